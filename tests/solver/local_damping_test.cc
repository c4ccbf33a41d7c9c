// Cundall's local damping (ExplicitDynamics::set_local_damping), the settling
// of a blow. A fixed-base elastic cylinder vibrating freely (as in
// energy_conservation_test.cc) is damped.
// Oracles: conservation of energy and the definition of rest. With the
// damping's work booked, the audit residual stays at round-off (the same
// algebra as for every other force); the vibration's energy ends up as damping
// work, all of it: once kinetic and elastic energy are gone, the damping work
// equals the initial kinetic energy to their remaining size. Undamped, the
// same run keeps its energy (the second test), so the damping does the work.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <cstdio>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  struct Vibration
  {
    double initial, kinetic, elastic, damping, residual; // J
    unsigned int steps;
  };

  Vibration vibrate(const double damping_factor)
  {
    constexpr double radius = 0.2, height = 1.0, speed = 0.01; // m, m, m/s: strains ~ 1e-4
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {4U, 20U}, Point<2>(0.0, 0.0), Point<2>(radius, height),
                                              true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.fixed_boundary_ids = {support::boundary::bottom};
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    engine.set_velocity([&](const Point<2> &p) {
      return Tensor<1, 2>({0.5 * speed * p[0] / radius, speed * std::sin(0.5 * M_PI * p[1] / height)});
    });
    engine.set_local_damping(damping_factor);
    // Twenty periods of the first axial mode (4 H / sqrt(E / rho) = 38 ms).
    while (engine.time() < 0.76)
      engine.advance();
    const EnergyBalance e = engine.energy_balance();
    const Vibration v{e.initial_kinetic, e.kinetic,    e.elastic_energy_change,
                      e.damping_work,    e.residual(), engine.step_number()};
    std::printf("damping %.1f, %u steps: initial %.4e J, kinetic %.2e, elastic %.2e, damping work %.6e, "
                "residual %.1e J\n",
                damping_factor, v.steps, v.initial, v.kinetic, v.elastic, v.damping, v.residual);
    return v;
  }
} // namespace

TEST(LocalDamping, BringsAVibrationToRestAndBooksItsWork)
{
  const Vibration v = vibrate(0.8);
  const double left = std::abs(v.kinetic) + std::abs(v.elastic);
  // At rest the stresses are gone, but the elastic energy change is booked
  // step by step and keeps the hypoelastic update's e(sigma) dV terms, of the
  // order of the strain (1e-4) times the energy: measured 2.4e-6.
  EXPECT_LT(v.kinetic, 1e-20 * v.initial) << "not at rest after twenty periods";
  EXPECT_LT(left, 1e-5 * v.initial);
  EXPECT_NEAR(v.damping, v.initial, 1e-6 * v.initial + left);
  EXPECT_LT(std::abs(v.residual), 1e-10 * v.initial);
}

TEST(LocalDamping, WithoutItTheVibrationKeepsItsEnergy)
{
  const Vibration v = vibrate(0.0);
  EXPECT_EQ(v.damping, 0.0);
  EXPECT_GT(v.kinetic + v.elastic, 0.99 * v.initial);
}

TEST(LocalDamping, RefusesAFactorOutsideItsRange)
{
  Triangulation<2> mesh;
  GridGenerator::hyper_cube(mesh, 0.0, 1.0, true);
  ExplicitDynamics<2> engine(mesh, support::undamped_parameters(), support::elastic_soil());
  for (const double factor : {-0.1, 1.0})
    EXPECT_THROW(engine.set_local_damping(factor), std::invalid_argument) << factor;
}
