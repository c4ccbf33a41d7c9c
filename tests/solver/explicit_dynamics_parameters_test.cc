// The engine's parameter subsections: declared entries parse into the struct,
// and values a user can get wrong are refused with the entry's name.

#include "solver/explicit_dynamics_parameters.h"

#include <deal.II/base/parameter_handler.h>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

using penetrator::solver::ExplicitDynamicsParameters;

namespace
{
  ExplicitDynamicsParameters parse(const std::string &input)
  {
    dealii::ParameterHandler prm;
    ExplicitDynamicsParameters::declare_parameters(prm);
    prm.parse_input_from_string(input);
    ExplicitDynamicsParameters parameters;
    parameters.parse_parameters(prm);
    return parameters;
  }

  std::string message_of(const std::string &input)
  {
    try
      {
        parse(input);
      }
    catch (const std::exception &error)
      {
        return error.what();
      }
    return "";
  }
} // namespace

TEST(ExplicitDynamicsParameters, ParsesTimeSteppingAndBoundaryConditions)
{
  const ExplicitDynamicsParameters p = parse("subsection Time stepping\n"
                                             "  set CFL safety factor = 0.5\n"
                                             "  set Linear bulk viscosity = 0.1\n"
                                             "  set Quadratic bulk viscosity = 1.2\n"
                                             "end\n"
                                             "subsection Boundary conditions\n"
                                             "  set Fixed boundary ids = 2\n"
                                             "  set Roller boundary ids = 0, 4\n"
                                             "  set Absorbing boundary ids = 1, 3\n"
                                             "end\n");
  EXPECT_DOUBLE_EQ(p.cfl_safety_factor, 0.5);
  EXPECT_DOUBLE_EQ(p.linear_bulk_viscosity, 0.1);
  EXPECT_DOUBLE_EQ(p.quadratic_bulk_viscosity, 1.2);
  EXPECT_EQ(p.fixed_boundary_ids, (std::vector<dealii::types::boundary_id>{2}));
  EXPECT_EQ(p.roller_boundary_ids, (std::vector<dealii::types::boundary_id>{0, 4}));
  EXPECT_EQ(p.absorbing_boundary_ids, (std::vector<dealii::types::boundary_id>{1, 3}));
}

TEST(ExplicitDynamicsParameters, DefaultsAreValid)
{
  const ExplicitDynamicsParameters p = parse("");
  EXPECT_DOUBLE_EQ(p.cfl_safety_factor, 0.8);
  EXPECT_TRUE(p.absorbing_boundary_ids.empty());
}

TEST(ExplicitDynamicsParameters, RefusesABoundaryWithTwoConditions)
{
  const std::string message = message_of("subsection Boundary conditions\n"
                                         "  set Fixed boundary ids = 2\n"
                                         "  set Absorbing boundary ids = 2\n"
                                         "end\n");
  EXPECT_NE(message.find("Boundary conditions/Absorbing boundary ids"), std::string::npos) << message;
}

TEST(ExplicitDynamicsParameters, RefusesOutOfRangeValuesNamingTheEntry)
{
  ExplicitDynamicsParameters p;
  p.cfl_safety_factor = 1.5;
  try
    {
      p.validate();
      FAIL() << "a safety factor of 1.5 was accepted";
    }
  catch (const std::invalid_argument &error)
    {
      EXPECT_NE(std::string(error.what()).find("Time stepping/CFL safety factor = 1.5"), std::string::npos)
          << error.what();
    }
  p.cfl_safety_factor = 0.8;
  p.density = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}
