#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "impact/blow_rules.h"
#include "impact/finite_element_penetration_implementation.h"
#include "impact/remeshing_table.h"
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
#include <optional>
#include <sstream>
#include <stdexcept>

namespace penetrator::impact
{
  namespace
  {
    /// The soil mesh of Soil domain and Mesh in @p dim dimensions, made on rank 0.
    template <int dim>
    geometry::SoilMesh<dim> initial_soil_mesh(const RunParameters &parameters, MPI_Comm communicator)
    {
      return geometry::generate_on_root_and_broadcast<dim>(
          [&] {
            const double shell_radius = parameters.penetrator.shell_radius;
            if constexpr (dim == 2)
              return geometry::mesh_axisymmetric_soil(parameters.soil_domain, parameters.mesh, shell_radius);
            else if (parameters.soil_domain.geometry == geometry::SoilDomain::Geometry::half_cylinder)
              return geometry::mesh_half_cylinder_soil(parameters.soil_domain, parameters.mesh, shell_radius);
            else
              return geometry::mesh_quarter_cylinder_soil(parameters.soil_domain, parameters.mesh,
                                                          shell_radius);
          },
          communicator);
    }
  } // namespace

  template <int dim>
  PenetrationModel<dim>::PenetrationModel(const RunParameters &run, MPI_Comm comm,
                                          geometry::SoilMesh<dim> mesh)
      : parameters(run)
      , communicator(comm)
      , soil_mesh(std::move(mesh))
      , triangulation(std::make_unique<dealii::parallel::distributed::Triangulation<dim>>(comm))
      , weight_gravity(run.impacts.include_weight ? run.gravity : 0.0)
  {
    const double shell_radius = parameters.penetrator.shell_radius;
    geometry::create_triangulation(soil_mesh, *triangulation);

    const geometry::PenetratorShape shape(shell_radius, parameters.penetrator.caliber_radius_head,
                                          parameters.penetrator.total_length);
    const double surface_size = parameters.mesh.penetrator_surface_size;
    geometry::PenetratorBoundaryMesh<2> meridian = geometry::mesh_penetrator_meridian(shape, surface_size);
    if constexpr (dim == 2)
      penetrator_output = std::make_unique<solver::PenetratorSurfaceOutput<2>>(meridian, communicator);
    else
      penetrator_output = std::make_unique<solver::PenetratorSurfaceOutput<3>>(
          geometry::mesh_penetrator_surface(shape, surface_size), communicator);
    surface = std::make_unique<Surface>(std::move(meridian));
    plastic_zone_table = std::make_unique<solver::PlasticZoneTable>(
        (std::filesystem::path(parameters.output.directory) / "plastic_zone_solver.csv").string(),
        communicator);
    shell_gap_table = std::make_unique<solver::ShellGapTable>(
        (std::filesystem::path(parameters.output.directory) / "shell_gap.csv").string(), communicator);

    soil = std::make_unique<solver::ExplicitDynamics<dim>>(*triangulation, parameters.engine,
                                                           parameters.soil.mohr_coulomb);
    const double k0 = 1.0 - std::sin(parameters.soil.mohr_coulomb.friction_angle);
    soil->set_geostatic_stress(k0);
    if (parameters.soil_domain.stone_radius > 0.0)
      {
        // The rigid stone: its nodes held where they are, in every direction.
        const auto in_stone = [domain = parameters.soil_domain](const dealii::Point<dim> &x) {
          return domain.in_stone(x);
        };
        for (unsigned int d = 0; d < dim; ++d)
          soil->prescribe_velocity(in_stone, d, [](double) { return 0.0; });
      }
    fresh_mesh_stable_time_step = soil->stable_time_step();

    solver::RigidBodyState<dim> start;
    start.position[dim - 1] = -parameters.impacts.initial_embedment;
    contact = make_contact(start, parameters.contact.initial_penetration_tolerance);
  }

  namespace
  {
    template <int dim>
    std::string unsound_mesh_text(const unsigned int blow, const solver::LeastConvexCell<dim> &cell,
                                  const double floor, const std::string &cause)
    {
      std::ostringstream text;
      text << "blow " << blow << ": " << cause << "; the least convex cell, at ";
      if constexpr (dim == 2)
        text << "r = " << cell.centre[0] * 1e3 << " mm, z = " << cell.centre[1] * 1e3 << " mm";
      else
        text << "x = " << cell.centre[0] * 1e3 << " mm, y = " << cell.centre[1] * 1e3
             << " mm, z = " << cell.centre[2] * 1e3 << " mm";
      text << ", has a scaled Jacobian of " << cell.scaled_jacobian << " (the floor within a blow is "
           << floor << ")";
      return text.str();
    }
  } // namespace

