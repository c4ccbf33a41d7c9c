#include "closed_form/numerics/bracketed_root.h"

#include <cmath>
#include <stdexcept>

namespace penetrator::closed_form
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
    enum class End
    {
      none,
      lower,
      upper
    } last_retained = End::none;
    unsigned int times_retained = 0;
    for (unsigned int iteration = 0; iteration < 200; ++iteration)
      {
        const double scale = std::max({std::abs(lower), std::abs(upper), floor_scale});
        if (std::abs(upper - lower) <= relative_tolerance * scale)
          return 0.5 * (lower + upper);

        double x = (lower * f_upper - upper * f_lower) / (f_upper - f_lower);
        // Bisect when the secant leaves the bracket, or when one end has been
        // kept three times running despite the Illinois halving.
        if (!(x > std::min(lower, upper) && x < std::max(lower, upper)) || times_retained >= 3)
          {
            x = 0.5 * (lower + upper);
            times_retained = 0;
            last_retained = End::none;
          }
        const double f_x = f(x);
        if (f_x == 0.0)
          return x;
        const End retained = (f_x > 0.0) == (f_upper > 0.0) ? End::lower : End::upper;
        if (retained == End::lower)
          {
            upper = x;
            f_upper = f_x;
          }
        else
          {
            lower = x;
            f_lower = f_x;
          }
        // Illinois: an end kept twice running has its value halved, which
        // pulls the next secant towards it.
        if (retained == last_retained)
          {
            ++times_retained;
            (retained == End::lower ? f_lower : f_upper) *= 0.5;
          }
        else
          times_retained = 1;
        last_retained = retained;
      }
    throw std::runtime_error("find_bracketed_root: no convergence in 200 iterations");
  }
} // namespace penetrator::closed_form
