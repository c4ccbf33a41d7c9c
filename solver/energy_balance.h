#pragma once

namespace penetrator::solver
{
  /**
   * Energy bookkeeping of the explicit run, in J (axisymmetric: of the whole
   * body of revolution). Every term is booked where it arises, with the
   * midpoint rule of central differences:
   * - the nodal terms (internal_work, external_work, support_work,
   *   gravity_work, held_load_work, boundary_spring_energy) from the trapezoidal work
   *   1/2 (f^n + f^{n+1}) . (u^{n+1} - u^n) of their nodal forces;
   * - the material terms (elastic_energy_change, plastic_dissipation,
   *   viscous_dissipation) at the quadrature points, from the midpoint stress
   *   1/2 (sigma^n + sigma^{n+1}) of the step and its strain increments,
   *   without reference to the nodal forces.
   * So two independent checks hold up to the time-discretisation error:
   *   residual() = 0               (the nodal balance of central differences), and
   *   unattributed_internal_work() = 0   (the forces do the work the material books).
   * A force that is applied but not booked breaks the first, a stress update
   * that departs from the material's elasticity or a force assembly that is
   * not the transpose of the strain operator the second.
   */
  struct EnergyBalance
  {
    double kinetic = 0.0;
    double initial_kinetic = 0.0;
    /// Trapezoidal work of the internal (stress and bulk-viscosity) nodal forces on the deformation.
    double internal_work = 0.0;
    /**
     * Change of the stored elastic energy since the start, booked step by step
     * at each quadrature point as (e(sigma^{n+1}) - e(sigma^n)) dV^{n+1/2}
     * with e(sigma) = 1/2 sigma : C^{-1} : sigma (the material's compliance);
     * the hypoelastic update's e(sigma) dV term of a volume change is thereby
     * part of it.
     */
    double elastic_energy_change = 0.0;
    /// Plastic work: sigma^{n+1/2} : d_eps_p dV^{n+1/2} summed over points and steps.
    double plastic_dissipation = 0.0;
    /// Work of the bulk viscosity: 1/2 (q^n + q^{n+1}) (-d_eps_v) dV^{n+1/2}, q its pressure.
    double viscous_dissipation = 0.0;
    /// Energy taken out by the viscous absorbing boundaries.
    double absorbed = 0.0;
    /// Work taken out by the local (settling) damping, ExplicitDynamics::set_local_damping().
    double damping_work = 0.0;
    /**
     * Energy stored in the springs of spring-dashpot (Kelvin) far boundaries:
     * minus their trapezoidal work, which for linear springs is exactly
     * 1/2 u . K u.
     */
    double boundary_spring_energy = 0.0;
    /// Work of gravity on the displacements.
    double gravity_work = 0.0;
    /**
     * Work of the constant nodal load that holds the initial stress in
     * discrete equilibrium where the element's assembly does not (mean
     * dilatation; see ExplicitDynamics::set_geostatic_stress).
     */
    double held_load_work = 0.0;
    /// Work of the supports that carry the initial stress on absorbing boundaries.
    double support_work = 0.0;
    /// Work of prescribed tractions and of nodal forces handed in from outside (contact).
    double external_work = 0.0;
    /**
     * Kinetic energy that central differences themselves add when the step
     * changes: sum over steps of 1/2 m h_n (dt_{n-1} - h_n) |a^n|^2 with
     * h_n = (dt_{n-1} + dt_n) / 2, the velocity step. Zero at a constant
     * step; at the start (dt_{-1} = 0) it is the half step's -1/8 m (dt a^0)^2
     * of a state out of equilibrium. With it the audit closes exactly
     * whatever the sequence of steps.
     */
    double step_change_energy = 0.0;
    /**
     * Energy the remeshes' state transfers added (negative: removed): the
     * change of kinetic plus stored elastic energy between the old mesh and
     * the new one (ExplicitDynamics::start_from_carried_state). The stored
     * part is booked as internal work and elastic change as well, so that
     * both checks below stay closed across a remesh and this term shows what
     * the transfer did.
     */
    double remeshing_energy = 0.0;

    /**
     * Internal work the material does not account for: the difference between
     * the trapezoidal nodal work and the midpoint work at the points
     * (second order in the step per step), and any inconsistency between the
     * forces and the stress update.
     */
    double unattributed_internal_work() const
    {
      return internal_work - elastic_energy_change - plastic_dissipation - viscous_dissipation;
    }

    double residual() const
    {
      return kinetic + internal_work + absorbed + damping_work + boundary_spring_energy - initial_kinetic -
             gravity_work - held_load_work - support_work - external_work - step_change_energy -
             remeshing_energy;
    }
  };
} // namespace penetrator::solver
