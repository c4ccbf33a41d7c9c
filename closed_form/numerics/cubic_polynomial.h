#pragma once

#include <array>

namespace penetrator::closed_form
{
  /**
   * p(x) = c0 + c1 t + c2 t^2 + c3 t^3 with t = x - origin: one stage of the
   * closed-form energy function G(D), which is a polynomial of degree <= 3
   * in stages 2 and 3 (docs/closed_form_model.md section 4).
   */
  struct CubicPolynomial
  {
    double origin = 0.0;
    std::array<double, 4> coefficients = {{0.0, 0.0, 0.0, 0.0}};

    double value(double x) const;
    double derivative(double x) const;

    /**
     * The x in [lower, upper] with p(x) = target, for p increasing there and
     * p(lower) <= target <= p(upper): Newton's method on the polynomial,
     * kept inside a shrinking bracket, to a step below relative_tolerance |x|.
     */
    double solve_increasing(double target, double lower, double upper, double relative_tolerance) const;
  };
} // namespace penetrator::closed_form
