#include "materials/soil_mechanics_coefficients.h"

#include <cmath>

namespace penetrator::materials
{
  double rankine_passive_coefficient(const double friction_angle)
  {
    const double t = std::tan(0.25 * M_PI + 0.5 * friction_angle);
    return t * t;
  }

  double bearing_capacity_factor_nq(const double friction_angle)
  {
    return std::exp(M_PI * std::tan(friction_angle)) * rankine_passive_coefficient(friction_angle);
  }

  double bearing_capacity_factor_nc(const double friction_angle)
  {
    if (friction_angle == 0.0)
      return 2.0 + M_PI;
    // Nq - 1 = exp(pi tan phi + ln Kp) - 1 with ln Kp = 2 atanh(sin phi):
    // expm1 keeps the difference accurate for small phi, where both Nq - 1
    // and tan phi vanish.
    const double nq_minus_one =
        std::expm1(M_PI * std::tan(friction_angle) + 2.0 * std::atanh(std::sin(friction_angle)));
    return nq_minus_one / std::tan(friction_angle);
  }
} // namespace penetrator::materials
