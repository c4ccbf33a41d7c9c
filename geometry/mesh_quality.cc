#include "geometry/mesh_quality.h"

#include <algorithm>
#include <array>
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
  CellQuality compute_cell_quality(const dealii::ArrayView<const dealii::Point<dim>> vertices)
  {
    constexpr unsigned int n_vertices = 1u << dim;
    Assert(vertices.size() == n_vertices, dealii::ExcDimensionMismatch(vertices.size(), n_vertices));
    CellQuality quality{std::numeric_limits<double>::max(), 0.0};
    double shortest = std::numeric_limits<double>::max();
    double longest = 0.0;
    for (unsigned int v = 0; v < n_vertices; ++v)
      {
        // Edges along the reference axes, each pointing in the axis'
        // positive direction whichever end of it the corner is, so that
        // the determinant's sign is the orientation at every corner.
        std::array<dealii::Tensor<1, dim>, dim> edges;
        double length_product = 1.0;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const unsigned int neighbour = v ^ (1u << d);
            edges[d] = vertices[neighbour] - vertices[v];
            if (v & (1u << d))
              edges[d] *= -1.0;
            const double length = edges[d].norm();
            length_product *= length;
            // Every edge joins two vertices that differ in one bit: count it
            // once, from its lower end.
            if (!(v & (1u << d)))
              {
                shortest = std::min(shortest, length);
                longest = std::max(longest, length);
              }
          }
        quality.scaled_jacobian = std::min(quality.scaled_jacobian, determinant(edges) / length_product);
      }
    quality.aspect_ratio = longest / shortest;
    return quality;
  }

  void MeshQualityAccumulator::add(const CellQuality &cell)
  {
    min_jacobian = std::min(min_jacobian, cell.scaled_jacobian);
    sum_jacobian += cell.scaled_jacobian;
    max_aspect = std::max(max_aspect, cell.aspect_ratio);
    sum_aspect += cell.aspect_ratio;
    ++n_cells;
  }

  MeshQuality MeshQualityAccumulator::reduce(const MPI_Comm communicator) const
  {
    MeshQuality quality;
    quality.n_cells = dealii::Utilities::MPI::sum(n_cells, communicator);
    quality.min_scaled_jacobian = dealii::Utilities::MPI::min(min_jacobian, communicator);
    quality.max_aspect_ratio = dealii::Utilities::MPI::max(max_aspect, communicator);
    quality.mean_scaled_jacobian = dealii::Utilities::MPI::sum(sum_jacobian, communicator) / quality.n_cells;
    quality.mean_aspect_ratio = dealii::Utilities::MPI::sum(sum_aspect, communicator) / quality.n_cells;
    return quality;
  }

  template <int dim>
  MeshQuality compute_mesh_quality(const dealii::Triangulation<dim, dim> &triangulation)
  {
    MeshQualityAccumulator accumulator;
    std::array<dealii::Point<dim>, dealii::GeometryInfo<dim>::vertices_per_cell> vertices;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        for (const unsigned int v : cell->vertex_indices())
          vertices[v] = cell->vertex(v);
        accumulator.add(compute_cell_quality<dim>(
            dealii::ArrayView<const dealii::Point<dim>>(vertices.data(), vertices.size())));
      }
    return accumulator.reduce(triangulation.get_communicator());
  }

  std::ostream &operator<<(std::ostream &out, const MeshQuality &quality)
  {
    return out << "cells " << quality.n_cells << ", scaled Jacobian min " << quality.min_scaled_jacobian
               << " mean " << quality.mean_scaled_jacobian << ", aspect ratio max "
               << quality.max_aspect_ratio << " mean " << quality.mean_aspect_ratio;
  }

  template CellQuality compute_cell_quality<2>(dealii::ArrayView<const dealii::Point<2>>);
  template CellQuality compute_cell_quality<3>(dealii::ArrayView<const dealii::Point<3>>);
  template MeshQuality compute_mesh_quality(const dealii::Triangulation<2, 2> &);
  template MeshQuality compute_mesh_quality(const dealii::Triangulation<3, 3> &);
} // namespace penetrator::geometry
