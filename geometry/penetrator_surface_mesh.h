#pragma once

#include "geometry/concave_arc_nose.h"

#include <array>
#include <deal.II/base/point.h>
#include <vector>

namespace penetrator::geometry
{
  /**
   * The rigid penetrator: the concave-arc nose of docs/closed_form_model.md section 1
   * followed by a cylindrical shell of radius R and length L, closed by a flat
   * top. Its own frame has the tip at the origin and the axis as the last
   * coordinate, pointing from the tip to the top.
   */
  struct PenetratorShape
  {
    /**
     * @param total_length Tip-to-top length in m; the shell is what the nose
     * leaves, L = total_length - l, which must be positive.
     */
    PenetratorShape(double shell_radius, double caliber_radius_head, double total_length);

    ConcaveArcNose nose;
    double shell_length;
  };

  enum class PenetratorPart : unsigned char
  {
    nose,
    shell,
    top
  };

  /**
   * A gmsh mesh of the penetrator's boundary in its own frame.
   *
   * dim = 2: the meridian (r, z), segments from the tip up the nose and the
   * shell and across the top back to the axis; each segment has the body on
   * its left, so its outward normal is (t_z, -t_r).
   * dim = 3: the surface of revolution (x, y, z), triangles oriented
   * counter-clockwise seen from outside the body.
   */
  template <int dim>
  struct PenetratorBoundaryMesh
  {
    std::vector<dealii::Point<dim>> vertices;
    std::vector<std::array<unsigned int, dim>> elements;
    std::vector<PenetratorPart> element_parts;
  };

  /**
   * Meshes the meridian curve with gmsh, element size @p mesh_size in m
   * (in (0, l]; "Mesh/Penetrator surface mesh size").
   */
  PenetratorBoundaryMesh<2> mesh_penetrator_meridian(const PenetratorShape &shape, double mesh_size);

  /** Meshes the surface of revolution with gmsh (OpenCASCADE kernel), as above. */
  PenetratorBoundaryMesh<3> mesh_penetrator_surface(const PenetratorShape &shape, double mesh_size);

  /**
   * Volume enclosed by the meshed nose and the plane of its shoulder, in m^3:
   * frustums of the meridian segments (dim = 2) or the divergence theorem on
   * the flat triangles (dim = 3). Converges to ConcaveArcNose::volume() at
   * second order in the mesh size.
   */
  template <int dim>
  double meshed_nose_volume(const PenetratorBoundaryMesh<dim> &mesh);

  /** Lateral area of the meshed nose, in m^2. */
  template <int dim>
  double meshed_nose_lateral_area(const PenetratorBoundaryMesh<dim> &mesh);
} // namespace penetrator::geometry
