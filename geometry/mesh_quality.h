#pragma once

#include <iosfwd>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace penetrator::geometry
{
  /**
   * Shape quality of a quadrilateral or hexahedral mesh.
   *
   * Scaled Jacobian of a cell: the smallest, over its corners, of the
   * determinant of the unit edge vectors leaving the corner along the cell's
   * reference axes; 1 for a rectangle or box, <= 0 for an inverted or
   * degenerate corner. Aspect ratio: longest over shortest edge of the cell.
   */
  struct MeshQuality
  {
    double min_scaled_jacobian;
    double mean_scaled_jacobian;
    double max_aspect_ratio;
    double mean_aspect_ratio;
    unsigned long long n_cells;
  };

  /**
   * Quality of the active cells in their current vertex positions, over the
   * locally owned cells of all ranks of the triangulation's communicator.
   * Collective.
   */
  template <int dim>
  MeshQuality compute_mesh_quality(const dealii::Triangulation<dim, dim> &triangulation);

  /** One line: "cells N, scaled Jacobian min a mean b, aspect ratio max c mean d". */
  std::ostream &operator<<(std::ostream &out, const MeshQuality &quality);
} // namespace penetrator::geometry