  template <int dim>
  std::unique_ptr<solver::PenetratorContact<dim>>
  PenetrationModel<dim>::make_contact(const solver::RigidBodyState<dim> &state,
                                      const double penetration_tolerance)
  {
    solver::ContactParameters contact_parameters = parameters.contact;
    contact_parameters.initial_penetration_tolerance = penetration_tolerance;
    solver::RigidBody<dim> body;
    body.mass = whole_body_share() * parameters.penetrator.mass;
    body.gravity = weight_gravity;
    if (moves_sideways())
      body.free_directions[0] = true; // along x, in the half cylinder's symmetry plane
    return std::make_unique<solver::PenetratorContact<dim>>(
        *soil, communicator, *surface, parameters.soil_domain.guide_rod_radius, contact_parameters,
        parameters.soil.interface_friction_angle, parameters.engine.cfl_safety_factor, body, state);
  }

  const char *to_string(const RestMethod method)
  {
    switch (method)
      {
      case RestMethod::full_dynamics:
        return "full dynamics";
      case RestMethod::damped_settling:
        return "damped settling";
      case RestMethod::static_solve:
        return "static solve";
      case RestMethod::damped_settling_after_static_solve:
        return "damped settling after static solve";
      case RestMethod::damped_settling_then_static_solve:
        return "damped settling then static solve";
      }
    return "unknown";
  }

  template <int dim>
  double PenetrationModel<dim>::settling_body_damping() const
  {
    // Critical damping 2 sqrt(k M): the domain's stiffness and mass are both its share of the whole's.
    return whole_body_share() * impact::settling_body_damping(parameters, tip_depth());
  }

  template <int dim>
  double PenetrationModel<dim>::kinetic_energy() const
  {
    return soil->energy_balance().kinetic + contact->energies().body_kinetic;
  }

  template <int dim>
  EnergyTotals PenetrationModel<dim>::energy_totals() const
  {
    const solver::ContactEnergies c = contact->energies();
    EnergyTotals e;
    e.terms = solver::penetration_energy_terms(soil->energy_balance(), c);
    e.rod_work = c.rod_work_on_soil;
    e.bottom_displacement = bottom_displacement_offset +
                            soil->mean_boundary_displacement(geometry::soil_boundary_id::bottom, dim - 1);
    return e;
  }

  namespace
  {
    /// @p total + @p sign (@p a - @p b), term by term.
    void add_difference(solver::PenetrationEnergyTerms &total, const solver::PenetrationEnergyTerms &a,
                        const solver::PenetrationEnergyTerms &b, const double sign = 1.0)
    {
      const auto add = [&](double solver::PenetrationEnergyTerms::*term) {
        total.*term += sign * (a.*term - b.*term);
      };
      for (double solver::PenetrationEnergyTerms::*term :
           {&solver::PenetrationEnergyTerms::kinetic, &solver::PenetrationEnergyTerms::stored,
            &solver::PenetrationEnergyTerms::plastic, &solver::PenetrationEnergyTerms::viscous,
            &solver::PenetrationEnergyTerms::friction, &solver::PenetrationEnergyTerms::contact_correction,
            &solver::PenetrationEnergyTerms::absorbed, &solver::PenetrationEnergyTerms::damping,
            &solver::PenetrationEnergyTerms::gravity, &solver::PenetrationEnergyTerms::input,
            &solver::PenetrationEnergyTerms::remeshing})
        add(term);
    }
  } // namespace

