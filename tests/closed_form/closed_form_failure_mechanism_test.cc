// The closed form's failure mechanism on the r-z section
// (closed_form/closed_form_failure_mechanism.h).
//
// Oracles, each analytic and computed here apart from the construction:
// the log spiral's radius ratio exp(theta tan phi) and its slip-line angle
// pi/2 - phi to every ray from the fan's centre; Prandtl's wedge angle
// pi/4 + phi/2 and the Rankine passive angle pi/4 - phi/2, measured with
// atan2 on the constructed points; the quarter turn of the fan; the nose's
// shoulder and its half-section area in closed form (docs/closed_form_model.md section
// 1); Pappus's theorem for a triangle and a ring. Tolerances: 1e-12 where
// the construction is exact, the drawn polygon's chord error where it is not.

#include "closed_form/closed_form_failure_mechanism.h"
#include "geometry/concave_arc_nose.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace penetrator;
using closed_form::construct_failure_mechanism;
using closed_form::SectionPoint;

namespace
{
  constexpr double degree = M_PI / 180.0;
  constexpr double shell_radius = 0.0175; // R of the reference case, m

  double distance(const SectionPoint &a, const SectionPoint &b)
  {
    return std::hypot(a[0] - b[0], a[1] - b[1]);
  }

  // Angle of the line a -> b below the horizontal (positive when b is lower), rad.
  double angle_below_horizontal(const SectionPoint &a, const SectionPoint &b)
  {
    return std::atan2(a[1] - b[1], std::abs(b[0] - a[0]));
  }

  // Angle between two directions, rad, in [0, pi].
  double angle_between(const SectionPoint &u, const SectionPoint &v)
  {
    const double cross = u[0] * v[1] - u[1] * v[0], dot = u[0] * v[0] + u[1] * v[1];
    return std::abs(std::atan2(cross, dot));
  }

  SectionPoint difference(const SectionPoint &a, const SectionPoint &b)
  {
    return {a[0] - b[0], a[1] - b[1]};
  }

  // The spiral's tangent by a central difference in theta.
  SectionPoint spiral_tangent(const closed_form::ClosedFormFailureMechanism &mechanism, const double theta)
  {
    const double step = 1e-6;
    return difference(mechanism.spiral_point(theta + step), mechanism.spiral_point(theta - step));
  }
} // namespace

TEST(ClosedFormFailureMechanism, SpiralRadiusGrowsAsExpThetaTanPhi)
{
  const geometry::ConcaveArcNose nose(shell_radius, 2.0);
  for (const double phi_degrees : {20.0, 30.0, 45.0})
    {
      const double phi = phi_degrees * degree;
      const auto mechanism = construct_failure_mechanism(nose, phi, 0.1);
      const SectionPoint &E = mechanism.fan_centre;
      EXPECT_NEAR(distance(mechanism.spiral_point(0.0), mechanism.wedge_apex), 0.0, 1e-15);
      for (const double theta : {0.0, 0.4, 1.0, M_PI / 2.0})
        EXPECT_NEAR(distance(mechanism.spiral_point(theta), E) / distance(mechanism.wedge_apex, E),
                    std::exp(theta * std::tan(phi)), 1e-12)
            << "phi = " << phi_degrees << " deg, theta = " << theta << " rad";
      EXPECT_NEAR(mechanism.spiral_end_radius / mechanism.spiral_start_radius,
                  std::exp(M_PI / 2.0 * std::tan(phi)), 1e-12);
    }
  // phi = 45 deg: the quarter turn multiplies the radius by exp(pi/2).
  const auto steep = construct_failure_mechanism(nose, 45.0 * degree, 0.1);
  EXPECT_NEAR(steep.spiral_end_radius / steep.spiral_start_radius, 4.810477380965351, 1e-12);
}

