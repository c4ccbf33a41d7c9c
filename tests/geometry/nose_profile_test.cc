#include "geometry/concave_arc_nose.h"

#include <cmath>
#include <gtest/gtest.h>

namespace
{
  using penetrator::geometry::ConcaveArcNose;

  // Composite Simpson rule: an independent evaluation of the profile
  // integrals that the closed forms of ConcaveArcNose expand by hand.
  template <typename F>
  double simpson(const F &f, const double a, const double b, const unsigned int n_intervals)
  {
    const double h = (b - a) / n_intervals;
    double sum = f(a) + f(b);
    for (unsigned int i = 1; i < n_intervals; ++i)
      sum += (i % 2 == 1 ? 4.0 : 2.0) * f(a + i * h);
    return sum * h / 3.0;
  }

  // Oracle: CLOSED_FORM.md section 1. Values are analytic, so only round-off
  // separates them: 1e-14 relative.
  TEST(NoseProfile, ShoulderAndTipAreWhereTheSpecificationPutsThem)
  {
    for (const double psi : {0.5, 1.0, 2.0, 5.0})
      {
        const ConcaveArcNose nose(0.0175, psi);
        const double R = nose.shell_radius();
        const double b0 = nose.shoulder_angle();
        EXPECT_NEAR(nose.radius(b0), R, 1e-14 * R);
        EXPECT_NEAR(nose.height(b0), nose.length(), 1e-14 * R);
        EXPECT_NEAR(nose.radius(M_PI / 2), 0.0, 1e-14 * R);
        EXPECT_NEAR(nose.height(M_PI / 2), 0.0, 1e-14 * R);
        EXPECT_NEAR(nose.length(), R * std::sqrt(4 * psi - 1), 1e-14 * R);
      }
  }

  // Oracle: the arc is tangent to the axis at the tip (slope dr/dz -> 0) and
  // the specified normal is orthogonal to the profile's tangent everywhere.
  // The central difference of step 1e-6 rad is accurate to ~1e-12, hence
  // the 1e-9 tolerances.
  TEST(NoseProfile, SlopeIsContinuousWithTheAxisAndNormalIsOrthogonalToTheTangent)
  {
    const ConcaveArcNose nose(0.0175, 2.0);
    const double step = 1e-6;
    const double near_tip = M_PI / 2 - 1e-4;
    const double slope_near_tip = (nose.radius(near_tip + step) - nose.radius(near_tip - step)) /
                                  (nose.height(near_tip + step) - nose.height(near_tip - step));
    EXPECT_NEAR(slope_near_tip, 0.0, 1e-3);
    for (double beta = nose.shoulder_angle(); beta < M_PI / 2; beta += 0.05)
      {
        const double dr = nose.radius(beta + step) - nose.radius(beta - step);
        const double dz = nose.height(beta + step) - nose.height(beta - step);
        const auto n = nose.outward_normal(beta);
        EXPECT_NEAR((n[0] * dr + n[1] * dz) / std::hypot(dr, dz), 0.0, 1e-9);
        EXPECT_NEAR(std::hypot(n[0], n[1]), 1.0, 1e-14);
        // Outward: away from the axis side of the body, i.e. towards the
        // camber's centre of curvature (S, 0).
        EXPECT_GT(n[0] * (nose.camber_radius() - nose.radius(beta)) + n[1] * (0.0 - nose.height(beta)), 0.0);
      }
  }

  // Oracle: Simpson quadrature of V = pi Integral_0^l r(z)^2 dz and
  // A = 2 pi S^2 Integral (1 - sin b) db; 2000 intervals give ~1e-12
  // relative error for these smooth integrands.
  TEST(NoseProfile, VolumeAndAreaEqualQuadratureOfTheProfile)
  {
    const ConcaveArcNose nose(0.0175, 2.0);
    const double volume = simpson(
        [&](const double z) {
          const double r = nose.radius_at_height(z);
          return M_PI * r * r;
        },
        0.0, nose.length(), 2000);
    const double S = nose.camber_radius();
    const double area = simpson([&](const double b) { return 2 * M_PI * S * S * (1 - std::sin(b)); },
                                nose.shoulder_angle(), M_PI / 2, 2000);
    EXPECT_NEAR(nose.volume(), volume, 1e-10 * volume);
    EXPECT_NEAR(nose.lateral_area(), area, 1e-10 * area);
  }
} // namespace
