#include "impact/adaptive_quadrature.h"

#include <deal.II/base/quadrature_lib.h>

#include <cmath>
#include <stdexcept>

namespace penetrator::impact
{
  namespace
  {
    const dealii::QGauss<1> &gauss_legendre_rule()
    {
      static const dealii::QGauss<1> rule(8);
      return rule;
    }

    double apply_rule(const std::function<double(double)> &f, const double a, const double b)
    {
      const auto &rule = gauss_legendre_rule();
      double sum = 0.0;
      for (unsigned int q = 0; q < rule.size(); ++q)
        sum += rule.weight(q) * f(a + (b - a) * rule.point(q)[0]);
      return sum * (b - a);
    }

    double integrate_piece(const std::function<double(double)> &f, const double a, const double b,
                           const double whole, const double tolerance, const unsigned int depth)
    {
      const double middle = 0.5 * (a + b);
      const double left = apply_rule(f, a, middle);
      const double right = apply_rule(f, middle, b);
      const double halves = left + right;
      if (!std::isfinite(halves))
        throw std::runtime_error("adaptive quadrature: the integrand is not finite");
      if (std::abs(halves - whole) <= tolerance)
        return halves;
      if (depth == 0)
        throw std::runtime_error("adaptive quadrature: tolerance not reached at the recursion limit");
      return integrate_piece(f, a, middle, left, 0.5 * tolerance, depth - 1) +
             integrate_piece(f, middle, b, right, 0.5 * tolerance, depth - 1);
    }
  } // namespace

  double integrate_adaptively(const std::function<double(double)> &f, const double a, const double b,
                              const double relative_tolerance, const double absolute_tolerance)
  {
    if (a == b)
      return 0.0;
    const double whole = apply_rule(f, a, b);
    const double tolerance = std::max(absolute_tolerance, relative_tolerance * std::abs(whole));
    return integrate_piece(f, a, b, whole, tolerance, 40);
  }
} // namespace penetrator::impact
