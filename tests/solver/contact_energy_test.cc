// Energy audits of the contact on a short impact of the reference penetrator
// (axisymmetric, Mohr-Coulomb regolith, guide rod, friction, weight).

#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetration_energy_audit.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace impact = penetrator::solver::testing::nose_impact;
} // namespace

// Oracle: conservation of energy, three ways.
// - The body: its kinetic estimate against the work on it (contact and
//   weight) and the step-change term; the same algebra as the engine's, exact
//   up to round-off (1e-12 of the impact energy).
// - The contact: work on the soil + work on the body + stored springs +
//   friction = 0. In a step in contact with a fixed normal, the trapezoidal
//   work is exactly minus the change of spring energy plus the trapezoidal
//   work on the slip, which is how friction is booked. What remains are the
//   steps in which a node enters or leaves contact (the trapezoid counts the
//   force over the whole step), signed and largely cancelling, and the
//   turning of the normal on the curved nose. The run also rescales the
//   springs half-way (update_penalty()), whose energy is booked exactly
//   (penalty_update_energy; with an update in every step, the booking takes
//   the residual from 4.5e-4 J down to 3e-5 J). Measured: 3.2e-5 of the
//   impact energy; tolerance 7e-5. Booking friction with the end-of-step
//   force instead (|f_t| |slip|, inconsistent with the trapezoid) gave
//   1.4e-4 (without the half-way update) and fails, as does any friction
//   term left out (0.14).
// - The whole (PenetrationEnergyTerms, as the blow sequence books it): blows
//   + gravity, supports and held load = kinetic + stored (soil, contact
//   springs) + plastic + viscous + friction + absorbed, every term booked
//   where it arises and the contact's work on the soil in neither list.
//   What remains is the contact's residual above and the difference between
//   the engine's trapezoidal nodal work and the material's midpoint work
//   (unattributed_internal_work, second order per step). Bound 2e-4 of the
//   impact energy (see the measured figure printed).
TEST(ContactEnergy, ImpactAuditsClose)
{
  Triangulation<2> mesh;
  geometry::create_triangulation(impact::soil_mesh(), mesh);
  impact::Setup setup(mesh, MPI_COMM_SELF, 2.0);
  ExplicitDynamics<2> &engine = setup.engine;
  const PenetratorContact<2> &contact = setup.contact;

  unsigned int largest_active = 0;
  bool penalty_updated = false;
  while (engine.time() < 3e-3)
    {
      // As at the start of a blow; the deformed mesh has a slightly different stable step.
      if (!penalty_updated && engine.time() > 1.5e-3)
        {
          setup.contact.update_penalty();
          penalty_updated = true;
        }
      engine.advance();
      largest_active = std::max(largest_active, contact.n_active_contact_nodes());
    }
  const ContactEnergies e = contact.energies();
  const EnergyBalance soil_energy = engine.energy_balance();
  const PenetrationEnergyTerms whole = penetration_energy_terms(soil_energy, e);
  const double input = e.body_kinetic_input;
  std::printf("%u steps, tip at %.3f mm, v = %.3f m/s, %u nodes in contact at most, force %.1f N\n",
              engine.step_number(), contact.tip_height() * 1e3, contact.axial_velocity(), largest_active,
              contact.axial_contact_force());
  std::printf("input %.5f J: friction %.5f, stored %.2e, on soil %.5f, on body %.5f, gravity (body) %.2e; "
              "plastic %.5f, viscous %.5f, absorbed %.5f\n",
              input, e.friction_dissipation, e.stored_penalty_energy, e.work_on_soil, e.work_on_body,
              e.body_gravity_work, soil_energy.plastic_dissipation, soil_energy.viscous_dissipation,
              soil_energy.absorbed);
  std::printf(
      "residuals: body %.2e, contact %.2e, engine %.2e, unattributed internal work %.2e, whole %.2e J; "
      "penalty update %.2e J\n",
      e.body_residual(), e.contact_residual(), soil_energy.residual(),
      soil_energy.unattributed_internal_work(), whole.residual(), e.penalty_update_energy);

  // The impact must have done something for the audits to mean anything.
  ASSERT_GT(e.friction_dissipation, 0.01 * input);
  ASSERT_GT(soil_energy.plastic_dissipation, 0.01 * input);
  EXPECT_LT(std::abs(e.body_residual()), 1e-12 * input);
  EXPECT_LT(std::abs(e.contact_residual()), 7e-5 * input);
  EXPECT_LT(std::abs(whole.residual()), 2e-4 * input);
}

// The whole audit is a check: a planted error makes it fail. The contact's
// forces are applied 5 % larger than the contact computes and books them (a
// force that is applied but not booked). The engine books the work of what
// it applied, the contact what it computed; the difference, 5 % of the
// contact's work on the soil, must show in the residual, far above the bound
// of the unplanted run.
TEST(ContactEnergy, PlantedUnbookedForceBreaksTheAudit)
{
  Triangulation<2> mesh;
  geometry::create_triangulation(impact::soil_mesh(), mesh);
  impact::Setup setup(mesh, MPI_COMM_SELF, 2.0);
  PenetratorContact<2> &contact = setup.contact;
  setup.engine.set_nodal_force_callback([&contact](const double time, const std::vector<Point<2>> &positions,
                                                   const std::vector<Tensor<1, 2>> &velocities,
                                                   std::vector<Tensor<1, 2>> &forces) {
    contact.apply(time, positions, velocities, forces);
    for (Tensor<1, 2> &force : forces)
      force *= 1.05;
  });
  while (setup.engine.time() < 3e-3)
    setup.engine.advance();
  const ContactEnergies e = contact.energies();
  const PenetrationEnergyTerms whole = penetration_energy_terms(setup.engine.energy_balance(), e);
  std::printf("planted 5 %% force: residual %.2e J of an input %.5f J, contact work on the soil %.5f J\n",
              whole.residual(), e.body_kinetic_input, e.work_on_soil);
  EXPECT_GT(std::abs(whole.residual()), 0.02 * std::abs(e.work_on_soil));
  EXPECT_GT(std::abs(whole.residual()), 10.0 * 2e-4 * e.body_kinetic_input);
}
