#include "solver/current_mesh_quality.h"

#include <deal.II/base/mpi.h>
#include <limits>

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

  template <int dim>
  LeastConvexCell<dim> find_least_convex_cell(const ExplicitDynamics<dim> &engine, const MPI_Comm communicator)
  {
    LeastConvexCell<dim> least{std::numeric_limits<double>::max(), dealii::Point<dim>()};
    engine.for_each_cell([&](const dealii::ArrayView<const dealii::Point<dim>> vertices,
                             const dealii::ArrayView<const materials::MaterialPointState> &,
                             const dealii::ArrayView<const double> &) {
      const double scaled_jacobian = geometry::compute_cell_quality<dim>(vertices).scaled_jacobian;
      if (scaled_jacobian < least.scaled_jacobian)
        {
          least.scaled_jacobian = scaled_jacobian;
          least.centre = dealii::Point<dim>();
          for (const auto &vertex : vertices)
            least.centre += vertex / static_cast<double>(vertices.size());
        }
    });
    struct
    {
      double value;
      int rank;
    } mine{least.scaled_jacobian, static_cast<int>(dealii::Utilities::MPI::this_mpi_process(communicator))},
        winner{};
    MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, communicator);
    least.scaled_jacobian = winner.value;
    least.centre = dealii::Utilities::MPI::broadcast(communicator, least.centre, winner.rank);
    return least;
  }

  template geometry::MeshQuality compute_current_mesh_quality(const ExplicitDynamics<2> &, MPI_Comm);
  template geometry::MeshQuality compute_current_mesh_quality(const ExplicitDynamics<3> &, MPI_Comm);
  template LeastConvexCell<2> find_least_convex_cell(const ExplicitDynamics<2> &, MPI_Comm);
  template LeastConvexCell<3> find_least_convex_cell(const ExplicitDynamics<3> &, MPI_Comm);
} // namespace penetrator::solver
