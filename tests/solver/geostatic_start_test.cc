// Geostatic start with gravity. Oracle: static equilibrium of the K0 state
// sigma_zz = -rho g (H - z), sigma_rr = sigma_thetatheta = K0 sigma_zz. The
// engine starts from it with dashpot boundaries carrying the matching support
// tractions, so nothing may move: the stresses must stay at the geostatic
// values to round-off over many steps.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double width = 2.0, height = 4.0, gravity = 9.81;

  struct Drift
  {
    double stress;    ///< largest |sigma - sigma_geostatic| over all quadrature points, over rho g H
    double held_load; ///< ExplicitDynamics::held_load_ratio()
  };

  /// The drift after `steps` steps.
  Drift stress_drift(const bool geostatic_start, const unsigned int steps, const bool mean_dilatation = false)
  {
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 16U}, Point<2>(0.0, 0.0), Point<2>(width, height),
                                              true);
    ExplicitDynamicsParameters parameters;
    parameters.density = support::density;
    parameters.gravity = gravity;
    parameters.absorbing_boundary_ids = {support::boundary::outer, support::boundary::bottom};
    parameters.mean_dilatation = mean_dilatation;
    // The defaults are the reference regolith of docs/design.md (c = 8 kPa, phi = 45 deg):
    // it yields for real, so the start must not disturb it.
    const penetrator::materials::MohrCoulombParameters soil;
    ExplicitDynamics<2> engine(mesh, parameters, soil);
    const double k0 = 1.0 - std::sin(soil.friction_angle);
    if (geostatic_start)
      engine.set_geostatic_stress(k0);
    for (unsigned int n = 0; n < steps; ++n)
      engine.advance();

    const double overburden = support::density * gravity * height;
    double drift = 0.0;
    engine.for_each_quadrature_point(
        [&](const Point<2> &x, const penetrator::materials::MaterialPointState &state) {
          SymmetricTensor<2, 3> expected;
          expected[1][1] = -support::density * gravity * (height - x[1]);
          expected[0][0] = expected[2][2] = k0 * expected[1][1];
          drift = std::max(drift, (state.stress - expected).norm() / overburden);
        });
    return {drift, engine.held_load_ratio()};
  }
} // namespace

TEST(GeostaticStart, StressesStayAtTheGeostaticState)
{
  // 2000 steps are ~ 30 P-wave transits of the domain: any imbalance would
  // have produced waves of the size of the overburden by then.
  const double drift = stress_drift(true, 2000).stress;
  std::printf("geostatic start: drift %.3e of the overburden\n", drift);
  // Issue bound 1e-6; the discrete equilibrium is exact (Gauss rule exact for
  // the linear stress field, gravity on the row-sum lumped mass), so only
  // round-off remains.
  EXPECT_LT(drift, 1e-6);
}

TEST(GeostaticStart, SwitchingGravityOnWithoutItIsDetected)
{
  // The discriminating power of the test above: starting stress-free, the same
  // run moves far from the geostatic state.
  const double drift = stress_drift(false, 200).stress;
  std::printf("stress-free start: drift %.3e of the overburden\n", drift);
  EXPECT_GT(drift, 1e-2);
}

// With mean dilatation the forces see each cell's mean pressure, so the
// linear geostatic pressure is out of balance at the nodes where the
// contributions of neighbouring cells do not cancel (the top and bottom rows).
// set_geostatic_stress() holds that imbalance as a constant load. Oracles:
// the start stays at the geostatic state to round-off, as without mean
// dilatation; and the held load is a correction, not the support of the
// soil's weight: it stays well below the nodal weight (measured 0.05 of the
// largest nodal weight on this mesh).
// A start without the geostatic stress would need the whole weight held
// (ratio 1), which the second bound refuses.
TEST(GeostaticStart, MeanDilatationStartIsHeldInEquilibrium)
{
  const Drift drift = stress_drift(true, 2000, true);
  std::printf("mean dilatation, geostatic start: drift %.3e of the overburden, held load %.3f of the "
              "largest nodal weight\n",
              drift.stress, drift.held_load);
  EXPECT_LT(drift.stress, 1e-6);
  EXPECT_GT(drift.held_load, 0.0);
  EXPECT_LT(drift.held_load, 0.2);
  EXPECT_EQ(stress_drift(true, 0, false).held_load, 0.0) << "no held load without mean dilatation";
}
