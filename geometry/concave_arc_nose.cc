#include "geometry/concave_arc_nose.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace penetrator::geometry
{
  namespace
  {
    constexpr double half_pi = 1.57079632679489661923;
  }

  ConcaveArcNose::ConcaveArcNose(const double shell_radius, const double caliber_radius_head)
      : shell_radius_(shell_radius)
      , caliber_radius_head_(caliber_radius_head)
  {
    if (!(shell_radius > 0.0) || !std::isfinite(shell_radius))
      {
        std::ostringstream message;
        message << "Penetrator/Shell radius = " << shell_radius
                << " m is outside the allowed range (0, inf) m";
        throw std::invalid_argument(message.str());
      }
    if (!(caliber_radius_head >= 0.5) || !std::isfinite(caliber_radius_head))
      {
        std::ostringstream message;
        message << "Penetrator/Caliber radius head = " << caliber_radius_head
                << " is outside the allowed range [0.5, inf)";
        throw std::invalid_argument(message.str());
      }
    camber_radius_ = 2.0 * caliber_radius_head * shell_radius;
    length_ = shell_radius * std::sqrt(4.0 * caliber_radius_head - 1.0);
    shoulder_angle_ = std::asin((2.0 * caliber_radius_head - 1.0) / (2.0 * caliber_radius_head));
  }

  double ConcaveArcNose::radius(const double beta) const
  {
    return camber_radius_ * (1.0 - std::sin(beta));
  }

  double ConcaveArcNose::height(const double beta) const
  {
    return camber_radius_ * std::cos(beta);
  }

  std::array<double, 2> ConcaveArcNose::outward_normal(const double beta) const
  {
    return {{std::sin(beta), -std::cos(beta)}};
  }

  double ConcaveArcNose::angle_at_height(const double z) const
  {
    return std::acos(z / camber_radius_);
  }

  double ConcaveArcNose::radius_at_height(const double z) const
  {
    return radius(angle_at_height(z));
  }

  double ConcaveArcNose::volume() const
  {
    // V = pi S^3 Integral_{beta0}^{pi/2} (1 - sin b)^2 sin b db, expanded in
    // powers of sin b and integrated term by term.
    const double b0 = shoulder_angle_;
    const double c0 = std::cos(b0);
    const double S = camber_radius_;
    return M_PI * S * S * S * (2.0 * c0 - c0 * c0 * c0 / 3.0 - (half_pi - b0) - 0.5 * std::sin(2.0 * b0));
  }

  double ConcaveArcNose::lateral_area() const
  {
    // A = 2 pi S^2 Integral_{beta0}^{pi/2} (1 - sin b) db.
    const double b0 = shoulder_angle_;
    const double S = camber_radius_;
    return 2.0 * M_PI * S * S * ((half_pi - b0) - std::cos(b0));
  }
} // namespace penetrator::geometry
