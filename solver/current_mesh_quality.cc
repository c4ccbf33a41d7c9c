#include "solver/current_mesh_quality.h"

namespace penetrator::solver
{
  template <int dim>
  geometry::MeshQuality compute_current_mesh_quality(const ExplicitDynamics<dim> &engine,
                                                     const MPI_Comm communicator)
  {
    geometry::MeshQualityAccumulator accumulator;
    engine.for_each_cell([&](const dealii::ArrayView<const dealii::Point<dim>> vertices,
                             const dealii::ArrayView<const materials::MaterialPointState> &,
                             const dealii::ArrayView<const double> &) {
      accumulator.add(geometry::compute_cell_quality<dim>(vertices));
    });
    return accumulator.reduce(communicator);
  }

  template geometry::MeshQuality compute_current_mesh_quality(const ExplicitDynamics<2> &, MPI_Comm);
  template geometry::MeshQuality compute_current_mesh_quality(const ExplicitDynamics<3> &, MPI_Comm);
} // namespace penetrator::solver
