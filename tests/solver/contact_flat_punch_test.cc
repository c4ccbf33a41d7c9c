// A heavy rigid flat punch settling on an elastic half-space by contact
// (axisymmetric), against Boussinesq-Sneddon's settlement, as
// rigid_punch_test.cc does with the settlement prescribed instead.

#include "geometry/rigid_surface.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <cstdio>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double punch_radius = 0.1; // m
  constexpr double domain_size = 40.0 * punch_radius;
  constexpr unsigned int cells_under_punch = 16;

  /// Cell sizes from 0 to domain_size: uniform under the punch, then growing geometrically by 20 %.
  std::vector<double> cell_sizes()
  {
    return support::punch_cell_sizes(punch_radius, domain_size, cells_under_punch);
  }
} // namespace

// Oracle: Sneddon's settlement of a smooth rigid flat punch of radius a,
// w = P (1 - nu^2) / (2 a E), less Boussinesq's settlement at the fixed
// bottom H = 40 a, P (1 + nu) (3 - 2 nu) / (2 pi E H), as in
// rigid_punch_test.cc. The punch is a body of weight M g dropped from rest
// onto the surface, frictionless; it swings about the static settlement as
// delta(t) = w (1 - cos(omega t)) (smooth start: the force rises from zero
// with zero rate). M is chosen so that the first peak comes after 8 P-wave
// transits of the domain, as slow as rigid_punch_test.cc's ramp; the soil
// settlement under the centre and the contact force, averaged over two
// transits about the peak, give the stiffness compared with Sneddon's.
// The punch's radius is half a cell beyond a = 0.1 m, so the same 17 surface
// nodes carry it as in rigid_punch_test.cc (whose discrete edge makes the
// mesh 1.6 % stiffer than Sneddon). The penalty lets the nodes penetrate the
// punch by about 3 % of the settlement (h / (4 alpha a)), more at the
// edge, which softens the punch's rim slightly. Tolerance: 3 %, as there.
TEST(ContactFlatPunch, StiffnessMatchesSneddon)
{
  const std::vector<double> radial = cell_sizes();
  Triangulation<2> mesh;
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  support::make_punch_half_space(mesh, radial, domain_size, parameters);
  ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());

  const double nu = support::poissons_ratio, e = support::youngs_modulus;
  const double sneddon_compliance = (1.0 - nu * nu) / (2.0 * punch_radius * e) -
                                    (1.0 + nu) * (3.0 - 2.0 * nu) / (2.0 * M_PI * e * domain_size);
  const double transit = domain_size / support::p_wave_speed();
  const double peak_time = 8.0 * transit;
  const double omega = M_PI / peak_time;
  const double weight = 230.0; // N: a peak settlement of 1e-4 m, strains ~ 1e-3 at the rim
  RigidBody<2> punch;
  punch.mass = 1.0 / (sneddon_compliance * omega * omega);
  punch.gravity = weight / punch.mass;
  RigidBodyState<2> at_rest;
  at_rest.acceleration[1] = -punch.gravity;
  const geometry::RigidSurface<2> surface(
      support::flat_punch_meridian(punch_radius * (1.0 + 0.5 / cells_under_punch), 0.05));
  PenetratorContact<2> contact(engine, MPI_COMM_SELF, surface, 0.0, ContactParameters(), 0.0,
                               parameters.cfl_safety_factor, punch, at_rest);

  double force_sum = 0.0, settlement_sum = 0.0;
  while (engine.time() < peak_time + transit)
    {
      engine.advance();
      if (engine.time() > peak_time - transit)
        {
          force_sum += contact.axial_contact_force();
          settlement_sum -= engine.displacement_at(Point<2>(0.0, 0.0))[1];
        }
    }
  const double compliance = settlement_sum / force_sum;
  std::printf(
      "%u steps: force %.1f N (2 M g = %.1f N at the peak), tip at %.4e m, compliance %.4e m/N, Sneddon "
      "%.4e m/N, ratio %.4f\n",
      engine.step_number(), contact.axial_contact_force(), 2.0 * weight, contact.tip_height(), compliance,
      sneddon_compliance, compliance / sneddon_compliance);
  // The body swings as the oracle assumes: M g (1 - cos(omega t)) at the end, one transit past the peak.
  EXPECT_NEAR(contact.axial_contact_force() / (weight * (1.0 - std::cos(omega * engine.time()))), 1.0, 0.03);
  EXPECT_NEAR(compliance / sneddon_compliance, 1.0, 0.03);
}
