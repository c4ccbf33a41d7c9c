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
} // namespace penetrator::solver
