// The closed form's resistance factors and their calibration to a depth curve.
//
// Oracles: a depth curve made by the closed form itself with known factors
// (the fit must give them back, 1e-6); the same curve fitted with a planted
// wrong model (another gravity), which must not; a straight line with
// Gaussian noise of known spread, whose least-squares solution and
// covariance are in closed form (the normal equations of linear
// regression); the energy function with factors against the tests' own
// quadrature of F - M g.

#include "closed_form/closed_form_calibration.h"
#include "closed_form/closed_form_model.h"
#include "closed_form/numerics/least_squares_fit.h"
#include "geometry/concave_arc_nose.h"
#include "support/composite_gauss.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <stdexcept>

using namespace penetrator;
using closed_form::ClosedFormPenetrationModel;
using closed_form::ResistanceFactors;

namespace
{
  constexpr double degree = M_PI / 180.0;

  // The reference case of docs/design.md, at a chosen gravity.
  ClosedFormPenetrationModel reference_model(const double gravity = 9.81,
                                             const ResistanceFactors &factors = {})
  {
    const geometry::ConcaveArcNose nose(0.0175, 2.0);
    return ClosedFormPenetrationModel(
        nose, 0.325 - nose.length(), 0.42, gravity,
        closed_form::ClosedFormSoil{1800.0 * gravity, 8000.0, 45.0 * degree, 30.0 * degree}, factors);
  }

  std::vector<double> depths_of(const std::vector<closed_form::ImpactRecord> &records)
  {
    std::vector<double> depths;
    for (const auto &record : records)
      depths.push_back(record.depth);
    return depths;
  }

  // The closed form's own curve with @p factors from the start depth 20 mm
  // (about where the finite-element penetrator settles under its weight).
  std::vector<double> synthetic_curve(const ResistanceFactors &factors, const unsigned int blows)
  {
    return depths_of(reference_model(9.81, factors).impact_sequence(0.020, 1.0, blows));
  }
} // namespace

TEST(ResistanceFactors, UnitFactorsAreTheSpecification)
{
  const ClosedFormPenetrationModel specified = reference_model();
  const ClosedFormPenetrationModel factored = specified.with_resistance_factors({1.0, 1.0});
  for (const double depth : {0.01, 0.03, 0.1, 0.4})
    {
      EXPECT_EQ(factored.resistance(depth), specified.resistance(depth));
      EXPECT_EQ(factored.energy_function(depth), specified.energy_function(depth));
    }
}

// Oracle: F = nose F_n + shell F_s, and G(D) = Integral_0^D (F - M g) by the
// tests' composite Gauss rule, stage by stage (the model's stage 2-3 cubics
// carry the factors in their own coefficients), to 1e-10 relative.
TEST(ResistanceFactors, ScaleTheirResistanceAndTheEnergyFunction)
{
  const ResistanceFactors factors{0.6, 1.7};
  const ClosedFormPenetrationModel specified = reference_model();
  const ClosedFormPenetrationModel factored = specified.with_resistance_factors(factors);
  const double l = specified.nose().length();
  const double end_of_shell = l + specified.shell_length();
  for (const double depth : {0.5 * l, 2.0 * l, end_of_shell + 0.1})
    {
      EXPECT_NEAR(factored.nose_resistance(depth), 0.6 * specified.nose_resistance(depth),
                  1e-12 * specified.nose_resistance(depth));
      EXPECT_NEAR(factored.shell_resistance(depth), 1.7 * specified.shell_resistance(depth),
                  1e-12 * (1.0 + specified.shell_resistance(depth)));

      const auto excess = [&](const double x) { return factored.resistance(x) - 0.42 * 9.81; };
      double integral = test::composite_gauss(excess, 0.0, std::min(depth, l), 8);
      if (depth > l)
        integral += test::composite_gauss(excess, l, std::min(depth, end_of_shell));
      if (depth > end_of_shell)
        integral += test::composite_gauss(excess, end_of_shell, depth);
      EXPECT_NEAR(factored.energy_function(depth), integral, 1e-10 * std::abs(integral)) << depth;
    }
}

