// The quality of the engine's mesh in its current configuration
// (penetrator::solver::compute_current_mesh_quality), on 1 or 2 ranks.
//
// Oracle: analytic. An engine at rest without gravity or stress is given the
// velocity field v(x) = L (x - x0); with no force anywhere its first step
// moves every node by dt v, a homogeneous deformation x = F X with
// F = I + dt L. With F = [[lambda, gamma], [0, 1]] (2D, r-z, the mesh
// away from the axis so that no node is held at r = 0) every square cell
// becomes the same parallelogram: scaled Jacobian 1 / sqrt(1 + gamma^2),
// aspect ratio max(lambda, sqrt(1 + gamma^2)) / min(...). In 3D the shear of
// x by z. Tolerance 1e-12: positions are the sum of a reference position
// and a displacement, rounded once each. The triangulation's own measure is
// the reference mesh's and must not change (the reason for this function).

#include "geometry/mesh_quality.h"
#include "solver/current_mesh_quality.h"
#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  namespace support = penetrator::solver::testing;

  constexpr double tolerance = 1e-12;
} // namespace

TEST(CurrentMeshQuality, FollowsAHomogeneousShearAndStretchInTheAxisymmetricEngine)
{
  parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
  // Square cells of 0.1 m, from r = 1 m: off the axis.
  GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 6U}, Point<2>(1.0, -0.6), Point<2>(1.8, 0.0));
  penetrator::solver::ExplicitDynamics<2> engine(mesh, support::undamped_parameters(),
                                                 support::elastic_soil());

  const penetrator::geometry::MeshQuality reference =
      penetrator::solver::compute_current_mesh_quality(engine, MPI_COMM_WORLD);
  EXPECT_EQ(reference.n_cells, 48u);
  EXPECT_NEAR(reference.min_scaled_jacobian, 1.0, tolerance);
  EXPECT_NEAR(reference.max_aspect_ratio, 1.0, tolerance);

  const double lambda = 1.6, gamma = 0.5;
  const double dt = engine.stable_time_step();
  const Point<2> x0(1.0, -0.6);
  engine.set_velocity([&](const Point<2> &x) {
    const Tensor<1, 2> d = x - x0;
    Tensor<1, 2> v;
    v[0] = ((lambda - 1.0) * d[0] + gamma * d[1]) / dt;
    return v;
  });
  engine.advance(dt);

  const penetrator::geometry::MeshQuality current =
      penetrator::solver::compute_current_mesh_quality(engine, MPI_COMM_WORLD);
  const double sheared_edge = std::sqrt(1.0 + gamma * gamma);
  EXPECT_EQ(current.n_cells, 48u);
  EXPECT_NEAR(current.min_scaled_jacobian, 1.0 / sheared_edge, tolerance);
  EXPECT_NEAR(current.mean_scaled_jacobian, 1.0 / sheared_edge, tolerance);
  EXPECT_NEAR(current.max_aspect_ratio, lambda / sheared_edge, tolerance);
  EXPECT_NEAR(current.mean_aspect_ratio, lambda / sheared_edge, tolerance);
  // The triangulation still holds the reference mesh.
  EXPECT_NEAR(penetrator::geometry::compute_mesh_quality(mesh).min_scaled_jacobian, 1.0, tolerance);
}

TEST(CurrentMeshQuality, FollowsAHomogeneousShearIn3D)
{
  parallel::distributed::Triangulation<3> mesh(MPI_COMM_WORLD);
  // Cells 0.1 x 0.2 x 0.1 m.
  GridGenerator::subdivided_hyper_rectangle(mesh, {4U, 2U, 4U}, Point<3>(0.0, 0.0, -0.4),
                                            Point<3>(0.4, 0.4, 0.0));
  penetrator::solver::ExplicitDynamics<3> engine(mesh, support::undamped_parameters(),
                                                 support::elastic_soil());
  const double gamma = 0.75;
  const double dt = engine.stable_time_step();
  engine.set_velocity([&](const Point<3> &x) {
    Tensor<1, 3> v;
    v[0] = gamma * x[2] / dt;
    return v;
  });
  engine.advance(dt);

  const penetrator::geometry::MeshQuality current =
      penetrator::solver::compute_current_mesh_quality(engine, MPI_COMM_WORLD);
  EXPECT_EQ(current.n_cells, 32u);
  EXPECT_NEAR(current.min_scaled_jacobian, 1.0 / std::sqrt(1.0 + gamma * gamma), tolerance);
  // Edges 0.1, 0.2 and 0.1 sqrt(1 + gamma^2) = 0.125.
  EXPECT_NEAR(current.max_aspect_ratio, 0.2 / 0.1, tolerance);
}