TEST(ClosedFormFailureMechanism, SpiralIsASlipLineJoiningTheWedgeLines)
{
  const geometry::ConcaveArcNose nose(shell_radius, 2.0);
  const double phi = 35.0 * degree;
  const auto mechanism = construct_failure_mechanism(nose, phi, 0.1);
  const SectionPoint &E = mechanism.fan_centre;
  // Every ray from E meets the spiral at pi/2 - phi.
  for (const double theta : {0.1, 0.7, 1.3})
    EXPECT_NEAR(angle_between(spiral_tangent(mechanism, theta), difference(mechanism.spiral_point(theta), E)),
                M_PI / 2.0 - phi, 1e-8)
        << "theta = " << theta << " rad";
  // At the apex it continues the mirrored wedge line (from (-b, z_b)), at P the passive line PQ.
  const SectionPoint mirrored_edge{-E[0], E[1]};
  EXPECT_NEAR(angle_between(spiral_tangent(mechanism, 1e-6), difference(mechanism.wedge_apex, mirrored_edge)),
              0.0, 1e-5);
  EXPECT_NEAR(angle_between(spiral_tangent(mechanism, M_PI / 2.0 - 1e-6),
                            difference(mechanism.passive_end, mechanism.spiral_end)),
              0.0, 1e-5);
}

TEST(ClosedFormFailureMechanism, PrandtlWedgeAndRankinePassiveAngles)
{
  const geometry::ConcaveArcNose nose(shell_radius, 2.0);
  for (const double phi_degrees : {10.0, 30.0, 45.0})
    {
      const double phi = phi_degrees * degree;
      const auto mechanism = construct_failure_mechanism(nose, phi, 0.12);
      const SectionPoint &E = mechanism.fan_centre;
      const SectionPoint &P = mechanism.spiral_end;
      const SectionPoint &Q = mechanism.passive_end;
      EXPECT_NEAR(angle_below_horizontal(E, mechanism.wedge_apex), (45.0 + phi_degrees / 2.0) * degree,
                  1e-12);
      EXPECT_NEAR(angle_below_horizontal(E, P), (45.0 - phi_degrees / 2.0) * degree, 1e-12);
      EXPECT_NEAR(angle_below_horizontal(Q, P), (45.0 - phi_degrees / 2.0) * degree, 1e-12);
      EXPECT_GT(Q[0], P[0]);
      EXPECT_NEAR(Q[1], E[1], 1e-15);
      // The fan between the wedge line and the passive line is a quarter turn.
      EXPECT_NEAR(angle_between(difference(mechanism.wedge_apex, E), difference(P, E)), M_PI / 2.0, 1e-12);
    }
}

TEST(ClosedFormFailureMechanism, BaseIsTheHighestBuriedSectionOfTheNose)
{
  const geometry::ConcaveArcNose nose(shell_radius, 2.0);
  const double phi = 45.0 * degree;
  // Buried nose: E is the shoulder (R, l - D).
  const double D = 0.1;
  const auto buried = construct_failure_mechanism(nose, phi, D);
  EXPECT_NEAR(buried.fan_centre[0], shell_radius, 1e-15);
  EXPECT_NEAR(buried.fan_centre[1], nose.length() - D, 1e-15);
  EXPECT_NEAR(buried.wedge_apex[1], nose.length() - D - shell_radius * std::tan(67.5 * degree), 1e-14);
  // Deeper, the same mechanism moved down rigidly.
  const auto deeper = construct_failure_mechanism(nose, phi, D + 0.03);
  ASSERT_EQ(deeper.transition_region.size(), buried.transition_region.size());
  for (std::size_t i = 0; i < buried.transition_region.size(); ++i)
    {
      EXPECT_NEAR(deeper.transition_region[i][0], buried.transition_region[i][0], 1e-14);
      EXPECT_NEAR(deeper.transition_region[i][1], buried.transition_region[i][1] - 0.03, 1e-14);
    }
  EXPECT_NEAR(deeper.volume(), buried.volume(), 1e-12 * buried.volume());
  // Partly buried: E is where the face crosses the surface.
  const double shallow_depth = 0.5 * nose.length();
  const auto shallow = construct_failure_mechanism(nose, phi, shallow_depth);
  EXPECT_NEAR(shallow.fan_centre[0], nose.radius_at_height(shallow_depth), 1e-15);
  EXPECT_EQ(shallow.fan_centre[1], 0.0);
  // Tip at the surface: nothing to draw.
  const auto at_surface = construct_failure_mechanism(nose, phi, 0.0);
  EXPECT_EQ(at_surface.base_half_width, 0.0);
  EXPECT_TRUE(at_surface.compacted_region.empty() && at_surface.passive_region.empty());
  EXPECT_EQ(at_surface.volume(), 0.0);
}

