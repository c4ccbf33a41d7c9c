// Elastic rigid circular punch on a half-space, axisymmetric, pushed slowly.
// Oracle: Boussinesq-Sneddon's solution for a smooth rigid flat punch of
// radius a: settlement w = P (1 - nu^2) / (2 a E) under the total load P.
// The half-space is truncated at depth H = 40 a (fixed bottom, roller side),
// graded from a/16 under the punch. The fixed bottom removes the settlement
// the half-space has at depth H, which at H >> a is Boussinesq's point-load
// value on the axis, w(H) = P (1 + nu) (3 - 2 nu) / (2 pi E H) (2.7 % of the
// punch settlement here); the oracle is Sneddon's settlement minus w(H).

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double punch_radius = 0.1; // m
  constexpr double domain_size = 40.0 * punch_radius;

  /// Cell sizes: `n_uniform` cells over the punch radius, then growing by `ratio` up to domain_size.
  std::vector<double> graded_steps(const unsigned int n_uniform, const double ratio)
  {
    std::vector<double> steps(n_uniform, punch_radius / n_uniform);
    double covered = punch_radius, h = punch_radius / n_uniform;
    while (covered < domain_size)
      {
        h = std::min(h * ratio, domain_size - covered);
        if (domain_size - covered - h < 0.5 * h)
          h = domain_size - covered;
        steps.push_back(h);
        covered += h;
      }
    return steps;
  }
} // namespace

TEST(RigidPunch, SettlementMatchesSneddon)
{
  const std::vector<double> radial = graded_steps(16, 1.2);
  Triangulation<2> mesh;
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  support::make_punch_half_space(mesh, radial, domain_size, parameters);
  ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());

  // A smooth ramp (zero velocity and acceleration at both ends) over many
  // wave transits keeps the push quasi-static; then hold and average.
  const double transit = domain_size / support::p_wave_speed();
  const double ramp = 8.0 * transit, settlement = 1e-4; // m: strain ~ 1e-3 at the edge, small
  engine.prescribe_velocity(
      [](const Point<2> &x) { return std::abs(x[1]) < 1e-12 && x[0] <= punch_radius * (1.0 + 1e-9); }, 1,
      [&](const double t) {
        return t < ramp ? -settlement / ramp * (1.0 - std::cos(2.0 * M_PI * t / ramp)) : 0.0;
      });

  while (engine.time() < ramp)
    engine.advance();
  double force_sum = 0.0, time_sum = 0.0;
  while (engine.time() < ramp + 2.0 * transit)
    {
      const double dt = engine.stable_time_step();
      engine.advance(dt);
      force_sum -= engine.drive_reaction() * dt;
      time_sum += dt;
    }
  const double load = force_sum / time_sum;
  const double measured = -engine.displacement_at(Point<2>(0.0, 0.0))[1];
  const double nu = support::poissons_ratio, e = support::youngs_modulus;
  const double expected = load * (1.0 - nu * nu) / (2.0 * punch_radius * e) -
                          load * (1.0 + nu) * (3.0 - 2.0 * nu) / (2.0 * M_PI * e * domain_size);
  std::printf("%u steps: load %.2f N, settlement %.4e m, Sneddon %.4e m, relative error %.4f\n",
              engine.step_number(), load, measured, expected, measured / expected - 1.0);
  EXPECT_NEAR(measured, settlement, 1e-9 * settlement);
  // Remaining errors: the discrete punch edge (the loaded region reaches
  // about a third of a cell beyond r = a: ~ 2 % at a/16), the roller side and
  // the dynamics left from the ramp (averaged out over two transits).
  EXPECT_NEAR(measured / expected, 1.0, 0.03);
}
