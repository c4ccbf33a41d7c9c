#include "geometry/innermost_radius.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/geometry_info.h>

namespace penetrator::geometry
{
  namespace
  {
    template <int dim>
    double distance_from_axis(const dealii::Point<dim> &x)
    {
      if constexpr (dim == 2)
        return x[0];
      else
        return std::hypot(x[0], x[1]);
    }
  } // namespace

  template <int dim>
  void lower_innermost_radius(const dealii::ArrayView<const dealii::Point<dim>> cell_vertices,
                              const AxialStations &stations, std::vector<double> &innermost)
  {
    for (unsigned int line = 0; line < dealii::GeometryInfo<dim>::lines_per_cell; ++line)
      {
        const dealii::Point<dim> &a =
            cell_vertices[dealii::GeometryInfo<dim>::line_to_cell_vertices(line, 0)];
        const dealii::Point<dim> &b =
            cell_vertices[dealii::GeometryInfo<dim>::line_to_cell_vertices(line, 1)];
        const double za = a[dim - 1], zb = b[dim - 1];
        const double low = std::min(za, zb), high = std::max(za, zb);
        // The stations this edge spans, from the uniform spacing; a station
        // within round-off of an end counts as on the edge.
        constexpr double index_round_off = 1e-9;
        const double first_index = std::ceil((low - stations.first) / stations.spacing - index_round_off);
        const double last_index = std::floor((high - stations.first) / stations.spacing + index_round_off);
        const unsigned int k_begin = static_cast<unsigned int>(std::max(first_index, 0.0));
        const double k_end_real = std::min(last_index, static_cast<double>(stations.count) - 1.0);
        if (k_end_real < 0.0)
          continue;
        for (unsigned int k = k_begin; k <= static_cast<unsigned int>(k_end_real); ++k)
          {
            const double z = stations.position(k);
            // An edge in the station's plane: both its ends are in the section.
            const double t = high > low ? std::clamp((z - za) / (zb - za), 0.0, 1.0) : 0.0;
            const double r = high > low ? distance_from_axis<dim>(a + t * (b - a))
                                        : std::min(distance_from_axis<dim>(a), distance_from_axis<dim>(b));
            innermost[k] = std::min(innermost[k], r);
          }
      }
  }

  template void lower_innermost_radius<2>(dealii::ArrayView<const dealii::Point<2>>, const AxialStations &,
                                          std::vector<double> &);
  template void lower_innermost_radius<3>(dealii::ArrayView<const dealii::Point<3>>, const AxialStations &,
                                          std::vector<double> &);
} // namespace penetrator::geometry
