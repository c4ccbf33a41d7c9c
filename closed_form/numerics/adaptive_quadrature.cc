#include "closed_form/numerics/adaptive_quadrature.h"

#include <cmath>
#include <deal.II/base/quadrature_lib.h>
#include <queue>
#include <stdexcept>
#include <string>

namespace penetrator::closed_form
{
  namespace
  {
    double apply_rule(const dealii::Quadrature<1> &rule, const std::function<double(double)> &f,
                      const double a, const double b)
    {
      double sum = 0.0;
      for (unsigned int q = 0; q < rule.size(); ++q)
        sum += rule.weight(q) * f(a + (b - a) * rule.point(q)[0]);
      return sum * (b - a);
    }

    // A piece of [a, b] with the rule applied to its two halves and the
    // difference to the rule on the whole piece as its error estimate.
    struct Piece
    {
      double a, b, value, error;
      bool operator<(const Piece &other) const { return error < other.error; }
    };

    Piece evaluate_piece(const std::function<double(double)> &f, const double a, const double b)
    {
      static const dealii::QGauss<1> rule(8);
      const double middle = 0.5 * (a + b);
      const double halves = apply_rule(rule, f, a, middle) + apply_rule(rule, f, middle, b);
      if (!std::isfinite(halves))
        throw std::runtime_error("adaptive quadrature: the integrand is not finite");
      return {a, b, halves, std::abs(halves - apply_rule(rule, f, a, b))};
    }
  } // namespace

  double integrate_gauss_legendre(const std::function<double(double)> &f, const double a, const double b)
  {
    static const dealii::QGauss<1> rule(16);
    return apply_rule(rule, f, a, b);
  }

  double integrate_adaptively(const std::function<double(double)> &f, const double a, const double b,
                              const double relative_tolerance, const double absolute_tolerance)
  {
    if (a == b)
      return 0.0;
    // Global adaptivity: always split the piece with the largest error, so
    // that an end-point singularity costs a few extra pieces rather than a
    // deep recursion with an ever smaller local tolerance.
    std::priority_queue<Piece> pieces;
    pieces.push(evaluate_piece(f, a, b));
    double value = pieces.top().value;
    double error = pieces.top().error;
    constexpr unsigned int maximum_pieces = 10000;
    while (error > std::max(absolute_tolerance, relative_tolerance * std::abs(value)))
      {
        if (pieces.size() >= maximum_pieces)
          throw std::runtime_error("adaptive quadrature: tolerance not reached with " +
                                   std::to_string(maximum_pieces) + " pieces");
        const Piece worst = pieces.top();
        pieces.pop();
        const double middle = 0.5 * (worst.a + worst.b);
        const Piece left = evaluate_piece(f, worst.a, middle);
        const Piece right = evaluate_piece(f, middle, worst.b);
        value += left.value + right.value - worst.value;
        error += left.error + right.error - worst.error;
        pieces.push(left);
        pieces.push(right);
      }
    return value;
  }
} // namespace penetrator::closed_form
