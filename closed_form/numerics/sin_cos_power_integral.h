#pragma once

namespace penetrator::closed_form
{
  /**
   * Integral_a^b sin^m(x) cos^n(x) dx in closed form, by the reduction
   * formulas that lower m (or n) by two until an elementary antiderivative
   * remains. The closed-form resistance of the nose (docs/closed_form_model.md section 3)
   * is a sum of such integrals.
   */
  double sin_cos_power_integral(unsigned int sin_power, unsigned int cos_power, double a, double b);
} // namespace penetrator::closed_form
