#include "geometry/mesh_quality.h"
#include "geometry/soil_mesh.h"
#include "tests/geometry/coarse_soil_mesh_sizes.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_tools.h>
#include <gtest/gtest.h>

namespace
{
  using namespace penetrator::geometry;

  using test_support::coarse_soil_mesh_sizes;

  // Generated on rank 0, broadcast, and imported into a p4est triangulation
  // on two ranks. Oracles: the rectangle's area (round-off), the cell count
  // and quality equal to a serial import of the same mesh, and cells shared
  // out to more than one rank.
  TEST(DistributedSoilMesh, RootGeneratedMeshIsImportedIdenticallyOnEveryRank)
  {
    const MPI_Comm communicator = MPI_COMM_WORLD;
    const SoilDomain domain;
    const SoilMesh<2> mesh = generate_on_root_and_broadcast<2>(
        [&] { return mesh_axisymmetric_soil(domain, coarse_soil_mesh_sizes(), 0.0175); }, communicator);

    dealii::parallel::distributed::Triangulation<2> distributed(communicator);
    create_triangulation(mesh, distributed);
    const double area = dealii::GridTools::volume(distributed);
    EXPECT_NEAR(area, (domain.outer_radius - domain.guide_rod_radius) * domain.depth, 1e-12);

    dealii::Triangulation<2> serial;
    create_triangulation(mesh, serial);
    const MeshQuality parallel_quality = compute_mesh_quality(distributed);
    const MeshQuality serial_quality = compute_mesh_quality(serial);
    EXPECT_EQ(parallel_quality.n_cells, serial.n_active_cells());
    EXPECT_DOUBLE_EQ(parallel_quality.min_scaled_jacobian, serial_quality.min_scaled_jacobian);
    EXPECT_NEAR(parallel_quality.mean_scaled_jacobian, serial_quality.mean_scaled_jacobian, 1e-12);
    EXPECT_LT(distributed.n_locally_owned_active_cells(), serial.n_active_cells());
  }

  // A user error on rank 0 reaches every rank as the same exception, so no
  // rank waits forever in the broadcast.
  TEST(DistributedSoilMesh, ErrorOnTheRootIsRethrownOnEveryRank)
  {
    SoilDomain domain;
    domain.guide_rod_radius = 0.02;
    EXPECT_THROW(
        generate_on_root_and_broadcast<2>(
            [&] { return mesh_axisymmetric_soil(domain, coarse_soil_mesh_sizes(), 0.0175); }, MPI_COMM_WORLD),
        std::invalid_argument);
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
