// The concave arc nose of docs/closed_form_model.md section 1, with the geometry checks of
// its section 6.

#include "geometry/concave_arc_nose.h"
#include "support/composite_gauss.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>
#include <tuple>

using penetrator::geometry::ConcaveArcNose;
using penetrator::test::composite_gauss;

namespace
{
  constexpr double R = 0.0175;

  class NoseProfile : public ::testing::TestWithParam<double>
  {
  };
} // namespace

TEST_P(NoseProfile, EndsAtShoulderAndTip)
{
  const ConcaveArcNose nose(R, GetParam());
  // Oracle: the definitions of section 1; round-off tolerance.
  EXPECT_NEAR(nose.radius(nose.shoulder_angle()), R, 1e-15);
  EXPECT_NEAR(nose.height(nose.shoulder_angle()), nose.length(), 1e-15);
  EXPECT_NEAR(nose.radius(M_PI / 2), 0.0, 1e-15);
  EXPECT_NEAR(nose.height(M_PI / 2), 0.0, 1e-15);
  EXPECT_NEAR(nose.length(), R * std::sqrt(4 * GetParam() - 1), 1e-15);
}

TEST_P(NoseProfile, TangentToTheAxisAtTheTip)
{
  // The arc's tangent d(r, z)/d beta at the tip is parallel to the axis,
  // and the normal there is radial.
  const ConcaveArcNose nose(R, GetParam());
  const double h = 1e-6;
  const double dr = nose.radius(M_PI / 2 - h) - nose.radius(M_PI / 2);
  const double dz = nose.height(M_PI / 2 - h) - nose.height(M_PI / 2);
  EXPECT_LT(std::abs(dr / dz), 1e-5); // dr ~ h^2 / 2 against dz ~ h
  const auto normal = nose.outward_normal(M_PI / 2);
  EXPECT_NEAR(normal[0], 1.0, 1e-15);
  EXPECT_NEAR(normal[1], 0.0, 1e-15);
}

TEST_P(NoseProfile, NormalIsPerpendicularToTheCamber)
{
  const ConcaveArcNose nose(R, GetParam());
  for (const double fraction : {0.0, 0.3, 0.7, 1.0})
    {
      const double beta = nose.shoulder_angle() + fraction * (M_PI / 2 - nose.shoulder_angle());
      const double h = 1e-7;
      const double tr = nose.radius(beta + h) - nose.radius(beta - h);
      const double tz = nose.height(beta + h) - nose.height(beta - h);
      const auto n = nose.outward_normal(beta);
      EXPECT_NEAR((n[0] * tr + n[1] * tz) / std::hypot(tr, tz), 0.0, 1e-8);
      EXPECT_NEAR(std::hypot(n[0], n[1]), 1.0, 1e-15);
      // The normal makes the angle beta with the downward vertical, and points
      // out of the body, towards the camber's centre of curvature (S, 0).
      EXPECT_NEAR(-n[1], std::cos(beta), 1e-15);
      EXPECT_GT(n[0] * (nose.camber_radius() - nose.radius(beta)) - n[1] * nose.height(beta), 0.0);
    }
}

TEST_P(NoseProfile, VolumeAndAreaEqualQuadratureOfTheProfile)
{
  // Oracle: quadrature in z of the profile r(z) = S - sqrt(S^2 - z^2), an
  // independent parametrisation: V = Int pi r^2 dz, A = Int 2 pi r ds.
  const ConcaveArcNose nose(R, GetParam());
  const double S = nose.camber_radius();
  const auto r = [S](const double z) { return S - std::sqrt(S * S - z * z); };
  const auto ds_dz = [S](const double z) { return S / std::sqrt(S * S - z * z); };
  const double volume =
      composite_gauss([&](const double z) { return M_PI * r(z) * r(z); }, 0.0, nose.length());
  const double area =
      composite_gauss([&](const double z) { return 2.0 * M_PI * r(z) * ds_dz(z); }, 0.0, nose.length());
  EXPECT_NEAR(nose.volume() / volume, 1.0, 1e-12);
  EXPECT_NEAR(nose.lateral_area() / area, 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(CaliberRadiusHeads, NoseProfile, ::testing::Values(0.75, 1.0, 2.0, 4.0));

TEST(NoseProfileLimits, QuarterCircleAtHalfCaliber)
{
  // psi = 1/2: S = R and l = R, the camber is a quarter circle centred at
  // (r, z) = (R, 0). Oracle, by hand: V = Int_0^R pi (R - sqrt(R^2 - z^2))^2 dz
  // = pi R^3 (5/3 - pi/2); by Pappus, the arc (length pi R / 2, centroid at
  // r = R (1 - 2/pi)) sweeps A = 2 pi R^2 (pi/2 - 1).
  const ConcaveArcNose nose(R, 0.5);
  EXPECT_NEAR(nose.length(), R, 1e-17);
  EXPECT_NEAR(nose.volume() / (M_PI * R * R * R * (5.0 / 3.0 - M_PI / 2)), 1.0, 1e-13);
  EXPECT_NEAR(nose.lateral_area() / (2 * M_PI * R * R * (M_PI / 2 - 1)), 1.0, 1e-13);
}

TEST(NoseProfileInput, RejectsOutOfRangeValuesNamingTheParameter)
{
  for (const auto &[radius, psi, entry] :
       {std::tuple{0.0, 2.0, "Penetrator/Shell radius"}, std::tuple{-1.0, 2.0, "Penetrator/Shell radius"},
        std::tuple{R, 0.49, "Penetrator/Caliber radius head"},
        std::tuple{R, std::nan(""), "Penetrator/Caliber radius head"}})
    {
      try
        {
          ConcaveArcNose(radius, psi);
          ADD_FAILURE() << "no error for R = " << radius << ", psi = " << psi;
        }
      catch (const std::invalid_argument &error)
        {
          EXPECT_NE(std::string(error.what()).find(entry), std::string::npos) << error.what();
          EXPECT_NE(std::string(error.what()).find("allowed range"), std::string::npos) << error.what();
        }
    }
}
