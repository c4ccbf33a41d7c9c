#include "geometry/penetrator_surface_mesh.h"

#include "base/parameter_range_check.h"
#include "geometry/gmsh_node_table.h"
#include "geometry/gmsh_session.h"

#include <cmath>
#include <gmsh.h>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace penetrator::geometry
{
  namespace
  {
    void check_surface_mesh_size(const PenetratorShape &shape, const double mesh_size)
    {
      const double l = shape.nose.length();
      base::require_in_range(mesh_size > 0.0 && mesh_size <= l, "Mesh/Penetrator surface mesh size",
                             mesh_size, "m", base::range_text('(', 0.0, l, ']', "m (the nose length)"));
    }

    std::vector<std::array<std::size_t, 2>> gmsh_segments_of_curve(const int curve_tag)
    {
      std::vector<std::size_t> element_tags;
      std::vector<std::size_t> node_tags;
      gmsh::model::mesh::getElementsByType(1, element_tags, node_tags, curve_tag);
      std::vector<std::array<std::size_t, 2>> segments(element_tags.size());
      for (std::size_t e = 0; e < segments.size(); ++e)
        segments[e] = {{node_tags[2 * e], node_tags[2 * e + 1]}};
      return segments;
    }

    using Edge = std::pair<unsigned int, unsigned int>;

    // Makes neighbouring triangles traverse their shared edge in opposite
    // directions (gmsh orients each surface entity on its own), then turns the
    // whole surface outward using the sign of the enclosed volume.
    void orient_closed_surface(PenetratorBoundaryMesh<3> &mesh)
    {
      auto &triangles = mesh.elements;
      std::map<Edge, std::vector<unsigned int>> triangles_of_edge;
      for (unsigned int t = 0; t < triangles.size(); ++t)
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int a = triangles[t][k];
            const unsigned int b = triangles[t][(k + 1) % 3];
            triangles_of_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
          }
      for (const auto &edge : triangles_of_edge)
        if (edge.second.size() != 2)
          throw std::runtime_error("gmsh's penetrator surface mesh is not a closed manifold surface");

      const auto traverses = [&](const unsigned int t, const unsigned int a, const unsigned int b) {
        for (unsigned int k = 0; k < 3; ++k)
          if (triangles[t][k] == a && triangles[t][(k + 1) % 3] == b)
            return true;
        return false;
      };

      std::vector<bool> visited(triangles.size(), false);
      for (unsigned int seed = 0; seed < triangles.size(); ++seed)
        {
          if (visited[seed])
            continue;
          visited[seed] = true;
          std::vector<unsigned int> front{seed};
          while (!front.empty())
            {
              const unsigned int t = front.back();
              front.pop_back();
              for (unsigned int k = 0; k < 3; ++k)
                {
                  const unsigned int a = triangles[t][k];
                  const unsigned int b = triangles[t][(k + 1) % 3];
                  for (const unsigned int neighbour : triangles_of_edge[{std::min(a, b), std::max(a, b)}])
                    if (!visited[neighbour])
                      {
                        if (traverses(neighbour, a, b))
                          std::swap(triangles[neighbour][1], triangles[neighbour][2]);
                        visited[neighbour] = true;
                        front.push_back(neighbour);
                      }
                }
            }
        }

      double six_times_volume = 0.0;
      for (const auto &triangle : triangles)
        {
          const auto &a = mesh.vertices[triangle[0]];
          const auto &b = mesh.vertices[triangle[1]];
          const auto &c = mesh.vertices[triangle[2]];
          six_times_volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                              a[2] * (b[0] * c[1] - b[1] * c[0]);
        }
      if (six_times_volume < 0.0)
        for (auto &triangle : triangles)
          std::swap(triangle[1], triangle[2]);
    }

    // The meridian's three curves (nose arc, shell, top) in gmsh's built-in
    // kernel, in the plane y = 0 with the axis along y for the 2D mesh
    // (@p axis = 1) or along z for the surface of revolution (@p axis = 2).
    std::array<int, 3> add_meridian_curves(const PenetratorShape &shape, const double h,
                                           const unsigned int axis)
    {
      namespace geo = gmsh::model::geo;
      const auto add_point = [&](const double r, const double z) {
        std::array<double, 3> x{{r, 0.0, 0.0}};
        x[axis] = z;
        return geo::addPoint(x[0], x[1], x[2], h);
      };
      const double R = shape.nose.shell_radius();
      const double l = shape.nose.length();
      const double top = l + shape.shell_length;
      const int tip = add_point(0.0, 0.0);
      const int centre = add_point(shape.nose.camber_radius(), 0.0);
      const int shoulder = add_point(R, l);
      const int top_of_shell = add_point(R, top);
      const int top_on_axis = add_point(0.0, top);
      return {{geo::addCircleArc(tip, centre, shoulder), geo::addLine(shoulder, top_of_shell),
               geo::addLine(top_of_shell, top_on_axis)}};
    }

    constexpr std::array<PenetratorPart, 3> meridian_parts{
        {PenetratorPart::nose, PenetratorPart::shell, PenetratorPart::top}};
  } // namespace

  PenetratorShape::PenetratorShape(const double shell_radius, const double caliber_radius_head,
                                   const double total_length)
      : nose(shell_radius, caliber_radius_head)
      , shell_length(total_length - nose.length())
  {
    base::require_in_range(shell_length > 0.0, "Penetrator/Total length", total_length, "m",
                           base::range_text('(', nose.length(), INFINITY, ')', "m (beyond the nose length)"));
  }

  PenetratorBoundaryMesh<2> mesh_penetrator_meridian(const PenetratorShape &shape, const double mesh_size)
  {
    check_surface_mesh_size(shape, mesh_size);
    return rethrowing_gmsh_errors([&] {
      const GmshSession session("penetrator_meridian");
      const std::array<int, 3> curves = add_meridian_curves(shape, mesh_size, 1);
      gmsh::model::geo::synchronize();
      gmsh::option::setNumber("Mesh.MeshSizeMax", mesh_size);
      gmsh::model::mesh::generate(1);

      PenetratorBoundaryMesh<2> mesh;
      GmshNodeTable nodes;
      for (unsigned int c = 0; c < curves.size(); ++c)
        for (const auto &segment : gmsh_segments_of_curve(curves[c]))
          {
            mesh.elements.push_back({{nodes.index(segment[0]), nodes.index(segment[1])}});
            mesh.element_parts.push_back(meridian_parts[c]);
          }
      for (const auto &x : nodes.used_coordinates())
        mesh.vertices.emplace_back(x[0], x[1]);
      return mesh;
    });
  }

  PenetratorBoundaryMesh<3> mesh_penetrator_surface(const PenetratorShape &shape, const double mesh_size)
  {
    check_surface_mesh_size(shape, mesh_size);
    return rethrowing_gmsh_errors([&] {
      const GmshSession session("penetrator_surface");
      namespace geo = gmsh::model::geo;
      const double R = shape.nose.shell_radius();
      const double l = shape.nose.length();
      const double top = l + shape.shell_length;
      const double h = mesh_size;
      gmsh::vectorpair meridian;
      for (const int curve : add_meridian_curves(shape, h, 2))
        meridian.emplace_back(1, curve);
      // The built-in kernel revolves by less than pi at a time, and its surfaces
      // of revolution mesh far faster than OpenCASCADE's near the needle-like
      // tip, so the surface is swept in four quarter turns.
      for (unsigned int quarter = 0; quarter < 4; ++quarter)
        for (auto &curve : meridian)
          {
            // gmsh returns the turned curve first and the swept surface second
            // (then the curves swept by end points off the axis).
            gmsh::vectorpair swept;
            geo::revolve({curve}, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5 * M_PI, swept);
            curve = swept[0];
          }
      geo::removeAllDuplicates();
      geo::synchronize();
      // Near the needle-like tip the hoop radius r of curvature falls below h,
      // and a uniform size h would make the faceting error converge only like
      // h^1.5 there; sizes shrinking with r, h (h + r) / (R + h), restore the
      // second order at a modest cost in elements.
      const int size_field = gmsh::model::mesh::field::add("MathEval");
      std::ostringstream size_expression;
      size_expression.precision(17);
      size_expression << h << " * (" << h << " + sqrt(x * x + y * y)) / " << R + h;
      gmsh::model::mesh::field::setString(size_field, "F", size_expression.str());
      gmsh::model::mesh::field::setAsBackgroundMesh(size_field);
      gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
      gmsh::model::mesh::generate(2);

      PenetratorBoundaryMesh<3> mesh;
      GmshNodeTable nodes;
      gmsh::vectorpair surfaces;
      gmsh::model::getEntities(surfaces, 2);
      const double tolerance = 1e-6 * top;
      for (const auto &surface : surfaces)
        {
          double x_min, y_min, z_min, x_max, y_max, z_max;
          gmsh::model::getBoundingBox(2, surface.second, x_min, y_min, z_min, x_max, y_max, z_max);
          const PenetratorPart part = z_max < l + tolerance     ? PenetratorPart::nose
                                      : z_min > top - tolerance ? PenetratorPart::top
                                                                : PenetratorPart::shell;
          std::vector<std::size_t> element_tags;
          std::vector<std::size_t> node_tags;
          gmsh::model::mesh::getElementsByType(2, element_tags, node_tags, surface.second);
          for (std::size_t e = 0; e < element_tags.size(); ++e)
            {
              mesh.elements.push_back({{nodes.index(node_tags[3 * e]), nodes.index(node_tags[3 * e + 1]),
                                        nodes.index(node_tags[3 * e + 2])}});
              mesh.element_parts.push_back(part);
            }
        }
      for (const auto &x : nodes.used_coordinates())
        mesh.vertices.emplace_back(x[0], x[1], x[2]);
      orient_closed_surface(mesh);
      return mesh;
    });
  }

  template <>
  double meshed_nose_volume(const PenetratorBoundaryMesh<2> &mesh)
  {
    double volume = 0.0;
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      if (mesh.element_parts[e] == PenetratorPart::nose)
        {
          const auto &a = mesh.vertices[mesh.elements[e][0]];
          const auto &b = mesh.vertices[mesh.elements[e][1]];
          volume += M_PI * (b[1] - a[1]) * (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]) / 3.0;
        }
    return volume;
  }

  template <>
  double meshed_nose_lateral_area(const PenetratorBoundaryMesh<2> &mesh)
  {
    double area = 0.0;
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      if (mesh.element_parts[e] == PenetratorPart::nose)
        {
          const auto &a = mesh.vertices[mesh.elements[e][0]];
          const auto &b = mesh.vertices[mesh.elements[e][1]];
          area += M_PI * (a[0] + b[0]) * a.distance(b);
        }
    return area;
  }

  namespace
  {
    // Twice the area-weighted outward normal of a triangle.
    dealii::Tensor<1, 3> doubled_area_normal(const PenetratorBoundaryMesh<3> &mesh, const std::size_t e)
    {
      const auto &a = mesh.vertices[mesh.elements[e][0]];
      const auto &b = mesh.vertices[mesh.elements[e][1]];
      const auto &c = mesh.vertices[mesh.elements[e][2]];
      return dealii::cross_product_3d(b - a, c - a);
    }
  } // namespace

  template <>
  double meshed_nose_volume(const PenetratorBoundaryMesh<3> &mesh)
  {
    // div (x, y, 0) / 2 = 1, and the field is tangent to the shoulder plane,
    // so the nose triangles alone give the enclosed volume; the field is
    // linear, so its flux through a flat triangle is exact at the centroid.
    double volume = 0.0;
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      if (mesh.element_parts[e] == PenetratorPart::nose)
        {
          const auto &element = mesh.elements[e];
          const dealii::Point<3> centroid =
              (mesh.vertices[element[0]] + mesh.vertices[element[1]] + mesh.vertices[element[2]]) / 3.0;
          const auto normal = doubled_area_normal(mesh, e);
          volume += 0.25 * (centroid[0] * normal[0] + centroid[1] * normal[1]);
        }
    return volume;
  }

  template <>
  double meshed_nose_lateral_area(const PenetratorBoundaryMesh<3> &mesh)
  {
    double area = 0.0;
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      if (mesh.element_parts[e] == PenetratorPart::nose)
        area += 0.5 * doubled_area_normal(mesh, e).norm();
    return area;
  }
} // namespace penetrator::geometry
