// The static rest (ExplicitDynamics::solve_static_rest): an elastic column
// under its own weight, a rigid flat punch resting on an elastic half-space
// (Sneddon), the contact force equal to the weight, and a solve that gives up
// leaving the state as it found it.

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
#include <sstream>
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

  /// The flat punch of contact_flat_punch_test.cc, resting 1 um deep in the surface of the half-space.
  struct PunchOnHalfSpace
  {
    static constexpr double weight = 230.0; // N: a settlement of about 1e-4 m
    Triangulation<2> mesh;
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    std::unique_ptr<ExplicitDynamics<2>> engine;
    std::unique_ptr<geometry::RigidSurface<2>> surface;
    std::unique_ptr<PenetratorContact<2>> contact;
    double sneddon_compliance = 0.0; ///< m/N

    PunchOnHalfSpace()
    {
      support::make_punch_half_space(mesh, cell_sizes(), domain_size, parameters);
      engine = std::make_unique<ExplicitDynamics<2>>(mesh, parameters, support::elastic_soil());
      const double nu = support::poissons_ratio, e = support::youngs_modulus;
      sneddon_compliance = (1.0 - nu * nu) / (2.0 * punch_radius * e) -
                           (1.0 + nu) * (3.0 - 2.0 * nu) / (2.0 * M_PI * e * domain_size);
      RigidBody<2> punch;
      punch.mass = 10.0;
      punch.gravity = weight / punch.mass;
      RigidBodyState<2> at_rest;
      at_rest.position[1] = -1e-6;
      surface = std::make_unique<geometry::RigidSurface<2>>(
          support::flat_punch_meridian(punch_radius * (1.0 + 0.5 / cells_under_punch), 0.05));
      ContactParameters contact_parameters;
      contact_parameters.initial_penetration_tolerance = 1e-3; // every trial of the solve starts before the first check
      contact = std::make_unique<PenetratorContact<2>>(*engine, MPI_COMM_SELF, *surface, 0.0, contact_parameters,
                                                       0.0, parameters.cfl_safety_factor, punch, at_rest);
    }

    StaticRestControls controls(const double tolerance) const
    {
      StaticRestControls c;
      c.tolerance = tolerance;
      c.reference_force = weight;
      c.maximum_iterations = 100;
      return c;
    }
  };

  /// The punch's contact, with a planted error: it reports the body's unbalanced force 1 % of the weight off.
  class MisreportedBodyForce : public StaticRestCoupling<2>
  {
  public:
    explicit MisreportedBodyForce(PenetratorContact<2> &contact)
        : contact(contact)
    {}
    void tangent_blocks(std::vector<Tensor<2, 2>> &blocks, std::vector<char> &touches) const override
    {
      contact.tangent_blocks(blocks, touches);
    }
    bool body_is_free_along_axis() const override { return contact.body_is_free_along_axis(); }
    double body_unbalanced_force() const override
    {
      return contact.body_unbalanced_force() + 0.01 * PunchOnHalfSpace::weight;
    }
    void prepare_static_increment(const double move) override { contact.prepare_static_increment(move); }
    void finish_static_increment() override { contact.finish_static_increment(); }
    void save_state(std::ostream &out) const override { contact.save_state(out); }
    void load_state(std::istream &in) override { contact.load_state(in); }

  private:
    PenetratorContact<2> &contact;
  };
} // namespace

// Oracle: a column of height H on a fixed base, its sides on rollers, under
// its own weight from a stress-free start: uniaxial strain, sigma_zz = rho g z
// (z <= 0 up to the free top at z = 0), u_z(z) = rho g (z^2 - H^2) / (2 M),
// M the P-wave modulus. The column's radial cell carries no shear and no
// radial motion, so each layer of nodes is the 1D bar, whose linear elements
// with the consistent (here row-sum, the same) load are exact at the nodes.
// The solver is finite-strain (the stress balanced in the deformed
// configuration), the oracle small-strain: they differ by the order of the
// largest strain, rho g H / M = 6.6e-5; tolerance 2e-4 of u_z(0). The static
// solve's own tolerance, 1e-10 of the weight, is far below it.
TEST(StaticRest, ElasticColumnUnderGravityMatchesUniaxialStrain)
{
  constexpr double height = 0.1, width = 0.02;
  constexpr unsigned int layers = 20;
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {1U, layers}, Point<2>(0.0, -height), Point<2>(width, 0.0),
                                            true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.gravity = 9.81;
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  parameters.roller_boundary_ids = {support::boundary::outer};
  ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());

  const double weight = support::density * parameters.gravity * height * M_PI * width * width;
  StaticRestControls controls;
  controls.tolerance = 1e-10;
  controls.reference_force = weight;
  const StaticRestReport report = engine.solve_static_rest(nullptr, controls);
  ASSERT_TRUE(report.converged) << report.failure;

  const double rho_g = support::density * parameters.gravity, m = support::p_wave_modulus();
  const double top = -rho_g * height * height / (2.0 * m);
  double largest_error = 0.0;
  for (unsigned int k = 0; k <= layers; ++k)
    {
      const double z = -height + height * k / layers;
      const double exact = rho_g * (z * z - height * height) / (2.0 * m);
      for (const double r : {0.0, width})
        largest_error = std::max(largest_error, std::abs(engine.displacement_at(Point<2>(r, z))[1] - exact));
    }
  std::printf("column: %u iterations, top settlement %.6e m (exact %.6e m), largest error %.2e of it\n",
              report.iterations, engine.displacement_at(Point<2>(0.0, 0.0))[1], top,
              largest_error / std::abs(top));
  EXPECT_LT(largest_error, 2e-4 * std::abs(top));
  // At rest: the soil does not move.
  EXPECT_EQ(engine.energy_balance().kinetic, 0.0);
}