  template <int dim>
  BlowRecord PenetrationModel<dim>::run_until_rest(const unsigned int blow, const EnergyTotals &before,
                                                   const std::function<void(double)> &frame_writer,
                                                   const bool settling_only,
                                                   const std::function<RemeshRecord()> &remesh_in_place)
  {
    const auto &sequence = parameters.blow_sequence;
    const double start_depth = -contact->tip_height();
    const double start_time = soil->time();
    // What the run reports is of the whole body: the domain holds its share of every force and energy.
    const double whole = 1.0 / whole_body_share();
    contact->update_penalty();

    // The rules' thresholds are fractions of the blow's energy: of the domain's share, like its kinetic
    // energy.
    BlowRules rules(sequence, whole_body_share() * parameters.impacts.impact_energy, weight_gravity != 0.0,
                    soil->energy_balance().plastic_dissipation, settling_only);
    unsigned int steps = 0, frames_written = 0;
    double peak_force = 0.0, peak_rod_force = 0.0, peak_lateral_force = 0.0;
    double flight_time = 0.0;
    BlowPhases phases;
    // A cell's shape changes over many steps: the penetrator moves at most
    // V dt a step, V = 2.18 m/s (1 J on 0.42 kg, about the fastest it moves
    // in a blow) and dt the reference mesh's stable step at rest, about
    // 2.0 us (1.16 us once a remesh cuts the loosened soil beside the shell
    // small; docs/measurements.md, Reference run): 4.4 um a step, 0.22 mm
    // over 50 steps, against its 2 mm cells near the axis. An element
    // inverted within a step is caught by the engine itself.
    constexpr unsigned int steps_between_quality_checks = 50;
    const double quality_floor = sequence.remeshing.floor_within_blow();
    unsigned int remeshes_tried = 0;
    const auto throw_unsound_mesh = [&](const std::string &cause) {
      const solver::LeastConvexCell<dim> cell = solver::find_least_convex_cell(*soil, communicator);
      std::string text = unsound_mesh_text(blow, cell, quality_floor, cause);
      if (remesh_in_place)
        text += " after " + std::to_string(remeshes_tried) +
                " remesh(es) within the blow (Remeshing/Maximum remeshes within a blow = " +
                std::to_string(sequence.remeshing.maximum_within_blow) + ")";
      throw UnsoundMeshError(text);
    };

    // The blow's audit over several meshes: each engine and contact books its
    // own totals, so the blow's terms are the sum of each mesh's differences
    // (`segment_start` is the current mesh's start), plus each transfer's
    // change of kinetic and stored energy, booked as remeshing energy.
    solver::PenetrationEnergyTerms earlier_meshes;
    EnergyTotals segment_start = before;
    double earlier_rod_work = 0.0;
    // The contact force on the new mesh is the record's once a step has found it.
    std::optional<std::size_t> record_awaiting_force;
    const auto remesh_within_blow = [&] {
      ++remeshes_tried;
      const EnergyTotals old_totals = energy_totals();
      const solver::EnergyBalance old_soil = soil->energy_balance();
      const solver::ContactEnergies old_contact = contact->energies();
      RemeshRecord record = remesh_in_place();
      if (record.accepted())
        {
          // The new contact starts with the body's state but without springs:
          // their energy is part of what the transfer changed.
          const solver::EnergyBalance new_soil = soil->energy_balance();
          const solver::ContactEnergies new_contact = contact->energies();
          const double kinetic_change =
              (new_soil.kinetic - old_soil.kinetic) + (new_contact.body_kinetic - old_contact.body_kinetic);
          const double stored_change =
              (new_soil.elastic_energy_change - old_soil.elastic_energy_change) +
              (new_soil.boundary_spring_energy - old_soil.boundary_spring_energy) +
              (new_contact.stored_penalty_energy - old_contact.stored_penalty_energy);
          add_difference(earlier_meshes, old_totals.terms, segment_start.terms);
          earlier_meshes.kinetic += kinetic_change;
          earlier_meshes.stored += stored_change;
          earlier_meshes.remeshing += kinetic_change + stored_change;
          earlier_rod_work += old_totals.rod_work - segment_start.rod_work;
          segment_start = energy_totals();
          record.remeshing_energy = whole * (kinetic_change + stored_change);
          record_awaiting_force = remeshes_within_blows.size();
        }
      remeshes_within_blows.push_back(record);
      return record.accepted();
    };

    bool inertia_scaled = false, damped = false;
    const auto start_damped_settling = [&] {
      damped = true;
      soil->set_local_damping(sequence.settling_damping_factor);
      contact->set_body_damping(settling_body_damping());
      if (sequence.settling_mass_scaling)
        {
          soil->set_inertial_density_floor(parameters.soil.density);
          contact->update_penalty();
          inertia_scaled = true;
        }
    };
    // The true masses and no dampers: for the rest, and for a static solve.
    const auto stop_damped_settling = [&] {
      soil->set_local_damping(0.0);
      contact->set_body_damping(0.0);
      if (inertia_scaled)
        {
          soil->set_inertial_density_floor(0.0);
          contact->update_penalty();
          inertia_scaled = false;
        }
    };
    // Rest = static solve: the equilibrium of the configuration at the end
    // of the penetration, in place of the damped settling; the damped
    // settling from the same state when it fails.
    phases.rest_method = sequence.settling == BlowSequenceParameters::Settling::damped
                             ? RestMethod::damped_settling
                             : RestMethod::full_dynamics;
    std::string rest_failure;
    double rest_closure = 0.0;
    // The static solve from the current state; @p after_settling: from the damped settling's rest.
    const auto rest_by_static_solve = [&](const bool after_settling) {
      solver::StaticRestControls controls;
      controls.tolerance = sequence.rest_tolerance;
      controls.maximum_iterations = sequence.rest_maximum_iterations;
      const double weight = whole_body_share() * parameters.penetrator.mass * weight_gravity;
      controls.reference_force = std::max({peak_force, weight, 1e-300});
      const solver::PenetrationEnergyTerms before_rest = energy_totals().terms;
      const solver::StaticRestReport report = soil->solve_static_rest(contact.get(), controls);
      phases.rest_iterations = report.iterations;
      phases.rest_wall_time = report.wall_time;
      if (!report.converged)
        {
          if (!after_settling)
            phases.rest_method = RestMethod::damped_settling_after_static_solve;
          rest_failure = report.failure;
          return false;
        }
      // The solve has no path in time: what it takes out is what closes the
      // balance between the state at the first stop and the rest, every
      // other term (the stored energies from the stresses and springs, the
      // plastic work and friction of the return, gravity) booked as in a
      // step. The solve's pseudo step books the kinetic energy and the
      // trapezoidal work of the unbalanced forces as damping; the rest,
      // what one large increment's trapezoidal rule leaves open (nodes that
      // leave the contact within it, the nodal against the material work),
      // is rest_closure.
      const solver::PenetrationEnergyTerms after_rest = energy_totals().terms;
      rest_closure = whole * (after_rest.residual() - before_rest.residual());
      phases.rest_method =
          after_settling ? RestMethod::damped_settling_then_static_solve : RestMethod::static_solve;
      phases.rest_residual = report.final_residual;
      phases.rest_depth_change = -report.body_displacement;
      phases.rest_energy = whole * (after_rest.damping - before_rest.damping) + rest_closure;
      return true;
    };

    // Rest = static solve with Rest solve start < 1: the static solve once
    // the damped settling has brought the kinetic energy below that fraction of W.
    bool static_rest_pending = false;
    const double static_rest_start_energy =
        sequence.rest_solve_start * whole_body_share() * parameters.impacts.impact_energy;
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
        if (record_awaiting_force)
          {
            remeshes_within_blows[*record_awaiting_force].axial_force_after =
                whole * contact->axial_contact_force();
            record_awaiting_force.reset();
          }
        // A remesh within the blow comes after this step's rules, so that the
        // step is judged on the mesh that took it and the next one starts on
        // the new mesh.
        bool remesh_due = false;
        if (steps % steps_between_quality_checks == 0)
          {
            const double quality = solver::find_least_convex_cell(*soil, communicator).scaled_jacobian;
            remesh_due = remesh_in_place && remeshes_tried < sequence.remeshing.maximum_within_blow &&
                         quality <= sequence.remeshing.within_blow_threshold;
            if (quality <= quality_floor && !remesh_due)
              throw_unsound_mesh("a cell reached the floor of its scaled Jacobian");
          }
        const double force = contact->axial_contact_force();
        peak_force = std::max(peak_force, force);
        if (moves_sideways())
          {
            const double lateral = contact->contact_force_on_body()[0];
            if (std::abs(lateral) > std::abs(peak_lateral_force))
              peak_lateral_force = lateral;
          }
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
              {
                const bool static_rest = sequence.rest == BlowSequenceParameters::Rest::static_solve;
                if (static_rest && sequence.rest_solve_start >= 1.0)
                  {
                    if (rest_by_static_solve(false))
                      break;
                  }
                else
                  static_rest_pending = static_rest;
                start_damped_settling();
              }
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

        if (static_rest_pending && kinetic_energy() < static_rest_start_energy)
          {
            // The damped settling has spent the soil's motion: the rest by the
            // static solve from here, undamped; damped again if it fails.
            static_rest_pending = false;
            stop_damped_settling();
            if (rest_by_static_solve(false))
              break;
            start_damped_settling();
          }
        if (rules.at_rest(steps, time_in_blow, contact->axial_velocity(), force,
                          [&] { return soil->energy_balance().kinetic; }))
          break;
        if (time_in_blow > sequence.maximum_blow_duration)
          {
            std::ostringstream message;
            message << "blow " << blow << " has not come to rest after " << time_in_blow
                    << " s = Blow sequence/Maximum blow duration (kinetic energy " << whole * kinetic_energy()
                    << " J, rest threshold " << whole * rules.rest_energy() << " J, penetrator velocity "
                    << contact->axial_velocity() << " m/s): raise the maximum duration or the rest "
                    << "threshold, or check for a soil that cannot stop the penetrator";
            throw std::runtime_error(message.str());
          }
        if (remesh_due)
          {
            if (remesh_within_blow())
              {
                // The new engine and contact start undamped.
                if (damped)
                  start_damped_settling();
              }
            else if (solver::find_least_convex_cell(*soil, communicator).scaled_jacobian <= quality_floor)
              throw_unsound_mesh(std::string("a cell reached the floor of its scaled Jacobian and the remesh "
                                             "within the blow was refused (") +
                                 to_string(remeshes_within_blows.back().outcome) +
                                 "): " + remeshes_within_blows.back().refusal_reason);
          }
      }

