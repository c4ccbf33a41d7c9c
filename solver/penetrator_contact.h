#pragma once

#include "solver/contact_parameters.h"
#include "solver/explicit_dynamics.h"
#include "solver/static_rest.h"

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <iosfwd>
#include <memory>
#include <mpi.h>
#include <vector>

namespace penetrator::geometry
{
  template <int dim>
  class RigidSurfaceQuery;
}

namespace penetrator::solver
{
  /**
   * A rigid body that translates: the penetrator (free along the axis only)
   * or, for verification, a block free in every direction.
   */
  template <int dim>
  struct RigidBody
  {
    /// kg (axisymmetric: the whole body of revolution).
    double mass = 0.0;
    /// Acceleration of gravity on the body along -z (the last coordinate), m/s^2; 0 makes it weightless.
    double gravity = 0.0;
    /// The directions in which the body moves; the others are held.
    std::array<bool, dim> free_directions = axis_only();

    static std::array<bool, dim> axis_only()
    {
      std::array<bool, dim> free{};
      free[dim - 1] = true;
      return free;
    }
  };

  /**
   * The body's central-difference state after a step n: translation of its
   * frame (in which the RigidSurface is meshed, tip at the origin) in the
   * soil frame, so position[dim - 1] is the tip height; the half-step
   * velocity v^{n-1/2} (before the first step: the initial velocity); the
   * acceleration a^n; the step dt_{n-1} that led to it (0 before the first).
   * It is what a new PenetratorContact needs to continue a run on a new mesh.
   */
  template <int dim>
  struct RigidBodyState
  {
    dealii::Tensor<1, dim> position;
    dealii::Tensor<1, dim> velocity;
    dealii::Tensor<1, dim> acceleration;
    double previous_time_step = 0.0;
  };

  /**
   * Energies of the contact and the body since the PenetratorContact was
   * made, in J (axisymmetric: of the whole body of revolution), with the
   * engine's midpoint rule: work increments 1/2 (f^n + f^{n+1}) . dt v^{n+1/2}.
   */
  struct ContactEnergies
  {
    /**
     * Penalty: work of the capped tangential forces on the slip, plus the
     * stick springs' energy when a node lets go. Kinematic: the midpoint-rule
     * work of the tangential forces on the relative motion, with the sign of a dissipation.
     */
    double friction_dissipation = 0.0;
    /// Normal penalty springs 1/2 k_n g^2 plus tangential stick springs 1/2 |f_t|^2 / k_t, now.
    double stored_penalty_energy = 0.0;
    /// Work of the contact forces on the soil (the engine books the same work in its external_work).
    double work_on_soil = 0.0;
    /**
     * Kinematic contact (ContactParameters::Method::kinematic): the energy
     * the corrections took out of the soil and the body, the midpoint-rule
     * work -1/2 (f_n^k + f_n^{k+1}) . (du_node - du_body) of the normal
     * forces on the relative motion, summed over the nodes and steps; >= 0
     * up to the time discretisation (each correction is a perfectly plastic
     * impact: a node of mass m hitting a resting body of mass M at speed v
     * loses 1/2 m M / (m + M) v^2). 0 for the penalty.
     */
    double kinematic_correction_energy = 0.0;
    /// The guide rod's part of work_on_soil.
    double rod_work_on_soil = 0.0;
    /// Work of the contact forces on the body.
    double work_on_body = 0.0;
    /**
     * Energy the springs gained, without work, when update_penalty() changed
     * them under nodes in contact: in the step after the change, the
     * trapezoidal work of node i falls short of its spring energy change by
     * 1/2 (k' - k) p^n p^{n+1} + 1/2 |f_t^n|^2 (1 / k_t' - 1 / k_t).
     */
    double penalty_update_energy = 0.0;

