// Stable time step and bulk viscosity.
// Oracles: bounded free vibration at the full estimated step (the
// central-difference scheme grows exponentially above its limit), the step
// estimate's formula on uniform and compressed meshes, and the jump
// condition of a plane step wave, v = p / (rho c), which the bulk viscosity
// must keep while it removes the overshoot (Gibbs ringing) behind the front.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <stdexcept>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  struct StepWave
  {
    double overshoot;     // largest velocity behind the front over the jump value, minus one
    double plateau_error; // relative error of the mean velocity well behind the front
    double viscous_share; // viscous dissipation over the work put in
    double residual;      // energy audit residual over the work put in
  };

  /// A pressure step p on the top of a laterally confined column, observed at half depth.
  StepWave step_wave(const double linear, const double quadratic)
  {
    constexpr double height = 1.0, h = 0.01, pressure = 2e5, depth = 0.5;
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {1U, 100U}, Point<2>(0.0, 0.0), Point<2>(h, height),
                                              true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.linear_bulk_viscosity = linear;
    parameters.quadratic_bulk_viscosity = quadratic;
    parameters.roller_boundary_ids = {support::boundary::outer};
    parameters.fixed_boundary_ids = {support::boundary::bottom};
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    engine.add_boundary_traction(support::boundary::top, [](const double, const Point<2> &) {
      return Tensor<1, 2>({0.0, -pressure});
    });
    const double c = support::p_wave_speed(), jump = pressure / (support::density * c);
    const double arrival = depth / c;
    double largest = 0.0, plateau = 0.0;
    unsigned int plateau_samples = 0;
    // Until the front reaches the bottom.
    while (engine.time() < 0.95 * height / c)
      {
        engine.advance();
        const double v = -engine.velocity_at(Point<2>(0.0, height - depth))[1];
        largest = std::max(largest, v);
        if (engine.time() > arrival + 0.25 * (height - depth) / c)
          {
            plateau += v;
            ++plateau_samples;
          }
      }
    const EnergyBalance e = engine.energy_balance();
    return {largest / jump - 1.0, std::abs(plateau / plateau_samples - jump) / jump,
            e.viscous_dissipation / e.external_work, std::abs(e.residual()) / e.external_work};
  }
} // namespace

TEST(TimeStep, FollowsTheEstimateOnUniformMeshes)
{
  // dt = 0.8 / (c sqrt(|J^{-1}|_F^2 + sum over free-u_r vertices (N_v / r)^2)).
  // In a cell on the axis the two outer vertices carry the hoop row, whose
  // sum at a Gauss point (xi, eta) is ((1 - eta)^2 + eta^2) / h^2 = (2/3) / h^2
  // whatever xi; cells off the axis give less. In 3D there is no hoop row.
  const double h = 0.05, c = support::p_wave_speed();
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.cfl_safety_factor = 0.8;

  Triangulation<2> square;
  GridGenerator::subdivided_hyper_rectangle(square, {4U, 4U}, Point<2>(0.0, 0.0), Point<2>(4 * h, 4 * h),
                                            true);
  const ExplicitDynamics<2> axisymmetric(square, parameters, support::elastic_soil());
  EXPECT_NEAR(axisymmetric.stable_time_step(), 0.8 * h / (c * std::sqrt(2.0 + 2.0 / 3.0)), 1e-12 * h / c);

  Triangulation<3> cube;
  GridGenerator::subdivided_hyper_rectangle(cube, {2U, 2U, 2U}, Point<3>(), Point<3>(2 * h, 2 * h, 2 * h),
                                            true);
  const ExplicitDynamics<3> solid(cube, parameters, support::elastic_soil());
  EXPECT_NEAR(solid.stable_time_step(), 0.8 * h / (c * std::sqrt(3.0)), 1e-12 * h / c);
}

