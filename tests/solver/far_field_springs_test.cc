// Far-field springs in parallel with the Lysmer dashpots (Boundary
// conditions/Far-field stiffness factor): a dashpot carries no static load,
// so a block resting on dashpots alone creeps under a sustained load; the
// springs give it the static stiffness of the far soil.
//
// Oracle: Clapeyron's theorem. A linear elastic body (soil and springs)
// under a dead load P at static equilibrium stores half the work the load
// did, 1/2 P . u; the other half went into the dashpots and the settling
// damping. So (elastic energy change + spring energy) / external work = 1/2.
// The engine's hypoelastic update at strains of 1e-5 departs from linear
// elasticity by that order; at rest to 1e-6 of the load's work the
// tolerance 1e-3 covers both. Without the springs there is no equilibrium:
// the block keeps sinking (the second test).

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

  constexpr double radius = 1.0, height = 1.0, pressure = 2.0e3, load_radius = 0.25;

  struct Settled
  {
    double stored_over_work; ///< (elastic change + spring energy) / external work
    double kinetic_over_work;
    double bottom_early, bottom_late; ///< mean bottom displacement after 1/2 and all of the run, m
    double residual_over_work;
  };

  Settled settle(const double stiffness_factor)
  {
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {10U, 10U}, Point<2>(0.0, -height), Point<2>(radius, 0.0),
                                              true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.absorbing_boundary_ids = {support::boundary::outer, support::boundary::bottom};
    parameters.far_field_stiffness_factor = stiffness_factor;
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    engine.add_boundary_traction(support::boundary::top, [](const double, const Point<2> &x) {
      return Tensor<1, 2>({0.0, x[0] < load_radius ? -pressure : 0.0});
    });
    engine.set_local_damping(0.8);
    // 200 P-wave transits of the block.
    const double duration = 200.0 * height / support::p_wave_speed();
    Settled settled{};
    bool early_taken = false;
    while (engine.time() < duration)
      {
        engine.advance();
        if (!early_taken && engine.time() > 0.5 * duration)
          {
            settled.bottom_early = engine.mean_boundary_displacement(support::boundary::bottom, 1);
            early_taken = true;
          }
      }
    settled.bottom_late = engine.mean_boundary_displacement(support::boundary::bottom, 1);
    const EnergyBalance e = engine.energy_balance();
    settled.stored_over_work = (e.elastic_energy_change + e.boundary_spring_energy) / e.external_work;
    settled.kinetic_over_work = e.kinetic / e.external_work;
    settled.residual_over_work = e.residual() / e.external_work;
    std::printf(
        "stiffness factor %.1f: %u steps, stored / work %.6f (springs %.3e J, soil %.3e J), kinetic / "
        "work %.1e, damping %.3e J, absorbed %.3e J, bottom %.4e -> %.4e m, residual %.1e\n",
        stiffness_factor, engine.step_number(), settled.stored_over_work, e.boundary_spring_energy,
        e.elastic_energy_change, settled.kinetic_over_work, e.damping_work, e.absorbed, settled.bottom_early,
        settled.bottom_late, settled.residual_over_work);
    return settled;
  }
} // namespace

TEST(FarFieldSprings, CarryTheStaticLoad)
{
  const Settled settled = settle(1.0);
  ASSERT_LT(settled.kinetic_over_work, 1e-6) << "not at rest: the comparison below would mean nothing";
  EXPECT_NEAR(settled.stored_over_work, 0.5, 1e-3);
  // At rest the bottom no longer moves (to the 1e-3 of the settling's tail).
  EXPECT_LT(std::abs(settled.bottom_late - settled.bottom_early), 1e-3 * std::abs(settled.bottom_late));
  EXPECT_LT(settled.bottom_late, 0.0) << "the load pushes the block down";
  // The audit closes with the springs' and the damping's energy booked.
  EXPECT_LT(std::abs(settled.residual_over_work), 1e-9);
}

TEST(FarFieldSprings, DashpotsAloneLetTheBlockCreep)
{
  const Settled settled = settle(0.0);
  // The unbalanced load keeps the block moving: its bottom sinks on and on.
  EXPECT_LT(settled.bottom_late, 1.5 * settled.bottom_early);
  EXPECT_LT(std::abs(settled.residual_over_work), 1e-9);
}
