#include "geometry/soil_domain.h"

#include "base/parameter_range_check.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/parameter_handler.h>
#include <stdexcept>
#include <string>

namespace penetrator::geometry
{
  void SoilDomain::declare_parameters(dealii::ParameterHandler &prm)
  {
    const SoilDomain defaults;
    prm.enter_subsection("Soil domain");
    prm.declare_entry("Geometry", "axisymmetric",
                      dealii::Patterns::Selection("axisymmetric|3D|3D half cylinder"),
                      "The finite-element model's domain. axisymmetric: the meridian plane (r, z) of the "
                      "body of revolution. 3D: a quarter of the cylinder (x, y >= 0, rollers on the planes "
                      "x = 0 and y = 0), hexahedra revolved from the axisymmetric mesh in azimuthal layers "
                      "of about Mesh/Size far away at the outer radius. 3D half cylinder: the half y >= 0 "
                      "(rollers on y = 0) in twice the layers, the penetrator free to move along x as well "
                      "as down; the geometry of a stone beside the path (Stone radius). Forces and "
                      "energies are reported for the whole body. 3D runs without Remeshing.");
    prm.declare_entry("Stone radius", "0", dealii::Patterns::Double(0.0),
                      "Radius of a rigid stone held in place beside the penetrator's path, in m; 0 for "
                      "none. Geometry = 3D half cylinder only: the soil nodes within the sphere do not "
                      "move. Its centre lies in the symmetry plane y = 0 at Stone distance from the axis "
                      "and Stone depth; the sphere must lie in the soil, clear of the penetrator's shell "
                      "radius R: R <= distance - radius, distance + radius < Outer radius, "
                      "0 < depth - radius, depth + radius < Depth.");
    prm.declare_entry("Stone distance from the axis", std::to_string(defaults.stone_axis_distance),
                      dealii::Patterns::Double(0.0),
                      "Distance of the stone's centre from the penetrator's axis, along x, in m; see Stone "
                      "radius for the range.");
    prm.declare_entry("Stone depth", std::to_string(defaults.stone_depth), dealii::Patterns::Double(0.0),
                      "Depth of the stone's centre below the original surface, in m; see Stone radius for "
                      "the range.");
    prm.declare_entry("Outer radius", std::to_string(defaults.outer_radius), dealii::Patterns::Double(0.0),
                      "Radius of the soil container, in m; > guide-rod radius.");
    prm.declare_entry("Depth", std::to_string(defaults.depth), dealii::Patterns::Double(0.0),
                      "Depth of the soil container below the original surface (z = 0), in m; > 0.");
    prm.declare_entry("Guide-rod radius", std::to_string(defaults.guide_rod_radius),
                      dealii::Patterns::Double(0.0),
                      "Radius r0 of the rigid, frictionless guide rod on the axis ahead of the tip, in m; "
                      "in (0, R) with R the penetrator's shell radius for the finite-element penetrator run: "
                      "the rod lets the soil part at the tip, which without it is a singular point pressing "
                      "on soil nodes held on the axis, so r0 = 0 is refused there. It hides the lowest "
                      "sqrt(2 S r0 - r0^2) of the nose (S = 2 psi R), which bounds Impacts/Initial "
                      "embedment. 0 (no rod) is accepted for axisymmetric soil meshes without a "
                      "penetrator only.");
    prm.leave_subsection();
  }