TEST(TimeStep, FullEstimatedStepIsStableInElongatedCellsAtAFreeInnerFace)
{
  // The worst case for the hoop stiffness: cells three times taller than
  // wide whose inner face, at r = 1e-6 m, is free (a guide-rod hole). At a
  // safety factor of 1 the estimate without the hoop row exceeds the true
  // limit here and the highest mode grows exponentially; with it, free
  // vibration of small amplitude keeps its energy.
  const double width = 0.01;
  Triangulation<2> column;
  GridGenerator::subdivided_hyper_rectangle(column, {4U, 4U}, Point<2>(1e-6, 0.0),
                                            Point<2>(4 * width, 12 * width), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.cfl_safety_factor = 1.0;
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  ExplicitDynamics<2> engine(column, parameters, support::elastic_soil());
  // A rough initial velocity excites the highest modes, where instability
  // starts; small, so that the motion stays linear.
  engine.set_velocity([](const Point<2> &x) {
    return Tensor<1, 2>({1e-3 * std::sin(1e3 * x[0] + 7e2 * x[1]), 1e-3 * std::cos(9e2 * x[0] - 5e2 * x[1])});
  });
  const auto energy = [&engine] {
    return engine.energy_balance().kinetic + engine.energy_balance().elastic_energy_change;
  };
  // Past the start-up step, whose kinetic estimate is not yet centred.
  for (unsigned int step = 0; step < 10; ++step)
    engine.advance();
  const double initial = energy();
  for (unsigned int step = 0; step < 3000; ++step)
    engine.advance();
  // Measured drift 5e-6; without the hoop row the mesh inverts within the
  // 3000 steps (the engine throws).
  EXPECT_NEAR(energy() / initial, 1.0, 1e-4);
}

TEST(TimeStep, ShrinksAsTheMeshIsCompressed)
{
  // A laterally confined column squeezed slowly (60 wave transits) to 10 %
  // strain: the cells are uniformly h x h (1 - strain), the density
  // rho / (1 - strain), so dt = 0.8 / (c' sqrt(|J^{-1}|_F^2 + (2/3) / h^2))
  // with c' = sqrt(M (1 - strain) / rho) (hypoelastic: the modulus stays M)
  // and (2/3) / h^2 the hoop row of the outer vertices (radius unchanged).
  constexpr double h = 0.01, height = 0.2, strain = 0.1, duration = 0.1;
  Triangulation<2> column;
  GridGenerator::subdivided_hyper_rectangle(column, {1U, 20U}, Point<2>(0.0, 0.0), Point<2>(h, height), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.roller_boundary_ids = {support::boundary::outer};
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  ExplicitDynamics<2> engine(column, parameters, support::elastic_soil());
  // Velocity (1 - cos) / duration: smooth start and stop, total travel strain * height.
  engine.prescribe_velocity(
      [&](const Point<2> &x) { return x[1] > height - 1e-9; }, 1,
      [&](const double t) {
        return t < duration ? -strain * height / duration * (1.0 - std::cos(2.0 * M_PI * t / duration)) : 0.0;
      });
  const double initial = engine.stable_time_step();
  while (engine.time() < duration)
    engine.advance();
  const double compressed = 1.0 - strain;
  EXPECT_NEAR(-engine.displacement_at(Point<2>(0.0, height))[1], strain * height, 1e-3 * strain * height);
  const double c = std::sqrt(support::p_wave_modulus() * compressed / support::density);
  const double expected =
      0.8 / (c * std::sqrt(1.0 / (h * h) + 1.0 / (h * h * compressed * compressed) + 2.0 / 3.0 / (h * h)));
  std::printf("dt %.4e -> %.4e s, expected %.4e s\n", initial, engine.stable_time_step(), expected);
  // Shorter cells and a slower wave nearly cancel here (net -0.3 %), but each
  // alone moves dt by 5-6 %: a step from the undeformed cells (with the new
  // density) would be 5.7 % too large, one with the reference density 5 %
  // too small. Measured agreement 1e-4 (left-over dynamics make the strain
  // slightly nonuniform); bound 0.5 %.
  EXPECT_NEAR(engine.stable_time_step() / expected, 1.0, 5e-3);
}

TEST(TimeStep, RefusesAStepAboveTheStableOne)
{
  Triangulation<2> square;
  GridGenerator::hyper_cube(square, 0.0, 1.0, true);
  ExplicitDynamics<2> engine(square, support::undamped_parameters(), support::elastic_soil());
  EXPECT_THROW(engine.advance(1.01 * engine.stable_time_step()), std::invalid_argument);
  EXPECT_THROW(engine.advance(0.0), std::invalid_argument);
}

TEST(BulkViscosity, DampsTheOvershootAndKeepsTheJumpCondition)
{
  const StepWave plain = step_wave(0.0, 0.0);
  const StepWave damped = step_wave(0.06, 1.5);
  std::printf(
      "overshoot %.3f -> %.3f, plateau error %.4f -> %.4f, viscous share %.2e -> %.2e, residual %.1e\n",
      plain.overshoot, damped.overshoot, plain.plateau_error, damped.plateau_error, plain.viscous_share,
      damped.viscous_share, damped.residual);
  // Without viscosity central differences ring behind a step (measured
  // overshoot: see the printout); the default coefficients must at least halve it.
  EXPECT_LT(damped.overshoot, 0.5 * plain.overshoot);
  // The viscosity acts only where the volume changes fast, so the plateau keeps
  // v = p / (rho c) (strain 0.7 %: nonlinear terms ~ 1 %).
  EXPECT_LT(damped.plateau_error, 0.02);
  // Without viscosity the 'viscous' share is the hypoelastic update's
  // departure from hyperelasticity, O(strain) (measured 1.3e-3); the viscosity
  // must dissipate well above that (measured 1.3e-2).
  EXPECT_LT(std::abs(plain.viscous_share), 5e-3);
  EXPECT_GT(damped.viscous_share, 5.0 * std::abs(plain.viscous_share));
  // With the step-change energy of the sudden start booked, the audit closes
  // to round-off even with the rate-dependent viscous force (measured 6e-18;
  // without that booking it was 8e-4).
  EXPECT_LT(damped.residual, 1e-10);
}
