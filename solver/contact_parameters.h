#pragma once

namespace dealii
{
  class ParameterHandler;
}

namespace penetrator::solver
{
  /**
   * Settings of the contact between the soil nodes and the rigid
   * obstacle (penetrator and guide rod), subsection "Contact". The friction
   * coefficient is not here: it is tan(Soil/Interface friction angle).
   *
   * Penalty rule: node i in contact gets the normal stiffness
   *   k_n,i = alpha m_i omega_i^2,  omega_i = 2 / (dt_i / f),
   * with m_i its lumped mass, f the CFL safety factor and dt_i the stable
   * step (which includes f) of the cells around node i (PenaltyFrequency::node)
   * or of the whole mesh (PenaltyFrequency::mesh), so omega_i is the engine's
   * estimate of the highest eigenfrequency of those cells. The contact
   * springs raise node i's frequency by at most a factor sqrt(1 + alpha);
   * central differences at the mesh's step dt <= dt_i then stay stable if
   * alpha <= 1 / f^2 - 1. The tangential stick stiffness is
   * k_t,i = ratio k_n,i with ratio <= 1, so it never sets the limit.
   */
  struct ContactParameters
  {
    /**
     * How the soil nodes are kept out of the obstacle ("Contact/Method").
     * kinematic: after each step's predictor the force that puts every
     * penetrating node back on the surface at the next step is solved for,
     * with the penetrator's opposite reaction in the same solve (perfectly
     * plastic in the normal direction, the way explicit codes treat rigid
     * bodies); no stiffness, so no time-step bound and no contact mode to
     * chatter; the energy the corrections remove is booked as
     * ContactEnergies::kinematic_correction_energy. penalty: the springs
     * below, whose stored energy and trapezoidal work differ at every
     * crossing of the surface (ContactEnergies::contact_residual()).
     */
    enum class Method
    {
      kinematic,
      penalty
    };
    /// penalty until the reference case remeshed after every blow confirms the kinematic one (issue 23).
    Method method = Method::penalty;
    /// alpha above, dimensionless, in (0, 1 / f^2 - 1]; penalty method only.
    double penalty_factor = 0.5;
    /**
     * Whose stable step sets omega_i above ("Contact/Penalty frequency").
     * node: the cells around node i. mesh: the whole mesh's, the same for
     * every node; then a remote cell that shrinks the step (a loosened cell
     * of the heave after a remesh, 1/7 of the density) stiffens every
     * contact spring with it, by 3 times in the reference run, and the
     * contact chatters.
     */
    enum class PenaltyFrequency
    {
      node,
      mesh
    };
    PenaltyFrequency penalty_frequency = PenaltyFrequency::node;
    /// k_t / k_n, dimensionless, in (0, 1]; penalty method only.
    double tangential_penalty_ratio = 0.5;
    /**
     * A start with soil nodes deeper than this inside the penetrator is
     * refused (m, >= 0): they would be thrown out by the contact at once.
     */
    double initial_penetration_tolerance = 1e-5;

    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads subsection "Contact" and check()s it.
    void parse_parameters(dealii::ParameterHandler &prm);

    /// Throws std::invalid_argument naming the parameter-file entry of the first value out of its range.
    void check() const;
    /**
     * The stability bound alpha <= 1 / f^2 - 1 for the engine's CFL safety
     * factor f ("Time stepping/CFL safety factor"): throws
     * std::invalid_argument naming "Contact/Penalty factor", its value and the range.
     */
    void check_stability(double cfl_safety_factor) const;
  };
} // namespace penetrator::solver
