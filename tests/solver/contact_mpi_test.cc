// The contact on two ranks: the body trajectory of a short nose impact must
// not depend on the partition.

#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace impact = penetrator::solver::testing::nose_impact;

  struct Trajectory
  {
    std::vector<double> tip_height, axial_force;
    ContactEnergies energies;
    /// Ranks on which some owned soil node touched the obstacle.
    unsigned int ranks_in_contact = 0;
  };

  Trajectory run(const Triangulation<2> &mesh, const MPI_Comm communicator)
  {
    impact::Setup setup(mesh, communicator, 4.0);
    ExplicitDynamics<2> &engine = setup.engine;
    PenetratorContact<2> &contact = setup.contact;
    bool touched_here = false;
    engine.set_nodal_force_callback([&](const double time, const std::vector<Point<2>> &positions,
                                        const std::vector<Tensor<1, 2>> &velocities,
                                        std::vector<Tensor<1, 2>> &forces) {
      contact.apply(time, positions, velocities, forces);
      for (const Tensor<1, 2> &force : forces)
        touched_here = touched_here || force.norm_square() > 0.0;
    });
    Trajectory trajectory;
    for (unsigned int n = 0; n < 300; ++n)
      {
        engine.advance();
        trajectory.tip_height.push_back(contact.tip_height());
        trajectory.axial_force.push_back(contact.axial_contact_force());
      }
    trajectory.energies = contact.energies();
    trajectory.ranks_in_contact = Utilities::MPI::sum(touched_here ? 1u : 0u, communicator);
    return trajectory;
  }
} // namespace

// Oracle: the one-rank run of the same case (the serial mesh on
// MPI_COMM_SELF). The partition changes only the order of the sums (the
// engine's shared-node forces, the contact's force on the body), so the two
// agree to round-off grown over 300 nonlinear steps (plastic soil, friction,
// contact entries): 1e-8 relative to the tip's travel and the largest force.
TEST(ContactMpi, TwoRanksReproduceOneRank)
{
  ASSERT_GT(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 1U) << "register this test with MPI_RANKS 2";
  const geometry::SoilMesh<2> soil_mesh =
      geometry::generate_on_root_and_broadcast<2>(impact::soil_mesh, MPI_COMM_WORLD);

  Triangulation<2> serial_mesh;
  geometry::create_triangulation(soil_mesh, serial_mesh);
  const Trajectory serial = run(serial_mesh, MPI_COMM_SELF);

  parallel::distributed::Triangulation<2> distributed_mesh(MPI_COMM_WORLD);
  geometry::create_triangulation(soil_mesh, distributed_mesh);
  const Trajectory distributed = run(distributed_mesh, MPI_COMM_WORLD);
  // Parity is cheap unless both ranks carry contact nodes.
  ASSERT_EQ(distributed.ranks_in_contact, Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD));

  const double travel = serial.tip_height.front() - serial.tip_height.back();
  double largest_force = 0.0;
  for (const double force : serial.axial_force)
    largest_force = std::max(largest_force, std::abs(force));
  ASSERT_GT(largest_force, 10.0);
  for (unsigned int n = 0; n < serial.tip_height.size(); ++n)
    {
      ASSERT_NEAR(distributed.tip_height[n], serial.tip_height[n], 1e-8 * travel) << "step " << n;
      ASSERT_NEAR(distributed.axial_force[n], serial.axial_force[n], 1e-8 * largest_force) << "step " << n;
    }
  const double input = serial.energies.body_kinetic_input;
  EXPECT_NEAR(distributed.energies.friction_dissipation, serial.energies.friction_dissipation, 1e-8 * input);
  EXPECT_NEAR(distributed.energies.work_on_soil, serial.energies.work_on_soil, 1e-8 * input);
  EXPECT_NEAR(distributed.energies.stored_penalty_energy, serial.energies.stored_penalty_energy,
              1e-8 * input);
}
