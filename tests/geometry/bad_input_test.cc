#include "geometry/penetrator_surface_mesh.h"
#include "geometry/soil_mesh.h"
#include "tests/geometry/coarse_soil_mesh_sizes.h"

#include <deal.II/base/parameter_handler.h>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace
{
  using namespace penetrator::geometry;

  constexpr double shell_radius = 0.0175;

  // Each user error must be a std::invalid_argument whose message names the
  // parameter as the parameter file spells it and says the allowed range.
  template <typename Call>
  void expect_error_naming(const Call &call, const std::string &parameter)
  {
    try
      {
        call();
        ADD_FAILURE() << "no exception for a bad " << parameter;
      }
    catch (const std::invalid_argument &error)
      {
        const std::string message = error.what();
        EXPECT_NE(message.find(parameter), std::string::npos) << message;
        EXPECT_NE(message.find("allowed range"), std::string::npos) << message;
      }
  }

  using test_support::coarse_soil_mesh_sizes;

  TEST(BadInput, CaliberRadiusHeadBelowOneHalf)
  {
    expect_error_naming([] { PenetratorShape(shell_radius, 0.49, 0.325); }, "Penetrator/Caliber radius head");
  }

  TEST(BadInput, TotalLengthNotBeyondTheNose)
  {
    expect_error_naming([] { PenetratorShape(shell_radius, 2.0, 0.03); }, "Penetrator/Total length");
  }

  TEST(BadInput, NonPositivePenetratorSurfaceMeshSize)
  {
    const PenetratorShape shape(shell_radius, 2.0, 0.325);
    for (const double size : {0.0, -0.001})
      {
        expect_error_naming([&] { mesh_penetrator_meridian(shape, size); },
                            "Mesh/Penetrator surface mesh size");
        expect_error_naming([&] { mesh_penetrator_surface(shape, size); },
                            "Mesh/Penetrator surface mesh size");
      }
  }

  TEST(BadInput, NonPositiveSoilMeshSizes)
  {
    const SoilDomain domain;
    for (const double size : {0.0, -0.01})
      {
        SoilMeshParameters sizes = coarse_soil_mesh_sizes();
        sizes.size_near_axis = size;
        expect_error_naming([&] { mesh_axisymmetric_soil(domain, sizes, shell_radius); },
                            "Mesh/Size near the axis");
        sizes = coarse_soil_mesh_sizes();
        sizes.size_far_away = size;
        expect_error_naming([&] { mesh_axisymmetric_soil(domain, sizes, shell_radius); },
                            "Mesh/Size far away");
        sizes = coarse_soil_mesh_sizes();
        sizes.grading_length = size;
        expect_error_naming([&] { mesh_axisymmetric_soil(domain, sizes, shell_radius); },
                            "Mesh/Grading length");
      }
  }

  TEST(BadInput, GuideRodNotThinnerThanThePenetrator)
  {
    SoilDomain domain;
    domain.guide_rod_radius = shell_radius;
    expect_error_naming([&] { mesh_axisymmetric_soil(domain, coarse_soil_mesh_sizes(), shell_radius); },
                        "Soil domain/Guide-rod radius");
    expect_error_naming([&] { mesh_quarter_cylinder_soil(domain, coarse_soil_mesh_sizes(), shell_radius); },
                        "Soil domain/Guide-rod radius");
  }

  TEST(BadInput, ThreeDimensionalSoilWithoutGuideRod)
  {
    SoilDomain domain;
    domain.guide_rod_radius = 0.0;
    expect_error_naming([&] { mesh_quarter_cylinder_soil(domain, coarse_soil_mesh_sizes(), shell_radius); },
                        "Soil domain/Guide-rod radius");
  }

  TEST(BadInput, MeshSizeLargerThanTheDomain)
  {
    SoilDomain domain;
    domain.depth = 0.04;
    expect_error_naming([&] { mesh_axisymmetric_soil(domain, coarse_soil_mesh_sizes(), shell_radius); },
                        "Mesh/Size far away");
    SoilMeshParameters sizes = coarse_soil_mesh_sizes();
    sizes.size_near_axis = 0.1;
    expect_error_naming([&] { mesh_axisymmetric_soil(SoilDomain(), sizes, shell_radius); },
                        "Mesh/Size near the axis");
    const PenetratorShape shape(shell_radius, 2.0, 0.325);
    expect_error_naming([&] { mesh_penetrator_meridian(shape, 0.1); }, "Mesh/Penetrator surface mesh size");
  }

  TEST(BadInput, ClockwiseOutlineIsRefused)
  {
    SoilOutline outline = rectangle_outline(SoilDomain());
    std::reverse(outline.vertices.begin(), outline.vertices.end());
    EXPECT_THROW(mesh_soil_outline(outline, coarse_soil_mesh_sizes(), 0.002), std::invalid_argument);
  }

  // The parameter file route: entries reach the structs, and deal.II's
  // patterns refuse negative values before any check runs.
  TEST(BadInput, ParameterFileEntriesAreParsedAndNegativeValuesRefused)
  {
    dealii::ParameterHandler prm;
    SoilDomain::declare_parameters(prm);
    SoilMeshParameters::declare_parameters(prm);
    prm.parse_input_from_string("subsection Soil domain\n  set Outer radius = 0.25\nend\n"
                                "subsection Mesh\n  set Size near the axis = 0.003\nend\n");
    SoilDomain domain;
    domain.parse_parameters(prm);
    SoilMeshParameters sizes;
    sizes.parse_parameters(prm);
    EXPECT_EQ(domain.outer_radius, 0.25);
    EXPECT_EQ(domain.depth, SoilDomain().depth);
    EXPECT_EQ(sizes.size_near_axis, 0.003);
    EXPECT_ANY_THROW(prm.parse_input_from_string("subsection Mesh\n  set Size far away = -1\nend\n"));
  }
} // namespace
