// The solver's plastic-zone measure (solver/plastic_zone.h) on two ranks.
// Oracles: the analytic volume, radius and depth of a plastic region made of
// whole cells (a cylinder and a ring of revolution in the axisymmetric case, a
// box in 3D); a rigid translation of the soil, which moves the zone's depth
// below a fixed tip by the translation and leaves its size alone; the
// definition by cell means, checked on a cell with half its points plastic.
// Tolerances: the Gauss rule integrates 2 pi r det J exactly on these
// rectangles, so the volumes agree to round-off (1e-12 relative).

#include "solver/explicit_dynamics.h"
#include "solver/plastic_zone.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using penetrator::materials::MaterialPointState;
  namespace support = penetrator::solver::testing;

  constexpr double cell_size = 0.05; // m
  constexpr double round_off = 1e-12;

  /// A state with the given plastic strain and no stress.
  MaterialPointState plastic(const double strain)
  {
    MaterialPointState state;
    state.equivalent_plastic_strain = strain;
    return state;
  }

  /// An axisymmetric block r in [0, 0.4] m, z in [-0.4, 0] m of 8 x 8 cells, on all ranks.
  struct AxisymmetricBlock
  {
    AxisymmetricBlock()
        : mesh(MPI_COMM_WORLD)
    {
      GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 8U}, Point<2>(0.0, -0.4), Point<2>(0.4, 0.0),
                                                true);
      engine = std::make_unique<solver::ExplicitDynamics<2>>(mesh, support::undamped_parameters(),
                                                             support::elastic_soil());
    }

    void set_plastic_strain(const std::function<double(const Point<2> &)> &strain)
    {
      engine->set_quadrature_point_states([&](const Point<2> &x) { return plastic(strain(x)); });
    }

    parallel::distributed::Triangulation<2> mesh;
    std::unique_ptr<solver::ExplicitDynamics<2>> engine;
  };
} // namespace

TEST(PlasticZone, CylinderOfRevolutionUnderTheTip)
{
  AxisymmetricBlock block;
  // Whole cells: 3 columns (r < 0.15 m) of 4 rows (z > -0.2 m).
  block.set_plastic_strain([](const Point<2> &x) { return x[0] < 0.15 && x[1] > -0.2 ? 0.3 : 0.0; });
  const double tip_height = -0.05;
  const solver::PlasticZone zone =
      solver::measure_plastic_zone(*block.engine, 0.1, tip_height, MPI_COMM_WORLD);
  EXPECT_EQ(zone.n_cells, 12U);
  EXPECT_NEAR(zone.depth_below_tip_m, 0.15, round_off);
  EXPECT_NEAR(zone.radius_m, 0.15, round_off);
  const double cylinder = M_PI * 0.15 * 0.15 * 0.2;
  EXPECT_NEAR(zone.volume_m3, cylinder, round_off * cylinder) << "the volume of revolution, not the area";

  const solver::PlasticZone none =
      solver::measure_plastic_zone(*block.engine, 0.5, tip_height, MPI_COMM_WORLD);
  EXPECT_EQ(none.n_cells, 0U);
  EXPECT_EQ(none.depth_below_tip_m, 0.0);
  EXPECT_EQ(none.radius_m, 0.0);
  EXPECT_EQ(none.volume_m3, 0.0);
}

TEST(PlasticZone, RingOfRevolutionAboveTheTip)
{
  AxisymmetricBlock block;
  // 0.1 m < r < 0.2 m, z > -0.1 m: the annulus volume pi (r2^2 - r1^2) h
  // tells the 2 pi r weight from a weight at the cell centroids' mean radius.
  block.set_plastic_strain(
      [](const Point<2> &x) { return x[0] > 0.1 && x[0] < 0.2 && x[1] > -0.1 ? 1.0 : 0.0; });
  const solver::PlasticZone zone = solver::measure_plastic_zone(*block.engine, 0.5, -0.3, MPI_COMM_WORLD);
  EXPECT_EQ(zone.n_cells, 4U);
  EXPECT_NEAR(zone.depth_below_tip_m, -0.2, round_off) << "negative: the zone lies above the tip";
  EXPECT_NEAR(zone.radius_m, 0.2, round_off);
  const double ring = M_PI * (0.2 * 0.2 - 0.1 * 0.1) * 0.1;
  EXPECT_NEAR(zone.volume_m3, ring, round_off * ring);
}

