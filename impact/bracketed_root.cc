#include "impact/bracketed_root.h"

#include <cmath>
#include <stdexcept>

namespace penetrator::impact
{
  double find_bracketed_root(const std::function<double(double)> &f, double lower, double upper,
                             const double relative_tolerance)
  {
    double f_lower = f(lower);
    double f_upper = f(upper);
    if (f_lower == 0.0)
      return lower;
    if (f_upper == 0.0)
      return upper;
    if ((f_lower > 0.0) == (f_upper > 0.0))
      throw std::invalid_argument("find_bracketed_root: the function has the same sign at both ends");

    // A root at zero has no relative scale; fall back to a small fraction of
    // the initial bracket.
    const double floor_scale = 1e-3 * std::abs(upper - lower);
    int side_kept = 0;
    for (unsigned int iteration = 0; iteration < 200; ++iteration)
      {
        const double width = upper - lower;
        const double scale = std::max({std::abs(lower), std::abs(upper), floor_scale});
        if (std::abs(width) <= relative_tolerance * scale)
          break;

        double x = (lower * f_upper - upper * f_lower) / (f_upper - f_lower);
        // Fall back to bisection when the secant leaves the bracket or when
        // one end has been kept twice running (regula falsi stalls there).
        if (!(x > std::min(lower, upper) && x < std::max(lower, upper)) || std::abs(side_kept) > 2)
          {
            x = 0.5 * (lower + upper);
            side_kept = 0;
          }
        const double f_x = f(x);
        if (f_x == 0.0)
          return x;
        if ((f_x > 0.0) == (f_upper > 0.0))
          {
            upper = x;
            f_upper = f_x;
            f_lower *= 0.5; // Illinois: halve the value at the end kept
            side_kept = side_kept < 0 ? side_kept - 1 : -1;
          }
        else
          {
            lower = x;
            f_lower = f_x;
            f_upper *= 0.5;
            side_kept = side_kept > 0 ? side_kept + 1 : 1;
          }
      }
    return 0.5 * (lower + upper);
  }
} // namespace penetrator::impact
