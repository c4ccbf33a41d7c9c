#include "geometry/concave_arc_nose.h"
#include "geometry/gmsh_session.h"

#include <cmath>
#include <cstdlib>
#include <gmsh.h>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <tuple>

namespace
{
  using namespace penetrator::geometry;

  const std::string meshes_dir = PENETRATOR_MESHES_DIR;

  // Nodes of a physical group of the current gmsh mesh, as (x, y, z).
  std::vector<double> physical_group_nodes(const int dim, const int tag)
  {
    std::vector<std::size_t> node_tags;
    std::vector<double> coordinates;
    gmsh::model::mesh::getNodesForPhysicalGroup(dim, tag, node_tags, coordinates);
    return coordinates;
  }

  // Meshes a .geo source the way a user does, `gmsh file.geo -<dim>
  // -setnumber name value ...`, and opens the result in the current session.
  void mesh_geo_file(const std::string &file, const std::vector<std::pair<std::string, double>> &numbers,
                     const int dim)
  {
    const std::string output = testing::TempDir() + "/" + file + ".msh";
    std::ostringstream command;
    command << PENETRATOR_GMSH_EXECUTABLE << " " << meshes_dir << "/" << file << " -" << dim << " -v 0";
    for (const auto &[name, value] : numbers)
      command << " -setnumber " << name << " " << value;
    command << " -o " << output;
    ASSERT_EQ(std::system(command.str().c_str()), 0) << command.str();
    gmsh::open(output);
  }

  // Oracle: docs/closed_form_model.md section 1 for psi = 3 (not the file's default 2,
  // so the -setnumber override must take effect): the nose nodes lie on the camber
  // circle, the shell nodes at r = R; 1e-9 m is round-off of the .geo text.
  TEST(GeoFiles, MeridianAndSurfaceSourcesDescribeTheSameNose)
  {
    const ConcaveArcNose nose(0.0175, 3.0);
    const double S = nose.camber_radius();
    for (const auto &[file, dim] : {std::pair<std::string, int>{"penetrator_meridian.geo", 1},
                                    std::pair<std::string, int>{"penetrator_surface.geo", 2}})
      {
        const GmshSession session(file);
        mesh_geo_file(file, {{"psi", 3.0}, {"h", 0.004}}, dim);
        if (HasFatalFailure())
          return;
        const auto nose_nodes = physical_group_nodes(dim, 1);
        ASSERT_FALSE(nose_nodes.empty()) << file;
        double highest = 0.0;
        for (std::size_t i = 0; i < nose_nodes.size(); i += 3)
          {
            const double r = dim == 1 ? nose_nodes[i] : std::hypot(nose_nodes[i], nose_nodes[i + 1]);
            const double z = dim == 1 ? nose_nodes[i + 1] : nose_nodes[i + 2];
            EXPECT_NEAR(std::hypot(r - S, z), S, 1e-9) << file;
            highest = std::max(highest, z);
          }
        EXPECT_NEAR(highest, nose.length(), 1e-9) << file;
        const auto shell_nodes = physical_group_nodes(dim, 2);
        for (std::size_t i = 0; i < shell_nodes.size(); i += 3)
          {
            const double r = dim == 1 ? shell_nodes[i] : std::hypot(shell_nodes[i], shell_nodes[i + 1]);
            EXPECT_NEAR(r, nose.shell_radius(), 1e-9) << file;
          }
      }
  }

  // The soil sources give only quadrilaterals / hexahedra and every boundary
  // id of geometry/soil_mesh.h as a physical group.
  TEST(GeoFiles, SoilSourcesGiveRecombinedCellsAndAllBoundaryGroups)
  {
    for (const auto &[file, dim, n_groups, cell_type] :
         {std::tuple<std::string, int, std::size_t, int>{"soil_axisymmetric.geo", 2, 4, 3},
          std::tuple<std::string, int, std::size_t, int>{"soil_quarter_cylinder.geo", 3, 6, 5}})
      {
        const GmshSession session(file);
        mesh_geo_file(file, {{"size_near", 0.01}, {"size_far", 0.05}}, dim);
        if (HasFatalFailure())
          return;
        std::vector<int> types;
        gmsh::model::mesh::getElementTypes(types, dim);
        EXPECT_EQ(types, std::vector<int>{cell_type}) << file;
        gmsh::vectorpair groups;
        gmsh::model::getPhysicalGroups(groups, dim - 1);
        EXPECT_EQ(groups.size(), n_groups) << file;
        for (const auto &group : groups)
          EXPECT_FALSE(physical_group_nodes(group.first, group.second).empty()) << file;
      }
  }
} // namespace
