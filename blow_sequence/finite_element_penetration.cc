#include "blow_sequence/blow_rules.h"
#include "blow_sequence/finite_element_penetration_implementation.h"
#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "solver/current_mesh_quality.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetration_energy_audit.h"
#include "solver/penetrator_contact.h"
#include "solver/penetrator_surface_output.h"
#include "solver/plastic_zone.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/distributed/tria.h>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace penetrator::blow_sequence
{
  FiniteElementPenetration::Implementation::Implementation(const RunParameters &run, MPI_Comm comm,
                                                           geometry::SoilMesh<2> mesh)
      : parameters(run)
      , communicator(comm)
      , soil_mesh(std::move(mesh))
      , triangulation(std::make_unique<dealii::parallel::distributed::Triangulation<2>>(comm))
      , weight_gravity(run.impacts.include_weight ? run.gravity : 0.0)
  {
    const double shell_radius = parameters.penetrator.shell_radius;
    geometry::create_triangulation(soil_mesh, *triangulation);

    const geometry::PenetratorShape shape(shell_radius, parameters.penetrator.caliber_radius_head,
                                          parameters.penetrator.total_length);
    penetrator_mesh = geometry::mesh_penetrator_meridian(shape, parameters.mesh.penetrator_surface_size);
    surface = std::make_unique<geometry::RigidSurface<2>>(penetrator_mesh);
    penetrator_output = std::make_unique<solver::PenetratorSurfaceOutput<2>>(penetrator_mesh, communicator);
    plastic_zone_table = std::make_unique<solver::PlasticZoneTable>(
        (std::filesystem::path(parameters.output.directory) / "plastic_zone_solver.csv").string(),
        communicator);

    soil = std::make_unique<solver::ExplicitDynamics<2>>(*triangulation, parameters.engine,
                                                         parameters.soil.mohr_coulomb);
    const double k0 = 1.0 - std::sin(parameters.soil.mohr_coulomb.friction_angle);
    soil->set_geostatic_stress(k0);
    fresh_mesh_stable_time_step = soil->stable_time_step();

    solver::RigidBodyState<2> start;
    start.position[1] = -parameters.impacts.initial_embedment;
    contact = make_contact(start, parameters.contact.initial_penetration_tolerance);
  }

  namespace
  {
    std::string unsound_mesh_text(const unsigned int blow, const solver::LeastConvexCell<2> &cell,
                                  const double floor, const std::string &cause)
    {
      std::ostringstream text;
      text << "blow " << blow << ": " << cause << "; the least convex cell, at r = " << cell.centre[0] * 1e3
           << " mm, z = " << cell.centre[1] * 1e3 << " mm, has a scaled Jacobian of " << cell.scaled_jacobian
           << " (the floor within a blow is " << floor << ")";
      return text.str();
    }
  } // namespace

  std::unique_ptr<solver::PenetratorContact<2>>
  FiniteElementPenetration::Implementation::make_contact(const solver::RigidBodyState<2> &state,
                                                         const double penetration_tolerance)
  {
    solver::ContactParameters contact_parameters = parameters.contact;
    contact_parameters.initial_penetration_tolerance = penetration_tolerance;
    solver::RigidBody<2> body;
    body.mass = parameters.penetrator.mass;
    body.gravity = weight_gravity;
    return std::make_unique<solver::PenetratorContact<2>>(
        *soil, communicator, *surface, parameters.soil_domain.guide_rod_radius, contact_parameters,
        parameters.soil.interface_friction_angle, parameters.engine.cfl_safety_factor, body, state);
  }

  double FiniteElementPenetration::Implementation::settling_body_damping() const
  {
    return blow_sequence::settling_body_damping(parameters, -contact->tip_height());
  }

  double FiniteElementPenetration::Implementation::kinetic_energy() const
  {
    return soil->energy_balance().kinetic + contact->energies().body_kinetic;
  }

  EnergyTotals FiniteElementPenetration::Implementation::energy_totals() const
  {
    const solver::ContactEnergies c = contact->energies();
    EnergyTotals e;
    e.terms = solver::penetration_energy_terms(soil->energy_balance(), c);
    e.rod_work = c.rod_work_on_soil;
    e.bottom_displacement =
        bottom_displacement_offset + soil->mean_boundary_displacement(geometry::soil_boundary_id::bottom, 1);
    return e;
  }

  BlowRecord FiniteElementPenetration::Implementation::run_until_rest(
      const unsigned int blow, const EnergyTotals &before, const std::function<void(double)> &frame_writer,
      const bool settling_only)
  {
    const auto &sequence = parameters.blow_sequence;
    const double start_depth = -contact->tip_height();
    const double start_time = soil->time();
    contact->update_penalty();

    BlowRules rules(sequence, parameters.impacts.impact_energy, weight_gravity != 0.0,
                    soil->energy_balance().plastic_dissipation, settling_only);
    unsigned int steps = 0, frames_written = 0;
    double peak_force = 0.0, peak_rod_force = 0.0;
    double flight_time = 0.0;
    BlowPhases phases;
    // A cell's shape changes over many steps: the penetrator moves at most
    // V dt = 2.2 m/s x 2.8 us = 6 um a step in the reference case (V of 1 J
    // on 0.42 kg, the step measured at blow 10), 0.3 mm over 50 steps against
    // its 2 mm cells near the axis. An element inverted within a step is
    // caught by the engine itself.
    constexpr unsigned int steps_between_quality_checks = 50;
    const double quality_floor = sequence.remeshing.floor_within_blow();
    const auto throw_unsound_mesh = [&](const std::string &cause) {
      const solver::LeastConvexCell<2> cell = solver::find_least_convex_cell(*soil, communicator);
      throw UnsoundMeshError(unsound_mesh_text(blow, cell, quality_floor, cause));
    };
    bool inertia_scaled = false;
    const auto start_damped_settling = [&] {
      soil->set_local_damping(sequence.settling_damping_factor);
      contact->set_body_damping(settling_body_damping());
      if (sequence.settling_mass_scaling)
        {
          soil->set_inertial_density_floor(parameters.soil.density);
          contact->update_penalty();
          inertia_scaled = true;
        }
    };
    if (settling_only)
      start_damped_settling();
    for (;;)
      {
        try
          {
            soil->advance();
          }
        catch (const solver::InvertedElementError &error)
          {
            throw_unsound_mesh(error.what());
          }
        ++steps;
        if (steps % steps_between_quality_checks == 0 &&
            solver::find_least_convex_cell(*soil, communicator).scaled_jacobian <= quality_floor)
          throw_unsound_mesh("a cell reached the floor of its scaled Jacobian");
        const double force = contact->axial_contact_force();
        peak_force = std::max(peak_force, force);
        peak_rod_force = std::max(peak_rod_force, contact->guide_rod_force());
        const BlowRules::PenetrationEvent event =
            rules.after_step(contact->axial_velocity(), soil->energy_balance().plastic_dissipation);
        if (event != BlowRules::PenetrationEvent::none && rules.stops() == 1)
          phases.first_stop_depth = -contact->tip_height();
        if (event == BlowRules::PenetrationEvent::penetration_ended)
          {
            phases.penetration_steps = steps;
            phases.penetration_time = soil->time() - start_time + flight_time;
            if (rules.damped_settling())
              start_damped_settling();
          }
        // A rebounding penetrator flies clear of a soil at rest: its flight is
        // exact without stepping the soil (PenetratorContact::fly_freely).
        if (rules.may_fly(force, soil->energy_balance().kinetic))
          flight_time +=
              contact->fly_freely(sequence.maximum_blow_duration - (soil->time() - start_time) - flight_time);
        const double time_in_blow = soil->time() - start_time + flight_time;

        if (frame_writer && frames_written + 1 < sequence.frames_per_blow &&
            time_in_blow >= (frames_written + 1) * sequence.sub_blow_frame_interval)
          {
            ++frames_written;
            frame_writer(time_in_blow);
          }

        if (rules.at_rest(steps, time_in_blow, contact->axial_velocity(), force,
                          [&] { return soil->energy_balance().kinetic; }))
          break;
        if (time_in_blow > sequence.maximum_blow_duration)
          {
            std::ostringstream message;
            message << "blow " << blow << " has not come to rest after " << time_in_blow
                    << " s = Blow sequence/Maximum blow duration (kinetic energy " << kinetic_energy()
                    << " J, rest threshold " << rules.rest_energy() << " J, penetrator velocity "
                    << contact->axial_velocity() << " m/s): raise the maximum duration or the rest "
                    << "threshold, or check for a soil that cannot stop the penetrator";
            throw std::runtime_error(message.str());
          }
      }

    soil->set_local_damping(0.0);
    contact->set_body_damping(0.0);
    if (inertia_scaled)
      {
        soil->set_inertial_density_floor(0.0);
        contact->update_penalty();
      }
    if (rules.penetrating())
      {
        phases.penetration_steps = steps;
        phases.penetration_time = soil->time() - start_time + flight_time;
      }
    phases.stops = rules.stops();
    if (phases.stops == 0)
      phases.first_stop_depth = -contact->tip_height();
    phases.settling_steps = steps - phases.penetration_steps;
    phases.settling_time = soil->time() - start_time + flight_time - phases.penetration_time;
    phases.flight_time = flight_time;

    const EnergyTotals after = energy_totals();
    const solver::PenetrationEnergyTerms &a = after.terms, &b = before.terms;
    BlowRecord record;
    record.blow = blow;
    record.depth = -contact->tip_height();
    record.increment = record.depth - start_depth;
    record.peak_force = peak_force;
    record.impact_energy = a.input - b.input;
    record.plastic_work = a.plastic - b.plastic;
    record.viscous_work = a.viscous - b.viscous;
    record.damping_work = a.damping - b.damping;
    record.phases = phases;
    record.friction_work = a.friction - b.friction;
    record.contact_correction_work = a.contact_correction - b.contact_correction;
    record.absorbed = a.absorbed - b.absorbed;
    record.elastic_energy_change = a.stored - b.stored;
    record.kinetic_energy_change = a.kinetic - b.kinetic;
    record.gravity_work = a.gravity - b.gravity;
    record.energy_residual = a.residual() - b.residual();
    record.rod_work = after.rod_work - before.rod_work;
    record.peak_rod_force = peak_rod_force;
    record.bottom_displacement = after.bottom_displacement;
    record.bottom_drift = after.bottom_displacement - before.bottom_displacement;
    record.simulated_time = soil->time() - start_time + flight_time;
    record.steps = steps;
    const geometry::MeshQuality quality = solver::compute_current_mesh_quality(*soil, communicator);
    if (quality.min_scaled_jacobian <= quality_floor)
      throw_unsound_mesh("a cell reached the floor of its scaled Jacobian at rest");
    record.min_scaled_jacobian = quality.min_scaled_jacobian;
    record.max_aspect_ratio = quality.max_aspect_ratio;
    return record;
  }

  FiniteElementPenetration::FiniteElementPenetration(const RunParameters &parameters, MPI_Comm communicator)
      : impl(std::make_unique<Implementation>(parameters, communicator,
                                              geometry::generate_on_root_and_broadcast<2>(
                                                  [&] {
                                                    return geometry::mesh_axisymmetric_soil(
                                                        parameters.soil_domain, parameters.mesh,
                                                        parameters.penetrator.shell_radius);
                                                  },
                                                  communicator)))
  {
  }

  FiniteElementPenetration::~FiniteElementPenetration() = default;

  BlowRecord FiniteElementPenetration::settle()
  {
    const EnergyTotals before = impl->energy_totals();
    return impl->run_until_rest(0, before, {});
  }

  BlowRecord FiniteElementPenetration::strike(const unsigned int blow,
                                              const std::function<void(double)> &frame_writer)
  {
    const EnergyTotals before = impl->energy_totals();
    const double mass = impl->parameters.penetrator.mass;
    dealii::Tensor<1, 2> strike;
    strike[1] = -std::sqrt(2.0 * impl->parameters.impacts.impact_energy / mass);
    impl->contact->set_body_velocity(strike);
    return impl->run_until_rest(blow, before, frame_writer);
  }

  double FiniteElementPenetration::tip_depth() const
  {
    return -impl->contact->tip_height();
  }

  double FiniteElementPenetration::stable_time_step() const
  {
    return impl->soil->stable_time_step();
  }

  double FiniteElementPenetration::fresh_mesh_stable_time_step() const
  {
    return impl->fresh_mesh_stable_time_step;
  }

  unsigned long long FiniteElementPenetration::n_cells() const
  {
    return impl->triangulation->n_global_active_cells();
  }

  void FiniteElementPenetration::write_frame(const unsigned int frame, const double time_value)
  {
    impl->soil->write_output(impl->parameters.output.directory, "solution", frame, time_value);
    impl->penetrator_output->write(impl->parameters.output.directory, "penetrator", frame, time_value,
                                   impl->contact->tip_height());
    impl->plastic_zone_table->add(
        time_value,
        solver::measure_plastic_zone(*impl->soil, impl->parameters.output.plastic_strain_threshold,
                                     impl->contact->tip_height(), impl->communicator));
  }

  ResistanceCurve FiniteElementPenetration::push_at_constant_speed(
      const double push_speed, const double maximum_depth, const double recording_interval,
      const std::function<void(const ResistanceSample &)> &on_record)
  {
    Implementation &m = *impl;
    const double start_depth = tip_depth();
    const double start_time = m.soil->time();
    const double start_plastic = m.soil->energy_balance().plastic_dissipation;
    m.contact->update_penalty();
    m.contact->prescribe_axial_velocity(-push_speed);
    const double start_drive_work = m.contact->energies().drive_work;

    ResistanceCurve curve;
    unsigned int steps = 0;
    const auto record = [&] {
      ResistanceSample sample;
      sample.depth = tip_depth();
      const std::array<double, 2> parts = m.contact->axial_contact_force_parts();
      sample.nose_force = parts[0];
      sample.shell_force = parts[1];
      sample.total_force = m.contact->axial_contact_force();
      const solver::ContactEnergies contact_energies = m.contact->energies();
      const solver::EnergyBalance soil_energies = m.soil->energy_balance();
      sample.kinetic_energy = soil_energies.kinetic + contact_energies.body_kinetic;
      sample.plastic_work = soil_energies.plastic_dissipation - start_plastic;
      sample.drive_work = contact_energies.drive_work - start_drive_work;
      sample.steps = steps;
      sample.time = m.soil->time() - start_time;
      curve.samples.push_back(sample);
      if (on_record)
        on_record(sample);
    };

    record();
    // Depths are compared with a margin of round-off: the tip moves by sums of v dt.
    const double margin = 1e-9 * recording_interval;
    unsigned int next_row = 1;
    try
      {
        while (tip_depth() < maximum_depth)
          {
            m.soil->advance();
            ++steps;
            if (tip_depth() - start_depth >= next_row * recording_interval - margin)
              {
                record();
                while (tip_depth() - start_depth >= next_row * recording_interval - margin)
                  ++next_row;
              }
          }
        std::ostringstream reason;
        reason << "reached Resistance curve/Maximum depth = " << maximum_depth << " m";
        curve.stop_reason = reason.str();
        curve.reached_maximum_depth = true;
      }
    catch (const std::runtime_error &error)
      {
        std::ostringstream reason;
        reason << "stopped at a tip depth of " << tip_depth() * 1e3 << " mm: " << error.what();
        curve.stop_reason = reason.str();
      }
    return curve;
  }
} // namespace penetrator::blow_sequence