TEST(PlasticZone, CellsCountByTheMeanOfTheirPoints)
{
  AxisymmetricBlock block;
  // In the corner cell (r < 0.05 m, z > -0.05 m) only the points nearer the
  // axis are plastic: the cell mean is half their strain.
  block.set_plastic_strain(
      [](const Point<2> &x) { return x[1] > -cell_size && x[0] < 0.5 * cell_size ? 1.0 : 0.0; });
  EXPECT_EQ(solver::measure_plastic_zone(*block.engine, 0.49, 0.0, MPI_COMM_WORLD).n_cells, 1U);
  EXPECT_EQ(solver::measure_plastic_zone(*block.engine, 0.51, 0.0, MPI_COMM_WORLD).n_cells, 0U);
}

TEST(PlasticZone, FollowsTheSoilInItsCurrentConfiguration)
{
  AxisymmetricBlock block;
  block.set_plastic_strain([](const Point<2> &x) { return x[0] < 0.1 && x[1] > -0.1 ? 1.0 : 0.0; });
  const double speed = 2.0; // m/s, the whole unloaded block sinks rigidly
  block.engine->set_velocity([&](const Point<2> &) { return Tensor<1, 2>({0.0, -speed}); });
  const double tip_height = 0.0;
  const solver::PlasticZone before =
      solver::measure_plastic_zone(*block.engine, 0.5, tip_height, MPI_COMM_WORLD);
  for (unsigned int n = 0; n < 20; ++n)
    block.engine->advance();
  const double sunk = speed * block.engine->time();
  const solver::PlasticZone after =
      solver::measure_plastic_zone(*block.engine, 0.5, tip_height, MPI_COMM_WORLD);
  ASSERT_GT(sunk, 0.1 * cell_size);
  EXPECT_NEAR(after.depth_below_tip_m - before.depth_below_tip_m, sunk, 1e-9);
  EXPECT_NEAR(after.radius_m, before.radius_m, 1e-9);
  EXPECT_NEAR(after.volume_m3, before.volume_m3, 1e-9 * before.volume_m3);
}

TEST(PlasticZone, BoxIn3D)
{
  parallel::distributed::Triangulation<3> mesh(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 8U, 8U}, Point<3>(-0.2, -0.2, -0.4),
                                            Point<3>(0.2, 0.2, 0.0), true);
  solver::ExplicitDynamics<3> engine(mesh, support::undamped_parameters(), support::elastic_soil());
  engine.set_quadrature_point_states([](const Point<3> &x) {
    return plastic(std::abs(x[0]) < 0.1 && std::abs(x[1]) < 0.1 && x[2] > -0.2 ? 1.0 : 0.0);
  });
  const solver::PlasticZone zone = solver::measure_plastic_zone(engine, 0.5, -0.1, MPI_COMM_WORLD);
  EXPECT_EQ(zone.n_cells, 64U);
  EXPECT_NEAR(zone.depth_below_tip_m, 0.1, round_off);
  EXPECT_NEAR(zone.radius_m, std::sqrt(0.02), round_off) << "distance of the box's edge from the axis";
  EXPECT_NEAR(zone.volume_m3, 0.2 * 0.2 * 0.2, round_off);
}

TEST(PlasticZone, RefusesAThresholdThatCountsElasticCells)
{
  AxisymmetricBlock block;
  try
    {
      solver::measure_plastic_zone(*block.engine, 0.0, 0.0, MPI_COMM_WORLD);
      FAIL() << "a zero threshold was accepted";
    }
  catch (const std::invalid_argument &error)
    {
      EXPECT_NE(std::string(error.what()).find("threshold = 0"), std::string::npos) << error.what();
    }
}

TEST(PlasticZoneTable, RewritesTheWholeTableOnRankZero)
{
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "penetrator_plastic_zone_table.csv";
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::filesystem::remove(path);
  MPI_Barrier(MPI_COMM_WORLD);
  solver::PlasticZoneTable table(path.string(), MPI_COMM_WORLD);
  table.add(1.0, {0.125, 0.05, 1.5e-4, 3});
  table.add(2.5, {0.25, 0.0625, 3e-4, 7});
  MPI_Barrier(MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "blow,plastic_zone_depth_below_tip_m,plastic_zone_radius_m,plastic_zone_volume_m3\n"
                        "1,0.125,0.05,0.00015\n"
                        "2.5,0.25,0.0625,0.0003\n");
}
