// One rank versus two ranks. Oracle: an independent run of the same problem
// on a serial mesh (MPI_COMM_SELF) on every rank. The distributed runs split
// the mesh (p4est, and a fully distributed mesh partitioned by METIS as a
// gmsh mesh would be), exchange ghost values and sum forces across ranks;
// they must reproduce the serial energies and displacements to round-off.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/grid/tria_description.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  struct RunResult
  {
    EnergyBalance energy;
    std::vector<Tensor<1, 2>> displacements;
  };

  void make_block(Triangulation<2> &mesh)
  {
    GridGenerator::subdivided_hyper_rectangle(mesh, {16U, 16U}, Point<2>(0.0, 0.0), Point<2>(2.0, 2.0), true);
  }

  /// Geostatic start, then a surface pulse strong enough to yield the reference regolith.
  RunResult run(const Triangulation<2> &mesh)
  {
    ExplicitDynamicsParameters parameters;
    parameters.density = support::density;
    parameters.gravity = 9.81;
    parameters.absorbing_boundary_ids = {support::boundary::outer, support::boundary::bottom};
    penetrator::materials::MohrCoulombParameters soil;
    ExplicitDynamics<2> engine(mesh, parameters, soil);
    engine.set_geostatic_stress(1.0 - std::sin(soil.friction_angle));
    engine.add_boundary_traction(support::boundary::top, [](const double t, const Point<2> &x) {
      const double s = std::sin(M_PI * std::min(t / 4e-3, 1.0));
      return Tensor<1, 2>({0.0, x[0] < 0.3 ? -2e5 * s * s : 0.0});
    });
    for (unsigned int n = 0; n < 200; ++n)
      engine.advance();

    RunResult result{engine.energy_balance(), {}};
    for (const Point<2> &p :
         {Point<2>(0.0, 2.0), Point<2>(0.25, 1.875), Point<2>(1.0, 1.0), Point<2>(1.875, 0.5)})
      result.displacements.push_back(engine.displacement_at(p));
    return result;
  }

  void expect_same(const RunResult &serial, const RunResult &distributed)
  {
    // Only the order of the force summation at shared nodes differs, so results
    // agree to round-off amplified over 200 (nonlinear) steps: 1e-9 relative.
    const auto close = [](const double a, const double b, const double scale) {
      return std::abs(a - b) <= 1e-9 * std::max(std::abs(scale), 1e-300);
    };
    const EnergyBalance &s = serial.energy, &d = distributed.energy;
    EXPECT_TRUE(close(s.kinetic, d.kinetic, s.kinetic)) << s.kinetic << " vs " << d.kinetic;
    EXPECT_TRUE(close(s.internal_work, d.internal_work, s.internal_work));
    EXPECT_TRUE(close(s.elastic_energy_change, d.elastic_energy_change, s.internal_work));
    EXPECT_TRUE(close(s.plastic_dissipation, d.plastic_dissipation, s.plastic_dissipation));
    EXPECT_TRUE(close(s.absorbed, d.absorbed, s.absorbed));
    EXPECT_TRUE(close(s.gravity_work, d.gravity_work, s.external_work));
    EXPECT_TRUE(close(s.external_work, d.external_work, s.external_work));
    double largest = 0.0;
    for (const auto &u : serial.displacements)
      largest = std::max(largest, u.norm());
    for (unsigned int k = 0; k < serial.displacements.size(); ++k)
      EXPECT_LE((serial.displacements[k] - distributed.displacements[k]).norm(), 1e-9 * largest)
          << "point " << k;
  }
} // namespace

TEST(MpiParity, TwoRanksReproduceOneRank)
{
  ASSERT_GT(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 1U) << "register this test with MPI_RANKS 2";

  Triangulation<2> serial_mesh;
  make_block(serial_mesh);
  const RunResult serial = run(serial_mesh);
  // The run must exercise plasticity and the dashpots, else parity is cheap.
  EXPECT_GT(serial.energy.plastic_dissipation, 0.0);
  EXPECT_GT(serial.energy.absorbed, 0.0);

  parallel::distributed::Triangulation<2> p4est_mesh(MPI_COMM_WORLD);
  make_block(p4est_mesh);
  EXPECT_LT(p4est_mesh.n_locally_owned_active_cells(), p4est_mesh.n_global_active_cells());
  expect_same(serial, run(p4est_mesh));

  Triangulation<2> partitioned(Triangulation<2>::limit_level_difference_at_vertices);
  make_block(partitioned);
  GridTools::partition_triangulation(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), partitioned);
  parallel::fullydistributed::Triangulation<2> fully_distributed_mesh(MPI_COMM_WORLD);
  fully_distributed_mesh.create_triangulation(
      TriangulationDescription::Utilities::create_description_from_triangulation(partitioned,
                                                                                 MPI_COMM_WORLD));
  EXPECT_LT(fully_distributed_mesh.n_locally_owned_active_cells(),
            fully_distributed_mesh.n_global_active_cells());
  expect_same(serial, run(fully_distributed_mesh));
}
