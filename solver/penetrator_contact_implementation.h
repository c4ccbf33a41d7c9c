#pragma once

// The state of PenetratorContact, shared by its files (penetrator_contact.cc:
// the contact forces and the body; penetrator_contact_checkpoint.cc: its
// checkpoint). Not part of the interface: include only from solver/.

#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace penetrator::solver
{
  using dealii::Point;
  using dealii::Tensor;

  /// What a soil node touches.
  enum class Obstacle : unsigned char
  {
    none,
    guide_rod,
    penetrator
  };

  /// Distance from the axis (the last coordinate) and the unit vector away from it.
  template <int dim>
  double radial_direction(const Point<dim> &x, Tensor<1, dim> &direction)
  {
    double r_squared = 0.0;
    for (unsigned int d = 0; d + 1 < dim; ++d)
      r_squared += x[d] * x[d];
    const double r = std::sqrt(r_squared);
    direction = Tensor<1, dim>();
    if (r > 0.0)
      for (unsigned int d = 0; d + 1 < dim; ++d)
        direction[d] = x[d] / r;
    else
      direction[0] = 1.0;
    return r;
  }

  template <int dim>
  struct PenetratorContact<dim>::Implementation
  {
    Implementation(ExplicitDynamics<dim> &engine, MPI_Comm communicator,
                   const geometry::RigidSurfaceQuery<dim> &surface, double guide_rod_radius,
                   const ContactParameters &parameters, double interface_friction_angle,
                   double cfl_safety_factor, const RigidBody<dim> &body,
                   const RigidBodyState<dim> &initial_state);

    Tensor<1, dim> free_part(const Tensor<1, dim> &vector) const
    {
      Tensor<1, dim> result;
      for (unsigned int d = 0; d < dim; ++d)
        if (body.free_directions[d])
          result[d] = vector[d];
      return result;
    }

    double body_kinetic(const double time_step) const
    {
      return 0.5 * body.mass * (state.velocity * (state.velocity + time_step * state.acceleration));
    }

    /// Whether a point (soil frame, lateral offset removed) can lie inside the penetrator's bounding box.
    bool near_penetrator(const Point<dim> &point) const
    {
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double coordinate = d + 1 == dim ? point[d] - state.position[d] : point[d];
          if (coordinate < box_lower[d] || coordinate > box_upper[d])
            return false;
        }
      return true;
    }

    /**
     * The obstacle nearest to the soil-frame point @p x: the rod or the
     * penetrator (at the body's current position), with the signed distance
     * (infinite for none) and the obstacle's outward normal. Before the
     * start check, counts in @p n_started_inside the points deeper inside
     * the penetrator than the tolerance and their deepest penetration.
     */
    Obstacle closest_obstacle(const Point<dim> &x, double &gap, Tensor<1, dim> &normal,
                              std::int64_t &n_started_inside, double &deepest_start) const;

    /**
     * The kinematic method's forces on the owned nodes (penetrator_contact_kinematic.cc):
     * fills @p forces, the nodes' histories and this rank's energy terms for
     * a step of @p time_step in which the body moved by @p body_displacement,
     * and adds to @p local_sums what apply() sums over the ranks (the forces
     * on the body, the active nodes, the rod's force, in force quanta). Collective.
     */
    void kinematic_forces(double time_step, const Tensor<1, dim> &body_displacement,
                          const std::vector<Point<dim>> &positions,
                          const std::vector<Tensor<1, dim>> &velocities, std::vector<Tensor<1, dim>> &forces,
                          std::array<std::int64_t, dim + 3> &local_sums, double &deepest_start);

    void update_penalty();
    void advance_body(double time_step);
    void throw_if_started_inside(unsigned int n_inside, double deepest) const;

    ExplicitDynamics<dim> &engine;
    MPI_Comm communicator;
    const geometry::RigidSurfaceQuery<dim> &surface;
    double guide_rod_radius;
    ContactParameters parameters;
    double friction_coefficient;
    double cfl_safety_factor;
    RigidBody<dim> body;
    RigidBodyState<dim> state;
    double initial_tip_height;

    double last_time;
    bool checked_start = false;
    /// Bounding box of the penetrator in its own frame.
    Point<dim> box_lower, box_upper;

    /// Per owned node, in the engine's callback order.
    std::vector<double> masses, normal_stiffness;
    /// The stiffness and penetration at the last step (penetration 0: not in contact).
    std::vector<double> applied_stiffness, penetration;
    std::vector<Tensor<1, dim>> tangential_force, previous_force;
    /// The guide rod's share of previous_force, for its own work.
    std::vector<Tensor<1, dim>> previous_rod_force;
    /// Node positions of the last step, for fly_freely().
    std::vector<Point<dim>> last_positions;

    Tensor<1, dim> force_on_body;
    /// Sum over all ranks of the rod's normal forces on the soil nodes at the last step, N.
    double rod_force = 0.0;
    double body_damping = 0.0;
    Tensor<1, dim> body_damping_force;
    /// 2^-40 of the body's weight at 1 m/s^2 or more (a power of two), N: the resolution of the body's force.
    double force_quantum;
    unsigned int n_active = 0;
    /// This rank's share; summed in energies().
    double local_friction = 0.0, local_stored = 0.0, local_work_on_soil = 0.0, local_penalty_update = 0.0,
           local_rod_work = 0.0, local_correction = 0.0;
    /// The kinematic method's work space: the engine's other forces on the nodes and their free directions.
    std::vector<Tensor<1, dim>> free_forces;
    std::vector<std::array<bool, dim>> free_node_directions;
    /// The body's terms, the same on every rank.
    ContactEnergies body_energies;

    /// Per owned node at the last step (penalty): the obstacle it touched, its outward normal, whether it slid.
    std::vector<Obstacle> touched;
    std::vector<Tensor<1, dim>> contact_normal;
    std::vector<char> sliding;
    /**
     * Between prepare_static_increment() and finish_static_increment(): the
     * body's axial move in the pseudo step, and its kinetic energy and the
     * contact force on it before.
     */
    bool static_increment_pending = false;
    double static_body_increment = 0.0;
    double kinetic_before_static_increment = 0.0;
    Tensor<1, dim> force_before_static_increment;

    /// Set by prescribe_axial_velocity(): the body moves at its velocity whatever the force.
    bool velocity_prescribed = false;
    /// The force on the body at the previous step, for the drive's midpoint-rule work.
    Tensor<1, dim> drive_previous_force;

    /**
     * With a prescribed velocity, at the end of apply(): books the drive's
     * work over the step's @p displacement (the force that cancels contact
     * and weight) and cancels the acceleration. Nothing for a free body.
     */
    void hold_prescribed_velocity(const Tensor<1, dim> &displacement)
    {
      if (!velocity_prescribed)
        return;
      body_energies.drive_work -= 0.5 * ((drive_previous_force + force_on_body) * displacement) -
                                  body.mass * body.gravity * displacement[dim - 1];
      drive_previous_force = force_on_body;
      state.acceleration = Tensor<1, dim>();
    }
  };
} // namespace penetrator::solver
