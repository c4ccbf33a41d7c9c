#include "geometry/mesh_quality.h"

#include <algorithm>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>
#include <limits>
#include <ostream>

namespace penetrator::geometry
{
  namespace
  {
    double determinant(const std::array<dealii::Tensor<1, 2>, 2> &e)
    {
      return e[0][0] * e[1][1] - e[0][1] * e[1][0];
    }

    double determinant(const std::array<dealii::Tensor<1, 3>, 3> &e)
    {
      return e[0] * dealii::cross_product_3d(e[1], e[2]);
    }
  } // namespace

  template <int dim>
  MeshQuality compute_mesh_quality(const dealii::Triangulation<dim, dim> &triangulation)
  {
    double min_jacobian = std::numeric_limits<double>::max();
    double sum_jacobian = 0.0;
    double max_aspect = 0.0;
    double sum_aspect = 0.0;
    unsigned long long n_cells = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        double cell_jacobian = std::numeric_limits<double>::max();
        for (const unsigned int v : cell->vertex_indices())
          {
            // Edges along the reference axes, each pointing in the axis'
            // positive direction whichever end of it the corner is, so that
            // the determinant's sign is the orientation at every corner.
            std::array<dealii::Tensor<1, dim>, dim> edges;
            double length_product = 1.0;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int neighbour = v ^ (1u << d);
                edges[d] = cell->vertex(neighbour) - cell->vertex(v);
                if (v & (1u << d))
                  edges[d] *= -1.0;
                length_product *= edges[d].norm();
              }
            cell_jacobian = std::min(cell_jacobian, determinant(edges) / length_product);
          }
        double shortest = std::numeric_limits<double>::max();
        double longest = 0.0;
        for (const unsigned int l : cell->line_indices())
          {
            const double length = cell->line(l)->diameter();
            shortest = std::min(shortest, length);
            longest = std::max(longest, length);
          }
        const double aspect = longest / shortest;
        min_jacobian = std::min(min_jacobian, cell_jacobian);
        sum_jacobian += cell_jacobian;
        max_aspect = std::max(max_aspect, aspect);
        sum_aspect += aspect;
        ++n_cells;
      }

    const MPI_Comm communicator = triangulation.get_communicator();
    MeshQuality quality;
    quality.n_cells = dealii::Utilities::MPI::sum(n_cells, communicator);
    quality.min_scaled_jacobian = dealii::Utilities::MPI::min(min_jacobian, communicator);
    quality.max_aspect_ratio = dealii::Utilities::MPI::max(max_aspect, communicator);
    quality.mean_scaled_jacobian = dealii::Utilities::MPI::sum(sum_jacobian, communicator) / quality.n_cells;
    quality.mean_aspect_ratio = dealii::Utilities::MPI::sum(sum_aspect, communicator) / quality.n_cells;
    return quality;
  }

  std::ostream &operator<<(std::ostream &out, const MeshQuality &quality)
  {
    return out << "cells " << quality.n_cells << ", scaled Jacobian min " << quality.min_scaled_jacobian
               << " mean " << quality.mean_scaled_jacobian << ", aspect ratio max "
               << quality.max_aspect_ratio << " mean " << quality.mean_aspect_ratio;
  }

  template MeshQuality compute_mesh_quality(const dealii::Triangulation<2, 2> &);
  template MeshQuality compute_mesh_quality(const dealii::Triangulation<3, 3> &);
} // namespace penetrator::geometry
