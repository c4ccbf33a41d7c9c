// Inputs the contact must refuse, with messages naming the parameter, and the
// parameter file round trip of subsection "Contact".

#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "solver/contact_parameters.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"
#include "tests/solver/solver_test_support.h"

#include <cstdio>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
  namespace impact = penetrator::solver::testing::nose_impact;

  /// The message of the std::invalid_argument that `action` throws ("" if none).
  template <typename Action>
  std::string refusal(const Action &action)
  {
    try
      {
        action();
      }
    catch (const std::invalid_argument &error)
      {
        return error.what();
      }
    return "";
  }
} // namespace

TEST(ContactParameters, ParsesTheContactSubsection)
{
  ParameterHandler prm;
  ContactParameters::declare_parameters(prm);
  prm.parse_input_from_string("subsection Contact\n"
                              "  set Penalty factor = 0.25\n"
                              "  set Tangential penalty ratio = 0.75\n"
                              "  set Initial penetration tolerance = 2e-5\n"
                              "  set Penalty frequency = mesh\n"
                              "end\n");
  ContactParameters parameters;
  parameters.parse_parameters(prm);
  EXPECT_EQ(parameters.penalty_factor, 0.25);
  EXPECT_EQ(parameters.penalty_frequency, ContactParameters::PenaltyFrequency::mesh);
  EXPECT_EQ(parameters.tangential_penalty_ratio, 0.75);
  EXPECT_EQ(parameters.initial_penetration_tolerance, 2e-5);

  ContactParameters defaults;
  ParameterHandler default_prm;
  ContactParameters::declare_parameters(default_prm);
  ContactParameters parsed_defaults;
  parsed_defaults.parse_parameters(default_prm);
  EXPECT_EQ(parsed_defaults.penalty_factor, defaults.penalty_factor);
  EXPECT_EQ(parsed_defaults.tangential_penalty_ratio, defaults.tangential_penalty_ratio);
  EXPECT_EQ(parsed_defaults.penalty_frequency, ContactParameters::PenaltyFrequency::node);
  EXPECT_EQ(defaults.penalty_frequency, ContactParameters::PenaltyFrequency::node);
  // The default must be stable with the engine's default safety factor.
  EXPECT_NO_THROW(defaults.check_stability(ExplicitDynamicsParameters().cfl_safety_factor));

  ContactParameters bad_ratio;
  bad_ratio.tangential_penalty_ratio = 1.5;
  EXPECT_EQ(refusal([&] { bad_ratio.check(); }),
            "Contact/Tangential penalty ratio = 1.5 is outside the allowed range (0, 1]");
}

// The bound alpha <= 1 / f^2 - 1 (0.5625 at f = 0.8): a penalty above it would
// make the step unstable, so the contact refuses to be made.
TEST(ContactRefusals, PenaltyFactorBeyondTheStabilityBound)
{
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {4, 4}, Point<2>(0.0, -0.1), Point<2>(0.1, 0.0), true);
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
  const geometry::RigidSurface<2> surface(support::flat_punch_meridian(0.02, 0.05));
  RigidBody<2> body;
  body.mass = 1.0;
  ContactParameters too_stiff;
  too_stiff.penalty_factor = 0.6;
  const std::string message = refusal([&] {
    PenetratorContact<2> contact(engine, MPI_COMM_SELF, surface, 0.0, too_stiff, 0.5,
                                 parameters.cfl_safety_factor, body, RigidBodyState<2>());
  });
  EXPECT_EQ(message.rfind("Contact/Penalty factor = 0.6 is outside the allowed range (0, 0.5625]", 0), 0u)
      << message;
  EXPECT_NE(message.find("CFL safety factor f = 0.8"), std::string::npos) << message;

  ContactParameters at_bound;
  at_bound.penalty_factor = 0.5625;
  EXPECT_NO_THROW(PenetratorContact<2>(engine, MPI_COMM_SELF, surface, 0.0, at_bound, 0.5,
                                       parameters.cfl_safety_factor, body, RigidBodyState<2>()));
}

// With the tip 30 mm deep in an intact soil mesh (the concave nose reaches the
// rod radius 2 mm a few mm above its tip), soil nodes lie inside the
// penetrator (10 on this mesh): the first step must refuse, naming the count, the depth and the embedment.
TEST(ContactRefusals, PenetratorStartingInsideTheSoil)
{
  Triangulation<2> mesh;
  geometry::create_triangulation(impact::soil_mesh(), mesh);
  impact::Setup deep(mesh, MPI_COMM_SELF, 0.0, -0.03);
  const std::string message = refusal([&] { deep.engine.advance(); });
  const std::string start = "the penetrator starts inside the soil beyond the guide rod: ";
  ASSERT_EQ(message.rfind(start, 0), 0u) << message;
  const unsigned int n_inside = std::stoul(message.substr(start.size()));
  EXPECT_GE(n_inside, 5u) << message;
  std::printf("%s\n", message.c_str());
  EXPECT_NE(message.find(" soil nodes lie up to "), std::string::npos) << message;
  EXPECT_NE(message.find(" mm inside it (Impacts/Initial embedment = 0.03 m)"), std::string::npos) << message;
}

// The same mesh with the nose just meeting the soil at the rod starts.
TEST(ContactRefusals, NoseTouchingTheSurfaceStarts)
{
  Triangulation<2> mesh;
  geometry::create_triangulation(impact::soil_mesh(), mesh);
  impact::Setup touching(mesh, MPI_COMM_SELF, 0.0);
  EXPECT_NO_THROW(touching.engine.advance());
}
