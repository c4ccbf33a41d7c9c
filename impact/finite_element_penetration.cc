#include "impact/finite_element_penetration.h"

#include "geometry/mesh_quality.h"
#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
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

namespace penetrator::impact
{
  namespace
  {
    // The cumulative energy terms the per-blow audit takes differences of.
    struct EnergyTotals
    {
      double kinetic = 0.0; ///< soil and penetrator, less the step-change energy of central differences
      double stored = 0.0;  ///< soil elastic energy change plus contact springs
      double plastic = 0.0;
      double friction = 0.0;
      double absorbed = 0.0;
      double gravity = 0.0; ///< gravity on soil and penetrator, and the supports of the soil's weight
      double internal = 0.0;
      double soil_elastic = 0.0;
    };
  } // namespace

  struct FiniteElementPenetration::Implementation
  {
    Implementation(const RunParameters &parameters, MPI_Comm communicator);

    EnergyTotals energy_totals() const;
    double kinetic_energy() const;
    /// Runs from the current state until rest; the body's velocity is already set.
    BlowRecord run_until_rest(unsigned int blow, double impact_energy, const EnergyTotals &before,
                              const std::function<void(double)> &frame_writer);

    RunParameters parameters;
    MPI_Comm communicator;
    dealii::parallel::distributed::Triangulation<2> triangulation;
    geometry::PenetratorBoundaryMesh<2> penetrator_mesh;
    std::unique_ptr<geometry::RigidSurface<2>> surface;
    std::unique_ptr<solver::ExplicitDynamics<2>> soil;
    std::unique_ptr<solver::PenetratorContact<2>> contact;
    std::unique_ptr<solver::PenetratorSurfaceOutput<2>> penetrator_output;
    std::unique_ptr<solver::PlasticZoneTable> plastic_zone_table;
    double weight_gravity; ///< gravity acting on the penetrator, m/s^2 (0 without Include weight)
  };

  FiniteElementPenetration::Implementation::Implementation(const RunParameters &run, MPI_Comm comm)
      : parameters(run)
      , communicator(comm)
      , triangulation(comm)
      , weight_gravity(run.impacts.include_weight ? run.gravity : 0.0)
  {
    const double shell_radius = parameters.penetrator.shell_radius;
    const geometry::SoilMesh<2> mesh = geometry::generate_on_root_and_broadcast<2>(
        [&] {
          return geometry::mesh_axisymmetric_soil(parameters.soil_domain, parameters.mesh, shell_radius);
        },
        communicator);
    geometry::create_triangulation(mesh, triangulation);

    const geometry::PenetratorShape shape(shell_radius, parameters.penetrator.caliber_radius_head,
                                          parameters.penetrator.total_length);
    penetrator_mesh = geometry::mesh_penetrator_meridian(shape, parameters.mesh.penetrator_surface_size);
    surface = std::make_unique<geometry::RigidSurface<2>>(penetrator_mesh);
    penetrator_output = std::make_unique<solver::PenetratorSurfaceOutput<2>>(penetrator_mesh, communicator);
    plastic_zone_table = std::make_unique<solver::PlasticZoneTable>(
        (std::filesystem::path(parameters.output.directory) / "plastic_zone_solver.csv").string(),
        communicator);

    soil = std::make_unique<solver::ExplicitDynamics<2>>(triangulation, parameters.engine,
                                                         parameters.soil.mohr_coulomb);
    const double k0 = 1.0 - std::sin(parameters.soil.mohr_coulomb.friction_angle);
    soil->set_geostatic_stress(k0);

    solver::RigidBody<2> body;
    body.mass = parameters.penetrator.mass;
    body.gravity = weight_gravity;
    solver::RigidBodyState<2> start;
    start.position[1] = -parameters.impacts.initial_embedment;
    contact = std::make_unique<solver::PenetratorContact<2>>(
        *soil, communicator, *surface, parameters.soil_domain.guide_rod_radius, parameters.contact,
        parameters.soil.interface_friction_angle, parameters.engine.cfl_safety_factor, body, start);
  }

  double FiniteElementPenetration::Implementation::kinetic_energy() const
  {
    return soil->energy_balance().kinetic + contact->energies().body_kinetic;
  }

  EnergyTotals FiniteElementPenetration::Implementation::energy_totals() const
  {
    const solver::EnergyBalance s = soil->energy_balance();
    const solver::ContactEnergies c = contact->energies();
    EnergyTotals e;
    e.kinetic = s.kinetic + c.body_kinetic - s.step_change_energy - c.body_step_change_energy;
    e.soil_elastic = s.elastic_energy_change;
    // Re-scaling the penalty springs at a blow's start changes their energy without work.
    e.stored = s.elastic_energy_change + c.stored_penalty_energy - c.penalty_update_energy;
    e.plastic = s.plastic_dissipation;
    e.friction = c.friction_dissipation;
    e.absorbed = s.absorbed;
    // The engine's external work is the contact's work on the soil plus the
    // work of the supports that carry the geostatic stress at the far boundaries.
    e.gravity = s.gravity_work + c.body_gravity_work + (s.external_work - c.work_on_soil);
    e.internal = s.internal_work;
    return e;
  }

