// The energy audit with a changing time step and a start out of
// equilibrium. Oracle: conservation of energy, exactly as central
// differences book it (kinetic + internal work + absorbed = initial kinetic
// + gravity work + external work + step-change energy), which must close to
// round-off whatever the step sequence; the step-change energy itself is
// checked against its closed form at the start, -1/8 sum m (dt a^0)^2.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
} // namespace

TEST(EnergyAuditVariableStep, ClosesWithGravitySwitchedOnAndAChangingStep)
{
  // A column under gravity without its geostatic stress: every free node
  // starts with a = -g, far from equilibrium, as after a state transfer.
  constexpr double width = 0.1, height = 0.5, gravity = 9.81;
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {2U, 10U}, Point<2>(0.0, 0.0), Point<2>(width, height),
                                            true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.gravity = gravity;
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  parameters.roller_boundary_ids = {support::boundary::outer};
  ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());

  // First step: the half step out of rest books -1/8 sum m (dt g)^2 over the
  // free vertical degrees of freedom; their mass is the column's mass less
  // the fixed bottom row's share (one row of 10: a twentieth, from the
  // lumped half cells at the bottom).
  const double dt = 0.5 * engine.stable_time_step();
  engine.advance(dt);
  const double column_mass = support::density * M_PI * width * width * height;
  const double free_mass = column_mass * (1.0 - 1.0 / 20.0);
  EXPECT_NEAR(engine.energy_balance().step_change_energy / (-0.125 * free_mass * dt * dt * gravity * gravity),
              1.0, 1e-10);

  // Then steps alternating between half and all of the stable step.
  double largest_residual = 0.0, largest_unbooked = 0.0;
  for (unsigned int step = 0; step < 400; ++step)
    {
      engine.advance((step % 2 == 0 ? 1.0 : 0.5) * engine.stable_time_step());
      const EnergyBalance e = engine.energy_balance();
      const double scale = std::abs(e.gravity_work);
      largest_residual = std::max(largest_residual, std::abs(e.residual()) / scale);
      largest_unbooked = std::max(largest_unbooked, std::abs(e.residual() + e.step_change_energy) / scale);
    }
  std::printf("largest residual %.2e, without the step-change energy %.2e (of the gravity work)\n",
              largest_residual, largest_unbooked);
  // Booked, the audit closes to round-off (measured below 1e-12); unbooked,
  // the step changes leave a residual of order (omega dt)^2 of the energy.
  EXPECT_LT(largest_residual, 1e-9);
  EXPECT_GT(largest_unbooked, 1e-4);
}
