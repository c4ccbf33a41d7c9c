// The kinematic contact (ContactParameters::Method::kinematic): the energy of
// a perfectly plastic impact against its closed form, and an impact on a
// badly graded mesh on which the penalty chatters.

#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetration_energy_audit.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
  namespace impact = penetrator::solver::testing::nose_impact;
} // namespace

// Oracle: a body of mass M at speed V hits the top face of a soil cell at
// rest, and the contact is perfectly plastic: the top nodes (mass m, half
// the cell's, by the symmetry of row-sum lumping in z) take the body's speed,
// which costs 1/2 m M / (m + M) V^2. With M = m that is a quarter of the
// body's kinetic energy, far from what a solve without the body's reaction
// (m_eff = m: one half) or a penalty (nothing, until the springs return it)
// would give. In the discrete scheme the midpoint-rule correction work of a
// free node is exactly 1/2 m_eff V^2 whatever gap it had left at the step
// before the impact (the two steps' terms telescope); the cell's internal
// force adds 1/2 f_int g with g that gap, which the start removes: the body
// starts one stable step above the soil, so it touches at the first step.
// What is left is round-off and the 2^-40 quanta of the fixed-point sums:
// tolerance 1e-9 of the expected energy (measured: equal to 12 digits). The
// contact's audit closes to round-off (1e-9 of the input; measured 2e-16),
// the whole one to the engine's own second-order difference between the
// trapezoidal nodal work and the material's midpoint work (measured 5.4e-6
// of the input; bound 2e-5).
TEST(KinematicContact, PlasticImpactRemovesTheReducedMassEnergy)
{
  constexpr double cell_size = 0.01, speed = 0.1; // m, m/s
  Triangulation<2> mesh;
  GridGenerator::hyper_rectangle(mesh, Point<2>(0.0, -cell_size), Point<2>(cell_size, 0.0));

  ExplicitDynamicsParameters parameters;
  parameters.gravity = 0.0;
  parameters.linear_bulk_viscosity = 0.0;
  parameters.quadratic_bulk_viscosity = 0.0;
  materials::MohrCoulombParameters soil;
  soil.cohesion = 1e9; // elastic
  ExplicitDynamics<2> engine(mesh, parameters, soil);

  const geometry::PenetratorBoundaryMesh<2> meridian = support::flat_punch_meridian(2.0 * cell_size, 0.1);
  const geometry::RigidSurface<2> surface(meridian);
  const double top_mass = 0.5 * engine.total_mass();
  RigidBody<2> body;
  body.mass = top_mass;
  body.gravity = 0.0;
  RigidBodyState<2> start;
  start.velocity[1] = -speed;
  start.position[1] = speed * engine.stable_time_step();
  ContactParameters contact_parameters;
  contact_parameters.method = ContactParameters::Method::kinematic;
  PenetratorContact<2> contact(engine, MPI_COMM_SELF, surface, 0.0, contact_parameters, 0.0,
                               parameters.cfl_safety_factor, body, start);

  for (unsigned int step = 0; step < 6; ++step)
    engine.advance();
  const ContactEnergies e = contact.energies();
  const double expected = 0.5 * top_mass * body.mass / (top_mass + body.mass) * speed * speed;
  const PenetrationEnergyTerms whole = penetration_energy_terms(engine.energy_balance(), e);
  std::printf("correction %.12e J, expected %.12e J (input %.6e J); contact residual %.2e, whole %.2e; "
              "body at %.6f m/s\n",
              e.kinematic_correction_energy, expected, e.body_kinetic_input, e.contact_residual(),
              whole.residual(), contact.axial_velocity());
  EXPECT_NEAR(e.kinematic_correction_energy, expected, 1e-9 * expected);
  EXPECT_LT(std::abs(e.contact_residual()), 1e-9 * e.body_kinetic_input);
  EXPECT_LT(std::abs(whole.residual()), 2e-5 * e.body_kinetic_input);
}

namespace
{
  struct ImpactFigures
  {
    double peak_force = 0.0;   // N, largest axial contact force on the penetrator
    double residual = 0.0;     // J, the whole audit (PenetrationEnergyTerms::residual())
    double input = 0.0;        // J
    double depth = 0.0;        // m, the tip's travel
    unsigned int steps = 0;
  };

