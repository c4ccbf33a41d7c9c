// Energy audit of a plastic run. Oracle: conservation of energy with the
// plastic work the Mohr-Coulomb update reports. A surface load on the
// geostatically stressed reference regolith yields it; the nodal work of the
// stresses must split into stored elastic energy and that plastic work, and
// the audit (kinetic + internal + absorbed = gravity + external) must close.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  struct Audit
  {
    EnergyBalance energy;
    double largest_unattributed; // |internal work - elastic change - plastic work| over the run, J
    double largest_residual;     // J
  };

  Audit run(const double cfl_safety_factor)
  {
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {32U, 32U}, Point<2>(0.0, 0.0), Point<2>(2.0, 2.0), true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.gravity = 9.81;
    parameters.cfl_safety_factor = cfl_safety_factor;
    parameters.absorbing_boundary_ids = {support::boundary::outer, support::boundary::bottom};
    const penetrator::materials::MohrCoulombParameters soil; // the reference regolith
    ExplicitDynamics<2> engine(mesh, parameters, soil);
    engine.set_geostatic_stress(1.0 - std::sin(soil.friction_angle));
    // 300 kPa on a disc of radius 0.2 m, raised over 10 ms: far beyond the bearing capacity.
    engine.add_boundary_traction(support::boundary::top, [](const double t, const Point<2> &x) {
      const double s = std::sin(0.5 * M_PI * std::min(t / 10e-3, 1.0));
      return Tensor<1, 2>({0.0, x[0] < 0.2 ? -3e5 * s * s : 0.0});
    });
    Audit audit{{}, 0.0, 0.0};
    while (engine.time() < 25e-3)
      {
        engine.advance();
        const EnergyBalance e = engine.energy_balance();
        audit.largest_unattributed =
            std::max(audit.largest_unattributed, std::abs(e.unattributed_internal_work()));
        audit.largest_residual = std::max(audit.largest_residual, std::abs(e.residual()));
      }
    audit.energy = engine.energy_balance();
    const EnergyBalance &e = audit.energy;
    std::printf(
        "CFL %.1f: input %.3e J, gravity %.3e J, plastic %.3e J, elastic change %.3e J, absorbed %.3e J, "
        "kinetic %.3e J; unattributed %.2e J, residual %.2e J\n",
        cfl_safety_factor, e.external_work, e.gravity_work, e.plastic_dissipation, e.elastic_energy_change,
        e.absorbed, e.kinetic, audit.largest_unattributed, audit.largest_residual);
    return audit;
  }
} // namespace

TEST(EnergyAudit, PlasticWorkClosesTheBalance)
{
  const Audit audit = run(0.8), finer = run(0.4);
  const EnergyBalance &e = audit.energy;
  // The load must really yield the soil: measured, 38 % of the input goes into plastic work.
  EXPECT_GT(e.plastic_dissipation, 0.25 * e.external_work);
  // Without bulk viscosity, the forces' trapezoidal work = the elastic change
  // + the plastic work the material books with the midpoint stress, up to the
  // difference between the trapezoidal nodal work and the midpoint work at the
  // points (second order per step, first order over the run): measured 1.4e-5
  // of the plastic work, and half that at half the step. Booking the plastic
  // work with the end-of-step stress instead gave 0.6 % (first order per step).
  EXPECT_LT(audit.largest_unattributed, 1e-4 * e.plastic_dissipation);
  EXPECT_LT(finer.largest_unattributed, 0.6 * audit.largest_unattributed);
  // The audit itself closes to round-off and the second-order error of the
  // midpoint rule: measured 2e-7 of the input.
  EXPECT_LT(audit.largest_residual, 1e-4 * (e.external_work + std::abs(e.gravity_work)));
}
