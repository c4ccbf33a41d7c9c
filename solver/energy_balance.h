#pragma once

namespace penetrator::solver
{
  /**
   * Energy bookkeeping of the explicit run, in J (axisymmetric: of the whole
   * body of revolution). Work terms are accumulated since the start with the
   * midpoint rule of central differences, so that
   *   kinetic + internal_work + absorbed = initial_kinetic + gravity_work + external_work
   * holds up to the time-discretisation error; residual() is the solver's
   * own honesty check.
   */
  struct EnergyBalance
  {
    double kinetic = 0.0;
    double initial_kinetic = 0.0;
    /// Work of the stresses (incl. bulk viscosity) on the deformation.
    double internal_work = 0.0;
    /// Stored elastic energy now minus at the start, from the stresses and the elastic compliance.
    double elastic_energy_change = 0.0;
    /// Plastic work integrated from the Mohr-Coulomb updates (part of internal_work).
    double plastic_dissipation = 0.0;
    /// Energy taken out by the viscous absorbing boundaries.
    double absorbed = 0.0;
    /// Work of gravity on the displacements.
    double gravity_work = 0.0;
    /// Work of prescribed tractions, of supports of the initial stress on absorbing boundaries,
    /// and of nodal forces handed in from outside (contact).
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
     * Internal work neither stored elastically nor dissipated plastically: the
     * bulk viscosity's share, plus two small errors: the hypoelastic update's
     * O(strain) departure from an elastic potential, and the first-order
     * difference between the step's trapezoidal work and the material's
     * end-of-step plastic work.
     */
    double viscous_dissipation() const { return internal_work - elastic_energy_change - plastic_dissipation; }

    double residual() const
    {
      return kinetic + internal_work + absorbed - initial_kinetic - gravity_work - external_work -
             step_change_energy;
    }
  };
} // namespace penetrator::solver
