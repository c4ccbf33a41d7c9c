#pragma once

#include "closed_form/closed_form_model.h"

#include <vector>

namespace penetrator::closed_form
{
  /** What the depth curve says about the shell factor. */
  enum class ShellFactorFit
  {
    fitted,            ///< determined by the curve, with its uncertainty
    shell_not_reached, ///< the curve stays above the nose length l: held at 1, the specification's value
    zero,              ///< the best fit is on the bound 0: the curve shows no shell resistance
  };

  /**
   * The closed form (docs/closed_form_model.md) fitted to another model's depth curve,
   * e.g. a finite-element run's, by the two efficiency factors of
   * ResistanceFactors: F(D) = nose F_n(D) + shell F_s(D). Everything else of
   * the closed form (soil, geometry, weight, the energy balance per blow)
   * stays as specified.
   *
   * The fit is least squares on the depth increments, one residual a blow:
   * the closed form's increment of blow k started from the other model's
   * depth before that blow, D_{k-1}, minus that model's increment,
   *   r_k = [G^{-1}(G(D_{k-1}) + W) - D_{k-1}] - (D_k - D_{k-1}),  k = 1..N.
   * Started from the measured depth, each residual is that blow's own
   * misfit, not an accumulation of the earlier ones, which is what the
   * uncertainty from the residual variance assumes (independent residuals
   * of equal variance).
   */
  struct ClosedFormCalibration
  {
    ResistanceFactors factors; ///< the fitted (or held) factors, dimensionless
    /// One standard uncertainty of each factor, s sqrt((J^T J)^-1_jj); 0 for a held factor or one at 0.
    ResistanceFactors standard_uncertainty;
    /**
     * The shell factor is fitted only when the curve reaches the shell (its
     * deepest depth below the nose length l); otherwise the curve says
     * nothing about it (its column of the Jacobian is zero) and it is held
     * at 1. It is bounded below by 0 (no shell friction): a curve whose best
     * fit wants less leaves it at 0, the nose factor fitted alone.
     */
    ShellFactorFit shell_fit;
    double factor_correlation;      ///< of the two fitted factors, in [-1, 1]; 0 with one
    double residual_rms;            ///< sqrt(sum r_k^2 / N), m
    double residual_standard_error; ///< s = sqrt(sum r_k^2 / (N - fitted factors)), m
    unsigned int iterations;        ///< Levenberg–Marquardt iterations

    /// The calibrated closed form's increment of each blow from the measured depth before it (blows 1..N), m.
    std::vector<double> one_blow_increments;
  };

  /** The fewest blows (after the settling, blow 0) a calibration of this many factors needs. */
  unsigned int minimum_blows_to_calibrate(unsigned int fitted_factors);

  /**
   * Fits @p model's resistance factors to @p depths, the other model's tip
   * depths D_0..D_N, m (blow 0 the depth the blows start from), for blows
   * of @p impact_energy W, J, starting from factors 1 and 1.
   *
   * Throws std::invalid_argument, naming the number of blows, when there
   * are fewer than minimum_blows_to_calibrate() of them.
   */
  ClosedFormCalibration calibrate_closed_form(const ClosedFormPenetrationModel &model,
                                              const std::vector<double> &depths, double impact_energy);

  /** Impacts to reach a target depth with the calibrated factors. */
  struct CalibratedPrediction
  {
    double impacts_to_target;             ///< N(D_target), impacts
    double impacts_to_target_uncertainty; ///< one standard uncertainty of it, impacts
  };

  /**
   * Impacts to reach @p target_depth, m, from @p initial_depth, m, with the
   * calibrated factors (N(D) of docs/closed_form_model.md section 4), and its standard
   * uncertainty from the factors' covariance: N is linear in the factors,
   * so the linear propagation is exact. A held shell factor contributes no
   * uncertainty: the figure is conditional on it.
   */
  CalibratedPrediction predict_impacts_to_target(const ClosedFormPenetrationModel &model,
                                                 const ClosedFormCalibration &calibration,
                                                 double initial_depth, double impact_energy,
                                                 double target_depth);
} // namespace penetrator::closed_form
