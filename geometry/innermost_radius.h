#pragma once

#include <deal.II/base/array_view.h>
#include <deal.II/base/point.h>
#include <vector>

namespace penetrator::geometry
{
  /** Equally spaced axial positions z_k = first + k spacing, k = 0..count-1, in m. */
  struct AxialStations
  {
    double first = 0.0;
    double spacing = 1.0;
    unsigned int count = 0;

    double position(const unsigned int k) const { return first + k * spacing; }
  };

  /**
   * Lowers @p innermost[k] to the smallest distance from the axis at which
   * an edge of the cell with vertices @p cell_vertices (deal.II's vertex
   * order, current positions) crosses the plane of axial position
   * stations.position(k). The axis is the last coordinate; the distance is
   * x_0 in 2D (the axisymmetric meridian, x_0 = r >= 0) and
   * sqrt(x_0^2 + x_1^2) in 3D. Visited over every cell of a soil mesh, it
   * gives at each station the radius of the innermost soil: the wall of the
   * cavity the penetrator leaves. Exact in 2D, where a Q1 cell's edges are
   * straight and the innermost point of a cross-section lies on one; in 3D
   * an edge crossing is a point of the section, so the value is an upper
   * bound that is exact at the vertices.
   */
  template <int dim>
  void lower_innermost_radius(dealii::ArrayView<const dealii::Point<dim>> cell_vertices,
                              const AxialStations &stations, std::vector<double> &innermost);
} // namespace penetrator::geometry
