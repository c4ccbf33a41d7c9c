#pragma once

#include <functional>
#include <vector>

namespace penetrator::closed_form
{
  /** A small dense matrix, row by row. */
  using DenseMatrix = std::vector<std::vector<double>>;

  /** Settings of fit_least_squares(). */
  struct LeastSquaresSettings
  {
    /// Stop when no parameter changes by more than this times its magnitude (dimensionless, > 0).
    double relative_step_tolerance = 1e-13;
    /// Give up after this many Jacobian evaluations.
    unsigned int maximum_iterations = 100;
    /**
     * Central-difference step of the Jacobian relative to the parameter's
     * magnitude (dimensionless): about the cube root of the round-off of
     * the residuals, which balances truncation (h^2) against cancellation
     * (eps / h).
     */
    double relative_difference_step = 1e-5;
  };

  /** The outcome of a least-squares fit, at the parameters found. */
  struct LeastSquaresFit
  {
    std::vector<double> parameters;
    std::vector<double> residuals;
    DenseMatrix jacobian;     ///< d residual_i / d parameter_j, by central differences
    double residual_variance; ///< s^2 = sum r_i^2 / (n - p), in the residuals' unit squared
    /// s^2 (J^T J)^-1 over the parameters off their bounds (rows and columns of those at a bound are 0).
    DenseMatrix covariance;
    std::vector<bool> at_lower_bound; ///< the parameter ends on its lower bound, pushed against it
    unsigned int iterations;
  };

  /**
   * Minimises the sum of squares of residuals(x) over x by Levenberg–
   * Marquardt: each iteration solves (J^T J + lambda diag(J^T J)) dx = -J^T r
   * with the Jacobian J by central differences, accepts dx when the sum of
   * squares falls (then lambda / 10) and otherwise retries with 10 lambda.
   * With positive_parameters, a step to a parameter <= 0 counts as a step
   * that fails; residuals is then never called there.
   *
   * The covariance is the linearised one of independent residuals of equal
   * variance, estimated from the residuals themselves, s^2 (J^T J)^-1.
   *
   * Throws std::invalid_argument when there are not more residuals than
   * parameters (no residual variance), a start below its bound, or J^T J
   * is singular (a parameter the residuals do not depend on), and std::runtime_error when the iteration
   * does not converge within the settings' maximum.
   */
  LeastSquaresFit
  fit_least_squares(const std::function<std::vector<double>(const std::vector<double> &)> &residuals,
                    const std::vector<double> &initial_parameters, const std::vector<double> &lower_bounds,
                    const LeastSquaresSettings &settings = {});

  /** The inverse of a symmetric base::positive definite matrix by Cholesky; throws std::invalid_argument if
   * singular. */
  DenseMatrix invert_symmetric_positive_definite(const DenseMatrix &matrix);
} // namespace penetrator::closed_form
