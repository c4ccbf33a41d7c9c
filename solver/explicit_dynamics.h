#pragma once

#include "materials/material_point_state.h"
#include "materials/mohr_coulomb_parameters.h"
#include "solver/energy_balance.h"
#include "solver/explicit_dynamics_parameters.h"
#include "solver/static_rest.h"

#include <array>
#include <deal.II/base/array_view.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace penetrator::solver
{
  /**
   * Thrown, on every rank alike, by a step in which an element turned inside
   * out (a non-positive Jacobian at a quadrature point): the mesh cannot
   * follow the deformation; the run remeshes or stops (impact/).
   */
  class InvertedElementError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * Explicit dynamic finite-element engine for the soil: updated Lagrangian,
   * Q1 elements with 2^dim Gauss points, row-sum lumped mass, central
   * differences with the stable time step recomputed from the current mesh.
   *
   * dim = 2 is the axisymmetric r-z half-plane (coordinate 0 = r >= 0,
   * coordinate 1 = z up, integrals weighted by 2 pi r, hoop strain u_r / r,
   * u_r = 0 imposed on every node at r = 0); dim = 3 is Cartesian with z
   * the last coordinate.
   * Gravity acts in -z.
   *
   * One step (docs/finite_element_model.md, One explicit step): half-step velocities and new positions; at
   * every quadrature point of the new configuration the increment gradient, the Mohr-Coulomb update and the
   * internal force; external nodal forces (tractions, a hook for contact); accelerations from the lumped
   * mass; dashpot forces with the mean of the old and new half-step velocities (solved node by node in the
   * velocity update: a half-step-lagged dashpot is unstable where two absorbing faces meet); energies with
   * the same midpoint rule.
   *
   * The mesh comes from outside (serial, parallel::distributed or
   * parallel::fullydistributed triangulation, conforming, straight-sided Q1
   * cells); it must stay alive as long as this object. Member
   * functions that change the state, write output or return global values
   * (energies, values at a point) are collective over the triangulation's
   * communicator.
   */
  template <int dim>
  class ExplicitDynamics
  {
  public:
    using VectorFunction = std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)>;
    using TractionFunction = std::function<dealii::Tensor<1, dim>(double time, const dealii::Point<dim> &)>;
    /**
     * The place for contact and driven bodies: called once per step after the
     * internal forces with the locally owned nodes' current positions x^{n+1}
     * and half-step velocities v^{n+1/2}; fills `forces` (N, zero on entry)
     * with external nodal forces. Their work enters the energy balance.
     */
    using NodalForceCallback = std::function<void(
        double time, const std::vector<dealii::Point<dim>> &positions,
        const std::vector<dealii::Tensor<1, dim>> &velocities, std::vector<dealii::Tensor<1, dim>> &forces)>;

    /**
     * @name Construction and the initial state
     * Implemented in solver/explicit_dynamics_setup.cc,
     * the destructor in solver/explicit_dynamics.cc, where the class is
     * instantiated.
     * @{
     */
    ExplicitDynamics(const dealii::Triangulation<dim, dim> &triangulation,
                     const ExplicitDynamicsParameters &parameters,
                     const materials::MohrCoulombParameters &soil);
    ~ExplicitDynamics();
    ExplicitDynamics(const ExplicitDynamics &) = delete;
    ExplicitDynamics &operator=(const ExplicitDynamics &) = delete;

    /**
     * Geostatic stress sigma_zz = -rho g (z_top - z), horizontal stresses
     * K0 sigma_zz, with z_top the highest point of the mesh; the dashpot
     * boundaries get the matching support tractions so that the state is in
     * discrete equilibrium with gravity from the first step. With mean
     * dilatation the cells' forces see only their mean pressure, and the
     * out-of-balance force of the (linear) geostatic pressure is held as a
     * constant nodal load (EnergyBalance::held_load_work books its work);
     * held_load_ratio() measures it.
     */
    void set_geostatic_stress(double k0);
    void set_velocity(const VectorFunction &velocity);
    /**
     * Sets every quadrature point's state (stress, plastic history) from a
     * function of its position, e.g. the state mapped from an old mesh when
     * remeshing; the elastic energy of these stresses becomes the reference.
     */
    void set_quadrature_point_states(
        const std::function<materials::MaterialPointState(const dealii::Point<dim> &position)> &state_at);
    /** @} */

    /**
     * @name Loads and boundary conditions
     * Implemented in solver/explicit_dynamics_boundaries.cc.
     * @{
     */
    void add_boundary_traction(dealii::types::boundary_id boundary_id, const TractionFunction &traction);
    /**
     * Drives component `component` of the nodes whose reference position
     * satisfies `select` with the velocity `velocity(t)` (m/s), e.g. a rigid
     * punch. Replaces an earlier drive of the same component; drives of
     * different components coexist (a rough punch: axial velocity and zero
     * radial velocity on the same nodes). The drive's work enters external_work.
     */
    void prescribe_velocity(const std::function<bool(const dealii::Point<dim> &)> &select,
                            unsigned int component, const std::function<double(double time)> &velocity);
    /// Total force (N) the drive of `component` exerts on the soil in that component (0 if none),
    /// inertia of the driven nodes included.
    double drive_reaction(unsigned int component = dim - 1) const;

    /**
     * The largest held nodal load of set_geostatic_stress() over the largest
     * nodal weight (dimensionless; 0 without mean dilatation). Collective.
     */
    double held_load_ratio() const;

    /**
     * Area-weighted mean of displacement component `component` (m) over the
     * faces with `boundary_id` in the reference configuration (axisymmetric:
     * weighted by 2 pi r), e.g. the drift of the bottom of the soil.
     * Collective.
     */
    double mean_boundary_displacement(dealii::types::boundary_id boundary_id, unsigned int component) const;
    /** @} */

    /**
     * @name The explicit step
     * Implemented in solver/explicit_dynamics.cc,
     * its internal forces in solver/explicit_dynamics_internal_forces.cc.
     * @{
     */
    void set_nodal_force_callback(const NodalForceCallback &callback);
    /**
     * For a NodalForceCallback that constrains the nodes (kinematic contact),
     * to be called from inside it: every owned node's force (N, in the
     * callback's order) from everything but the callback, at the callback's
     * positions: tractions, supports, far-field springs, gravity, held load,
     * minus the internal force; and which of its components move freely (not
     * on the axis, not driven). The next acceleration of a free component is
     * (this force + the callback's force) / mass, before local damping and,
     * at the dashpot nodes, the dashpots. Zero for a held component.
     */
    void free_nodal_forces(std::vector<dealii::Tensor<1, dim>> &forces,
                           std::vector<std::array<bool, dim>> &free_directions) const;
    /// Lumped mass (kg; axisymmetric: of the whole ring) of each locally owned node, in the order of the
    /// NodalForceCallback's vectors.
    std::vector<double> owned_node_masses() const;

    /**
     * Cundall's local non-viscous damping, for bringing the soil to rest
     * quickly (the settling after a blow's penetration): every free dof
     * feels -factor |F| sign(v), F its unbalanced nodal force and v its
     * latest half-step velocity. It only ever opposes the motion, needs no
     * frequency, and keeps central differences stable. Its work is booked in
     * EnergyBalance::damping_work. `factor` in [0, 1), 0 switches it off.
     */
    void set_local_damping(double factor);

    /**
     * Mass scaling for a search of static equilibrium (the damped settling):
     * every cell whose current density is below @p floor (kg/m^3) moves with
     * the inertia of @p floor instead, so that loosened soil does not shrink
     * the stable step; 0 switches it off and restores the true masses. Only
     * the inertia changes: gravity, the stress and the internal forces keep
     * the true densities, so the static equilibrium is the same. Each
     * node's momentum is kept across the change; the kinetic energy that
     * changes with it is booked as EnergyBalance::damping_work. Collective;
     * refuses a negative or NaN floor (std::invalid_argument). A checkpoint
     * (save_state()) needs the floor off.
     */
    void set_inertial_density_floor(double floor);

    /// Stable time step of the current configuration (s), safety factor included.
    double stable_time_step() const;
    /**
     * For each locally owned node (in the order of owned_node_masses()), the
     * stable time step of the cells around it alone (s), safety factor
     * included, as of the last step: the smallest of them is
     * stable_time_step(). A contact that scales its stiffness with a node's
     * own frequency does not stiffen when a remote cell shrinks the step.
     */
    std::vector<double> owned_node_stable_time_steps() const;
    /// One explicit step of length stable_time_step().
    void advance();
    /// One explicit step of the given length (s); it must not exceed the stable one.
    void advance(double time_step);
    /** @} */

    /**
     * @name The static rest
     * Implemented in solver/explicit_dynamics_static_rest.cc.
     * @{
     */
    /**
     * Takes the soil (and, through @p coupling, a rigid body in contact with
     * it) from the current state to the static equilibrium of the current
     * configuration, in place of a damped settling: modified Newton
     * iterations with a line search on the displacement increment from the
     * current state (and the body's axial position), each residual evaluated
     * by one quasi-static pseudo step of the stable step's length from the
     * current state: the Mohr-Coulomb return over the whole increment with
     * the step's kinematics (mean dilatation, objective rate), gravity, the
     * held load, the supports and far-field springs, the contact; no
     * inertia, bulk viscosity or dashpots. The tangent is the elastic
     * stiffness of the current configuration (B-bar with mean dilatation),
     * the far-field springs and the contact's blocks, the body eliminated by
     * its Schur complement; its linear systems are solved by conjugate
     * gradients with Trilinos ML's algebraic multigrid.
     *
     * On convergence the state is the equilibrium, at rest; the soil's
     * kinetic energy and the work of the unbalanced forces over the
     * increment are booked as EnergyBalance::damping_work (the body's by the
     * coupling), so that the audit stays closed. Without convergence (the
     * iteration limit, a diverging residual, a line search that finds no
     * decrease with a fresh tangent, an element turned inside out in every
     * trial) the state is restored to the one at the call, bit for bit, and
     * the report says why. Needs no local damping, no drive and no inertial
     * density floor (std::logic_error). Collective.
     */
    StaticRestReport solve_static_rest(StaticRestCoupling<dim> *coupling, const StaticRestControls &controls);
    /** @} */

    /**
     * @name Queries of the state
     * Implemented in solver/explicit_dynamics.cc.
     * @{
     */
    double time() const;
    unsigned int step_number() const;
    EnergyBalance energy_balance() const;

    /// Displacement / velocity of the mesh node nearest to `reference_point` (reference configuration).
    dealii::Tensor<1, dim> displacement_at(const dealii::Point<dim> &reference_point) const;
    dealii::Tensor<1, dim> velocity_at(const dealii::Point<dim> &reference_point) const;

    /// Visits the locally owned quadrature points: current position and material state.
    void for_each_quadrature_point(
        const std::function<void(const dealii::Point<dim> &position,
                                 const materials::MaterialPointState &state)> &visit) const;
    dealii::types::global_dof_index n_quadrature_points() const;
    /**
     * The smallest density of a cell, its true mass over its current volume
     * (kg/m^3, without set_inertial_density_floor()'s scaling), over all
     * ranks: how far the soil has loosened. Collective.
     */
    double lowest_density() const;

    /**
     * Visits the locally owned cells in the current configuration: the
     * positions of the cell's 2^dim vertices (deal.II's vertex order), and of
     * its 2^dim Gauss points the material states and the current volumes dV
     * (m^3; 2 pi r dA in the axisymmetric case).
     */
    using CellVisitor = std::function<void(dealii::ArrayView<const dealii::Point<dim>> vertices,
                                           dealii::ArrayView<const materials::MaterialPointState> states,
                                           dealii::ArrayView<const double> volumes)>;
    void for_each_cell(const CellVisitor &visit) const;
    /** @} */

    /**
     * @name Output
     * Implemented in solver/explicit_dynamics_output.cc.
     * @{
     */
    /**
     * Writes frame `frame` of the series `basename` into the existing
     * `directory`: basename_NNNN.pvtu with its .vtu pieces, the updated
     * basename.pvd, the same fields as basename_NNNN.h5 with the series
     * basename.xdmf, and the energies of every frame so far in
     * basename_energy.csv.
     *
     * `time_value` is the frame's time in the .pvd and .xdmf series, what
     * ParaView shows as "Time": the blow number for a frame at the end of a
     * blow, a fraction in between for frames within a blow. The physical time
     * goes to the energy table (time_s) and, with the frame number, to each
     * .vtu's TIME and CYCLE field data.
     *
     * The mesh is written in its current configuration (reference position
     * plus displacement), so that the soil meets a rigid body drawn at its
     * own current position without a Warp By Vector.
     *
     * Field names are the quantity followed by its SI unit (also attached to
     * the .vtu arrays as their unit), none for dimensionless quantities;
     * components are named by the axes, (r, z, theta) in the axisymmetric case
     * and (x, y, z) in 3D:
     * - nodal: displacement_m, velocity_m_per_s;
     * - cell means over the 2^dim Gauss points, constant in each cell:
     *   stress_rr_Pa, stress_zz_Pa, stress_thetatheta_Pa, stress_rz_Pa (3D:
     *   stress_xx_Pa ... stress_yz_Pa; Cauchy, tension positive),
     *   mean_stress_Pa (trace / 3), von_mises_stress_Pa,
     *   equivalent_plastic_strain, plastic_volumetric_strain (positive is
     *   dilation), yielding (fraction of the cell's points on the yield
     *   surface in the last step, 0 to 1), density_kg_per_m3 (from the
     *   cell's volume change).
     * deal.II writes cell data as values at the cell's own copies of its
     * vertices (the .vtu and the .h5 alike), so a ParaView threshold on a
     * cell field with all points required selects whole cells by their mean.
     */
    void write_output(const std::string &directory, const std::string &basename, unsigned int frame,
                      double time_value);
    /** @} */

    /**
     * @name The state carried over a remesh
     * Implemented in solver/explicit_dynamics_carried_state.cc.
     * @{
     */
    /**
     * What a remesh reads from the old mesh, cell by cell (locally owned
     * cells, in the order of for_each_cell): the 2^dim vertices' current
     * positions and latest half-step velocities, and of the 2^dim Gauss
     * points the current positions, material states, current volumes dV (m^3,
     * axisymmetric: 2 pi r dA) and masses (kg, constant: density times the
     * reference dV).
     */
    struct CellState
    {
      dealii::ArrayView<const dealii::Point<dim>> vertices;
      dealii::ArrayView<const dealii::Tensor<1, dim>> vertex_velocities;
      dealii::ArrayView<const dealii::Point<dim>> point_positions;
      dealii::ArrayView<const materials::MaterialPointState> states;
      dealii::ArrayView<const double> volumes;
      dealii::ArrayView<const double> masses;
    };
    void for_each_cell_state(const std::function<void(const CellState &)> &visit) const;

    /// Elastic energy stored in the soil, sum of 1/2 sigma : C^{-1} : sigma dV over the points (J).
    /// Collective.
    double stored_elastic_energy() const;
    /// Mass of the soil (kg; axisymmetric: of the whole body of revolution). Collective.
    double total_mass() const;

    /**
     * The state a remesh carries from the old mesh to this engine's new one,
     * in this engine's own order (for_each_cell_state at the start: cell c,
     * point q at c 2^dim + q, vertex v at c 2^dim + v).
     */
    struct CarriedState
    {
      std::vector<materials::MaterialPointState> states;
      /// Density at each point (kg/m^3), which with the point's dV gives its mass.
      std::vector<double> densities;
      /// Velocity of each cell's vertices (m/s); a node shared by cells takes its first cell's value.
      std::vector<dealii::Tensor<1, dim>> vertex_velocities;
    };
    /**
     * Starts this engine, built on a new mesh of `previous`'s current
     * configuration, from the state carried over (StateTransfer), in place of
     * set_geostatic_stress() and set_velocity(). It continues the previous
     * engine's time, energies and output series (the same .pvd, .xdmf and
     * energy table). The far soil beyond the dashpot boundaries carries the
     * carried stress: their support forces balance it as it stands, as they
     * balanced the geostatic stress at the first start, and the far-field
     * springs start from the new mesh. No nodal load is held (the carried
     * stress is not in exact discrete equilibrium: a damped re-equilibration
     * takes it there). The transfer's change of kinetic plus stored elastic
     * energy is booked as EnergyBalance::remeshing_energy. Collective; throws
     * std::invalid_argument if the carried arrays do not match this mesh.
     */
    void start_from_carried_state(const ExplicitDynamics &previous, const CarriedState &carried);
    /** @} */

    /**
     * @name Checkpoints
     * Implemented in solver/explicit_dynamics_checkpoint.cc.
     * @{
     */
    /**
     * Writes this rank's part of the dynamic state (binary, with format
     * version, sizes and a checksum): displacements, velocities,
     * accelerations, the previous step's forces, the geostatic support
     * forces, the quadrature points' states, positions, volumes and reference densities, time, step
     * count, previous and stable time step and each cell's stable step, the energies with their parts not
     * yet summed over the ranks, the elastic-energy reference, the drive's
     * reaction and the output series written so far. Not collective: every
     * rank writes its own stream, e.g. engine_rank_R.bin of a checkpoint
     * (base::CheckpointWriter). Tractions, the nodal-force callback and the drive are
     * code, not state: the caller installs them again before load_state().
     */
    void save_state(std::ostream &out) const;
    /**
     * Restores what save_state() wrote, so that this engine continues bit for
     * bit like the one that wrote it. Build this engine on the same mesh (the
     * same coarse mesh and refinement on the same number of ranks, so that
     * p4est partitions it alike) with the same parameters, install the same
     * tractions, nodal-force callback and drive, then call load_state() in
     * place of set_geostatic_stress(), set_velocity(),
     * set_quadrature_point_states() or start_from_carried_state() (a
     * remeshed engine's densities are part of the state). Collective. Throws std::invalid_argument
     * on every rank alike, leaving the engine unchanged, for a stream that is
     * not an engine state of this format, is truncated or corrupted, or was
     * written on another number of ranks, for another mesh or partition,
     * with other parameters, or with other constraints, tractions, callback or
     * drive.
     */
    void load_state(std::istream &in);
    /** @} */
  private:
    /**
     * The engine's state and its private steps
     * (solver/explicit_dynamics_implementation.h), implemented by concern in
     * the same files as the groups above.
     */
    struct Implementation;
    std::unique_ptr<Implementation> impl;

    /// Sizes and fingerprints (mesh, partition, parameters, constraints, loads) a saved state must match.
    /// Implemented in solver/explicit_dynamics_checkpoint.cc.
    std::string state_signature() const;
  };
} // namespace penetrator::solver
