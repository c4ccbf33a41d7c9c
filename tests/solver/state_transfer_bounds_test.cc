// The remesh's state transfer keeps the soil as it was (solver/state_transfer.h),
// on two ranks: a yielded old state with a shear band (stresses on the
// Mohr–Coulomb surface next to stresses well inside it) and a density jump
// across the band, the fields a consistent L2 projection overshoots (it made
// a density of -114.7 kg/m^3 on the reference case).
// Oracles, from the transfer's convex combinations:
// - every transferred stress is admissible: the yield function is at most
//   round-off above zero at every new point;
// - every transferred density lies in the old points' range (up to the one
//   mass-correction factor), and so do the plastic strains;
// - the return onto the yield surface only mends round-off: the energy it
//   releases is negligible next to the stored energy.
// Each check is shown to fail on a planted overshoot: the transferred
// values with one point's stress or density scaled by 1.01.

#include "materials/mohr_coulomb.h"
#include "solver/explicit_dynamics.h"
#include "solver/state_transfer.h"
#include "tests/solver/solver_test_support.h"
#include "tests/solver/state_transfer_test_support.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
  using penetrator::materials::MaterialPointState;
  using penetrator::materials::MohrCoulomb;
  using penetrator::materials::MohrCoulombParameters;

  /// Whether x lies in the shear band, 24 mm wide, that dips outwards from r = 40 mm at the surface.
  bool in_band(const Point<2> &x)
  {
    return std::abs(x[0] - 0.04 - 0.3 * -x[1]) < 0.012;
  }

  /**
   * Compression growing with depth (2 kPa + 200 kPa/m); in the band a trial
   * stress far outside the yield surface, returned onto it by the model, so
   * that the old state is admissible with the band on the surface.
   */
  MaterialPointState yielded_state(const MohrCoulomb &material, const Point<2> &x)
  {
    const double p = 2e3 + 2e5 * -x[1];
    MaterialPointState state;
    state.stress[0][0] = -p;
    state.stress[1][1] = -p;
    state.stress[2][2] = -0.8 * p;
    if (in_band(x))
      {
        state.stress[0][0] -= 3.0 * p;
        state.stress[1][1] += 0.5 * p;
        state.stress[0][1] = 1.5 * p;
      }
    material.return_to_yield_surface(state);
    return state;
  }

  /// kg/m^3: the band loosened by its dilatancy, a 400 kg/m^3 jump.
  double band_density(const Point<2> &x)
  {
    return in_band(x) ? 1500.0 : 1900.0;
  }

  struct PointValues
  {
    std::vector<MaterialPointState> states;
    std::vector<double> densities; ///< kg/m^3
  };

  PointValues point_values(const ExplicitDynamics<2> &engine)
  {
    PointValues values;
    engine.for_each_cell_state([&](const ExplicitDynamics<2>::CellState &cell) {
      for (unsigned int q = 0; q < cell.states.size(); ++q)
        {
          values.states.push_back(cell.states[q]);
          values.densities.push_back(cell.masses[q] / cell.volumes[q]);
        }
    });
    return values;
  }

  /// The largest yield function over every rank's points, Pa (<= 0: all admissible).
  double largest_yield_function(const MohrCoulomb &material, const PointValues &values)
  {
    double largest = -std::numeric_limits<double>::max();
    for (const MaterialPointState &state : values.states)
      largest = std::max(largest, material.yield_function(state.stress));
    return Utilities::MPI::max(largest, MPI_COMM_WORLD);
  }

  /// How far, relative, the densities over `scale` leave [smallest, largest] on any rank (<= 0: inside).
  double largest_density_excess(const PointValues &values, const double scale, const double smallest,
                                const double largest)
  {
    double excess = -std::numeric_limits<double>::max();
    for (const double density : values.densities)
      excess = std::max({excess, density / scale / largest - 1.0, 1.0 - density / scale / smallest});
    return Utilities::MPI::max(excess, MPI_COMM_WORLD);
  }

  /// Index of this rank's point where `measure` is largest.
  template <typename Measure>
  std::size_t worst_point(const std::size_t n, const Measure &measure)
  {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (measure(i) > measure(worst))
        worst = i;
    return worst;
  }
} // namespace

