#pragma once

#include <functional>

namespace penetrator::closed_form
{
  /**
   * Integral of f over [a, b] by globally adaptive bisection with an
   * 8-point Gauss–Legendre rule: the error of a piece is estimated by the
   * difference between the rule on the piece and on its two halves, and the
   * piece with the largest error is split until the summed estimate is below
   * max(absolute_tolerance, relative_tolerance |I|).
   * Throws std::runtime_error for a non-finite integrand or when the
   * tolerance is not met with 10000 pieces.
   */
  double integrate_adaptively(const std::function<double(double)> &f, double a, double b,
                              double relative_tolerance, double absolute_tolerance);

  /**
   * Integral of f over [a, b] by one 16-point Gauss–Legendre rule: exact for
   * polynomials of degree 31, and to round-off for smooth integrands such as
   * products of a few sines and cosines over an interval of order one.
   */
  double integrate_gauss_legendre(const std::function<double(double)> &f, double a, double b);
} // namespace penetrator::closed_form