  BlowRecord FiniteElementPenetration::Implementation::run_until_rest(
      const unsigned int blow, const double impact_energy, const EnergyTotals &before,
      const std::function<void(double)> &frame_writer)
  {
    const auto &sequence = parameters.blow_sequence;
    const double reference_energy = parameters.impacts.impact_energy;
    const double rest_energy = sequence.rest_kinetic_energy_fraction * reference_energy;
    const double start_depth = -contact->tip_height();
    const double start_time = soil->time();
    contact->update_penalty();

    // The soil's kinetic energy is sampled every few steps: the hold time spans hundreds.
    constexpr unsigned int steps_between_rest_tests = 10;
    unsigned int steps = 0, frames_written = 0;
    double peak_force = 0.0;
    double quiet_since = -1.0;
    double flight_time = 0.0;
    for (;;)
      {
        soil->advance();
        ++steps;
        const double force = contact->axial_contact_force();
        peak_force = std::max(peak_force, force);
        // A rebounding penetrator flies clear of a soil at rest: its flight is
        // exact without stepping the soil (PenetratorContact::fly_freely).
        if (force == 0.0 && soil->energy_balance().kinetic < rest_energy)
          flight_time +=
              contact->fly_freely(sequence.maximum_blow_duration - (soil->time() - start_time) - flight_time);
        const double time_in_blow = soil->time() - start_time + flight_time;

        if (frame_writer && frames_written + 1 < sequence.frames_per_blow &&
            time_in_blow >= (frames_written + 1) * sequence.sub_blow_frame_interval)
          {
            ++frames_written;
            frame_writer(time_in_blow);
          }

        // At rest: the penetrator slower than the rest velocity at every step
        // of the hold time, and the soil's kinetic energy below its threshold.
        if (std::abs(contact->axial_velocity()) >= sequence.rest_velocity)
          quiet_since = -1.0;
        else if (steps % steps_between_rest_tests == 0)
          {
            if (soil->energy_balance().kinetic >= rest_energy)
              quiet_since = -1.0;
            else if (quiet_since < 0.0)
              quiet_since = time_in_blow;
            else if (time_in_blow - quiet_since >= sequence.rest_hold_time)
              break;
          }
        if (time_in_blow > sequence.maximum_blow_duration)
          {
            std::ostringstream message;
            message << "blow " << blow << " has not come to rest after " << time_in_blow
                    << " s = Blow sequence/Maximum blow duration (kinetic energy " << kinetic_energy()
                    << " J, rest threshold " << rest_energy << " J, penetrator velocity "
                    << contact->axial_velocity() << " m/s): raise the maximum duration or the rest "
                    << "threshold, or check for a soil that cannot stop the penetrator";
            throw std::runtime_error(message.str());
          }
      }

    const EnergyTotals after = energy_totals();
    BlowRecord record;
    record.blow = blow;
    record.depth = -contact->tip_height();
    record.increment = record.depth - start_depth;
    record.peak_force = peak_force;
    record.impact_energy = impact_energy;
    record.plastic_work = after.plastic - before.plastic;
    record.friction_work = after.friction - before.friction;
    record.absorbed = after.absorbed - before.absorbed;
    record.elastic_energy_change = after.stored - before.stored;
    record.kinetic_energy_change = after.kinetic - before.kinetic;
    record.gravity_work = after.gravity - before.gravity;
    record.viscous_work =
        (after.internal - before.internal) - (after.soil_elastic - before.soil_elastic) - record.plastic_work;
    record.energy_residual = record.impact_energy + record.gravity_work -
                             (record.plastic_work + record.friction_work + record.absorbed +
                              record.elastic_energy_change + record.kinetic_energy_change);
    record.simulated_time = soil->time() - start_time + flight_time;
    record.steps = steps;
    record.min_scaled_jacobian = geometry::compute_mesh_quality(triangulation).min_scaled_jacobian;
    return record;
  }

  FiniteElementPenetration::FiniteElementPenetration(const RunParameters &parameters, MPI_Comm communicator)
      : impl(std::make_unique<Implementation>(parameters, communicator))
  {
  }

  FiniteElementPenetration::~FiniteElementPenetration() = default;

  BlowRecord FiniteElementPenetration::settle()
  {
    const EnergyTotals before = impl->energy_totals();
    return impl->run_until_rest(0, 0.0, before, {});
  }

  BlowRecord FiniteElementPenetration::strike(const unsigned int blow,
                                              const std::function<void(double)> &frame_writer)
  {
    const EnergyTotals before = impl->energy_totals();
    const double input_before = impl->contact->energies().body_kinetic_input;
    const double mass = impl->parameters.penetrator.mass;
    dealii::Tensor<1, 2> strike;
    strike[1] = -std::sqrt(2.0 * impl->parameters.impacts.impact_energy / mass);
    impl->contact->set_body_velocity(strike);
    const double impact_energy = impl->contact->energies().body_kinetic_input - input_before;
    return impl->run_until_rest(blow, impact_energy, before, frame_writer);
  }

  double FiniteElementPenetration::tip_depth() const
  {
    return -impl->contact->tip_height();
  }

  unsigned long long FiniteElementPenetration::n_cells() const
  {
    return impl->triangulation.n_global_active_cells();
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
} // namespace penetrator::impact