  void SoilDomain::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Soil domain");
    const std::string geometry_entry = prm.get("Geometry");
    geometry = geometry_entry == "3D"                 ? Geometry::quarter_cylinder
               : geometry_entry == "3D half cylinder" ? Geometry::half_cylinder
                                                      : Geometry::axisymmetric;
    stone_radius = prm.get_double("Stone radius");
    stone_axis_distance = prm.get_double("Stone distance from the axis");
    stone_depth = prm.get_double("Stone depth");
    outer_radius = prm.get_double("Outer radius");
    depth = prm.get_double("Depth");
    guide_rod_radius = prm.get_double("Guide-rod radius");
    prm.leave_subsection();
  }

  const char *geometry_name(const SoilDomain::Geometry geometry)
  {
    switch (geometry)
      {
      case SoilDomain::Geometry::quarter_cylinder:
        return "3D quarter cylinder";
      case SoilDomain::Geometry::half_cylinder:
        return "3D half cylinder";
      default:
        return "axisymmetric";
      }
  }

  void SoilDomain::check(const double penetrator_shell_radius) const
  {
    base::require_in_range(
        guide_rod_radius >= 0.0 && guide_rod_radius < penetrator_shell_radius, "Soil domain/Guide-rod radius",
        guide_rod_radius, "m",
        base::range_text('[', 0.0, penetrator_shell_radius, ')', "m (below the shell radius)"));
    base::require_in_range(
        outer_radius > guide_rod_radius, "Soil domain/Outer radius", outer_radius, "m",
        base::range_text('(', guide_rod_radius, INFINITY, ')', "m (beyond the guide rod)"));
    base::require_in_range(depth > 0.0, "Soil domain/Depth", depth, "m",
                           base::range_text('(', 0.0, INFINITY, ')', "m"));
    if (stone_radius == 0.0)
      return;
    if (geometry != Geometry::half_cylinder)
      throw std::invalid_argument("Soil domain/Stone radius = " + std::to_string(stone_radius) +
                                  " m needs Soil domain/Geometry = 3D half cylinder (the stone lies in its "
                                  "symmetry plane y = 0; the other geometries would mirror it)");
    base::require_in_range(stone_axis_distance - stone_radius >= penetrator_shell_radius &&
                               stone_axis_distance + stone_radius < outer_radius,
                           "Soil domain/Stone distance from the axis", stone_axis_distance, "m",
                           base::range_text('[', penetrator_shell_radius + stone_radius,
                                            outer_radius - stone_radius, ')',
                                            "m for a stone of radius " + std::to_string(stone_radius) +
                                                " m beside the path, inside the container"));
    base::require_in_range(stone_depth - stone_radius > 0.0 && stone_depth + stone_radius < depth,
                           "Soil domain/Stone depth", stone_depth, "m",
                           base::range_text('(', stone_radius, depth - stone_radius, ')',
                                            "m for a stone of radius " + std::to_string(stone_radius) +
                                                " m below the surface, above the bottom"));
  }

  void SoilMeshParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    const SoilMeshParameters defaults;
    prm.enter_subsection("Mesh");
    prm.declare_entry("Size near the axis", std::to_string(defaults.size_near_axis),
                      dealii::Patterns::Double(0.0),
                      "Soil cell size in the fine zone around the penetrator's path, in m; "
                      "in (0, Size far away].");
    prm.declare_entry("Size far away", std::to_string(defaults.size_far_away), dealii::Patterns::Double(0.0),
                      "Soil cell size far from the path, in m; at most the domain's width and depth.");
    prm.declare_entry("Fine zone width", std::to_string(defaults.fine_zone_width),
                      dealii::Patterns::Double(0.0),
                      "Radial extent of the fine zone beyond the guide rod, in m; >= 0.");
    prm.declare_entry("Fine zone depth", std::to_string(defaults.fine_zone_depth),
                      dealii::Patterns::Double(0.0),
                      "Depth below the original surface down to which the fine zone reaches (the "
                      "penetrator's path), in m; >= 0.");
    prm.declare_entry("Grading length", std::to_string(defaults.grading_length),
                      dealii::Patterns::Double(0.0),
                      "Distance from the fine zone over which the size grows linearly from near to "
                      "far, in m; > 0.");
    prm.declare_entry("Penetrator surface mesh size", std::to_string(defaults.penetrator_surface_size),
                      dealii::Patterns::Double(0.0),
                      "Element size of the penetrator's surface mesh, in m; in (0, l] with l the nose "
                      "length.");
    prm.leave_subsection();
  }

  void SoilMeshParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    size_near_axis = prm.get_double("Size near the axis");
    size_far_away = prm.get_double("Size far away");
    fine_zone_width = prm.get_double("Fine zone width");
    fine_zone_depth = prm.get_double("Fine zone depth");
    grading_length = prm.get_double("Grading length");
    penetrator_surface_size = prm.get_double("Penetrator surface mesh size");
    prm.leave_subsection();
  }

  void SoilMeshParameters::check(const double width, const double height) const
  {
    const double largest = std::min(width, height);
    base::require_in_range(size_far_away > 0.0 && size_far_away <= largest, "Mesh/Size far away",
                           size_far_away, "m",
                           base::range_text('(', 0.0, largest, ']', "m (the domain's smaller extent)"));
    base::require_in_range(size_near_axis > 0.0 && size_near_axis <= size_far_away, "Mesh/Size near the axis",
                           size_near_axis, "m",
                           base::range_text('(', 0.0, size_far_away, ']', "m (Size far away)"));
    base::require_in_range(fine_zone_width >= 0.0, "Mesh/Fine zone width", fine_zone_width, "m",
                           base::range_text('[', 0.0, INFINITY, ')', "m"));
    base::require_in_range(fine_zone_depth >= 0.0, "Mesh/Fine zone depth", fine_zone_depth, "m",
                           base::range_text('[', 0.0, INFINITY, ')', "m"));
    base::require_in_range(grading_length > 0.0, "Mesh/Grading length", grading_length, "m",
                           base::range_text('(', 0.0, INFINITY, ')', "m"));
    base::require_in_range(penetrator_surface_size > 0.0, "Mesh/Penetrator surface mesh size",
                           penetrator_surface_size, "m", base::range_text('(', 0.0, INFINITY, ')', "m"));
  }
} // namespace penetrator::geometry