  /**
   * The nose impact of contact_energy_test (2 m/s, 3 ms) on its coarse mesh
   * with the inner vertices moved at random by up to 35 % of their shortest
   * edge (seeded: the same mesh on every run): cells of every shape and
   * size under the nose, a global stable step set by the worst of them, as
   * after a remesh or on a distorted fixed mesh.
   */
  ImpactFigures distorted_mesh_impact(const ContactParameters::Method method,
                                      const ContactParameters::PenaltyFrequency frequency =
                                          ContactParameters::PenaltyFrequency::node)
  {
    Triangulation<2> mesh;
    geometry::create_triangulation(impact::soil_mesh(), mesh);
    GridTools::distort_random(0.35, mesh, true, 23);
    ContactParameters parameters;
    parameters.method = method;
    parameters.penalty_frequency = frequency;
    impact::Setup setup(mesh, MPI_COMM_SELF, 2.0, std::nullopt, parameters);
    ImpactFigures figures;
    const double start = setup.contact.tip_height();
    while (setup.engine.time() < 3e-3)
      {
        setup.engine.advance();
        figures.peak_force = std::max(figures.peak_force, setup.contact.axial_contact_force());
      }
    const ContactEnergies e = setup.contact.energies();
    figures.residual = penetration_energy_terms(setup.engine.energy_balance(), e).residual();
    figures.input = e.body_kinetic_input;
    figures.depth = start - setup.contact.tip_height();
    figures.steps = setup.engine.step_number();
    std::printf("%s: %u steps, depth %.3f mm, peak force %.1f N, residual %.3e J (%.2e of the input)\n",
                method == ContactParameters::Method::kinematic ? "kinematic"
                : frequency == ContactParameters::PenaltyFrequency::node ? "penalty, each node's frequency"
                                                                         : "penalty, the mesh's frequency",
                figures.steps,
                figures.depth * 1e3, figures.peak_force, figures.residual, figures.residual / figures.input);
    return figures;
  }
} // namespace

// Oracle: the audit of the blow sequence closes to 1e-3 of the impact
// energy (issue 23's bound for a blow), and the peak force stays within 15 %
// of the one on the undistorted mesh of contact_energy_test (the soil's
// resistance, not the contact's numerics, should set it; the distortion
// itself stiffens the discrete soil: measured +9 %). Measured, kinematic:
// residual 3e-7 of the input, peak 88.9 N against 81.5 N. The penalty on this
// mesh with the whole mesh's frequency is run too and must break at least
// one of the bounds, so the test keeps its power (measured: residual 3.6e-3
// of the input, peak 129.5 N); with each node's own frequency (the default)
// it keeps both.
TEST(KinematicContact, DistortedMeshImpactDoesNotChatter)
{
  Triangulation<2> regular_mesh;
  geometry::create_triangulation(impact::soil_mesh(), regular_mesh);
  ContactParameters kinematic_parameters;
  kinematic_parameters.method = ContactParameters::Method::kinematic;
  impact::Setup regular(regular_mesh, MPI_COMM_SELF, 2.0, std::nullopt, kinematic_parameters);
  double regular_peak = 0.0;
  while (regular.engine.time() < 3e-3)
    {
      regular.engine.advance();
      regular_peak = std::max(regular_peak, regular.contact.axial_contact_force());
    }
  std::printf("regular mesh (kinematic): peak force %.1f N\n", regular_peak);

  const auto sound = [&](const ImpactFigures &f) {
    return std::abs(f.residual) < 1e-3 * f.input && std::abs(f.peak_force - regular_peak) < 0.15 * regular_peak;
  };
  const ImpactFigures kinematic = distorted_mesh_impact(ContactParameters::Method::kinematic);
  EXPECT_LT(std::abs(kinematic.residual), 1e-3 * kinematic.input);
  EXPECT_NEAR(kinematic.peak_force, regular_peak, 0.15 * regular_peak);
  // The penalty with the whole mesh's frequency (the rule before each
  // node's) chatters here, so the bounds have their power; with each node's
  // own frequency it no longer does.
  const ImpactFigures mesh_penalty =
      distorted_mesh_impact(ContactParameters::Method::penalty, ContactParameters::PenaltyFrequency::mesh);
  EXPECT_FALSE(sound(mesh_penalty)) << "the mesh-frequency penalty no longer chatters: the test has lost its power";
  const ImpactFigures node_penalty = distorted_mesh_impact(ContactParameters::Method::penalty);
  EXPECT_TRUE(sound(node_penalty));
}