    stop_damped_settling();
    if (sequence.rest == BlowSequenceParameters::Rest::damped_settling_then_static_solve && !settling_only &&
        phases.rest_method == RestMethod::damped_settling)
      rest_by_static_solve(true);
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
    // With remeshes within the blow: the earlier meshes' terms, the transfers' and the current mesh's.
    solver::PenetrationEnergyTerms a = earlier_meshes;
    add_difference(a, after.terms, segment_start.terms);
    add_difference(a, before.terms, solver::PenetrationEnergyTerms());
    const solver::PenetrationEnergyTerms &b = before.terms;
    BlowRecord record;
    record.blow = blow;
    record.depth = -contact->tip_height();
    record.increment = record.depth - start_depth;
    record.peak_force = whole * peak_force;
    record.impact_energy = whole * (a.input - b.input);
    record.plastic_work = whole * (a.plastic - b.plastic);
    record.viscous_work = whole * (a.viscous - b.viscous);
    // The static solve's share is its own column (rest_energy).
    record.damping_work = whole * (a.damping - b.damping) - (phases.rest_energy - rest_closure);
    record.rest_failure = rest_failure;
    record.phases = phases;
    record.friction_work = whole * (a.friction - b.friction);
    record.contact_correction_work = whole * (a.contact_correction - b.contact_correction);
    record.absorbed = whole * (a.absorbed - b.absorbed);
    record.elastic_energy_change = whole * (a.stored - b.stored);
    record.kinetic_energy_change = whole * (a.kinetic - b.kinetic);
    record.gravity_work = whole * (a.gravity - b.gravity);
    record.energy_residual = whole * (a.residual() - b.residual()) - rest_closure;
    record.rod_work = whole * (earlier_rod_work + after.rod_work - segment_start.rod_work);
    record.peak_rod_force = whole * peak_rod_force;
    record.peak_lateral_force = whole * peak_lateral_force;
    record.lateral_offset = moves_sideways() ? contact->body_state().position[0] : 0.0;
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

