#pragma once

#include <functional>

namespace penetrator::impact
{
  /**
   * Integral of f over [a, b] by recursive bisection with an 8-point
   * Gauss–Legendre rule on each piece: a piece is accepted when the rule on
   * the whole piece and on its two halves agree within the piece's share of
   * the tolerance max(absolute_tolerance, relative_tolerance |I|).
   * Throws std::runtime_error when the recursion limit is reached without
   * meeting the tolerance (a non-smooth or non-finite integrand).
   */
  double integrate_adaptively(const std::function<double(double)> &f, double a, double b,
                              double relative_tolerance, double absolute_tolerance);
} // namespace penetrator::impact
