// Meshes the engine cannot apply its boundary conditions or the
// axisymmetric formulation to are refused with a message that names the
// cause, instead of running with a boundary silently free or with negative
// masses.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  std::string message_of(const Triangulation<2> &mesh, const ExplicitDynamicsParameters &parameters)
  {
    try
      {
        ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
      }
    catch (const std::invalid_argument &error)
      {
        return error.what();
      }
    return "";
  }
} // namespace

TEST(MeshChecks, RefusesABoundaryIdTheMeshDoesNotHave)
{
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {2U, 2U}, Point<2>(0.0, 0.0), Point<2>(1.0, 1.0), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.absorbing_boundary_ids = {support::boundary::outer, 7};
  const std::string message = message_of(mesh, parameters);
  EXPECT_NE(message.find("Boundary conditions/Absorbing boundary ids"), std::string::npos) << message;
  EXPECT_NE(message.find("boundary id 7"), std::string::npos) << message;
  EXPECT_NE(message.find("0, 1, 2, 3"), std::string::npos) << message;
}

TEST(MeshChecks, RefusesAnAxisymmetricMeshReachingBelowTheAxis)
{
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {2U, 2U}, Point<2>(-0.1, 0.0), Point<2>(1.0, 1.0), true);
  const std::string message = message_of(mesh, support::undamped_parameters());
  EXPECT_NE(message.find("r = -0.1"), std::string::npos) << message;
  EXPECT_NE(message.find("r >= 0"), std::string::npos) << message;
}

TEST(MeshChecks, AcceptsAMeshOnTheAxisWithItsOwnIds)
{
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {2U, 2U}, Point<2>(0.0, 0.0), Point<2>(1.0, 1.0), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  parameters.absorbing_boundary_ids = {support::boundary::outer};
  EXPECT_EQ(message_of(mesh, parameters), "");
}
