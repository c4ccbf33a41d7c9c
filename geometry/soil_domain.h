#pragma once

namespace dealii
{
  class ParameterHandler;
}

namespace penetrator::geometry
{
  /**
   * The soil container, subsection "Soil domain". Soil frame: the axis is the
   * last coordinate, pointing up; the original surface is at z = 0 and the
   * bottom at z = -depth, so a tip at depth D sits at z = -D.
   */
  struct SoilDomain
  {
    /** The model's domain: the meridian plane of the body of revolution, or a quarter or half of it in 3D. */
    enum class Geometry
    {
      axisymmetric,     ///< (r, z) quadrilaterals, hoop strain, 2 pi r weights
      quarter_cylinder, ///< "3D": hexahedra revolved from them over x, y >= 0, rollers on x = 0 and y = 0
      half_cylinder,    ///< "3D half cylinder": the same over y >= 0, rollers on y = 0
    };
    Geometry geometry = Geometry::axisymmetric;
    /**
     * A rigid stone held in place beside the penetrator's path (half
     * cylinder only): the soil nodes within the sphere of this radius about
     * (stone_axis_distance, 0, -stone_depth) do not move. 0: no stone. m.
     */
    double stone_radius = 0.0;
    double stone_axis_distance = 0.05; ///< of the stone's centre from the axis, along x, m
    double stone_depth = 0.05;         ///< of the stone's centre below the original surface, m
    /// Whether the reference point @p x (m, soil frame) lies in the stone.
    template <typename PointType>
    bool in_stone(const PointType &x) const
    {
      const double dx = x[0] - stone_axis_distance, dz = x[x.dimension - 1] + stone_depth;
      const double dy = x.dimension == 3 ? x[1] : 0.0;
      return stone_radius > 0.0 && dx * dx + dy * dy + dz * dz <= stone_radius * stone_radius;
    }
    /// The part of the body of revolution the domain holds: 1 (axisymmetric), 1/4 or 1/2.
    double whole_body_share() const
    {
      return geometry == Geometry::quarter_cylinder ? 0.25 : geometry == Geometry::half_cylinder ? 0.5 : 1.0;
    }
    double outer_radius = 0.3;
    double depth = 0.6;
    /** Radius r0 of the rigid guide rod on the axis; 0 for none (2D only). */
    double guide_rod_radius = 0.002;

    static void declare_parameters(dealii::ParameterHandler &prm);
    void parse_parameters(dealii::ParameterHandler &prm);

    /**
     * Throws std::invalid_argument naming the parameter unless
     * 0 <= r0 < R (the penetrator's shell radius), r0 < outer radius,
     * depth > 0, and a stone lies in the half cylinder's soil beside the
     * path: R <= distance - radius, distance + radius < outer radius,
     * 0 < depth - radius, depth + radius < Depth.
     */
    void check(double penetrator_shell_radius) const;
  };

  /** For the run log: "axisymmetric", "3D quarter cylinder" or "3D half cylinder". */
  const char *geometry_name(SoilDomain::Geometry geometry);

  /** Mesh sizes and grading of the soil and the penetrator, subsection "Mesh". */
  struct SoilMeshParameters
  {
    /** Cell size in the fine zone around the penetrator's path, in m. */
    double size_near_axis = 0.002;
    /** Cell size far from the path, in m. */
    double size_far_away = 0.03;
    /** Radial extent of the fine zone beyond the guide rod, in m. */
    double fine_zone_width = 0.03;
    /** Depth below the original surface down to which the fine zone reaches, in m. */
    double fine_zone_depth = 0.2;
    /** Distance over which the size grows from near to far, in m. */
    double grading_length = 0.1;
    /** Element size of the penetrator's surface mesh, in m. */
    double penetrator_surface_size = 0.001;

    static void declare_parameters(dealii::ParameterHandler &prm);
    void parse_parameters(dealii::ParameterHandler &prm);

    /**
     * Throws std::invalid_argument naming the parameter unless every size is
     * positive, size near <= size far, and the far size fits into a domain of
     * the given radial @p width and @p height.
     */
    void check(double width, double height) const;
  };
} // namespace penetrator::geometry
