#pragma once

#include <functional>

namespace penetrator::closed_form
{
  /**
   * A root of the continuous function f in [lower, upper], where f(lower)
   * and f(upper) differ in sign (or one is zero), by the Illinois variant of
   * regula falsi with a bisection step whenever the bracket fails to halve.
   * Converges to |bracket| <= relative_tolerance max(|x|, |upper - lower|_initial * 1e-3).
   * Throws std::invalid_argument when the values do not bracket a root.
   */
  double find_bracketed_root(const std::function<double(double)> &f, double lower, double upper,
                             double relative_tolerance);
} // namespace penetrator::closed_form