// Oracle: Sneddon's settlement of a smooth rigid flat punch of radius a under
// a load P, w = P (1 - nu^2) / (2 a E), less Boussinesq's settlement at the
// fixed bottom H = 40 a, as in contact_flat_punch_test.cc, whose tolerance of
// 3 % (the discrete edge makes the mesh 1.6 % stiffer, the penalty softens the
// rim) holds here too: the static solve finds the same equilibrium without the
// dynamics. At the rest the contact force equals the weight, to the solve's
// tolerance 1e-10 (tested at 1e-8).
TEST(StaticRest, PunchRestsOnHalfSpaceWithSneddonsSettlementAndItsWeight)
{
  PunchOnHalfSpace model;
  const StaticRestReport report = model.engine->solve_static_rest(model.contact.get(), model.controls(1e-10));
  ASSERT_TRUE(report.converged) << report.failure;
  const double settlement = -model.engine->displacement_at(Point<2>(0.0, 0.0))[1];
  const double force = model.contact->axial_contact_force();
  std::printf("punch: %u iterations, %u tangents, %u CG iterations, force %.10f N, settlement %.4e m, "
              "compliance ratio to Sneddon %.4f\n",
              report.iterations, report.tangent_assemblies, report.linear_iterations, force, settlement,
              settlement / force / model.sneddon_compliance);
  EXPECT_NEAR(force / PunchOnHalfSpace::weight, 1.0, 1e-8);
  EXPECT_NEAR(settlement / force / model.sneddon_compliance, 1.0, 0.03);
  EXPECT_EQ(model.contact->axial_velocity(), 0.0);
}

// Planted error: a coupling that reports the body's unbalanced force 1 % of
// the weight too large makes the solve balance the wrong force: the contact
// force misses the weight by that 1 %, which the check above (1e-8) refuses.
TEST(StaticRest, PlantedBodyForceErrorMissesTheWeight)
{
  PunchOnHalfSpace model;
  MisreportedBodyForce planted(*model.contact);
  const StaticRestReport report = model.engine->solve_static_rest(&planted, model.controls(1e-10));
  ASSERT_TRUE(report.converged) << report.failure;
  const double miss = std::abs(model.contact->axial_contact_force() / PunchOnHalfSpace::weight - 1.0);
  EXPECT_NEAR(miss, 0.01, 1e-6);
  EXPECT_GT(miss, 1e-8);
}

// A solve that gives up (one iteration where several are needed) says why and
// leaves the engine and the contact exactly as they were: their saved states
// are byte for byte those before the solve.
TEST(StaticRest, FailedSolveRestoresTheState)
{
  PunchOnHalfSpace model;
  std::ostringstream engine_before, contact_before;
  model.engine->save_state(engine_before);
  model.contact->save_state(contact_before);
  StaticRestControls controls = model.controls(1e-10);
  controls.maximum_iterations = 1;
  const StaticRestReport report = model.engine->solve_static_rest(model.contact.get(), controls);
  EXPECT_FALSE(report.converged);
  EXPECT_NE(report.failure.find("no static equilibrium within 1 Newton iterations"), std::string::npos)
      << report.failure;
  std::ostringstream engine_after, contact_after;
  model.engine->save_state(engine_after);
  model.contact->save_state(contact_after);
  EXPECT_EQ(engine_after.str(), engine_before.str());
  EXPECT_EQ(contact_after.str(), contact_before.str());
}
