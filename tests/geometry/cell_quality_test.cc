// The shape quality of one cell from its vertex positions
// (geometry::compute_cell_quality), the measure both the triangulation's and
// the engine's current-configuration quality use.
//
// Oracle: analytic values for affine images of the unit square and cube. A
// cell x = F X of edges a, b (, c) along the reference axes, with F a shear
// gamma and a stretch, is a parallelogram (parallelepiped) whose corners all
// have the same scaled Jacobian det(F e_i) / prod |F e_i|; with e.g.
// F = [[lambda, gamma], [0, 1]] that is 1 / sqrt(1 + gamma^2), and the
// aspect ratio is the ratio of the longest to the shortest |F e_i| edge
// length. Tolerance 1e-14: a few roundings of the same arithmetic.

#include "geometry/mesh_quality.h"

#include <array>
#include <cmath>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using dealii::Point;
  using penetrator::geometry::CellQuality;
  using penetrator::geometry::compute_cell_quality;

  template <int dim, std::size_t n>
  CellQuality quality_of(const std::array<Point<dim>, n> &vertices)
  {
    return compute_cell_quality<dim>(dealii::ArrayView<const Point<dim>>(vertices.data(), vertices.size()));
  }

  constexpr double tolerance = 1e-14;
} // namespace

TEST(CellQuality, RectangleHasUnitScaledJacobianAndItsSideRatio)
{
  // deal.II's vertex order: lexicographic, x fastest.
  const std::array<Point<2>, 4> rectangle = {
      {Point<2>(1, 2), Point<2>(4, 2), Point<2>(1, 2.5), Point<2>(4, 2.5)}};
  const CellQuality q = quality_of(rectangle);
  EXPECT_NEAR(q.scaled_jacobian, 1.0, tolerance);
  EXPECT_NEAR(q.aspect_ratio, 3.0 / 0.5, tolerance);
}

TEST(CellQuality, ShearedAndStretchedSquareHasTheAnalyticValues)
{
  const double gamma = 0.75, lambda = 2.5, a = 0.2;
  // x = F X with F = [[lambda, gamma], [0, 1]] on the square of side a at (1, -1).
  const auto map = [&](const double X, const double Y) {
    return Point<2>(1.0 + lambda * X + gamma * Y, -1.0 + Y);
  };
  const std::array<Point<2>, 4> cell = {{map(0, 0), map(a, 0), map(0, a), map(a, a)}};
  const CellQuality q = quality_of(cell);
  EXPECT_NEAR(q.scaled_jacobian, 1.0 / std::sqrt(1.0 + gamma * gamma), tolerance);
  EXPECT_NEAR(q.aspect_ratio, lambda / std::sqrt(1.0 + gamma * gamma), tolerance);
}

TEST(CellQuality, TheWorstCornerOfATrapezoidCounts)
{
  // Corners of 90, 90, 45 and 135 degrees: sin 45 deg = sin 135 deg.
  const std::array<Point<2>, 4> trapezoid = {
      {Point<2>(0, 0), Point<2>(2, 0), Point<2>(0, 1), Point<2>(1, 1)}};
  const CellQuality q = quality_of(trapezoid);
  EXPECT_NEAR(q.scaled_jacobian, std::sqrt(0.5), tolerance);
  EXPECT_NEAR(q.aspect_ratio, 2.0, tolerance);
}

TEST(CellQuality, AnInvertedCellIsNegative)
{
  // The square with two vertices swapped across: x -> -x, orientation reversed.
  const std::array<Point<2>, 4> mirrored = {{Point<2>(1, 0), Point<2>(0, 0), Point<2>(1, 1), Point<2>(0, 1)}};
  EXPECT_NEAR(quality_of(mirrored).scaled_jacobian, -1.0, tolerance);
}

TEST(CellQuality, ShearedBoxHasTheAnalyticValues)
{
  // x = X + gamma Z, edges a, b, c: det F = 1, |F e_z| = c sqrt(1 + gamma^2).
  const double gamma = 0.5, a = 1.0, b = 2.0, c = 0.5;
  std::array<Point<3>, 8> box;
  for (unsigned int v = 0; v < 8; ++v)
    {
      const double X = (v & 1) ? a : 0.0, Y = (v & 2) ? b : 0.0, Z = (v & 4) ? c : 0.0;
      box[v] = Point<3>(X + gamma * Z, Y, Z);
    }
  const CellQuality q = quality_of(box);
  EXPECT_NEAR(q.scaled_jacobian, 1.0 / std::sqrt(1.0 + gamma * gamma), tolerance);
  EXPECT_NEAR(q.aspect_ratio, b / (c * std::sqrt(1.0 + gamma * gamma)), tolerance);
}

TEST(CellQuality, TheTriangulationMeasureIsTheCellMeasure)
{
  // compute_mesh_quality of a sheared mesh of equal cells: every cell has the
  // analytic value, so min = mean, max = mean.
  const double gamma = 0.4;
  dealii::Triangulation<2> mesh;
  dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {4U, 2U}, Point<2>(0, 0), Point<2>(2, 1));
  dealii::GridTools::transform([&](const Point<2> &p) { return Point<2>(p[0] + gamma * p[1], p[1]); }, mesh);
  const auto quality = penetrator::geometry::compute_mesh_quality(mesh);
  EXPECT_EQ(quality.n_cells, 8u);
  EXPECT_NEAR(quality.min_scaled_jacobian, 1.0 / std::sqrt(1.0 + gamma * gamma), tolerance);
  EXPECT_NEAR(quality.mean_scaled_jacobian, 1.0 / std::sqrt(1.0 + gamma * gamma), tolerance);
  // Square cells of side 0.5: edges 0.5 and 0.5 sqrt(1 + gamma^2).
  EXPECT_NEAR(quality.max_aspect_ratio, std::sqrt(1.0 + gamma * gamma), tolerance);
}
