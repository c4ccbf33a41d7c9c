// Output of the engine on two ranks: a .pvd series of .pvtu frames with one
// .vtu piece per rank, and the same fields as HDF5 with an XDMF series, as a
// user opens them in ParaView.
// Oracles: the file formats' own structure (the series lists every frame with
// the caller's time value, every frame names every field with its unit); the
// geostatic stress sigma_zz = -rho g (z_top - z), whose mean over a cell's
// Gauss points is its value at the cell centre (it is linear in z), read back
// from the HDF5 file; the reference lattice of the mesh, recovered from the
// written (current) vertex positions minus the written displacement.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/hdf5.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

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

  /// The units attribute of the DataArray named `name` in a .vtu, empty if it has none.
  std::string unit_of(const std::string &vtu, const std::string &name)
  {
    const auto tag = vtu.find("Name=\"" + name + "\"");
    if (tag == std::string::npos)
      return "";
    const std::string attributes = vtu.substr(tag, vtu.find('>', tag) - tag);
    const auto unit = attributes.find("units=\"");
    if (unit == std::string::npos)
      return "";
    const auto begin = unit + 7;
    return attributes.substr(begin, attributes.find('"', begin) - begin);
  }

  /// A two-dimensional HDF5 dataset as rows of values.
  template <typename Number>
  std::vector<std::vector<Number>> read_rows(const HDF5::File &file, const std::string &name)
  {
    HDF5::DataSet dataset = file.open_dataset(name);
    const std::vector<hsize_t> dimensions = dataset.get_dimensions();
    EXPECT_EQ(dimensions.size(), 2U) << name;
    const std::vector<Number> values = dataset.read<std::vector<Number>>();
    std::vector<std::vector<Number>> rows(dimensions[0]);
    for (hsize_t i = 0; i < dimensions[0]; ++i)
      rows[i].assign(values.begin() + i * dimensions[1], values.begin() + (i + 1) * dimensions[1]);
    return rows;
  }

  constexpr unsigned int n_cells_per_side = 8;
  constexpr double gravity = 9.81;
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
  GridGenerator::subdivided_hyper_rectangle(mesh, {n_cells_per_side, n_cells_per_side}, Point<2>(0.0, 0.0),
                                            Point<2>(1.0, 1.0), true);
  ExplicitDynamicsParameters parameters;
  parameters.density = support::density;
  parameters.gravity = gravity;
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  ExplicitDynamics<2> engine(mesh, parameters, penetrator::materials::MohrCoulombParameters());
  engine.set_geostatic_stress(0.5);
  // A uniform sinking motion, so that the second frame's mesh has visibly moved.
  engine.set_velocity([](const Point<2> &) { return Tensor<1, 2>({0.0, -1.0}); });
  engine.write_output(directory.string(), "solution", 0, 1.0);
  for (unsigned int n = 0; n < 10; ++n)
    engine.advance();
  engine.write_output(directory.string(), "solution", 1, 2.5);
  MPI_Barrier(MPI_COMM_WORLD);

  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return;
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const std::string series = read(directory / "solution.pvd");
  EXPECT_EQ(count(series, "<DataSet"), 2U);
  EXPECT_EQ(count(series, "timestep=\"1\""), 1U) << series;
  EXPECT_EQ(count(series, "timestep=\"2.5\""), 1U) << series;
  EXPECT_EQ(count(series, "solution_0001.pvtu"), 1U);
  const std::string frame = read(directory / "solution_0001.pvtu");
  EXPECT_EQ(count(frame, "<Piece"), n_ranks);
  const std::string piece = read(directory / "solution_0001.0.vtu");
  const std::string xdmf = read(directory / "solution.xdmf");
  EXPECT_EQ(count(xdmf, "solution_0001.h5"), count(xdmf, "solution_0000.h5"));
  EXPECT_GT(count(xdmf, "solution_0001.h5"), 0U);
  EXPECT_EQ(count(xdmf, "Value=\"2.5\""), 1U) << "the XDMF series carries the same time values";
  const std::string energies = read(directory / "solution_energy.csv");
  EXPECT_EQ(count(energies, "\n"), 3U) << "header and one line per frame";
  EXPECT_EQ(energies.rfind("frame,time_s,kinetic_J", 0), 0U);
  for (const auto &[field, unit] :
       std::vector<std::pair<std::string, std::string>>{{"displacement_m", "m"},
                                                        {"velocity_m_per_s", "m/s"},
                                                        {"stress_rr_Pa", "Pa"},
                                                        {"stress_zz_Pa", "Pa"},
                                                        {"stress_rz_Pa", "Pa"},
                                                        {"stress_thetatheta_Pa", "Pa"},
                                                        {"mean_stress_Pa", "Pa"},
                                                        {"von_mises_stress_Pa", "Pa"},
                                                        {"equivalent_plastic_strain", ""},
                                                        {"plastic_volumetric_strain", ""},
                                                        {"yielding", ""},
                                                        {"density_kg_per_m3", "kg/m**3"}})
    {
      EXPECT_GT(count(frame, "Name=\"" + field + "\""), 0U) << field << " missing in the .pvtu";
      EXPECT_GT(count(xdmf, "Name=\"" + field + "\""), 0U) << field << " missing in the .xdmf";
      EXPECT_EQ(unit_of(piece, field), unit) << field << " in the .vtu";
    }

  // Written in float: 1e-6 of the largest stress (rho g times the 1 m depth)
  // is a few float roundings, while a cell off by one row (or a smeared value
  // of a neighbour) is 1/8 of it.
  {
    const HDF5::File file((directory / "solution_0000.h5").string(), HDF5::File::FileAccessMode::open);
    const auto nodes = read_rows<double>(file, "nodes");
    const auto cells = read_rows<unsigned int>(file, "cells");
    const auto stress_zz = read_rows<double>(file, "stress_zz_Pa");
    ASSERT_EQ(cells.size(), n_cells_per_side * n_cells_per_side);
    ASSERT_EQ(stress_zz.size(), nodes.size());
    const double scale = support::density * gravity;
    for (const auto &cell : cells)
      {
        double centre_z = 0.0;
        for (const unsigned int node : cell)
          centre_z += nodes[node][1] / cell.size();
        for (const unsigned int node : cell)
          EXPECT_NEAR(stress_zz[node][0], -scale * (1.0 - centre_z), 1e-6 * scale)
              << "node at z = " << nodes[node][1] << " of the cell with centre z = " << centre_z;
      }
  }

  // The vertices are current positions: minus the displacement they fall on
  // the reference lattice of spacing 1/8 (to float precision, 1e-6 m), while
  // the displacement itself is some 1e-2 m.
  {
    const HDF5::File file((directory / "solution_0001.h5").string(), HDF5::File::FileAccessMode::open);
    const auto nodes = read_rows<double>(file, "nodes");
    const auto displacement = read_rows<double>(file, "displacement_m");
    ASSERT_EQ(displacement.size(), nodes.size());
    double largest_displacement = 0.0;
    for (unsigned int i = 0; i < nodes.size(); ++i)
      for (unsigned int d = 0; d < 2; ++d)
        {
          const double reference = (nodes[i][d] - displacement[i][d]) * n_cells_per_side;
          EXPECT_NEAR(reference, std::round(reference), 1e-6 * n_cells_per_side);
          largest_displacement = std::max(largest_displacement, std::abs(displacement[i][d]));
        }
    EXPECT_GT(largest_displacement, 1e-3);
  }
}
