// An element that turns inside out on one rank stops the run on every rank
// with the same error, rather than leaving the other ranks waiting in a
// collective call (a deadlock that would show here as the ctest time-out).

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
} // namespace

TEST(InvertedElement, StopsEveryRankWithTheSameError)
{
  parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 8U}, Point<2>(0.0, 0.0), Point<2>(1.0, 1.0), true);
  ASSERT_EQ(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 2U);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
  // Only the top-right corner is hit, hard enough (far beyond the wave speed)
  // to fold its cells within a few steps: one rank meets it, both must stop.
  engine.set_velocity([](const Point<2> &x) {
    return Tensor<1, 2>({0.0, x[0] > 0.85 && x[1] > 0.85 ? -1e5 : 0.0});
  });
  std::string message;
  try
    {
      for (unsigned int step = 0; step < 100; ++step)
        engine.advance();
    }
  catch (const std::runtime_error &error)
    {
      message = error.what();
    }
  EXPECT_NE(message.find("turned inside out"), std::string::npos)
      << "rank " << Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) << ": '" << message << "'";
}
