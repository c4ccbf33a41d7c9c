// Elastic free vibration of a cylinder fixed at its base, axisymmetric engine.
// Oracle: conservation of energy. Without gravity, tractions, dashpots or
// bulk viscosity, kinetic plus stored elastic energy must stay at the initial
// kinetic energy, and the midpoint-rule work audit must close.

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
} // namespace

TEST(EnergyConservation, ElasticFreeVibrationKeepsTotalEnergy)
{
  constexpr double radius = 0.2, height = 1.0, speed = 0.01; // m, m, m/s: strains ~ 1e-4
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {4U, 20U}, Point<2>(0.0, 0.0), Point<2>(radius, height),
                                            true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
  // First axial mode of a fixed-free bar plus a radial breathing part, so that
  // the hoop terms take part in the exchange.
  engine.set_velocity([&](const Point<2> &p) {
    return Tensor<1, 2>({0.5 * speed * p[0] / radius, speed * std::sin(0.5 * M_PI * p[1] / height)});
  });

  const double initial = engine.energy_balance().initial_kinetic;
  ASSERT_GT(initial, 0.0);
  double largest_drift = 0.0, largest_residual = 0.0, largest_dissipation = 0.0, largest_stored = 0.0;
  // About three periods of the first axial mode (4 H / sqrt(E / rho) = 38 ms).
  while (engine.time() < 0.12)
    {
      engine.advance();
      const EnergyBalance e = engine.energy_balance();
      largest_drift =
          std::max(largest_drift, std::abs(e.kinetic + e.elastic_energy_change - initial) / initial);
      largest_residual = std::max(largest_residual, std::abs(e.residual()) / initial);
      largest_dissipation = std::max(largest_dissipation, std::abs(e.unattributed_internal_work()) / initial);
      largest_stored = std::max(largest_stored, e.elastic_energy_change / initial);
    }
  std::printf("steps %u: drift %.2e, audit residual %.2e, dissipation %.2e, largest stored %.3f\n",
              engine.step_number(), largest_drift, largest_residual, largest_dissipation, largest_stored);

  // The exchange must really happen, else conservation would be trivial.
  EXPECT_GT(largest_stored, 0.5);
  // For a linear elastic body, central differences with the trapezoidal work
  // and the kinetic energy 1/2 v^{n+1/2} M v^{n+3/2} (the product of successive
  // half-step velocities, as the engine reports it) conserve energy exactly;
  // what remains is the hypoelastic (Jaumann, updated Lagrangian) update's
  // departure from hyperelasticity, O(strain) = 1e-4 (measured 4e-5). A
  // missing hoop force, a wrong mass or a wrong work term gives errors of
  // order one, far above these bounds.
  EXPECT_LT(largest_drift, 5e-4);
  EXPECT_LT(largest_dissipation, 5e-4);
  // The audit closes the work terms against kinetic energy alone (measured 8e-7).
  EXPECT_LT(largest_residual, 1e-5);
}
