// ExplicitDynamics::set_inertial_density_floor(): mass scaling of loosened
// soil for the damped settling. A block whose top corner has a tenth of the
// density (as dilated soil has after many blows) is given the inertia of the
// intact soil there.
//
// Oracles: (1) the stable step with the floor is that of the same block of
// uniform density (an independent engine), to round-off; (2) the static
// rest state under gravity is that of the true densities, reached by damped
// settling with and without the floor; (3) the audit residual does not move
// when the floor is switched on in motion: the kinetic energy the momentum-
// keeping change removes is booked as damping work.
// Planted failures: the step without the floor is sqrt(10) smaller, so (1)
// fails without it; a block whose corner weighs as much as the intact soil
// (what gravity on the scaled masses would give) settles visibly otherwise,
// more than 20 times the tolerance of (2); without the booking, (3) is off by
// the kinetic change, which the test shows to be large.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <stdexcept>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double h = 0.01, loose_density = 0.1 * support::density;

  void make_block(Triangulation<2> &mesh)
  {
    GridGenerator::subdivided_hyper_rectangle(mesh, {4U, 4U}, Point<2>(0.01, -4 * h), Point<2>(0.01 + 4 * h, 0.0),
                                              true);
  }

  ExplicitDynamicsParameters block_parameters()
  {
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.gravity = 9.81;
    parameters.fixed_boundary_ids = {support::boundary::bottom};
    parameters.roller_boundary_ids = {support::boundary::outer};
    return parameters;
  }

  /// Starts @p engine from @p previous (same mesh, at rest) with the top outer corner's cells at @p corner_density.
  void start_with_corner_density(ExplicitDynamics<2> &engine, const ExplicitDynamics<2> &previous,
                                 const double corner_density)
  {
    ExplicitDynamics<2>::CarriedState carried;
    previous.for_each_cell_state([&](const ExplicitDynamics<2>::CellState &cell) {
      Point<2> centre;
      for (const Point<2> &vertex : cell.vertices)
        centre += 0.25 * vertex;
      const bool in_corner = centre[0] > 0.01 + 2 * h && centre[1] > -2 * h;
      for (const auto &state : cell.states)
        {
          carried.states.push_back(state);
          carried.densities.push_back(in_corner ? corner_density : support::density);
        }
      for (unsigned int v = 0; v < cell.vertices.size(); ++v)
        carried.vertex_velocities.emplace_back();
    });
    engine.start_from_carried_state(previous, carried);
  }

  /// The block's mesh, made before the engines on it.
  struct BlockMesh
  {
    BlockMesh() { make_block(mesh); }
    Triangulation<2> mesh;
  };

  /// The block at uniform density, and an engine started from it with the corner at @p corner_density.
  struct CornerBlock : BlockMesh
  {
    explicit CornerBlock(const double corner_density)
        : uniform(mesh, block_parameters(), support::elastic_soil())
        , engine(mesh, block_parameters(), support::elastic_soil())
    {
      start_with_corner_density(engine, uniform, corner_density);
    }
    const ExplicitDynamics<2> uniform;
    ExplicitDynamics<2> engine;
  };

  /// Axial displacement of the top outer corner after a damped settling under gravity.
  double settled_corner(const double corner_density, const double inertial_floor)
  {
    CornerBlock block(corner_density);
    ExplicitDynamics<2> &engine = block.engine;
    engine.set_local_damping(0.8);
    engine.set_inertial_density_floor(inertial_floor);
    while (engine.time() < 0.05) // some 40 periods of the block's first mode
      engine.advance();
    return engine.displacement_at(Point<2>(0.01 + 4 * h, 0.0))[1];
  }
} // namespace

TEST(InertialDensityFloor, TheLoosenedCellsTakeTheIntactStep)
{
  CornerBlock block(loose_density);
  const ExplicitDynamics<2> &uniform = block.uniform;
  ExplicitDynamics<2> &engine = block.engine;
  const double loose_step = engine.stable_time_step();
  EXPECT_LT(loose_step, 0.5 * uniform.stable_time_step()) << "the loose corner sets the step";
  engine.set_inertial_density_floor(support::density);
  EXPECT_NEAR(engine.stable_time_step(), uniform.stable_time_step(), 1e-12 * uniform.stable_time_step());
  engine.set_inertial_density_floor(0.0);
  EXPECT_NEAR(engine.stable_time_step(), loose_step, 1e-12 * loose_step);
  EXPECT_THROW(engine.set_inertial_density_floor(-1.0), std::invalid_argument);
}

TEST(InertialDensityFloor, TheRestStateIsTheTrueDensities)
{
  const double true_rest = settled_corner(loose_density, 0.0);
  const double scaled_rest = settled_corner(loose_density, support::density);
  const double heavy_corner_rest = settled_corner(support::density, 0.0);
  ASSERT_LT(true_rest, 0.0) << "the block settles under its weight";
  // Both settlings end within 1e-3 of the static answer (the damped rest).
  EXPECT_NEAR(scaled_rest, true_rest, 1e-3 * std::abs(true_rest));
  EXPECT_GT(std::abs(heavy_corner_rest - true_rest), 2e-2 * std::abs(true_rest));
}

TEST(InertialDensityFloor, SwitchingInMotionKeepsTheAudit)
{
  CornerBlock block(loose_density);
  ExplicitDynamics<2> &engine = block.engine;
  // Falling under its weight, undamped: in motion when the floor comes on.
  for (unsigned int step = 0; step < 200; ++step)
    engine.advance();
  const EnergyBalance before = engine.energy_balance();
  ASSERT_GT(before.kinetic, 0.0);
  engine.set_inertial_density_floor(support::density);
  const EnergyBalance after = engine.energy_balance();
  // The heavier corner keeps its momentum at less kinetic energy.
  const double kinetic_change = after.kinetic - before.kinetic;
  EXPECT_LT(kinetic_change, -1e-3 * before.kinetic);
  EXPECT_NEAR(after.damping_work - before.damping_work, -kinetic_change, 1e-15);
  EXPECT_NEAR(after.residual(), before.residual(), 1e-12 * before.kinetic);
  // And the run goes on with the floor, its residual bounded as before.
  for (unsigned int step = 0; step < 200; ++step)
    engine.advance();
  EXPECT_NEAR(engine.energy_balance().residual(), before.residual(), 1e-3 * std::abs(kinetic_change) + 1e-15);
}
