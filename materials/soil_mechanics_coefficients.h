#pragma once

namespace penetrator::materials
{
  /**
   * Dimensionless coefficients of classical soil mechanics for a
   * Mohr–Coulomb soil with friction angle phi in radians, 0 <= phi < pi/2
   * (docs/closed_form_model.md section 2).
   */

  /** Rankine passive earth-pressure coefficient Kp = tan^2(pi/4 + phi/2). */
  double rankine_passive_coefficient(double friction_angle);

  /** Bearing-capacity factor Nq = exp(pi tan phi) Kp. */
  double bearing_capacity_factor_nq(double friction_angle);

  /**
   * Bearing-capacity factor Nc = (Nq - 1) cot phi, evaluated without
   * cancellation so that it tends smoothly to 2 + pi as phi -> 0.
   */
  double bearing_capacity_factor_nc(double friction_angle);
} // namespace penetrator::materials
