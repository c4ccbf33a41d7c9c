#include "closed_form/closed_form_calibration.h"

#include "closed_form/numerics/least_squares_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace penetrator::closed_form
{
  namespace
  {
    constexpr double smallest_nose_factor = 1e-6;

    // The fitted parameters are the nose factor, then (when fitted) the shell factor.
    ResistanceFactors factors_from(const std::vector<double> &parameters)
    {
      return {parameters[0], parameters.size() > 1 ? parameters[1] : 1.0};
    }

    std::vector<double> one_blow_increments(const ClosedFormPenetrationModel &model,
                                            const std::vector<double> &depths, const double impact_energy)
    {
      std::vector<double> increments;
      increments.reserve(depths.size() - 1);
      for (std::size_t k = 1; k < depths.size(); ++k)
        {
          const double start = depths[k - 1];
          increments.push_back(model.depth_at_energy(model.energy_function(start) + impact_energy) - start);
        }
      return increments;
    }
  } // namespace

  unsigned int minimum_blows_to_calibrate(const unsigned int fitted_factors)
  {
    // One more residual than factors leaves the residual variance a degree of freedom.
    return fitted_factors + 1;
  }

  ClosedFormCalibration calibrate_closed_form(const ClosedFormPenetrationModel &model,
                                              const std::vector<double> &depths, const double impact_energy)
  {
    const double deepest = depths.empty() ? 0.0 : *std::max_element(depths.begin(), depths.end());
    const bool shell_reached = deepest > model.nose().length();
    const unsigned int fitted_factors = shell_reached ? 2 : 1;
    const unsigned int blows = depths.empty() ? 0 : static_cast<unsigned int>(depths.size() - 1);
    if (blows < minimum_blows_to_calibrate(fitted_factors))
      throw std::invalid_argument(
          "the depth curve has " + std::to_string(blows) + " blow(s) after blow 0; a calibration of " +
          std::to_string(fitted_factors) + " factor(s) (" + (shell_reached ? "nose and shell" : "nose only") +
          ") needs at least " + std::to_string(minimum_blows_to_calibrate(fitted_factors)));

    std::vector<double> measured_increments;
    for (std::size_t k = 1; k < depths.size(); ++k)
      measured_increments.push_back(depths[k] - depths[k - 1]);

    const auto residuals = [&](const std::vector<double> &parameters) {
      std::vector<double> r =
          one_blow_increments(model.with_resistance_factors(factors_from(parameters)), depths, impact_energy);
      for (std::size_t k = 0; k < r.size(); ++k)
        r[k] -= measured_increments[k];
      return r;
    };
    // The specification's factors, 1, are the natural start. The nose's
    // bound only keeps the model defined (a nose factor of 0 would stop
    // nothing): a fit of a penetration curve never comes near it.
    const std::vector<double> lower_bounds = {smallest_nose_factor, 0.0};
    const LeastSquaresFit fit =
        fit_least_squares(residuals, std::vector<double>(fitted_factors, 1.0),
                          std::vector<double>(lower_bounds.begin(), lower_bounds.begin() + fitted_factors));

    ClosedFormCalibration calibration;
    calibration.factors = factors_from(fit.parameters);
    calibration.standard_uncertainty = {std::sqrt(fit.covariance[0][0]),
                                        shell_reached ? std::sqrt(fit.covariance[1][1]) : 0.0};
    calibration.shell_fit = !shell_reached          ? ShellFactorFit::shell_not_reached
                            : fit.at_lower_bound[1] ? ShellFactorFit::zero
                                                    : ShellFactorFit::fitted;
    const double product = calibration.standard_uncertainty.nose * calibration.standard_uncertainty.shell;
    calibration.factor_correlation = product > 0.0 ? fit.covariance[0][1] / product : 0.0;
    double squares = 0.0;
    for (const double r : fit.residuals)
      squares += r * r;
    calibration.residual_rms = std::sqrt(squares / blows);
    // The fit's variance counts a factor left on its bound as not fitted.
    calibration.residual_standard_error = std::sqrt(fit.residual_variance);
    calibration.iterations = fit.iterations;
    calibration.one_blow_increments =
        one_blow_increments(model.with_resistance_factors(calibration.factors), depths, impact_energy);
    return calibration;
  }

  CalibratedPrediction predict_impacts_to_target(const ClosedFormPenetrationModel &model,
                                                 const ClosedFormCalibration &calibration,
                                                 const double initial_depth, const double impact_energy,
                                                 const double target_depth)
  {
    const auto impacts = [&](const ResistanceFactors &factors) {
      return model.with_resistance_factors(factors).impacts_to_reach(target_depth, initial_depth,
                                                                     impact_energy);
    };
    const ResistanceFactors &f = calibration.factors;
    const double nominal = impacts(f);
    // N = (G(D_target) - G(D_0)) / W is linear in each factor, so a central
    // difference of any width is its exact derivative up to round-off; the
    // width stays clear of 0, where a shell factor may sit.
    const double nose_step = 0.1 * f.nose;
    const double shell_step = 0.1 * std::max(f.shell, 1.0);
    const double nose_derivative =
        (impacts({f.nose + nose_step, f.shell}) - impacts({f.nose - nose_step, f.shell})) / (2.0 * nose_step);
    const double shell_derivative =
        (impacts({f.nose, f.shell + shell_step}) - impacts({f.nose, f.shell})) / shell_step;
    const double nose_term = nose_derivative * calibration.standard_uncertainty.nose;
    const double shell_term = shell_derivative * calibration.standard_uncertainty.shell;
    const double variance = nose_term * nose_term + shell_term * shell_term +
                            2.0 * calibration.factor_correlation * nose_term * shell_term;
    return {nominal, std::sqrt(std::max(variance, 0.0))};
  }
} // namespace penetrator::closed_form