    /// The engine's kinetic estimate 1/2 M v^{n+1/2} . (v^{n+1/2} + dt_n a^{n+1}) for the body.
    double body_kinetic = 0.0;
    /// The body's kinetic energy at the start plus what set_body_velocity() changed it by (the blows).
    double body_kinetic_input = 0.0;
    double body_gravity_work = 0.0;
    /// Work taken out of the body by its settling damping (set_body_damping), J.
    double body_damping_work = 0.0;
    /// Kinetic energy central differences add when the step changes (EnergyBalance::step_change_energy).
    double body_step_change_energy = 0.0;
    /**
     * Work of the drive that holds a prescribed velocity
     * (PenetratorContact::prescribe_axial_velocity()) on the body: the force
     * that cancels contact and weight, so per step -(1/2 (f^n + f^{n+1}) -
     * M g e_z) . dt v^{n+1/2}, the same midpoint rule as work_on_body. 0 for
     * a free body.
     */
    double drive_work = 0.0;

    /**
     * The contact's own audit, zero but for the time discretisation of the
     * steps in which a node enters or leaves contact, or in which its normal
     * turns (the trapezoidal work then differs from the change of spring energy).
     */
    double contact_residual() const
    {
      return work_on_soil + work_on_body + stored_penalty_energy + friction_dissipation +
             kinematic_correction_energy - penalty_update_energy;
    }
    /// The body's own audit: zero to round-off.
    double body_residual() const
    {
      return body_kinetic + body_damping_work - body_kinetic_input - work_on_body - body_gravity_work -
             body_step_change_energy - drive_work;
    }
  };

  /**
   * Contact with Coulomb friction (kinematic or penalty, ContactParameters::Method) between the soil nodes of an
   * ExplicitDynamics engine and a rigid obstacle: the union of a rigid body
   * bounded by a RigidSurfaceQuery (the penetrator, moving with the body: a
   * RigidSurface, or in 3D a RevolvedSurface of the meridian) and a
   * fixed, frictionless guide rod r <= r0 on the axis (absent when r0 = 0). The body is
   * advanced here with the engine's time steps.
   *
   * Every step, at the soil positions x^{n+1}: the body's central-difference
   * update (v^{n+1/2} = v^{n-1/2} + (dt_{n-1} + dt_n) / 2 a^n, x_b^{n+1} = x_b^n
   * + dt_n v^{n+1/2}, with dt_n = t^{n+1} - t^n from the engine's callback
   * time); for every owned node the signed distance g to the obstacle (the
   * smaller of the rod's r - r0 and the penetrator's); if g < 0 a normal force
   * k_n (-g) along the obstacle's outward normal (none when g >= 0: no
   * tension, and the node's history is dropped) and, against the penetrator,
   * a tangential force from a stick spring k_t on the tangential relative
   * motion dt (v - v_obstacle), added to the node's previous tangential force
   * re-projected on the current tangent plane and capped at tan(delta) times
   * the normal force (slip); the rod is frictionless. The
   * forces on the penetrator are summed over all ranks into its acceleration
   * a = F / M - g e_z, restricted to the free directions.
   *
   * That is the penalty method (the default). The kinematic method replaces
   * the springs by the force that puts the node on the obstacle's surface at
   * the next step, solved with the body's reaction
   * (penetrator_contact_kinematic.cc); update_penalty() then does nothing.
   *
   * Penalty stiffness and its stability bound: see ContactParameters; the
   * frequency omega is taken from the engine's stable step when the contact
   * is made and by update_penalty(), not every step.
   *
   * The constructor installs apply() as the engine's NodalForceCallback, so
   * the engine must outlive this object (the destructor removes the callback),
   * as must the surface. Functions marked collective must be called on every
   * rank of the communicator; apply() is collective through engine.advance().
   */
  template <int dim>
  class PenetratorContact : public StaticRestCoupling<dim>
  {
  public:
    /**
     * @param communicator The engine's (its triangulation's) communicator.
     * @param guide_rod_radius r0 in m, >= 0 (0: no rod).
     * @param interface_friction_angle delta in rad (Soil/Interface friction angle), in [0, pi/2).
     * @param cfl_safety_factor The engine's Time stepping/CFL safety factor, for the penalty rule.
     * @param initial_state The body at the engine's current time; its position[dim - 1] is the tip
     *        height, minus Impacts/Initial embedment when the soil surface is at z = 0.
     *
     * Throws std::invalid_argument for a penalty factor beyond the stability
     * bound ("Contact/Penalty factor"), a non-positive mass, a negative rod
     * radius or gravity, or a friction angle out of range. The check that no
     * soil node starts inside the penetrator by more than
     * Contact/Initial penetration tolerance is made on the first call of
     * apply() (the engine gives the node positions only there), on all ranks
     * alike, so the first engine.advance() throws std::invalid_argument:
     * "the penetrator starts inside the soil beyond the guide rod: N soil
     * nodes lie up to X mm inside it (Impacts/Initial embedment = E m)".
     */
    PenetratorContact(ExplicitDynamics<dim> &engine, MPI_Comm communicator,
                      const geometry::RigidSurfaceQuery<dim> &surface, double guide_rod_radius,
                      const ContactParameters &parameters, double interface_friction_angle,
                      double cfl_safety_factor, const RigidBody<dim> &body,
                      const RigidBodyState<dim> &initial_state);
    ~PenetratorContact();
    PenetratorContact(const PenetratorContact &) = delete;
    PenetratorContact &operator=(const PenetratorContact &) = delete;

