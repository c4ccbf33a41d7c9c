// The penetrator's surface series (solver/penetrator_surface_output.h) on two
// ranks. Oracles: the input mesh itself, moved along the axis by the tip
// height, read back from the .vtu; the .pvd listing every frame with the
// caller's time value; rank 0 the only writer, every file complete (no
// temporary left behind). Positions are written with 17 significant digits,
// so they must round-trip to 1e-15 relative.

#include "solver/penetrator_surface_output.h"

#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;

  std::string read(const std::filesystem::path &path)
  {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  /// The numbers of the DataArray named by `marker` (Name="..."), or of the first one after it, in an ASCII
  /// .vtu.
  std::vector<double> numbers_after(const std::string &vtu, const std::string &marker)
  {
    auto at = vtu.find(marker);
    if (marker.rfind("Name=", 0) != 0)
      at = vtu.find("<DataArray", at);
    const auto start = vtu.find('>', at) + 1;
    std::istringstream values(vtu.substr(start, vtu.find("</DataArray>", start) - start));
    std::vector<double> numbers;
    for (double value; values >> value;)
      numbers.push_back(value);
    return numbers;
  }

  std::filesystem::path fresh_directory(const std::string &name)
  {
    const std::filesystem::path directory = std::filesystem::temp_directory_path() / name;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::filesystem::remove_all(directory);
        std::filesystem::create_directories(directory);
      }
    MPI_Barrier(MPI_COMM_WORLD);
    return directory;
  }

  /// A cone of height 0.03 m and radius 0.01 m with its tip at the origin, as a meridian.
  geometry::PenetratorBoundaryMesh<2> cone_meridian()
  {
    geometry::PenetratorBoundaryMesh<2> mesh;
    mesh.vertices = {Point<2>(0.0, 0.0), Point<2>(0.01, 0.03), Point<2>(0.0, 0.03)};
    mesh.elements = {{{0, 1}}, {{1, 2}}};
    mesh.element_parts = {geometry::PenetratorPart::nose, geometry::PenetratorPart::top};
    return mesh;
  }

  /// A tetrahedron standing on its tip at the origin.
  geometry::PenetratorBoundaryMesh<3> tetrahedron()
  {
    geometry::PenetratorBoundaryMesh<3> mesh;
    mesh.vertices = {Point<3>(0.0, 0.0, 0.0), Point<3>(0.01, 0.0, 0.02), Point<3>(-0.005, 0.008, 0.02),
                     Point<3>(-0.005, -0.008, 0.02)};
    mesh.elements = {{{0, 1, 2}}, {{0, 2, 3}}, {{0, 3, 1}}, {{1, 3, 2}}};
    mesh.element_parts = {geometry::PenetratorPart::nose, geometry::PenetratorPart::nose,
                          geometry::PenetratorPart::nose, geometry::PenetratorPart::top};
    return mesh;
  }
} // namespace

TEST(PenetratorSurfaceOutput, MeridianAtTheTipHeightOfEachFrame)
{
  const std::filesystem::path directory = fresh_directory("penetrator_surface_output_2d");
  const geometry::PenetratorBoundaryMesh<2> meridian = cone_meridian();
  solver::PenetratorSurfaceOutput<2> output(meridian, MPI_COMM_WORLD);
  output.write(directory.string(), "penetrator", 0, 1.0, -0.0125);
  output.write(directory.string(), "penetrator", 1, 2.5, -0.25);
  MPI_Barrier(MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return;

  const std::string series = read(directory / "penetrator.pvd");
  EXPECT_NE(series.find("timestep=\"1\" group=\"\" part=\"0\" file=\"penetrator_0000.vtu\""),
            std::string::npos)
      << series;
  EXPECT_NE(series.find("timestep=\"2.5\" group=\"\" part=\"0\" file=\"penetrator_0001.vtu\""),
            std::string::npos)
      << series;

  const std::string frame = read(directory / "penetrator_0001.vtu");
  EXPECT_NE(frame.find("NumberOfPoints=\"3\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_EQ(numbers_after(frame, "Name=\"tip_height_m\""), std::vector<double>{-0.25});
  EXPECT_EQ(numbers_after(frame, "Name=\"TimeValue\""), std::vector<double>{2.5});
  const std::vector<double> points = numbers_after(frame, "<Points>");
  ASSERT_EQ(points.size(), 9U);
  for (unsigned int v = 0; v < 3; ++v)
    {
      EXPECT_NEAR(points[3 * v], meridian.vertices[v][0], 1e-17) << "r";
      EXPECT_NEAR(points[3 * v + 1], meridian.vertices[v][1] - 0.25, 1e-16) << "z moved by the tip height";
      EXPECT_EQ(points[3 * v + 2], 0.0) << "the meridian lies in the x-y plane";
    }
  EXPECT_EQ(numbers_after(frame, "Name=\"connectivity\""), (std::vector<double>{0, 1, 1, 2}));
  EXPECT_EQ(numbers_after(frame, "Name=\"offsets\""), (std::vector<double>{2, 4}));
  EXPECT_EQ(numbers_after(frame, "Name=\"types\""), (std::vector<double>{3, 3})) << "VTK_LINE";
  EXPECT_EQ(numbers_after(frame, "Name=\"part\""), (std::vector<double>{0, 2}));

  for (const auto &entry : std::filesystem::directory_iterator(directory))
    EXPECT_TRUE(entry.path().extension() == ".vtu" || entry.path().extension() == ".pvd")
        << "left behind: " << entry.path();
}

TEST(PenetratorSurfaceOutput, TrianglesIn3D)
{
  const std::filesystem::path directory = fresh_directory("penetrator_surface_output_3d");
  const geometry::PenetratorBoundaryMesh<3> surface = tetrahedron();
  solver::PenetratorSurfaceOutput<3> output(surface, MPI_COMM_WORLD);
  output.write(directory.string(), "penetrator", 7, 7.0, 0.5);
  MPI_Barrier(MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return;
  const std::string frame = read(directory / "penetrator_0007.vtu");
  const std::vector<double> points = numbers_after(frame, "<Points>");
  ASSERT_EQ(points.size(), 12U);
  for (unsigned int v = 0; v < 4; ++v)
    for (unsigned int d = 0; d < 3; ++d)
      EXPECT_NEAR(points[3 * v + d], surface.vertices[v][d] + (d == 2 ? 0.5 : 0.0), 1e-15);
  EXPECT_EQ(numbers_after(frame, "Name=\"offsets\""), (std::vector<double>{3, 6, 9, 12}));
  EXPECT_EQ(numbers_after(frame, "Name=\"types\""), (std::vector<double>{5, 5, 5, 5})) << "VTK_TRIANGLE";
  EXPECT_EQ(numbers_after(frame, "Name=\"connectivity\"").size(), 12U);
}
