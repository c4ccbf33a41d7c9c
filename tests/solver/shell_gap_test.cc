// The gap between the shell and the soil beside it
// (penetrator::solver::measure_shell_gap), on 1 or 2 ranks.
//
// Oracle: a known cavity. An annulus of soil a <= r <= b, -H <= z <= 0 is
// given one step of the velocity field whose displacement is
// u_r = s z (b - r) / (b - a): bilinear, so every cell edge stays straight
// and the cavity's wall becomes the line r = a + s z exactly, with the soil
// behind it further out. Against a shell of radius R the gap at depth d
// below the surface is a - s d - R. Tolerance 1e-12 m: positions are a
// reference position plus a displacement, each rounded once. In 3D a
// cylindrical shell's wall vertices lie on r = a, which the axial edges
// carry to every station. On 2 ranks the wall's cells are split between the
// ranks, so the reduction is tested as well.

#include "solver/explicit_dynamics.h"
#include "solver/shell_gap.h"
#include "tests/solver/solver_test_support.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  namespace support = penetrator::solver::testing;

  constexpr double tolerance = 1e-12;
  constexpr double wall_radius = 0.020;  // a, m
  constexpr double outer_radius = 0.100; // b, m
  constexpr double height = 0.060;       // H, m
  constexpr double shell_radius = 0.0175;
  constexpr double spacing = 0.001;
} // namespace

TEST(ShellGap, FollowsAKnownConicalCavityWall)
{
  parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 12U}, Point<2>(wall_radius, -height),
                                            Point<2>(outer_radius, 0.0));
  penetrator::solver::ExplicitDynamics<2> engine(mesh, support::undamped_parameters(),
                                                 support::elastic_soil());
  const double slope = -0.05; // the wall leans out by 5 % of the depth
  const double dt = engine.stable_time_step();
  engine.set_velocity([&](const Point<2> &x) {
    Tensor<1, 2> v;
    v[0] = slope * x[1] * (outer_radius - x[0]) / (outer_radius - wall_radius) / dt;
    return v;
  });
  engine.advance(dt);

  const double shoulder = -0.050;
  const std::vector<penetrator::solver::ShellGapStation> gaps =
      penetrator::solver::measure_shell_gap(engine, shoulder, shell_radius, spacing, MPI_COMM_WORLD);
  ASSERT_EQ(gaps.size(), 51u); // from the shoulder at 50 mm up to the surface, every 1 mm
  for (unsigned int k = 0; k < gaps.size(); ++k)
    {
      const double depth = -(shoulder + k * spacing);
      EXPECT_NEAR(gaps[k].depth_below_surface_m, depth, tolerance);
      EXPECT_NEAR(gaps[k].height_above_shoulder_m, k * spacing, tolerance);
      EXPECT_NEAR(gaps[k].gap_m, wall_radius - slope * depth - shell_radius, tolerance)
          << "at depth " << depth;
    }
}

TEST(ShellGap, NoStationsWhileTheShoulderIsAboveTheSurface)
{
  parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(mesh, {4U, 6U}, Point<2>(wall_radius, -height),
                                            Point<2>(outer_radius, 0.0));
  penetrator::solver::ExplicitDynamics<2> engine(mesh, support::undamped_parameters(),
                                                 support::elastic_soil());
  EXPECT_TRUE(
      penetrator::solver::measure_shell_gap(engine, 0.004, shell_radius, spacing, MPI_COMM_WORLD).empty());
}

TEST(ShellGap, ReadsTheWallOfACylindricalCavityIn3D)
{
  parallel::distributed::Triangulation<3> mesh(MPI_COMM_WORLD);
  GridGenerator::cylinder_shell(mesh, height, wall_radius, outer_radius, 8, 6);
  GridTools::shift(Tensor<1, 3>({0.0, 0.0, -height}), mesh);
  penetrator::solver::ExplicitDynamics<3> engine(mesh, support::undamped_parameters(),
                                                 support::elastic_soil());
  const std::vector<penetrator::solver::ShellGapStation> gaps =
      penetrator::solver::measure_shell_gap(engine, -0.030, shell_radius, spacing, MPI_COMM_WORLD);
  ASSERT_EQ(gaps.size(), 31u);
  for (const penetrator::solver::ShellGapStation &station : gaps)
    EXPECT_NEAR(station.gap_m, wall_radius - shell_radius, tolerance)
        << "at depth " << station.depth_below_surface_m;
}
