#include "closed_form/closed_form_failure_mechanism.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace penetrator::closed_form
{
  namespace
  {
    constexpr double quarter_turn = M_PI / 2.0;

    // The nose's face at height h above the tip (tip at tip_height), as a
    // point of the section.
    SectionPoint face_point(const geometry::ConcaveArcNose &nose, const double tip_height, const double h)
    {
      return {nose.radius_at_height(h), tip_height + h};
    }

    // The other height, besides the base height h_b, where the straight line
    // r(h) = b + cot(wedge) (h - h_b) meets the face r(h) = S - sqrt(S^2 - h^2):
    // squaring sqrt(S^2 - h^2) = m - c h with m = S - b + c h_b gives a
    // quadratic (1 + c^2) h^2 - 2 m c h + m^2 - S^2 = 0 whose roots sum to
    // 2 m c / (1 + c^2), and h_b is one of them.
    double wedge_line_meets_face(const geometry::ConcaveArcNose &nose, const double base_height_above_tip,
                                 const double base_half_width, const double wedge_angle)
    {
      const double S = nose.camber_radius();
      const double c = 1.0 / std::tan(wedge_angle);
      const double m = S - base_half_width + c * base_height_above_tip;
      return 2.0 * m * c / (1.0 + c * c) - base_height_above_tip;
    }
  } // namespace

  SectionPoint ClosedFormFailureMechanism::spiral_point(const double theta) const
  {
    const double direction = M_PI + wedge_angle + theta;
    const double radius = spiral_start_radius * std::exp(theta * std::tan(friction_angle));
    return {fan_centre[0] + radius * std::cos(direction), fan_centre[1] + radius * std::sin(direction)};
  }

  double ClosedFormFailureMechanism::depth_below_tip() const
  {
    if (transition_region.empty())
      return 0.0;
    double lowest = transition_region.front()[1];
    for (const auto *outline : {&compacted_region, &transition_region, &passive_region})
      for (const SectionPoint &point : *outline)
        lowest = std::min(lowest, point[1]);
    return -tip_depth - lowest;
  }

  double ClosedFormFailureMechanism::radius() const
  {
    double largest = 0.0;
    for (const auto *outline : {&compacted_region, &transition_region, &passive_region})
      for (const SectionPoint &point : *outline)
        largest = std::max(largest, point[0]);
    return largest;
  }

  double ClosedFormFailureMechanism::volume() const
  {
    return volume_of_revolution(compacted_region) + volume_of_revolution(transition_region) +
           volume_of_revolution(passive_region);
  }

  double section_area(const std::vector<SectionPoint> &outline)
  {
    double twice_area = 0.0;
    for (std::size_t i = 0; i < outline.size(); ++i)
      {
        const SectionPoint &a = outline[i], &b = outline[(i + 1) % outline.size()];
        twice_area += a[0] * b[1] - b[0] * a[1];
      }
    return 0.5 * twice_area;
  }

  double volume_of_revolution(const std::vector<SectionPoint> &outline)
  {
    // 2 pi Integral r dA, the integral of r over a polygon being
    // (1/6) Sum (r_i z_{i+1} - r_{i+1} z_i)(r_i + r_{i+1}) (Green's theorem).
    double six_first_moment = 0.0;
    for (std::size_t i = 0; i < outline.size(); ++i)
      {
        const SectionPoint &a = outline[i], &b = outline[(i + 1) % outline.size()];
        six_first_moment += (a[0] * b[1] - b[0] * a[1]) * (a[0] + b[0]);
      }
    return 2.0 * M_PI * six_first_moment / 6.0;
  }

  ClosedFormFailureMechanism construct_failure_mechanism(const geometry::ConcaveArcNose &nose,
                                                         const double friction_angle, const double tip_depth,
                                                         const unsigned int segments_per_curve)
  {
    if (!(friction_angle > 0.0 && friction_angle < quarter_turn))
      {
        std::ostringstream message;
        message << "Soil/Friction angle = " << friction_angle * 180.0 / M_PI
                << " deg is outside the allowed range (0, 90) deg for the failure mechanism";
        throw std::invalid_argument(message.str());
      }
    if (!(tip_depth >= 0.0) || !std::isfinite(tip_depth))
      {
        std::ostringstream message;
        message << "tip depth = " << tip_depth << " m is outside the allowed range [0, inf) m";
        throw std::invalid_argument(message.str());
      }
    const unsigned int segments = std::max(1u, segments_per_curve);

    ClosedFormFailureMechanism mechanism;
    mechanism.tip_depth = tip_depth;
    mechanism.friction_angle = friction_angle;
    mechanism.wedge_angle = M_PI / 4.0 + friction_angle / 2.0;
    mechanism.passive_angle = M_PI / 4.0 - friction_angle / 2.0;

    const double tip_height = -tip_depth;
    const double base_above_tip = std::min(tip_depth, nose.length());
    const double b = nose.radius_at_height(base_above_tip);
    mechanism.base_height = tip_height + base_above_tip;
    mechanism.base_half_width = b;
    const SectionPoint E{b, mechanism.base_height};
    mechanism.fan_centre = E;
    mechanism.wedge_apex = {0.0, E[1] - b * std::tan(mechanism.wedge_angle)};
    mechanism.spiral_start_radius = b / std::cos(mechanism.wedge_angle);
    mechanism.spiral_end_radius =
        mechanism.spiral_start_radius * std::exp(quarter_turn * std::tan(friction_angle));
    mechanism.spiral_end = mechanism.spiral_point(quarter_turn);
    mechanism.passive_end = {E[0] + 2.0 * mechanism.spiral_end_radius * std::cos(mechanism.passive_angle),
                             E[1]};
    mechanism.tip_below_wedge_apex = tip_height < mechanism.wedge_apex[1];
    if (b == 0.0)
      return mechanism;

    // Region I follows the face down from E, where the face is flatter than the
    // wedge line (camber angle below the wedge angle), to the tip or to X.
    const double base_camber_angle = nose.angle_at_height(base_above_tip);
    if (base_camber_angle < mechanism.wedge_angle)
      {
        const double lowest =
            mechanism.tip_below_wedge_apex
                ? std::clamp(wedge_line_meets_face(nose, base_above_tip, b, mechanism.wedge_angle), 0.0,
                             base_above_tip)
                : 0.0;
        const double beta_top = base_camber_angle, beta_bottom = nose.angle_at_height(lowest);
        for (unsigned int i = 0; i <= segments; ++i)
          {
            const double beta = beta_top + (beta_bottom - beta_top) * i / segments;
            mechanism.compacted_region.push_back(face_point(nose, tip_height, nose.height(beta)));
          }
        mechanism.compacted_region.front() = E;
        if (!mechanism.tip_below_wedge_apex && mechanism.wedge_apex[1] < tip_height)
          mechanism.compacted_region.push_back(mechanism.wedge_apex);
      }

    mechanism.transition_region.push_back(E);
    for (unsigned int i = 0; i <= segments; ++i)
      mechanism.transition_region.push_back(mechanism.spiral_point(quarter_turn * i / segments));

    mechanism.passive_region = {E, mechanism.spiral_end, mechanism.passive_end};
    return mechanism;
  }
} // namespace penetrator::closed_form
