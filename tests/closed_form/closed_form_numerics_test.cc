// The numerical building blocks of the closed-form model, each against an
// independent oracle.

#include "closed_form/numerics/adaptive_quadrature.h"
#include "closed_form/numerics/bracketed_root.h"
#include "closed_form/numerics/cubic_polynomial.h"
#include "closed_form/numerics/sin_cos_power_integral.h"
#include "support/composite_gauss.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace penetrator::closed_form;
using penetrator::test::composite_gauss;

TEST(SinCosPowerIntegral, EqualsQuadratureForAllPowersUsed)
{
  // Oracle: composite Gauss quadrature of the integrand (polynomial in sin,
  // cos: integrated to round-off).
  for (unsigned int m = 0; m <= 5; ++m)
    for (unsigned int n = 0; n <= 5; ++n)
      for (const auto &[a, b] : {std::pair{0.3, M_PI / 2}, std::pair{1.2, M_PI / 2}, std::pair{-0.4, 2.5}})
        {
          const double quadrature = composite_gauss(
              [m, n](const double x) { return std::pow(std::sin(x), m) * std::pow(std::cos(x), n); }, a, b);
          EXPECT_NEAR(sin_cos_power_integral(m, n, a, b), quadrature, 1e-14) << "m = " << m << ", n = " << n;
        }
}

TEST(SinCosPowerIntegral, KnownClosedForms)
{
  // Wallis: Int_0^{pi/2} sin^4 = 3 pi / 16, Int_0^{pi/2} sin^2 cos^2 = pi / 16.
  EXPECT_NEAR(sin_cos_power_integral(4, 0, 0.0, M_PI / 2), 3 * M_PI / 16, 1e-15);
  EXPECT_NEAR(sin_cos_power_integral(2, 2, 0.0, M_PI / 2), M_PI / 16, 1e-15);
  EXPECT_NEAR(sin_cos_power_integral(0, 0, 0.2, 0.7), 0.5, 1e-15);
}

TEST(AdaptiveQuadrature, ReachesTheToleranceOnPeakedIntegrands)
{
  // Oracles: antiderivatives. The Runge peak and the square root at the end
  // need refinement that a fixed rule would not do.
  EXPECT_NEAR(integrate_adaptively([](const double x) { return 1 / (1 + 400 * x * x); }, -1, 1, 1e-13, 0),
              std::atan(20.0) / 10, 1e-12);
  EXPECT_NEAR(integrate_adaptively([](const double x) { return std::sqrt(x); }, 0, 1, 1e-12, 0), 2.0 / 3.0,
              1e-11);
  EXPECT_EQ(integrate_adaptively([](const double) { return 1.0; }, 2, 2, 1e-12, 0), 0.0);
}

TEST(AdaptiveQuadrature, RefusesNonFiniteIntegrands)
{
  EXPECT_THROW(integrate_adaptively([](const double x) { return 1 / x; }, 0, 1, 1e-12, 0),
               std::runtime_error);
}

TEST(BracketedRoot, FindsRootsToTheTolerance)
{
  // Oracles: roots known in closed form, including a flat (cubic) root where
  // regula falsi alone stalls.
  EXPECT_NEAR(find_bracketed_root([](const double x) { return x * x - 2; }, 0, 2, 1e-14), std::sqrt(2.0),
              1e-14);
  EXPECT_NEAR(find_bracketed_root([](const double x) { return std::pow(x - 0.3, 3); }, 0, 1, 1e-13), 0.3,
              1e-12);
  EXPECT_NEAR(find_bracketed_root([](const double x) { return std::cos(x); }, 0, 3, 1e-14), M_PI / 2, 1e-14);
  EXPECT_NEAR(find_bracketed_root([](const double x) { return std::exp(x) - 1; }, -1, 1, 1e-14), 0.0, 1e-15);
  EXPECT_THROW(find_bracketed_root([](const double x) { return x * x + 1; }, -1, 1, 1e-14),
               std::invalid_argument);
}

TEST(CubicPolynomial, SolvesIncreasingCubicsToRoundOff)
{
  // p(x) = 1 + (x - 2) + 0.5 (x - 2)^2 + 3 (x - 2)^3 is increasing; the
  // target is p at a chosen x.
  CubicPolynomial p;
  p.origin = 2.0;
  p.coefficients = {{1.0, 1.0, 0.5, 3.0}};
  for (const double x : {2.0, 2.1, 2.5, 3.7})
    EXPECT_NEAR(p.solve_increasing(p.value(x), 2.0, 4.0, 1e-14), x, 2e-14 * x);
  EXPECT_NEAR(p.derivative(2.5), 1.0 + 0.5 + 9 * 0.25, 1e-15);
}