TEST(StateTransferBounds, StressesStayAdmissibleAndDensitiesInTheOldRange)
{
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const MohrCoulombParameters
      soil; // the coarse case's regolith: c = 8 kPa, phi = 45 deg, cut-off at the apex
  const MohrCoulomb material(soil);
  parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
  support::warped_rectangle(old_mesh, 16, 16, 0.3);
  support::warped_rectangle(new_mesh, 21, 13, -0.25);
  ExplicitDynamics<2> source(old_mesh, parameters, soil), old_engine(old_mesh, parameters, soil);
  support::start_with_point_densities(
      old_engine, source, [&](const Point<2> &x) { return yielded_state(material, x); }, band_density,
      [](const Point<2> &) { return Tensor<1, 2>(); });
  const PointValues old_values = point_values(old_engine);
  ASSERT_LE(largest_yield_function(material, old_values), 1e-7) << "the old state must be admissible";
  double smallest_density = std::numeric_limits<double>::max(), largest_density = 0.0;
  double largest_plastic_strain = 0.0, stress_scale = 0.0;
  unsigned int on_surface = 0;
  for (std::size_t i = 0; i < old_values.states.size(); ++i)
    {
      smallest_density = std::min(smallest_density, old_values.densities[i]);
      largest_density = std::max(largest_density, old_values.densities[i]);
      largest_plastic_strain =
          std::max(largest_plastic_strain, old_values.states[i].equivalent_plastic_strain);
      stress_scale = std::max(stress_scale, old_values.states[i].stress.norm());
      on_surface += material.yield_function(old_values.states[i].stress) > -1e-6 * stress_scale;
    }
  smallest_density = Utilities::MPI::min(smallest_density, MPI_COMM_WORLD);
  largest_density = Utilities::MPI::max(largest_density, MPI_COMM_WORLD);
  largest_plastic_strain = Utilities::MPI::max(largest_plastic_strain, MPI_COMM_WORLD);
  stress_scale = Utilities::MPI::max(stress_scale, MPI_COMM_WORLD);
  ASSERT_GT(Utilities::MPI::sum(on_surface, MPI_COMM_WORLD), 100U) << "the band must be on the yield surface";
  ASSERT_GT(largest_plastic_strain, 0.0);

  ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
  const StateTransferReport report = transfer_state(old_engine, old_mesh, new_engine, soil, MPI_COMM_WORLD);
  PointValues new_values = point_values(new_engine);
  const double mass_correction = report.old_mass / report.projected_mass;

  // Tolerance of the yield check: the return map closes to round-off (1e-7
  // Pa at 1e5 Pa, mohr_coulomb_return_test), the fixed-point nodal sums
  // round at 2^-53 of the largest contribution; 1e-9 of the stress scale
  // (1e-4 Pa here) is far above both and 1e-5 of the planted excess (1 % of
  // the cohesion term, ~4e2 Pa).
  const double yield_tolerance = 1e-9 * stress_scale;
  EXPECT_LE(largest_yield_function(material, new_values), yield_tolerance);
  // Densities: the clipped convex combination times the one mass factor;
  // 1e-12 leaves the division masses / volumes its round-off.
  constexpr double density_tolerance = 1e-12;
  EXPECT_LE(largest_density_excess(new_values, mass_correction, smallest_density, largest_density),
            density_tolerance);
  double plastic_excess = 0.0;
  for (const MaterialPointState &state : new_values.states)
    plastic_excess = std::max({plastic_excess, -state.equivalent_plastic_strain,
                               state.equivalent_plastic_strain - largest_plastic_strain});
  EXPECT_LE(Utilities::MPI::max(plastic_excess, MPI_COMM_WORLD), 1e-12 * largest_plastic_strain);
  // Convex combinations of admissible stresses are admissible: the return
  // only mends round-off, so what it releases is nothing next to the stored energy.
  EXPECT_LE(std::abs(report.returned_energy), 1e-9 * report.old_stored_energy)
      << report.points_returned << " points returned";
  std::cout << "mass correction " << mass_correction - 1.0 << ", " << report.points_returned
            << " points returned releasing " << report.returned_energy << " J of " << report.old_stored_energy
            << " J stored" << std::endl;

  // The checks can fail: a stress 1 % beyond the transferred one at the
  // point nearest the surface, a density 1 % above the largest.
  PointValues planted = new_values;
  const std::size_t i = worst_point(planted.states.size(), [&](const std::size_t k) {
    return material.yield_function(planted.states[k].stress);
  });
  planted.states[i].stress *= 1.01;
  EXPECT_GT(largest_yield_function(material, planted), 1e3 * yield_tolerance);
  planted = new_values;
  const std::size_t j =
      worst_point(planted.densities.size(), [&](const std::size_t k) { return planted.densities[k]; });
  planted.densities[j] *= 1.01;
  EXPECT_GT(largest_density_excess(planted, mass_correction, smallest_density, largest_density),
            1e3 * density_tolerance);
}