TEST(ClosedFormFailureMechanism, CompactedRegionIsTheWedgeLessTheNose)
{
  // psi = 1, phi = 40 deg: the nose (l = sqrt(3) R) ends above the apex
  // (R tan 65 deg = 2.14 R below the shoulder), so region I is the whole
  // wedge triangle less the nose's half-section, whose area is
  // S^2 (cos b0 + b0 / 2 - sin(2 b0) / 4 - pi / 4) with S = 2 R, b0 = 30 deg.
  const geometry::ConcaveArcNose nose(shell_radius, 1.0);
  const double phi = 40.0 * degree;
  const auto mechanism = construct_failure_mechanism(nose, phi, 0.1, 2000);
  EXPECT_FALSE(mechanism.tip_below_wedge_apex);
  const double R = shell_radius, S = 2.0 * R, b0 = 30.0 * degree;
  const double triangle = 0.5 * R * R * std::tan(65.0 * degree);
  const double nose_section = S * S * (std::cos(b0) + b0 / 2.0 - std::sin(2.0 * b0) / 4.0 - M_PI / 4.0);
  // The drawn face is a chord polygon: its area error falls as the square of the step.
  EXPECT_NEAR(closed_form::section_area(mechanism.compacted_region), triangle - nose_section,
              1e-6 * triangle);
}

TEST(ClosedFormFailureMechanism, SlenderNoseEndsTheWedgeOnItsFace)
{
  // The reference nose psi = 2 (l = sqrt(7) R = 2.65 R) at phi = 45 deg
  // reaches below the apex (2.41 R): region I ends at X on the face, where
  // the wedge line meets it.
  const geometry::ConcaveArcNose nose(shell_radius, 2.0);
  const auto mechanism = construct_failure_mechanism(nose, 45.0 * degree, 0.1);
  ASSERT_TRUE(mechanism.tip_below_wedge_apex);
  const SectionPoint &E = mechanism.fan_centre, &A = mechanism.wedge_apex;
  const SectionPoint X = mechanism.compacted_region.back();
  const SectionPoint along = difference(A, E), to_x = difference(X, E);
  EXPECT_NEAR(along[0] * to_x[1] - along[1] * to_x[0], 0.0, 1e-15) << "X is off the wedge line";
  const double height_above_tip = X[1] + 0.1;
  EXPECT_GT(height_above_tip, 0.0);
  EXPECT_NEAR(X[0], nose.radius_at_height(height_above_tip), 1e-12) << "X is off the face";
  EXPECT_GT(closed_form::section_area(mechanism.compacted_region), 0.0);
}

TEST(ClosedFormFailureMechanism, VolumesOfRevolutionByPappus)
{
  // A ring of rectangular section [r1, r2] x [z1, z2].
  const double r1 = 0.01, r2 = 0.03, z1 = -0.2, z2 = -0.1;
  EXPECT_NEAR(closed_form::volume_of_revolution({{r1, z1}, {r2, z1}, {r2, z2}, {r1, z2}}),
              M_PI * (r2 * r2 - r1 * r1) * (z2 - z1), 1e-18);
  // Region III, a triangle: 2 pi times its area times its centroid's radius.
  const geometry::ConcaveArcNose nose(shell_radius, 2.0);
  const auto mechanism = construct_failure_mechanism(nose, 30.0 * degree, 0.1);
  const SectionPoint &E = mechanism.fan_centre, &P = mechanism.spiral_end, &Q = mechanism.passive_end;
  const SectionPoint EP = difference(P, E), EQ = difference(Q, E);
  const double area = 0.5 * std::abs(EP[0] * EQ[1] - EP[1] * EQ[0]);
  const double pappus = 2.0 * M_PI * area * (E[0] + P[0] + Q[0]) / 3.0;
  EXPECT_NEAR(closed_form::volume_of_revolution(mechanism.passive_region), pappus, 1e-12 * pappus);
  EXPECT_NEAR(mechanism.radius(), Q[0], 1e-15);
  EXPECT_GT(mechanism.depth_below_tip(), 0.0);
}

TEST(ClosedFormFailureMechanism, RejectsAnglesAndDepthsOutOfRange)
{
  const geometry::ConcaveArcNose nose(shell_radius, 2.0);
  EXPECT_THROW(construct_failure_mechanism(nose, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(construct_failure_mechanism(nose, M_PI / 2.0, 0.1), std::invalid_argument);
  EXPECT_THROW(construct_failure_mechanism(nose, 0.5, -0.01), std::invalid_argument);
}
