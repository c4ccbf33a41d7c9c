#pragma once

#include "geometry/mesh_quality.h"
#include "solver/explicit_dynamics.h"

#include <mpi.h>

namespace penetrator::solver
{
  /**
   * Quality of the engine's soil mesh in its current configuration (reference
   * positions plus displacements, as ExplicitDynamics::for_each_cell gives
   * them): geometry::compute_cell_quality of every locally owned cell,
   * reduced over the ranks of @p communicator (the engine's triangulation's
   * communicator). The triangulation itself keeps the reference positions, so
   * geometry::compute_mesh_quality of it never changes during a run; this is
   * the measure a remeshing criterion needs. Collective.
   */
  template <int dim>
  geometry::MeshQuality compute_current_mesh_quality(const ExplicitDynamics<dim> &engine,
                                                     MPI_Comm communicator);

  /** Where the mesh is worst: for reports that name the cell. */
  template <int dim>
  struct LeastConvexCell
  {
    double scaled_jacobian;   ///< geometry::CellQuality::scaled_jacobian, dimensionless
    dealii::Point<dim> centre; ///< mean of the cell's current vertex positions, m
  };

  /**
   * The engine's cell of smallest scaled Jacobian in its current
   * configuration, over all ranks (on a tie, the lowest rank's).
   * Collective; the same answer on every rank.
   */
  template <int dim>
  LeastConvexCell<dim> find_least_convex_cell(const ExplicitDynamics<dim> &engine, MPI_Comm communicator);
} // namespace penetrator::solver