TEST(ResistanceFactors, OutOfRangeAreRefused)
{
  EXPECT_THROW(reference_model().with_resistance_factors({0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(reference_model().with_resistance_factors({1.0, -1e-9}), std::invalid_argument);
  EXPECT_THROW(reference_model().with_resistance_factors({NAN, 1.0}), std::invalid_argument);
  EXPECT_THROW(reference_model().with_resistance_factors({1.0, NAN}), std::invalid_argument);
  EXPECT_EQ(reference_model().with_resistance_factors({1.0, 0.0}).shell_resistance(0.2), 0.0);
}

// Oracle: linear regression y = a + b x, whose least-squares solution and
// covariance s^2 (X^T X)^-1 are in closed form; the noise's spread is known,
// so the residual standard error must come out near it.
TEST(LeastSquaresFit, MatchesLinearRegression)
{
  std::mt19937 generator(16);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> x, y;
  for (int i = 0; i < 40; ++i)
    {
      x.push_back(0.1 * i);
      y.push_back(2.0 + 0.5 * x.back() + noise(generator));
    }
  const auto residuals = [&](const std::vector<double> &p) {
    std::vector<double> r;
    for (std::size_t i = 0; i < x.size(); ++i)
      r.push_back(p[0] + p[1] * x[i] - y[i]);
    return r;
  };
  const closed_form::LeastSquaresFit fit = closed_form::fit_least_squares(residuals, {1.0, 1.0}, {0.0, 0.0});

  const double n = x.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    {
      sx += x[i];
      sy += y[i];
      sxx += x[i] * x[i];
      sxy += x[i] * y[i];
    }
  const double determinant = n * sxx - sx * sx;
  const double slope = (n * sxy - sx * sy) / determinant;
  const double intercept = (sy - slope * sx) / n;
  EXPECT_NEAR(fit.parameters[0], intercept, 1e-10);
  EXPECT_NEAR(fit.parameters[1], slope, 1e-10);

  double squares = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    squares += std::pow(intercept + slope * x[i] - y[i], 2);
  const double variance = squares / (n - 2);
  EXPECT_NEAR(fit.residual_variance, variance, 1e-10 * variance);
  EXPECT_NEAR(fit.covariance[0][0], variance * sxx / determinant, 1e-6 * variance * sxx / determinant);
  EXPECT_NEAR(fit.covariance[1][1], variance * n / determinant, 1e-6 * variance * n / determinant);
  EXPECT_NEAR(fit.covariance[0][1], -variance * sx / determinant, 1e-6 * variance * sx / determinant);
  EXPECT_NEAR(std::sqrt(variance), 0.05, 0.015); // 40 samples: the estimate's spread is about 11 %
}

TEST(LeastSquaresFit, RefusesTooFewResidualsAndAnUndeterminedParameter)
{
  const auto two = [](const std::vector<double> &p) { return std::vector<double>{p[0] - 1.0, p[0] - 2.0}; };
  const std::vector<double> unbounded(2, -HUGE_VAL);
  EXPECT_THROW(closed_form::fit_least_squares(two, {1.0, 1.0}, unbounded), std::invalid_argument);
  const auto ignores_second = [](const std::vector<double> &p) {
    return std::vector<double>{p[0] - 1.0, p[0] - 2.0, p[0] - 4.0};
  };
  EXPECT_THROW(closed_form::fit_least_squares(ignores_second, {1.0, 1.0}, unbounded), std::invalid_argument);
}

// Oracle: a line through data of negative slope, fitted with the slope
// bounded below by 0, has the constrained solution slope 0 and intercept
// the mean of y (the least-squares constant), with the intercept's variance
// that of a mean, s^2 / n, s^2 over n - 1 degrees of freedom.
TEST(LeastSquaresFit, StopsOnALowerBoundAndFitsTheRest)
{
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i)
    {
      x.push_back(i);
      y.push_back(3.0 - 0.2 * i + 0.01 * ((i * 7) % 3));
    }
  const auto residuals = [&](const std::vector<double> &p) {
    std::vector<double> r;
    for (std::size_t i = 0; i < x.size(); ++i)
      r.push_back(p[0] + p[1] * x[i] - y[i]);
    return r;
  };
  const closed_form::LeastSquaresFit fit =
      closed_form::fit_least_squares(residuals, {1.0, 1.0}, {-HUGE_VAL, 0.0});
  double mean = 0.0;
  for (const double v : y)
    mean += v / y.size();
  double squares = 0.0;
  for (const double v : y)
    squares += (v - mean) * (v - mean);
  EXPECT_TRUE(fit.at_lower_bound[1]);
  EXPECT_FALSE(fit.at_lower_bound[0]);
  EXPECT_EQ(fit.parameters[1], 0.0);
  EXPECT_NEAR(fit.parameters[0], mean, 1e-10);
  EXPECT_NEAR(fit.residual_variance, squares / 9.0, 1e-10);
  EXPECT_NEAR(fit.covariance[0][0], squares / 9.0 / 10.0, 1e-8);
  EXPECT_EQ(fit.covariance[1][1], 0.0);
}

// The oracle: a closed-form curve with known factors is given back to
// 1e-6. 40 blows from 20 mm cross the nose length (46 mm), so both factors
// are determined.
TEST(ClosedFormCalibration, RecoversKnownFactorsOfASyntheticCurve)
{
  const ResistanceFactors truth{0.6, 1.7};
  const std::vector<double> depths = synthetic_curve(truth, 40);
  ASSERT_GT(depths.back(), reference_model().nose().length() + 0.01);

  const closed_form::ClosedFormCalibration calibration =
      closed_form::calibrate_closed_form(reference_model(), depths, 1.0);
  EXPECT_EQ(calibration.shell_fit, closed_form::ShellFactorFit::fitted);
  EXPECT_NEAR(calibration.factors.nose, truth.nose, 1e-6);
  EXPECT_NEAR(calibration.factors.shell, truth.shell, 1e-6);
  EXPECT_LT(calibration.residual_rms, 1e-12); // m: the depths are exact to the model's 1e-13 root tolerance
  EXPECT_LT(calibration.standard_uncertainty.nose, 1e-6);
  for (std::size_t k = 0; k < calibration.one_blow_increments.size(); ++k)
    EXPECT_NEAR(calibration.one_blow_increments[k], depths[k + 1] - depths[k], 1e-12);

  // The calibrated prediction is the true model's.
  const double truth_impacts = reference_model(9.81, truth).impacts_to_reach(1.0, depths.front(), 1.0);
  const closed_form::CalibratedPrediction prediction =
      closed_form::predict_impacts_to_target(reference_model(), calibration, depths.front(), 1.0, 1.0);
  EXPECT_NEAR(prediction.impacts_to_target, truth_impacts, 1e-6 * truth_impacts);
}

// A curve that stays on the nose says nothing about the shell: the shell
// factor is held at 1 and the nose factor alone is recovered.
TEST(ClosedFormCalibration, HoldsTheShellFactorWhenTheCurveDoesNotReachTheShell)
{
  const std::vector<double> depths = synthetic_curve({2.5, 1.0}, 6);
  ASSERT_LT(depths.back(), reference_model().nose().length());
  const closed_form::ClosedFormCalibration calibration =
      closed_form::calibrate_closed_form(reference_model(), depths, 1.0);
  EXPECT_EQ(calibration.shell_fit, closed_form::ShellFactorFit::shell_not_reached);
  EXPECT_NEAR(calibration.factors.nose, 2.5, 1e-6);
  EXPECT_EQ(calibration.factors.shell, 1.0);
  EXPECT_EQ(calibration.standard_uncertainty.shell, 0.0);
}

// The planted wrong model: the synthetic curve of the lab model calibrated
// with the lunar weight and overburden (g = 1.62 m/s^2). The factors cannot
// absorb the difference: the fit misses them by far more than the 1e-6 of
// the recovery test and leaves residuals, so that test can fail.
TEST(ClosedFormCalibration, AWrongModelDoesNotRecoverTheFactors)
{
  const ResistanceFactors truth{0.6, 1.7};
  const std::vector<double> depths = synthetic_curve(truth, 40);
  const closed_form::ClosedFormCalibration calibration =
      closed_form::calibrate_closed_form(reference_model(1.62), depths, 1.0);
  EXPECT_GT(std::abs(calibration.factors.nose - truth.nose) +
                std::abs(calibration.factors.shell - truth.shell),
            1e-3);
  EXPECT_GT(calibration.residual_rms, 1e-7); // m
}

// A curve made without shell resistance (shell factor 0) by a model that
// reaches the shell: the fit ends on the bound 0 and recovers the nose factor
// alone, the residuals zero.
TEST(ClosedFormCalibration, EndsOnZeroForACurveWithoutShellResistance)
{
  const std::vector<double> depths = synthetic_curve({0.5, 0.0}, 40);
  ASSERT_GT(depths.back(), reference_model().nose().length() + 0.01);
  const closed_form::ClosedFormCalibration calibration =
      closed_form::calibrate_closed_form(reference_model(), depths, 1.0);
  EXPECT_EQ(calibration.shell_fit, closed_form::ShellFactorFit::zero);
  EXPECT_EQ(calibration.factors.shell, 0.0);
  EXPECT_NEAR(calibration.factors.nose, 0.5, 1e-6);
  EXPECT_LT(calibration.residual_rms, 1e-12);
}

// Noise of known spread on the increments: the standard error estimates it,
// and the factors land within a few of their standard uncertainties.
TEST(ClosedFormCalibration, UncertaintyReflectsTheScatterOfTheIncrements)
{
  const ResistanceFactors truth{0.8, 1.3};
  std::vector<double> depths = synthetic_curve(truth, 60);
  std::mt19937 generator(7);
  const double spread = 2e-5; // m a blow, against increments of about 1 mm
  std::normal_distribution<double> noise(0.0, spread);
  // Noise on each increment, accumulated into the depths.
  double accumulated = 0.0;
  for (std::size_t k = 1; k < depths.size(); ++k)
    {
      accumulated += noise(generator);
      depths[k] += accumulated;
    }
  const closed_form::ClosedFormCalibration calibration =
      closed_form::calibrate_closed_form(reference_model(), depths, 1.0);
  EXPECT_NEAR(calibration.residual_standard_error, spread, 0.35 * spread);
  EXPECT_GT(calibration.standard_uncertainty.nose, 0.0);
  EXPECT_LT(std::abs(calibration.factors.nose - truth.nose), 4.0 * calibration.standard_uncertainty.nose);
  EXPECT_LT(std::abs(calibration.factors.shell - truth.shell), 4.0 * calibration.standard_uncertainty.shell);
}

TEST(ClosedFormCalibration, RefusesTooFewBlows)
{
  EXPECT_EQ(closed_form::minimum_blows_to_calibrate(1), 2u);
  try
    {
      closed_form::calibrate_closed_form(reference_model(), synthetic_curve({1.0, 1.0}, 1), 1.0);
      FAIL() << "one blow was accepted";
    }
  catch (const std::invalid_argument &error)
    {
      EXPECT_NE(std::string(error.what()).find("1 blow(s)"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("at least 2"), std::string::npos) << error.what();
    }
  EXPECT_THROW(closed_form::calibrate_closed_form(reference_model(), {}, 1.0), std::invalid_argument);
}