    /**
     * Takes the engine's current node masses (which its inertial density
     * floor changes) and recomputes the penalty stiffnesses from them and
     * the current stable steps (e.g. at the start of each blow). The springs' stored energy
     * changes with them without work (ContactEnergies::penalty_update_energy):
     * call it when the body is at rest.
     */
    void update_penalty();

    /**
     * Sets the body's velocity (m/s; zero in the held directions), e.g. a blow
     * V = sqrt(2 W / M) along the axis; the change of kinetic energy is booked
     * in ContactEnergies::body_kinetic_input.
     */
    void set_body_velocity(const dealii::Tensor<1, dim> &velocity);

    /**
     * A viscous damper on the body for settling: while the soil touches it,
     * the body feels -coefficient v (N s/m, >= 0; 0 switches it off); in
     * flight it falls freely, so that fly_freely() stays exact. Its work is
     * booked in ContactEnergies::body_damping_work.
     */
    void set_body_damping(double coefficient);

    /**
     * Free flight: if nothing touches the penetrator (no contact force on it
     * at the last step), moves it along its exact ballistic path under its
     * weight, without stepping the soil, up to the moment its lower surface
     * reaches the first soil node (in the nodes' positions of the last step)
     * or for @p maximum_time (s), whichever comes first, and returns the
     * flight time (s); 0 when it touches something. For the rebound of a
     * blow, whose flight would otherwise cost tens of thousands of steps of
     * a soil at rest: the caller must judge the soil quiet enough for its
     * remaining motion to be left out over the flight. The body's energy
     * terms stay exact (kinetic plus potential energy are conserved along
     * the path). Bodies of revolution (a surface with a meridian(): the 2D
     * RigidSurface, the RevolvedSurface) moving along the axis only (a body
     * free to move sideways: from rest on the axis, the start of a run);
     * returns 0 otherwise. Collective.
     */
    double fly_freely(double maximum_time);

    /// Axial position of the tip in the soil frame, m.
    double tip_height() const;
    /// Axial half-step velocity of the body, m/s (positive up).
    double axial_velocity() const;
    const RigidBodyState<dim> &body_state() const;

