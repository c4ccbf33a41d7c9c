// Exact continuation on two ranks, through the checkpoint directory: every
// rank saves its part into checkpoint 1, a new distributed mesh and engine
// (p4est partitions the same coarse mesh alike) load it from the last complete
// checkpoint. Oracle: the uninterrupted two-rank run; same operations on the
// same numbers in the same order, so the observations must be identical (==).
// A state written on another number of ranks is refused on every rank.

#include "base/checkpoint_directory.h"
#include "solver/explicit_dynamics.h"
#include "tests/solver/checkpoint_test_support.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace base = penetrator::base;
  using namespace penetrator::solver::testing::checkpoint;
  namespace boundary = penetrator::solver::testing::boundary;
  namespace fs = std::filesystem;

  constexpr unsigned int coarse_cells = 4, refinements = 2, cells = coarse_cells << refinements;

  void make_block(Triangulation<2> &mesh)
  {
    GridGenerator::subdivided_hyper_rectangle(mesh, {coarse_cells, coarse_cells}, Point<2>(0.0, -depth),
                                              Point<2>(width, 0.0), true);
    mesh.refine_global(refinements);
  }

  ExplicitDynamicsParameters parameters_2d()
  {
    return parameters({}, {boundary::outer, boundary::bottom});
  }

  /// A fresh directory for this run, named on rank 0 and known to every rank.
  fs::path run_directory()
  {
    const int pid = Utilities::MPI::broadcast(MPI_COMM_WORLD, static_cast<int>(::getpid()), 0);
    return fs::temp_directory_path() / ("checkpoint_engine_mpi_test_" + std::to_string(pid));
  }
} // namespace

TEST(EngineCheckpointMpi, ContinuationOnTwoRanksIsBitForBit)
{
  ASSERT_EQ(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 2U);
  const unsigned int rank = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const fs::path run = run_directory();
  constexpr unsigned int steps_before = 120, steps_after = 80;

  parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
  make_block(mesh);
  ExplicitDynamics<2> uninterrupted(mesh, parameters_2d(), soil());
  install_loads(uninterrupted);
  start(uninterrupted);
  for (unsigned int n = 0; n < steps_before; ++n)
    uninterrupted.advance();
  expect_all_state_active(uninterrupted);
  base::CheckpointWriter writer(run, MPI_COMM_WORLD);
  {
    std::ofstream out(writer.begin(1) / base::rank_file_name("engine", rank), std::ios::binary);
    uninterrupted.save_state(out);
  }
  writer.commit();
  for (unsigned int n = 0; n < steps_after; ++n)
    uninterrupted.advance();

  parallel::distributed::Triangulation<2> new_mesh(MPI_COMM_WORLD);
  make_block(new_mesh);
  ExplicitDynamics<2> resumed(new_mesh, parameters_2d(), soil());
  install_loads(resumed);
  const auto last = base::last_complete_checkpoint(run);
  ASSERT_EQ(last, 1U);
  {
    std::ifstream in(base::checkpoint_path(run, *last) / base::rank_file_name("engine", rank),
                     std::ios::binary);
    resumed.load_state(in);
  }
  for (unsigned int n = 0; n < steps_after; ++n)
    resumed.advance();
  expect_identical(observe(uninterrupted, cells), observe(resumed, cells));

  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0)
    fs::remove_all(run);
}

TEST(EngineCheckpointMpi, RefusesAStateOfAnotherRankCount)
{
  Triangulation<2> serial_mesh;
  make_block(serial_mesh);
  ExplicitDynamics<2> serial(serial_mesh, parameters_2d(), soil());
  install_loads(serial);
  const std::string checkpoint = saved(serial);

  parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
  make_block(mesh);
  ExplicitDynamics<2> distributed(mesh, parameters_2d(), soil());
  install_loads(distributed);
  std::istringstream in(checkpoint);
  try
    {
      distributed.load_state(in);
      ADD_FAILURE() << "a one-rank state was loaded on two ranks";
    }
  catch (const std::invalid_argument &error)
    {
      EXPECT_NE(std::string(error.what()).find("of 1 MPI ranks"), std::string::npos) << error.what();
    }
  // Both ranks threw alike: both reach this collective call.
  EXPECT_EQ(distributed.step_number(), 0U);
  EXPECT_EQ(Utilities::MPI::sum(1U, MPI_COMM_WORLD), 2U);
}
