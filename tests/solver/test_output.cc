// Output of the engine on two ranks: a .pvd series of .pvtu frames with one
// .vtu piece per rank, and the same fields as HDF5 with an XDMF series, as a
// user opens them in ParaView. Oracle: the file formats' own structure (the
// series lists every frame, every frame names every field).

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  std::string read(const std::filesystem::path &path)
  {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  unsigned int count(const std::string &text, const std::string &word)
  {
    unsigned int n = 0;
    for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
      ++n;
    return n;
  }
} // namespace

TEST(Output, WritesPvdSeriesAndXdmfWithAllFields)
{
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / "penetrator_solver_output_test";
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::filesystem::remove_all(directory);
      std::filesystem::create_directories(directory);
    }
  MPI_Barrier(MPI_COMM_WORLD);

  parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 8U}, Point<2>(0.0, 0.0), Point<2>(1.0, 1.0), true);
  ExplicitDynamicsParameters parameters;
  parameters.density = support::density;
  parameters.gravity = 9.81;
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  ExplicitDynamics<2> engine(mesh, parameters, penetrator::materials::MohrCoulombParameters());
  engine.set_geostatic_stress(0.5);
  engine.write_output(directory.string(), "solution", 0);
  for (unsigned int n = 0; n < 10; ++n)
    engine.advance();
  engine.write_output(directory.string(), "solution", 1);
  MPI_Barrier(MPI_COMM_WORLD);

  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return;
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const std::string series = read(directory / "solution.pvd");
  EXPECT_EQ(count(series, "<DataSet"), 2U);
  EXPECT_EQ(count(series, "solution_0001.pvtu"), 1U);
  const std::string frame = read(directory / "solution_0001.pvtu");
  EXPECT_EQ(count(frame, "<Piece"), n_ranks);
  const std::string xdmf = read(directory / "solution.xdmf");
  EXPECT_EQ(count(xdmf, "solution_0001.h5"), count(xdmf, "solution_0000.h5"));
  EXPECT_GT(count(xdmf, "solution_0001.h5"), 0U);
  EXPECT_TRUE(std::filesystem::exists(directory / "solution_0001.h5"));
  const std::string energies = read(directory / "solution_energy.csv");
  EXPECT_EQ(count(energies, "\n"), 3U) << "header and one line per frame";
  EXPECT_EQ(energies.rfind("frame,time_s,kinetic_J", 0), 0U);
  for (const std::string field :
       {"displacement", "velocity", "stress_rr", "stress_zz", "stress_rz", "stress_thetatheta", "mean_stress",
        "von_mises_stress", "equivalent_plastic_strain", "yielding_now", "density"})
    {
      EXPECT_GT(count(frame, "Name=\"" + field + "\""), 0U) << field << " missing in the .pvtu";
      EXPECT_GT(count(xdmf, "Name=\"" + field + "\""), 0U) << field << " missing in the .xdmf";
    }
}
