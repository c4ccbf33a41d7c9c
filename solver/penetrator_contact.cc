#include "base/parameter_range_check.h"
#include "geometry/axial_clearance.h"
#include "geometry/rigid_surface_query.h"
#include "solver/penetrator_contact_implementation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deal.II/base/mpi.h>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace penetrator::solver
{
  namespace
  {
    constexpr double radians_per_degree = 3.14159265358979323846 / 180.0;
  } // namespace

  template <int dim>
  PenetratorContact<dim>::Implementation::Implementation(
      ExplicitDynamics<dim> &engine, MPI_Comm communicator, const geometry::RigidSurfaceQuery<dim> &surface,
      const double guide_rod_radius, const ContactParameters &parameters,
      const double interface_friction_angle, const double cfl_safety_factor, const RigidBody<dim> &body,
      const RigidBodyState<dim> &initial_state)
      : engine(engine)
      , communicator(communicator)
      , surface(surface)
      , guide_rod_radius(guide_rod_radius)
      , parameters(parameters)
      , friction_coefficient(std::tan(interface_friction_angle))
      , cfl_safety_factor(cfl_safety_factor)
      , body(body)
      , state(initial_state)
      , initial_tip_height(initial_state.position[dim - 1])
      , last_time(engine.time())
      , force_quantum(std::ldexp(1.0, std::ilogb(body.mass * std::max(body.gravity, 1.0)) - 40))
  {
    parameters.check();
    base::require_in_range(cfl_safety_factor > 0.0 && cfl_safety_factor <= 1.0,
                           "Time stepping/CFL safety factor", cfl_safety_factor, "", "(0, 1]");
    parameters.check_stability(cfl_safety_factor);
    base::require_in_range(interface_friction_angle >= 0.0 && interface_friction_angle < M_PI / 2.0,
                           "Soil/Interface friction angle", interface_friction_angle / radians_per_degree,
                           "deg", "[0, 90) deg");
    base::require_in_range(guide_rod_radius >= 0.0, "Soil domain/Guide-rod radius", guide_rod_radius, "m",
                           "[0, inf) m");
    base::require_in_range(body.mass > 0.0, "Penetrator/Mass", body.mass, "kg", "(0, inf) kg");
    base::require_in_range(body.gravity >= 0.0, "Environment/Gravity", body.gravity, "m/s^2",
                           "[0, inf) m/s^2");
    for (unsigned int d = 0; d < dim; ++d)
      if (!body.free_directions[d] && (state.velocity[d] != 0.0 || state.acceleration[d] != 0.0))
        throw std::invalid_argument("the rigid body's initial velocity and acceleration must vanish in its "
                                    "held directions");

    std::tie(box_lower, box_upper) = surface.bounding_box();
    // A node on the box's faces is inside by at most round-off; the margin
    // keeps it in the exact query.
    const double margin = 1e-9 * (box_upper - box_lower).norm();
    for (unsigned int d = 0; d < dim; ++d)
      {
        box_lower[d] -= margin;
        box_upper[d] += margin;
      }

    masses = engine.owned_node_masses();
    tangential_force.assign(masses.size(), Tensor<1, dim>());
    previous_force.assign(masses.size(), Tensor<1, dim>());
    previous_rod_force.assign(masses.size(), Tensor<1, dim>());
    update_penalty();
    applied_stiffness = normal_stiffness;
    penetration.assign(masses.size(), 0.0);
    touched.assign(masses.size(), Obstacle::none);
    contact_normal.assign(masses.size(), Tensor<1, dim>());
    sliding.assign(masses.size(), 0);

    body_energies.body_kinetic = body_energies.body_kinetic_input = body_kinetic(state.previous_time_step);
  }

  template <int dim>
  Obstacle PenetratorContact<dim>::Implementation::closest_obstacle(const Point<dim> &x, double &gap,
                                                                    Tensor<1, dim> &normal,
                                                                    std::int64_t &n_started_inside,
                                                                    double &deepest_start) const
  {
    gap = std::numeric_limits<double>::infinity();
    normal = Tensor<1, dim>();
    Obstacle obstacle = Obstacle::none;
    if (guide_rod_radius > 0.0)
      {
        gap = radial_direction(x, normal) - guide_rod_radius;
        obstacle = Obstacle::guide_rod;
      }
    Tensor<1, dim> lateral_offset = state.position;
    lateral_offset[dim - 1] = 0.0;
    const Point<dim> body_frame_point = x - lateral_offset;
    if (near_penetrator(body_frame_point))
      {
        const geometry::SurfaceProjection<dim> projection =
            surface.project(body_frame_point, state.position[dim - 1]);
        if (projection.signed_distance < gap)
          {
            gap = projection.signed_distance;
            normal = projection.outward_normal;
            obstacle = Obstacle::penetrator;
          }
        if (!checked_start && projection.signed_distance < -parameters.initial_penetration_tolerance)
          {
            n_started_inside += 1;
            deepest_start = std::max(deepest_start, -projection.signed_distance);
          }
      }
    return obstacle;
  }

  template <int dim>
  void PenetratorContact<dim>::Implementation::update_penalty()
  {
    // The engine's masses change with its inertial density floor.
    masses = engine.owned_node_masses();
    const std::vector<double> steps =
        parameters.penalty_frequency == ContactParameters::PenaltyFrequency::node
            ? engine.owned_node_stable_time_steps()
            : std::vector<double>(masses.size(), engine.stable_time_step());
    normal_stiffness.resize(masses.size());
    for (unsigned int i = 0; i < masses.size(); ++i)
      {
        const double omega = 2.0 * cfl_safety_factor / steps[i];
        normal_stiffness[i] = parameters.penalty_factor * masses[i] * omega * omega;
      }
  }

  template <int dim>
  void PenetratorContact<dim>::Implementation::advance_body(const double time_step)
  {
    // The same variable-step central differences as the engine's nodes,
    // including the kinetic energy a change of step creates.
    const double velocity_step = 0.5 * (state.previous_time_step + time_step);
    body_energies.body_step_change_energy += 0.5 * velocity_step *
                                             (state.previous_time_step - velocity_step) * body.mass *
                                             state.acceleration.norm_square();
    state.velocity += velocity_step * state.acceleration;
    state.position += time_step * state.velocity;
  }

  template <int dim>
  void PenetratorContact<dim>::Implementation::throw_if_started_inside(const unsigned int n_inside,
                                                                       const double deepest) const
  {
    if (n_inside == 0)
      return;
    std::ostringstream message;
    message << "the penetrator starts inside the soil beyond the guide rod: " << n_inside
            << " soil nodes lie up to " << deepest * 1e3
            << " mm inside it (Impacts/Initial embedment = " << -initial_tip_height << " m)";
    throw std::invalid_argument(message.str());
  }

  template <int dim>
  PenetratorContact<dim>::PenetratorContact(ExplicitDynamics<dim> &engine, MPI_Comm communicator,
                                            const geometry::RigidSurfaceQuery<dim> &surface,
                                            const double guide_rod_radius,
                                            const ContactParameters &parameters,
                                            const double interface_friction_angle,
                                            const double cfl_safety_factor, const RigidBody<dim> &body,
                                            const RigidBodyState<dim> &initial_state)
      : impl(std::make_unique<Implementation>(engine, communicator, surface, guide_rod_radius, parameters,
                                              interface_friction_angle, cfl_safety_factor, body,
                                              initial_state))
  {
    engine.set_nodal_force_callback(
        [this](const double time, const std::vector<Point<dim>> &positions,
               const std::vector<Tensor<1, dim>> &velocities,
               std::vector<Tensor<1, dim>> &forces) { apply(time, positions, velocities, forces); });
  }

  template <int dim>
  PenetratorContact<dim>::~PenetratorContact()
  {
    impl->engine.set_nodal_force_callback({});
  }

  template <int dim>
  void PenetratorContact<dim>::update_penalty()
  {
    impl->update_penalty();
  }

  template <int dim>
  void PenetratorContact<dim>::set_body_velocity(const Tensor<1, dim> &velocity)
  {
    Implementation &m = *impl;
    if (m.free_part(velocity) != velocity)
      throw std::invalid_argument("the rigid body cannot move in a held direction");
    const double before = m.body_kinetic(m.state.previous_time_step);
    m.state.velocity = velocity;
    const double after = m.body_kinetic(m.state.previous_time_step);
    m.body_energies.body_kinetic_input += after - before;
    m.body_energies.body_kinetic = after;
  }

  template <int dim>
  void PenetratorContact<dim>::set_body_damping(const double coefficient)
  {
    if (!(coefficient >= 0.0 && std::isfinite(coefficient)))
      throw std::invalid_argument("the body's damping coefficient = " + std::to_string(coefficient) +
                                  " N s/m is outside the allowed range [0, inf)");
    impl->body_damping = coefficient;
  }

  template <int dim>
  double PenetratorContact<dim>::tip_height() const
  {
    return impl->state.position[dim - 1];
  }

  template <int dim>
  double PenetratorContact<dim>::axial_velocity() const
  {
    return impl->state.velocity[dim - 1];
  }

  template <int dim>
  const RigidBodyState<dim> &PenetratorContact<dim>::body_state() const
  {
    return impl->state;
  }

  template <int dim>
  Tensor<1, dim> PenetratorContact<dim>::contact_force_on_body() const
  {
    return impl->force_on_body;
  }

  template <int dim>
  double PenetratorContact<dim>::axial_contact_force() const
  {
    return impl->force_on_body[dim - 1];
  }

  template <int dim>
  double PenetratorContact<dim>::guide_rod_force() const
  {
    return impl->rod_force;
  }

  template <int dim>
  unsigned int PenetratorContact<dim>::n_active_contact_nodes() const
  {
    return impl->n_active;
  }

  template <int dim>
  ContactEnergies PenetratorContact<dim>::energies() const
  {
    const Implementation &m = *impl;
    const double local[6] = {m.local_stored, m.local_friction, m.local_work_on_soil, m.local_penalty_update,
                             m.local_rod_work, m.local_correction};
    double global[6];
    MPI_Allreduce(local, global, 6, MPI_DOUBLE, MPI_SUM, m.communicator);
    ContactEnergies energies = m.body_energies;
    energies.stored_penalty_energy = global[0];
    energies.friction_dissipation = global[1];
    energies.work_on_soil = global[2];
    energies.penalty_update_energy = global[3];
    energies.rod_work_on_soil = global[4];
    energies.kinematic_correction_energy = global[5];
    return energies;
  }

  template <int dim>
  void PenetratorContact<dim>::apply(const double time, const std::vector<Point<dim>> &positions,
                                     const std::vector<Tensor<1, dim>> &velocities,
                                     std::vector<Tensor<1, dim>> &forces)
  {
    Implementation &m = *impl;
    const unsigned int n_nodes = m.masses.size();
    if (positions.size() != n_nodes || velocities.size() != n_nodes || forces.size() != n_nodes)
      throw std::logic_error("PenetratorContact: the engine's owned nodes changed");
    const double time_step = time - m.last_time;
    if (time_step < 0.0)
      throw std::logic_error("PenetratorContact: the engine's time went backwards");

    m.last_positions = positions;
    const Tensor<1, dim> body_displacement = -m.state.position;
    if (m.static_increment_pending)
      {
        // A static rest's pseudo step: the body moves as the solve says.
        Tensor<1, dim> move;
        move[dim - 1] = m.static_body_increment;
        m.state.position += move;
        m.state.velocity = time_step > 0.0 ? Tensor<1, dim>(move / time_step) : Tensor<1, dim>();
      }
    else if (time_step > 0.0)
      m.advance_body(time_step);
    const Tensor<1, dim> displacement = body_displacement + m.state.position;

    const double kt_ratio = m.parameters.tangential_penalty_ratio;

    // Forces on the body (dim, in units of force_quantum), active nodes,
    // nodes started inside: one reduction per step. Integers add exactly in
    // any order, so the body moves bit for bit alike on any number of ranks
    // (see OrderIndependentSum for why that matters here).
    std::array<std::int64_t, dim + 3> local_sums = {};
    double deepest_start = 0.0;
    m.local_stored = 0.0;
    if (m.parameters.method == ContactParameters::Method::kinematic)
      m.kinematic_forces(time_step, displacement, positions, velocities, forces, local_sums, deepest_start);
    else
    for (unsigned int i = 0; i < n_nodes; ++i)
      {
        double gap;
        Tensor<1, dim> normal;
        const Obstacle obstacle = m.closest_obstacle(positions[i], gap, normal, local_sums[dim + 1], deepest_start);

        Tensor<1, dim> force;
        Tensor<1, dim> &history = m.tangential_force[i];
        const double kn = m.normal_stiffness[i];
        const double kt = kt_ratio * kn;
        if (gap < 0.0)
          {
            const double penetration = -gap;
            const double normal_force = kn * penetration;
            const Tensor<1, dim> obstacle_velocity =
                obstacle == Obstacle::penetrator ? m.state.velocity : Tensor<1, dim>();
            const Tensor<1, dim> relative_motion = time_step * (velocities[i] - obstacle_velocity);
            const Tensor<1, dim> tangential_motion = relative_motion - (relative_motion * normal) * normal;
            const Tensor<1, dim> carried = history - (history * normal) * normal;
            const Tensor<1, dim> trial = carried - kt * tangential_motion;
            // The rod stands in for the symmetry axis, which carries no shear: frictionless.
            const double cap = obstacle == Obstacle::guide_rod ? 0.0 : m.friction_coefficient * normal_force;
            const double trial_norm = trial.norm();
            Tensor<1, dim> tangential = trial;
            m.touched[i] = obstacle;
            m.contact_normal[i] = normal;
            m.sliding[i] = trial_norm > cap;
            if (trial_norm > cap)
              {
                tangential = (cap / trial_norm) * trial;
                // The slip is the tangential motion the stick spring did not take up.
                const Tensor<1, dim> slip = (tangential - trial) / kt;
                m.local_friction -= 0.5 * ((carried + tangential) * slip);
              }
            // A node in contact across update_penalty(): the trapezoidal work
            // of this step differs from the change of spring energy by
            // 1/2 (k' - k) p^n p^{n+1} + 1/2 |f_t^n|^2 (1/k_t' - 1/k_t).
            const double old_kn = m.applied_stiffness[i];
            if (old_kn != kn && m.penetration[i] > 0.0)
              m.local_penalty_update += 0.5 * (kn - old_kn) * m.penetration[i] * penetration +
                                        0.5 * carried.norm_square() * (1.0 / kt - 1.0 / (kt_ratio * old_kn));
            history = tangential;
            force = normal_force * normal + tangential;
            m.local_stored += 0.5 * kn * penetration * penetration + 0.5 * tangential.norm_square() / kt;
            m.penetration[i] = penetration;
            local_sums[dim] += 1;
            if (obstacle == Obstacle::penetrator)
              for (unsigned int d = 0; d < dim; ++d)
                local_sums[d] -= std::llrint(force[d] / m.force_quantum);
            else
              local_sums[dim + 2] += std::llrint(normal_force / m.force_quantum);
          }
        else
          {
            m.penetration[i] = 0.0;
            m.touched[i] = Obstacle::none;
            // The stick spring of a node that lets go releases its energy: dissipated.
            m.local_friction += 0.5 * history.norm_square() / kt;
            history = Tensor<1, dim>();
          }
        m.applied_stiffness[i] = kn;
        forces[i] = force;
        m.local_work_on_soil += 0.5 * ((m.previous_force[i] + force) * (time_step * velocities[i]));
        m.previous_force[i] = force;
        const Tensor<1, dim> rod_force =
            (gap < 0.0 && obstacle == Obstacle::guide_rod) ? force : Tensor<1, dim>();
        m.local_rod_work += 0.5 * ((m.previous_rod_force[i] + rod_force) * (time_step * velocities[i]));
        m.previous_rod_force[i] = rod_force;
      }

    std::array<std::int64_t, dim + 3> sums;
    MPI_Allreduce(local_sums.data(), sums.data(), sums.size(), MPI_INT64_T, MPI_SUM, m.communicator);
    if (!m.checked_start)
      {
        deepest_start = dealii::Utilities::MPI::max(deepest_start, m.communicator);
        m.checked_start = true;
        m.throw_if_started_inside(static_cast<unsigned int>(sums[dim + 1]), deepest_start);
      }

    Tensor<1, dim> new_force;
    for (unsigned int d = 0; d < dim; ++d)
      new_force[d] = static_cast<double>(sums[d]) * m.force_quantum;
    m.n_active = static_cast<unsigned int>(sums[dim]);
    m.rod_force = static_cast<double>(sums[dim + 2]) * m.force_quantum;
    // Held directions do no work: displacement vanishes there.
    m.body_energies.work_on_body += 0.5 * ((m.force_on_body + new_force) * displacement);
    m.body_energies.body_gravity_work -= m.body.mass * m.body.gravity * displacement[dim - 1];
    m.force_on_body = new_force;

    Tensor<1, dim> unbalanced = new_force;
    unbalanced[dim - 1] -= m.body.mass * m.body.gravity;
    // Only a body in contact is damped: in flight it falls freely (and
    // fly_freely() stays exact).
    const Tensor<1, dim> damping_force = new_force.norm() > 0.0
                                             ? Tensor<1, dim>(-m.body_damping * m.free_part(m.state.velocity))
                                             : Tensor<1, dim>();
    m.body_energies.body_damping_work -= 0.5 * ((m.body_damping_force + damping_force) * displacement);
    m.body_damping_force = damping_force;
    m.state.acceleration = m.free_part((unbalanced + damping_force) / m.body.mass);
    m.hold_prescribed_velocity(displacement);
    if (time_step > 0.0)
      m.state.previous_time_step = time_step;
    m.body_energies.body_kinetic = m.body_kinetic(time_step);
    m.last_time = time;
  }

  template <int dim>
  void PenetratorContact<dim>::tangent_blocks(std::vector<Tensor<2, dim>> &blocks,
                                              std::vector<char> &touches_body) const
  {
    const Implementation &m = *impl;
    if (m.parameters.method != ContactParameters::Method::penalty)
      throw std::logic_error("a static rest needs the penalty contact (Contact/Method = penalty)");
    const unsigned int n_nodes = m.masses.size();
    blocks.assign(n_nodes, Tensor<2, dim>());
    touches_body.assign(n_nodes, 0);
    for (unsigned int i = 0; i < n_nodes; ++i)
      {
        if (m.touched[i] == Obstacle::none)
          continue;
        const double kn = m.normal_stiffness[i];
        const double kt = m.parameters.tangential_penalty_ratio * kn;
        const Tensor<1, dim> &n = m.contact_normal[i];
        const bool sticks = m.touched[i] == Obstacle::penetrator && !m.sliding[i];
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = 0; b < dim; ++b)
            blocks[i][a][b] = kn * n[a] * n[b] + (sticks ? kt * ((a == b ? 1.0 : 0.0) - n[a] * n[b]) : 0.0);
        touches_body[i] = m.touched[i] == Obstacle::penetrator;
      }
  }

  template <int dim>
  bool PenetratorContact<dim>::body_is_free_along_axis() const
  {
    return impl->body.free_directions == RigidBody<dim>::axis_only() && !impl->velocity_prescribed;
  }

  template <int dim>
  double PenetratorContact<dim>::body_unbalanced_force() const
  {
    return impl->force_on_body[dim - 1] - impl->body.mass * impl->body.gravity;
  }

  template <int dim>
  void PenetratorContact<dim>::prepare_static_increment(const double body_increment)
  {
    Implementation &m = *impl;
    m.static_increment_pending = true;
    m.static_body_increment = body_increment;
    m.kinetic_before_static_increment = m.body_energies.body_kinetic;
    m.force_before_static_increment = m.force_on_body;
  }

  template <int dim>
  void PenetratorContact<dim>::finish_static_increment()
  {
    Implementation &m = *impl;
    m.static_increment_pending = false;
    // The body's kinetic energy and the work of its unbalanced force would
    // move it in a dynamic step; at rest they are taken out.
    const double move = m.static_body_increment;
    m.body_energies.body_damping_work +=
        m.kinetic_before_static_increment +
        0.5 * (m.force_before_static_increment[dim - 1] + m.force_on_body[dim - 1]) * move -
        m.body.mass * m.body.gravity * move;
    m.state.velocity = Tensor<1, dim>();
    m.state.acceleration = Tensor<1, dim>();
    m.body_energies.body_kinetic = 0.0;
  }

  template struct RigidBody<2>;
  template struct RigidBody<3>;
  template <int dim>
  double PenetratorContact<dim>::fly_freely(const double maximum_time)
  {
    Implementation &m = *impl;
    // A body of revolution: the flight is decided in each node's meridian plane.
    const geometry::PenetratorBoundaryMesh<2> *meridian = m.surface.meridian();
    if (meridian == nullptr)
      return 0.0;
    else
      {
        constexpr unsigned int axis = dim - 1;
        // A body free to move sideways flies straight down only from rest on the axis (the start of a run):
        // the clearance is measured about the soil's axis.
        bool on_the_axis = true;
        for (unsigned int d = 0; d < axis; ++d)
          on_the_axis = on_the_axis && m.state.position[d] == 0.0 && m.state.velocity[d] == 0.0 &&
                        m.state.acceleration[d] == 0.0;
        if (!on_the_axis || m.force_on_body.norm() > 0.0 || !(maximum_time > 0.0))
          return 0.0;
        // Downward clearance of the nearest node below the body's lower surface.
        double clearance = std::numeric_limits<double>::infinity();
        Tensor<1, dim> radial;
        for (const Point<dim> &x : m.last_positions)
          clearance = std::min(clearance, geometry::downward_axial_clearance(
                                              *meridian, Point<2>(radial_direction(x, radial),
                                                                  x[axis] - m.state.position[axis])));
        clearance = dealii::Utilities::MPI::min(clearance, m.communicator);

        // The velocity at the last step's time from its half-step value, and
        // the time at which z(t) = z0 + v0 t - g t^2 / 2 has gone down by the clearance.
        const double g = m.body.gravity;
        const double a = m.state.acceleration[axis];
        const double v0 = m.state.velocity[axis] + 0.5 * m.state.previous_time_step * a;
        if (g == 0.0 && v0 >= 0.0)
          return 0.0; // at rest or leaving for good: nothing to skip
        double flight = maximum_time;
        if (std::isfinite(clearance))
          {
            if (g > 0.0)
              flight = std::min(flight, (v0 + std::sqrt(v0 * v0 + 2.0 * g * clearance)) / g);
            else if (v0 < 0.0)
              flight = std::min(flight, clearance / -v0);
          }
        const double drop = v0 * flight - 0.5 * g * flight * flight;
        const double v1 = v0 - g * flight;
        m.state.position[axis] += drop;
        // Back to a half-step velocity, so that the next step continues the path.
        m.state.velocity[axis] = v1 - 0.5 * m.state.previous_time_step * a;
        m.body_energies.body_gravity_work -= m.body.mass * g * drop;
        return flight;
      }
  }

  template <int dim>
  void PenetratorContact<dim>::prescribe_axial_velocity(const double velocity)
  {
    Implementation &m = *impl;
    if (m.body.free_directions != RigidBody<dim>::axis_only())
      throw std::invalid_argument("a prescribed axial velocity needs a body free along the axis only");
    Tensor<1, dim> axial;
    axial[dim - 1] = velocity;
    set_body_velocity(axial);
    // From now on the body does not accelerate; the estimate 1/2 M v (v + dt a)
    // changes with a, and the drive books that too.
    const double before = m.body_kinetic(m.state.previous_time_step);
    m.state.acceleration = Tensor<1, dim>();
    const double after = m.body_kinetic(m.state.previous_time_step);
    m.body_energies.body_kinetic_input += after - before;
    m.body_energies.body_kinetic = after;
    m.velocity_prescribed = true;
    m.drive_previous_force = m.force_on_body;
  }

  template <int dim>
  std::array<double, 2> PenetratorContact<dim>::axial_contact_force_parts() const
  {
    const Implementation &m = *impl;
    Tensor<1, dim> lateral_offset = m.state.position;
    lateral_offset[dim - 1] = 0.0;
    const double tip = m.state.position[dim - 1];
    // In force quanta, as apply() sums them: {nose, shell}.
    std::int64_t local[2] = {0, 0};
    for (unsigned int i = 0; i < m.last_positions.size(); ++i)
      {
        // Nodes that carry a force (for either method: the penalty's iff it penetrates).
        if (m.previous_force[i] == Tensor<1, dim>())
          continue;
        const Point<dim> &x = m.last_positions[i];
        double rod_gap = std::numeric_limits<double>::infinity();
        if (m.guide_rod_radius > 0.0)
          {
            Tensor<1, dim> direction;
            rod_gap = radial_direction(x, direction) - m.guide_rod_radius;
          }
        const Point<dim> body_frame_point = x - lateral_offset;
        if (!m.near_penetrator(body_frame_point))
          continue;
        const geometry::SurfaceProjection<dim> projection = m.surface.project(body_frame_point, tip);
        if (!(projection.signed_distance < rod_gap))
          continue; // the rod's node
        const std::int64_t quanta = -std::llrint(m.previous_force[i][dim - 1] / m.force_quantum);
        local[projection.part == geometry::PenetratorPart::nose ? 0 : 1] += quanta;
      }
    std::int64_t global[2];
    MPI_Allreduce(local, global, 2, MPI_INT64_T, MPI_SUM, m.communicator);
    return {
        {static_cast<double>(global[0]) * m.force_quantum, static_cast<double>(global[1]) * m.force_quantum}};
  }

  template class PenetratorContact<2>;
  template class PenetratorContact<3>;
} // namespace penetrator::solver
