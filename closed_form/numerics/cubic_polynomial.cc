#include "closed_form/numerics/cubic_polynomial.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace penetrator::closed_form
{
  double CubicPolynomial::value(const double x) const
  {
    const double t = x - origin;
    return coefficients[0] + t * (coefficients[1] + t * (coefficients[2] + t * coefficients[3]));
  }

  double CubicPolynomial::derivative(const double x) const
  {
    const double t = x - origin;
    return coefficients[1] + t * (2.0 * coefficients[2] + t * 3.0 * coefficients[3]);
  }

  double CubicPolynomial::solve_increasing(const double target, double lower, double upper,
                                           const double relative_tolerance) const
  {
    double x = 0.5 * (lower + upper);
    for (unsigned int iteration = 0; iteration < 200; ++iteration)
      {
        const double residual = value(x) - target;
        if (residual == 0.0)
          return x;
        if (residual > 0.0)
          upper = x;
        else
          lower = x;
        const double slope = derivative(x);
        double next = slope > 0.0 ? x - residual / slope : 0.5 * (lower + upper);
        if (!(next > lower && next < upper))
          next = 0.5 * (lower + upper);
        const double step = next - x;
        x = next;
        if (std::abs(step) <= relative_tolerance * std::abs(x) ||
            upper - lower <= relative_tolerance * std::abs(x))
          return x;
      }
    return x;
  }
} // namespace penetrator::closed_form