    /// Sum over all ranks of the contact forces on the body at the last step, N.
    dealii::Tensor<1, dim> contact_force_on_body() const;
    /// Its axial component, N: positive when the soil pushes the body up (resists penetration).
    double axial_contact_force() const;
    /**
     * Sum over the soil nodes (all ranks) of the guide rod's normal (radial)
     * forces at the last step, N; axisymmetric: of the whole rings. The rod
     * is frictionless (it stands in for the symmetry axis, which carries no
     * shear), so it exerts no axial force.
     */
    double guide_rod_force() const;
    /// Soil nodes (all ranks) touching the penetrator or the rod at the last step.
    unsigned int n_active_contact_nodes() const;

    /// Collective.
    ContactEnergies energies() const;

    /**
     * The engine's NodalForceCallback (installed by the constructor; public so
     * that a caller can wrap it): contact forces on the owned soil nodes at
     * `time`, and the body advanced to it. Called again at an unchanged time
     * it re-evaluates the forces without moving the body. Collective.
     */
    void apply(double time, const std::vector<dealii::Point<dim>> &positions,
               const std::vector<dealii::Tensor<1, dim>> &velocities,
               std::vector<dealii::Tensor<1, dim>> &forces);

    /**
     * Drives the body kinematically from now on: its axial velocity is @p
     * velocity (m/s, positive up; e.g. -0.05 pushes it into the soil at 5
     * cm/s) whatever the force on it, as by a stiff drive. The contact force
     * is still computed and summed (axial_contact_force()), but the body does
     * not accelerate; the drive's work on it is booked in
     * ContactEnergies::drive_work, the change of kinetic energy this call
     * makes in body_kinetic_input. For a body free along the axis only;
     * throws std::invalid_argument otherwise. Not for use with fly_freely().
     */
    void prescribe_axial_velocity(double velocity);

    /**
     * The axial contact force on the penetrator at the last step split by the
     * part of its surface the soil nodes touch: {nose, shell}, N, positive up.
     * A node counts for the part of the closest point of its projection on
     * the RigidSurface (the top face, never touched by the soil before the
     * penetrator is buried, counts for the shell). Recomputed from the nodes'
     * last positions and forces with the obstacle choice of apply(), in the
     * same fixed-point quanta, so that nose + shell equals
     * axial_contact_force() exactly when the two agree. Collective.
     */
    std::array<double, 2> axial_contact_force_parts() const;

    /**
     * Writes this rank's part of the contact's state (binary, with format
     * version and checksum): the body's state and damping, every node's
     * contact history (penalty stiffnesses, penetrations, tangential and
     * previous forces, positions of the last step), the energies and the
     * force on the body. Not collective: each rank its own stream, beside the
     * engine's (ExplicitDynamics::save_state()).
     */
    void save_state(std::ostream &out) const override;
    /**
     * Restores what save_state() wrote, so that the contact continues bit for
     * bit. Make this contact on the engine that is then loaded from the same
     * checkpoint (same mesh, ranks, body, rod and contact parameters; the
     * constructor's initial state is replaced). Collective. Throws
     * std::invalid_argument on every rank alike for a stream of another kind
     * or version, a truncated or corrupted one, or one written for another
     * setup.
     */
    void load_state(std::istream &in) override;

    /**
     * @name The contact in a static rest (StaticRestCoupling)
     * Implemented in solver/penetrator_contact.cc. The penalty method only:
     * a node in contact contributes k_n n n^T, and k_t (I - n n^T) while it
     * sticks to the penetrator (the rod is frictionless); the body's axial
     * position is an unknown when it moves along the axis only and is not
     * driven.
     * @{
     */
    void tangent_blocks(std::vector<dealii::Tensor<2, dim>> &blocks,
                        std::vector<char> &touches_body) const override;
    bool body_is_free_along_axis() const override;
    double body_unbalanced_force() const override;
    void prepare_static_increment(double body_increment) override;
    void finish_static_increment() override;
    /** @} */

  private:
    /// The sizes and parameters a saved state must match.
    std::string state_signature() const;

    struct Implementation;
    std::unique_ptr<Implementation> impl;
  };
} // namespace penetrator::solver