  template <int dim>
  BlowRecord PenetrationModel<dim>::strike(const unsigned int blow,
                                           const std::function<void(double)> &frame_writer,
                                           const std::function<RemeshRecord()> &remesh_in_place)
  {
    const EnergyTotals before = energy_totals();
    dealii::Tensor<1, dim> strike_velocity;
    strike_velocity[dim - 1] =
        -std::sqrt(2.0 * parameters.impacts.impact_energy / parameters.penetrator.mass);
    contact->set_body_velocity(strike_velocity);
    return run_until_rest(blow, before, frame_writer, false, remesh_in_place);
  }

  template <int dim>
  void PenetrationModel<dim>::write_frame(const unsigned int frame, const double time_value)
  {
    soil->write_output(parameters.output.directory, "solution", frame, time_value);
    penetrator_output->write(parameters.output.directory, "penetrator", frame, time_value,
                             contact->tip_height());
    solver::PlasticZone zone = solver::measure_plastic_zone(*soil, parameters.output.plastic_strain_threshold,
                                                            contact->tip_height(), communicator);
    zone.volume_m3 /= whole_body_share();
    plastic_zone_table->add(time_value, zone);

    // The gap along the buried shell, at the stations of the penetrator's surface mesh.
    const double nose_length =
        geometry::ConcaveArcNose(parameters.penetrator.shell_radius, parameters.penetrator.caliber_radius_head)
            .length();
    solver::ShellGapTable::Frame gap;
    gap.time_value = time_value;
    gap.shell_axial_force_N = contact->axial_contact_force_parts()[1] / whole_body_share();
    gap.stations = solver::measure_shell_gap(*soil, contact->tip_height() + nose_length,
                                             parameters.penetrator.shell_radius,
                                             parameters.mesh.penetrator_surface_size, communicator);
    shell_gap_table->add(std::move(gap));
  }

