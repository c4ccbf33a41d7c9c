#include "closed_form/numerics/sin_cos_power_integral.h"

#include <cmath>

namespace penetrator::closed_form
{
  namespace
  {
    // An antiderivative of sin^m cos^n at x, from
    //   Int s^m c^n = -s^(m-1) c^(n+1) / (m+n) + (m-1)/(m+n) Int s^(m-2) c^n
    //   Int s^m c^n =  s^(m+1) c^(n-1) / (m+n) + (n-1)/(m+n) Int s^m c^(n-2)
    double antiderivative(const unsigned int m, const unsigned int n, const double x)
    {
      const double s = std::sin(x);
      const double c = std::cos(x);
      if (m >= 2)
        return -std::pow(s, m - 1) * std::pow(c, n + 1) / (m + n) +
               (m - 1.0) / (m + n) * antiderivative(m - 2, n, x);
      if (n >= 2)
        return std::pow(s, m + 1) * std::pow(c, n - 1) / (m + n) +
               (n - 1.0) / (m + n) * antiderivative(m, n - 2, x);
      if (m == 0 && n == 0)
        return x;
      if (m == 1 && n == 0)
        return -c;
      if (m == 0 && n == 1)
        return s;
      return 0.5 * s * s; // m == 1, n == 1
    }
  } // namespace

  double sin_cos_power_integral(const unsigned int sin_power, const unsigned int cos_power, const double a,
                                const double b)
  {
    return antiderivative(sin_power, cos_power, b) - antiderivative(sin_power, cos_power, a);
  }
} // namespace penetrator::closed_form
