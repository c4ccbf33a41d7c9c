// The penetrator driven at a prescribed axial velocity (a quasi-static push):
// PenetratorContact::prescribe_axial_velocity() and the nose/shell split of
// the axial contact force, on the short nose-impact case of the contact tests.

#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace impact = penetrator::solver::testing::nose_impact;
} // namespace

// Oracles:
// - kinematics: with the velocity prescribed the tip moves as z0 + v t
//   whatever the contact force (which reaches tens of N here), to the round-off
//   of the sum of the steps (1e-12 m);
// - the body's audit with the drive's work booked: kinetic estimate =
//   input + work of contact, weight and drive + step-change term, exact up to
//   round-off (1e-12 of the drive's work); the drive pushes against the soil,
//   so its work is positive and above the weight's share M g |dz|;
// - the split: nose + shell equals the summed axial force exactly (both are
//   sums of the same integer quanta), and with the tip 2 mm deep, far above
//   the shoulder (l = 46 mm), all of it is on the nose.
TEST(ContactPrescribedVelocity, TheBodyMovesAtItsVelocityAndTheForceSplitsIntoNoseAndShell)
{
  Triangulation<2> mesh;
  geometry::create_triangulation(impact::soil_mesh(), mesh);
  impact::Setup setup(mesh, MPI_COMM_SELF, 0.0);
  ExplicitDynamics<2> &engine = setup.engine;
  PenetratorContact<2> &contact = setup.contact;

  const double speed = 1.0; // m/s, fast enough for a short test
  const double start_height = contact.tip_height();
  const double start_time = engine.time();
  contact.prescribe_axial_velocity(-speed);
  EXPECT_DOUBLE_EQ(contact.axial_velocity(), -speed);

  double largest_force = 0.0;
  unsigned int checks = 0;
  while (engine.time() - start_time < 2e-3)
    {
      engine.advance();
      largest_force = std::max(largest_force, contact.axial_contact_force());
      EXPECT_NEAR(contact.tip_height(), start_height - speed * (engine.time() - start_time), 1e-12);
      EXPECT_DOUBLE_EQ(contact.axial_velocity(), -speed);
      if (engine.step_number() % 50 == 0)
        {
          const std::array<double, 2> parts = contact.axial_contact_force_parts();
          EXPECT_EQ(parts[0] + parts[1], contact.axial_contact_force());
          EXPECT_EQ(parts[1], 0.0);
          ++checks;
        }
    }
  const ContactEnergies e = contact.energies();
  const double drop = start_height - contact.tip_height();
  std::printf("%u steps, tip %.3f mm below its start, force %.2f N (largest %.2f N), drive work %.4e J, "
              "on body %.4e J, body residual %.2e J\n",
              engine.step_number(), drop * 1e3, contact.axial_contact_force(), largest_force, e.drive_work,
              e.work_on_body, e.body_residual());
  ASSERT_GT(checks, 5u);
  ASSERT_GT(largest_force, 10.0) << "the push must meet the soil for the checks to mean anything";
  EXPECT_GT(contact.axial_contact_force_parts()[0], 0.0);
  EXPECT_GT(e.drive_work, impact::penetrator_mass * impact::gravity * drop);
  EXPECT_LT(std::abs(e.body_residual()), 1e-12 * e.drive_work);
}
