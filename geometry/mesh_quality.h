#pragma once

#include <deal.II/base/array_view.h>
#include <deal.II/base/point.h>
#include <iosfwd>
#include <limits>
#include <mpi.h>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace penetrator::geometry
{
  /**
   * Shape quality of one straight-sided quadrilateral or hexahedron.
   *
   * Scaled Jacobian: the smallest, over the cell's corners, of the
   * determinant of the unit edge vectors leaving the corner along the cell's
   * reference axes; 1 for a rectangle or box, <= 0 for an inverted or
   * degenerate corner (a parallelogram of interior angle theta: sin theta).
   * Aspect ratio: longest over shortest edge of the cell (>= 1).
   */
  struct CellQuality
  {
    double scaled_jacobian;
    double aspect_ratio;
  };

  /**
   * The quality of the cell whose 2^dim vertices, in deal.II's (lexicographic)
   * vertex order, are at @p vertices: the one implementation of the measure,
   * for a triangulation's cells and for the engine's cells in their current
   * configuration alike.
   */
  template <int dim>
  CellQuality compute_cell_quality(dealii::ArrayView<const dealii::Point<dim>> vertices);

  /**
   * Shape quality of a quadrilateral or hexahedral mesh: the extremes and
   * means of CellQuality over its cells.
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
   * Collects the qualities of one rank's cells and reduces them over the
   * ranks of a communicator into a MeshQuality.
   */
  class MeshQualityAccumulator
  {
  public:
    void add(const CellQuality &cell);
    /** The mesh's quality over the cells added on all ranks. Collective. */
    MeshQuality reduce(MPI_Comm communicator) const;

  private:
    double min_jacobian = std::numeric_limits<double>::max();
    double sum_jacobian = 0.0;
    double max_aspect = 0.0;
    double sum_aspect = 0.0;
    unsigned long long n_cells = 0;
  };

  /**
   * Quality of the active cells at their triangulation's vertex positions
   * (for the engine's meshes the reference configuration: the engine keeps
   * its displacements apart, see solver::compute_current_mesh_quality), over
   * the locally owned cells of all ranks of the triangulation's
   * communicator. Collective.
   */
  template <int dim>
  MeshQuality compute_mesh_quality(const dealii::Triangulation<dim, dim> &triangulation);

  /** One line: "cells N, scaled Jacobian min a mean b, aspect ratio max c mean d". */
  std::ostream &operator<<(std::ostream &out, const MeshQuality &quality);
} // namespace penetrator::geometry