  FiniteElementPenetration::FiniteElementPenetration(const RunParameters &parameters, MPI_Comm communicator)
      : impl(std::make_unique<Implementation>())
  {
    if (parameters.soil_domain.geometry == geometry::SoilDomain::Geometry::axisymmetric)
      impl->model = std::make_unique<PenetrationModel<2>>(parameters, communicator,
                                                          initial_soil_mesh<2>(parameters, communicator));
    else
      impl->model = std::make_unique<PenetrationModel<3>>(parameters, communicator,
                                                          initial_soil_mesh<3>(parameters, communicator));
  }

  FiniteElementPenetration::~FiniteElementPenetration() = default;

  BlowRecord FiniteElementPenetration::settle()
  {
    const std::function<RemeshRecord()> remesh = impl->remesh_within(0);
    return impl->visit([&](auto &m) { return m.run_until_rest(0, m.energy_totals(), {}, false, remesh); });
  }

  BlowRecord FiniteElementPenetration::strike(const unsigned int blow,
                                              const std::function<void(double)> &frame_writer)
  {
    const std::function<RemeshRecord()> remesh = impl->remesh_within(blow);
    return impl->visit([&](auto &m) { return m.strike(blow, frame_writer, remesh); });
  }

  double FiniteElementPenetration::tip_depth() const
  {
    return impl->visit([](const auto &m) { return m.tip_depth(); });
  }

  double FiniteElementPenetration::lowest_soil_density() const
  {
    return impl->visit([](const auto &m) { return m.soil->lowest_density(); });
  }

  double FiniteElementPenetration::stable_time_step() const
  {
    return impl->visit([](const auto &m) { return m.soil->stable_time_step(); });
  }

  double FiniteElementPenetration::fresh_mesh_stable_time_step() const
  {
    return impl->visit([](const auto &m) { return m.fresh_mesh_stable_time_step; });
  }

  unsigned long long FiniteElementPenetration::n_cells() const
  {
    return impl->visit([](const auto &m) { return m.triangulation->n_global_active_cells(); });
  }

  void FiniteElementPenetration::write_frame(const unsigned int frame, const double time_value)
  {
    impl->visit([&](auto &m) { m.write_frame(frame, time_value); });
  }

  ResistanceCurve FiniteElementPenetration::push_at_constant_speed(
      const double push_speed, const double maximum_depth, const double recording_interval,
      const std::function<void(const ResistanceSample &)> &on_record)
  {
    return impl->visit([&](auto &m) {
      return m.push_at_constant_speed(push_speed, maximum_depth, recording_interval, on_record);
    });
  }

  template <int dim>
  ResistanceCurve PenetrationModel<dim>::push_at_constant_speed(
      const double push_speed, const double maximum_depth, const double recording_interval,
      const std::function<void(const ResistanceSample &)> &on_record)
  {
    PenetrationModel &m = *this;
    const double whole = 1.0 / whole_body_share();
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
      sample.nose_force = whole * parts[0];
      sample.shell_force = whole * parts[1];
      sample.total_force = whole * m.contact->axial_contact_force();
      const solver::ContactEnergies contact_energies = m.contact->energies();
      const solver::EnergyBalance soil_energies = m.soil->energy_balance();
      sample.kinetic_energy = whole * (soil_energies.kinetic + contact_energies.body_kinetic);
      sample.plastic_work = whole * (soil_energies.plastic_dissipation - start_plastic);
      sample.drive_work = whole * (contact_energies.drive_work - start_drive_work);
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

  template struct PenetrationModel<2>;
  template struct PenetrationModel<3>;
} // namespace penetrator::impact
