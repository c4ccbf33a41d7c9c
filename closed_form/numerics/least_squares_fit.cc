#include "closed_form/numerics/least_squares_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace penetrator::closed_form
{
  namespace
  {
    // Beyond this damping the step is shorter than round-off of the
    // parameters: no descent is left to find.
    constexpr double largest_damping = 1e20;
    constexpr double initial_damping = 1e-3;

    double sum_of_squares(const std::vector<double> &values)
    {
      double sum = 0.0;
      for (const double v : values)
        sum += v * v;
      return sum;
    }

    // Lower-triangular L with L L^T = matrix.
    DenseMatrix cholesky_factor(const DenseMatrix &matrix)
    {
      const std::size_t n = matrix.size();
      double largest_diagonal = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        largest_diagonal = std::max(largest_diagonal, std::abs(matrix[i][i]));
      DenseMatrix factor(n, std::vector<double>(n, 0.0));
      for (std::size_t j = 0; j < n; ++j)
        {
          double pivot = matrix[j][j];
          for (std::size_t k = 0; k < j; ++k)
            pivot -= factor[j][k] * factor[j][k];
          // A pivot at round-off of the largest entry: the matrix is singular
          // to working precision.
          if (!(pivot > 1e-14 * largest_diagonal))
            throw std::invalid_argument(
                "the normal matrix of the least-squares fit is singular: the residuals "
                "do not determine parameter " +
                std::to_string(j));
          factor[j][j] = std::sqrt(pivot);
          for (std::size_t i = j + 1; i < n; ++i)
            {
              double sum = matrix[i][j];
              for (std::size_t k = 0; k < j; ++k)
                sum -= factor[i][k] * factor[j][k];
              factor[i][j] = sum / factor[j][j];
            }
        }
      return factor;
    }

    std::vector<double> cholesky_solve(const DenseMatrix &factor, std::vector<double> x)
    {
      const std::size_t n = factor.size();
      for (std::size_t i = 0; i < n; ++i)
        {
          for (std::size_t k = 0; k < i; ++k)
            x[i] -= factor[i][k] * x[k];
          x[i] /= factor[i][i];
        }
      for (std::size_t i = n; i-- > 0;)
        {
          for (std::size_t k = i + 1; k < n; ++k)
            x[i] -= factor[k][i] * x[k];
          x[i] /= factor[i][i];
        }
      return x;
    }

    // Central differences, one-sided (forward) where the backward point
    // would leave the bounds.
    DenseMatrix
    difference_jacobian(const std::function<std::vector<double>(const std::vector<double> &)> &residuals,
                        const std::vector<double> &x, const std::vector<double> &residuals_at_x,
                        const std::vector<double> &lower_bounds, const double relative_step)
    {
      DenseMatrix jacobian(residuals_at_x.size(), std::vector<double>(x.size()));
      for (std::size_t j = 0; j < x.size(); ++j)
        {
          const double h = relative_step * std::max(std::abs(x[j]), 1e-3);
          std::vector<double> plus = x;
          plus[j] += h;
          const std::vector<double> r_plus = residuals(plus);
          if (x[j] - h >= lower_bounds[j])
            {
              std::vector<double> minus = x;
              minus[j] -= h;
              const std::vector<double> r_minus = residuals(minus);
              for (std::size_t i = 0; i < residuals_at_x.size(); ++i)
                jacobian[i][j] = (r_plus[i] - r_minus[i]) / (2.0 * h);
            }
          else
            for (std::size_t i = 0; i < residuals_at_x.size(); ++i)
              jacobian[i][j] = (r_plus[i] - residuals_at_x[i]) / h;
        }
      return jacobian;
    }

    // The rows and columns of @p matrix (or entries of a vector) in @p subset.
    DenseMatrix restricted(const DenseMatrix &matrix, const std::vector<std::size_t> &subset)
    {
      DenseMatrix part(subset.size(), std::vector<double>(subset.size()));
      for (std::size_t a = 0; a < subset.size(); ++a)
        for (std::size_t b = 0; b < subset.size(); ++b)
          part[a][b] = matrix[subset[a]][subset[b]];
      return part;
    }

    DenseMatrix normal_matrix(const DenseMatrix &jacobian, const std::size_t p)
    {
      DenseMatrix product(p, std::vector<double>(p, 0.0));
      for (const auto &row : jacobian)
        for (std::size_t a = 0; a < p; ++a)
          for (std::size_t b = 0; b < p; ++b)
            product[a][b] += row[a] * row[b];
      return product;
    }
  } // namespace

  DenseMatrix invert_symmetric_positive_definite(const DenseMatrix &matrix)
  {
    const DenseMatrix factor = cholesky_factor(matrix);
    const std::size_t n = matrix.size();
    DenseMatrix inverse(n, std::vector<double>(n));
    for (std::size_t j = 0; j < n; ++j)
      {
        std::vector<double> unit(n, 0.0);
        unit[j] = 1.0;
        const std::vector<double> column = cholesky_solve(factor, unit);
        for (std::size_t i = 0; i < n; ++i)
          inverse[i][j] = column[i];
      }
    return inverse;
  }

  LeastSquaresFit
  fit_least_squares(const std::function<std::vector<double>(const std::vector<double> &)> &residuals,
                    const std::vector<double> &initial_parameters, const std::vector<double> &lower_bounds,
                    const LeastSquaresSettings &settings)
  {
    const std::size_t p = initial_parameters.size();
    if (lower_bounds.size() != p)
      throw std::invalid_argument("a least-squares fit needs one lower bound per parameter");
    for (std::size_t a = 0; a < p; ++a)
      if (!(initial_parameters[a] >= lower_bounds[a]))
        throw std::invalid_argument("the least-squares fit starts parameter " + std::to_string(a) +
                                    " below its lower bound");
    std::vector<double> x = initial_parameters;
    std::vector<double> r = residuals(x);
    const std::size_t n = r.size();
    if (n <= p)
      throw std::invalid_argument("a least-squares fit of " + std::to_string(p) +
                                  " parameters needs more than " + std::to_string(p) + " residuals (it has " +
                                  std::to_string(n) +
                                  "), so that the residual variance has a degree of freedom");
    // What counts as a small step of a parameter that is, or starts, near 0.
    std::vector<double> magnitude(p);
    for (std::size_t a = 0; a < p; ++a)
      magnitude[a] = std::max({std::abs(initial_parameters[a]), std::abs(x[a]), 1e-300});

    double squares = sum_of_squares(r);
    double damping = initial_damping;
    unsigned int iteration = 0;
    bool converged = squares == 0.0;
    while (!converged)
      {
        if (++iteration > settings.maximum_iterations)
          throw std::runtime_error("the least-squares fit did not converge in " +
                                   std::to_string(settings.maximum_iterations) + " iterations");
        const DenseMatrix jacobian =
            difference_jacobian(residuals, x, r, lower_bounds, settings.relative_difference_step);
        const DenseMatrix normal = normal_matrix(jacobian, p);
        std::vector<double> minus_gradient(p, 0.0);
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t a = 0; a < p; ++a)
            minus_gradient[a] -= jacobian[i][a] * r[i];

        // Held this iteration: the parameters on their bound that descent would push below it.
        std::vector<std::size_t> free;
        for (std::size_t a = 0; a < p; ++a)
          {
            if (normal[a][a] == 0.0)
              throw std::invalid_argument(
                  "the residuals of the least-squares fit do not depend on parameter " + std::to_string(a));
            if (!(x[a] <= lower_bounds[a] && minus_gradient[a] < 0.0))
              free.push_back(a);
          }
        if (free.empty())
          break;
        const DenseMatrix free_normal = restricted(normal, free);
        cholesky_factor(free_normal); // refuses parameters the residuals cannot tell apart
        std::vector<double> free_gradient;
        for (const std::size_t a : free)
          free_gradient.push_back(minus_gradient[a]);

        for (;;)
          {
            DenseMatrix damped = free_normal;
            for (std::size_t a = 0; a < free.size(); ++a)
              damped[a][a] *= 1.0 + damping;
            const std::vector<double> step = cholesky_solve(cholesky_factor(damped), free_gradient);
            std::vector<double> trial = x;
            double largest_relative_step = 0.0;
            for (std::size_t a = 0; a < free.size(); ++a)
              {
                const std::size_t k = free[a];
                trial[k] = std::max(x[k] + step[a], lower_bounds[k]);
                largest_relative_step =
                    std::max(largest_relative_step, std::abs(trial[k] - x[k]) / magnitude[k]);
              }
            if (largest_relative_step <= settings.relative_step_tolerance)
              {
                converged = true; // the step is below the tolerance whether or not it is taken
                break;
              }
            std::vector<double> trial_residuals = residuals(trial);
            const double trial_squares = sum_of_squares(trial_residuals);
            if (trial_squares < squares)
              {
                x = trial;
                r = std::move(trial_residuals);
                squares = trial_squares;
                damping = std::max(damping / 10.0, 1e-12);
                converged = squares == 0.0;
                break;
              }
            damping *= 10.0;
            if (damping > largest_damping)
              {
                converged = true; // no descent left at the parameters' round-off
                break;
              }
          }
      }

    LeastSquaresFit fit;
    fit.parameters = x;
    fit.residuals = r;
    fit.iterations = iteration;
    fit.jacobian = difference_jacobian(residuals, x, r, lower_bounds, settings.relative_difference_step);
    std::vector<std::size_t> off_bounds;
    fit.at_lower_bound.assign(p, false);
    for (std::size_t a = 0; a < p; ++a)
      {
        fit.at_lower_bound[a] = x[a] <= lower_bounds[a];
        if (!fit.at_lower_bound[a])
          off_bounds.push_back(a);
      }
    fit.residual_variance = squares / static_cast<double>(n - off_bounds.size());
    fit.covariance.assign(p, std::vector<double>(p, 0.0));
    const DenseMatrix inverse =
        invert_symmetric_positive_definite(restricted(normal_matrix(fit.jacobian, p), off_bounds));
    for (std::size_t a = 0; a < off_bounds.size(); ++a)
      for (std::size_t b = 0; b < off_bounds.size(); ++b)
        fit.covariance[off_bounds[a]][off_bounds[b]] = fit.residual_variance * inverse[a][b];
    return fit;
  }
} // namespace penetrator::closed_form
