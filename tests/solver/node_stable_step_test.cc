// ExplicitDynamics::owned_node_stable_time_steps(): each node's stable step
// is that of the cells around it, so that a contact spring scaled with it
// does not stiffen when a cell elsewhere shrinks the mesh's step.
//
// Oracle: the step estimate of a brick of sides a, b, c at its Gauss points,
// dt = f / (c_p sqrt(1/a^2 + 1/b^2 + 1/c^2)) (3D, no hoop row; the formula of
// time_step_and_bulk_viscosity_test). A box of h-cubes with one layer of
// cells h/4 thick at x = 3h .. 3.25h: nodes away from the layer have the
// cubes' step f h / (c_p sqrt 3), those on it the layer's f h / (c_p sqrt 18),
// which is also the mesh's step. Run on two ranks, so that a node on the
// partition boundary takes its value from cells of the other rank too.
// Tolerance: round-off of the Jacobian's inverse, 1e-12 relative.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
} // namespace

TEST(NodeStableStep, EachNodeHasTheStepOfItsOwnCells)
{
  ASSERT_GT(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 1U) << "register this test with MPI_RANKS 2";
  const double h = 0.01, f = 0.8, c = support::p_wave_speed();
  parallel::distributed::Triangulation<3> mesh(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(mesh, {{h, h, h, 0.25 * h}, {h, h}, {h, h}}, Point<3>(),
                                            Point<3>(3.25 * h, 2 * h, 2 * h), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.cfl_safety_factor = f;
  ExplicitDynamics<3> engine(mesh, parameters, support::elastic_soil());

  // The owned nodes' positions, in the order of the steps, from one step at rest.
  std::vector<Point<3>> owned_positions;
  engine.set_nodal_force_callback(
      [&](const double, const std::vector<Point<3>> &positions, const std::vector<Tensor<1, 3>> &,
          std::vector<Tensor<1, 3>> &) { owned_positions = positions; });
  engine.advance();
  const std::vector<double> steps = engine.owned_node_stable_time_steps();
  ASSERT_EQ(steps.size(), owned_positions.size());

  const double cube_step = f * h / (c * std::sqrt(3.0));
  const double layer_step = f * h / (c * std::sqrt(18.0));
  unsigned int cube_nodes = 0, layer_nodes = 0;
  double smallest = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < steps.size(); ++i)
    {
      const bool on_layer = owned_positions[i][0] > 3.0 * h - 1e-9 * h;
      EXPECT_NEAR(steps[i], on_layer ? layer_step : cube_step, 1e-12 * cube_step)
          << "node at " << owned_positions[i];
      (on_layer ? layer_nodes : cube_nodes) += 1;
      smallest = std::min(smallest, steps[i]);
    }
  // Both kinds on both ranks together: 2 x 3 x 3 layer nodes and 3 x 3 x 3 others.
  EXPECT_EQ(Utilities::MPI::sum(layer_nodes, MPI_COMM_WORLD), 18U);
  EXPECT_EQ(Utilities::MPI::sum(cube_nodes, MPI_COMM_WORLD), 27U);
  EXPECT_NEAR(engine.stable_time_step(), layer_step, 1e-12 * layer_step);
  EXPECT_EQ(Utilities::MPI::min(smallest, MPI_COMM_WORLD), engine.stable_time_step());
}
