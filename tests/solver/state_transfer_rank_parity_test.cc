// The remesh's state transfer gives the same fields, bit for bit, on one
// rank and on two (solver/state_transfer.h): the nodal sums are fixed-point
// (OrderIndependentSum), the totals too (order_independent_total), and a
// new point on a face of two ranks' cells takes the largest value, not a
// mean in the order the ranks answer. Oracle: the same transfer on a serial
// mesh (MPI_COMM_SELF) on every rank; every transferred stress, plastic
// strain, point mass and vertex velocity must be equal, not close. The
// comparison is shown to fail when one value differs by one unit in the
// last place.

#include "materials/mohr_coulomb.h"
#include "solver/explicit_dynamics.h"
#include "solver/state_transfer.h"
#include "tests/solver/solver_test_support.h"
#include "tests/solver/state_transfer_test_support.h"

#include <array>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <utility>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
  using penetrator::materials::MaterialPointState;
  using penetrator::materials::MohrCoulomb;
  using penetrator::materials::MohrCoulombParameters;

  using Key = std::pair<double, double>;
  /// Six stress components, two plastic strains and the point's mass (kg), or two velocity components.
  using PointRecord = std::array<double, 9>;
  using VertexRecord = std::array<double, 2>;

  Key key(const Point<2> &x)
  {
    return {x[0], x[1]};
  }

  /// A yielded state varying in every component, returned onto the surface where it lies outside.
  MaterialPointState varied_state(const MohrCoulomb &material, const Point<2> &x)
  {
    const double p = 2e3 + 2e5 * -x[1];
    MaterialPointState state;
    state.stress[0][0] = -p * (1.0 + 2.0 * std::sin(40.0 * x[0]));
    state.stress[1][1] = -p * (1.0 + std::cos(30.0 * x[1]));
    state.stress[2][2] = -0.8 * p;
    state.stress[0][1] = 0.7 * p * std::sin(50.0 * x[0] * x[1] + 1.0);
    state.equivalent_plastic_strain = 0.01 * (1.0 + std::sin(60.0 * x[0]));
    state.plastic_volumetric_strain = 0.002 * std::cos(45.0 * x[1]);
    material.return_to_yield_surface(state);
    return state;
  }

  struct Transferred
  {
    std::map<Key, PointRecord> points;
    std::map<Key, VertexRecord> vertices;
    StateTransferReport report;
  };

  /// The transfer on `communicator`, each rank's new points and vertices by their positions.
  Transferred transfer_on(const MPI_Comm communicator)
  {
    const ExplicitDynamicsParameters parameters = support::undamped_parameters();
    const MohrCoulombParameters soil;
    const MohrCoulomb material(soil);
    parallel::distributed::Triangulation<2> old_mesh(communicator), new_mesh(communicator);
    support::warped_rectangle(old_mesh, 16, 16, 0.3);
    support::warped_rectangle(new_mesh, 21, 13, -0.25);
    ExplicitDynamics<2> source(old_mesh, parameters, soil), old_engine(old_mesh, parameters, soil);
    support::start_with_point_densities(
        old_engine, source, [&](const Point<2> &x) { return varied_state(material, x); },
        [](const Point<2> &x) { return 1600.0 + 300.0 * std::sin(70.0 * x[0] + 20.0 * x[1]); },
        [](const Point<2> &x) {
          return Tensor<1, 2>({0.1 * std::sin(30.0 * x[1]), -0.2 * std::cos(20.0 * x[0])});
        });
    ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
    Transferred result;
    result.report = transfer_state(old_engine, old_mesh, new_engine, soil, communicator);
    new_engine.for_each_cell_state([&](const ExplicitDynamics<2>::CellState &cell) {
      for (unsigned int q = 0; q < cell.states.size(); ++q)
        {
          const SymmetricTensor<2, 3> &s = cell.states[q].stress;
          result.points[key(cell.point_positions[q])] = {s[0][0],
                                                         s[1][1],
                                                         s[2][2],
                                                         s[0][1],
                                                         s[0][2],
                                                         s[1][2],
                                                         cell.states[q].equivalent_plastic_strain,
                                                         cell.states[q].plastic_volumetric_strain,
                                                         cell.masses[q]};
        }
      for (unsigned int v = 0; v < cell.vertices.size(); ++v)
        result.vertices[key(cell.vertices[v])] = {cell.vertex_velocities[v][0], cell.vertex_velocities[v][1]};
    });
    return result;
  }

  /// Values of `distributed` (this rank's) that differ from, or are missing in, `serial`, summed over the
  /// ranks.
  template <typename Record>
  unsigned long long differences(const std::map<Key, Record> &distributed,
                                 const std::map<Key, Record> &serial)
  {
    unsigned long long n = 0;
    for (const auto &[position, values] : distributed)
      {
        const auto found = serial.find(position);
        if (found == serial.end())
          {
            n += values.size();
            continue;
          }
        for (std::size_t k = 0; k < values.size(); ++k)
          n += values[k] != found->second[k];
      }
    return Utilities::MPI::sum(n, MPI_COMM_WORLD);
  }
} // namespace

TEST(StateTransferRankParity, OneAndTwoRanksTransferTheSameBits)
{
  ASSERT_EQ(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 2U) << "run on two ranks (ctest does)";
  const Transferred serial = transfer_on(MPI_COMM_SELF);
  const Transferred distributed = transfer_on(MPI_COMM_WORLD);
  ASSERT_LT(distributed.points.size(), serial.points.size()) << "the two-rank mesh must be split";
  EXPECT_EQ(Utilities::MPI::sum(distributed.points.size(), MPI_COMM_WORLD), serial.points.size());

  EXPECT_EQ(differences(distributed.points, serial.points), 0ULL);
  EXPECT_EQ(differences(distributed.vertices, serial.vertices), 0ULL);
  EXPECT_EQ(distributed.report.old_mass, serial.report.old_mass);
  EXPECT_EQ(distributed.report.projected_mass, serial.report.projected_mass);
  EXPECT_EQ(distributed.report.returned_energy, serial.report.returned_energy);
  EXPECT_EQ(distributed.report.points_returned, serial.report.points_returned);
  // The old state has stresses outside the surface only where varied_state
  // returned them; the transfer's own returns are round-off mends.
  std::cout << distributed.report.points_returned << " points returned" << std::endl;

  // The comparison can fail: one stress component one unit in the last place off, on rank 0.
  Transferred planted = distributed;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      double &value = planted.points.begin()->second[0];
      value = std::nextafter(value, std::numeric_limits<double>::infinity());
    }
  EXPECT_EQ(differences(planted.points, serial.points), 1ULL);
}
