// Throughput of the explicit engine, axisymmetric and 3D: quadrature-point
// updates per second (force assembly + Mohr-Coulomb update + time step), on
// one rank and on all ranks of the run, and the parallel speed-up. The 3D
// block has about as many quadrature points as the axisymmetric one (m^3
// hexahedra of 8 points against n^2 quadrilaterals of 4, m = (n^2 / 2)^(1/3)),
// so the two figures compare the cost of a point, not of a mesh. On a machine shared
// with other jobs the wall-clock figures depend on their load; the CPU-time
// figures (process CPU time summed over the ranks; MPI busy-waits, so waiting
// counts) estimate what an otherwise idle machine would give.
//
//   mpirun -np 2 ./benchmark_explicit_dynamics [axisymmetric cells per direction] [steps]

#include "solver/explicit_dynamics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <string>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;

  struct Timing
  {
    double wall_seconds;
    double cpu_seconds; ///< summed over the ranks
  };

  /**
   * Timing of `steps` steps of a geostatic block of cells^dim cells under a
   * yielding load on part of its top, absorbing on the far sides and the
   * bottom (and, in 3D, rollers on the two planes through the load's corner).
   */
  template <int dim>
  Timing time_steps(const MPI_Comm communicator, const unsigned int cells, const unsigned int steps,
                    dealii::types::global_dof_index &n_points)
  {
    parallel::distributed::Triangulation<dim> mesh(communicator);
    std::vector<unsigned int> subdivisions(dim, cells);
    Point<dim> far_corner;
    for (unsigned int d = 0; d < dim; ++d)
      far_corner[d] = 2.0;
    GridGenerator::subdivided_hyper_rectangle(mesh, subdivisions, Point<dim>(), far_corner, true);
    // Colourised faces: 2 d at x_d = 0, 2 d + 1 at x_d = 2.
    const types::boundary_id top = 2 * dim - 1, bottom = 2 * dim - 2;
    ExplicitDynamicsParameters parameters;
    parameters.density = 1800.0;
    parameters.gravity = 9.81;
    if constexpr (dim == 2)
      parameters.absorbing_boundary_ids = {1, bottom};
    else
      {
        parameters.absorbing_boundary_ids = {1, 3, bottom};
        parameters.roller_boundary_ids = {0, 2};
      }
    const penetrator::materials::MohrCoulombParameters soil;
    ExplicitDynamics<dim> engine(mesh, parameters, soil);
    engine.set_geostatic_stress(1.0 - std::sin(soil.friction_angle));
    engine.add_boundary_traction(top, [](const double, const Point<dim> &x) {
      Tensor<1, dim> traction;
      bool loaded = true;
      for (unsigned int d = 0; d + 1 < dim; ++d)
        loaded = loaded && x[d] < 0.3;
      traction[dim - 1] = loaded ? -2e5 : 0.0;
      return traction;
    });
    n_points = engine.n_quadrature_points();
    MPI_Barrier(communicator);
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    for (unsigned int n = 0; n < steps; ++n)
      engine.advance();
    const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    MPI_Barrier(communicator);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            Utilities::MPI::sum(cpu_seconds, communicator)};
  }

  /// Times the dim-dimensional block on the first rank alone and on all ranks, and prints the figures.
  template <int dim>
  void benchmark(const unsigned int cells, const unsigned int steps)
  {
    const unsigned int rank = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    MPI_Comm first_rank_only;
    MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &first_rank_only);
    dealii::types::global_dof_index n_points = 0;
    Timing serial{0.0, 0.0};
    if (rank == 0)
      {
        serial = time_steps<dim>(first_rank_only, cells, steps, n_points);
        MPI_Comm_free(&first_rank_only);
      }
    MPI_Barrier(MPI_COMM_WORLD);
    const Timing parallel = time_steps<dim>(MPI_COMM_WORLD, cells, steps, n_points);
    if (rank != 0)
      return;
    const double updates = static_cast<double>(n_points) * steps;
    if constexpr (dim == 2)
      std::printf("axisymmetric Q1, %u x %u cells", cells, cells);
    else
      std::printf("3D Q1, %u x %u x %u cells", cells, cells, cells);
    std::printf(", %llu quadrature points, %u steps\n", static_cast<unsigned long long>(n_points), steps);
    const double million = 1e-6;
    std::printf(
        "  1 rank : wall %.3f s, %.2f million quadrature-point updates/s; CPU %.3f s, %.2f million/s\n",
        serial.wall_seconds, updates / serial.wall_seconds * million, serial.cpu_seconds,
        updates / serial.cpu_seconds * million);
    std::printf("  %u ranks: wall %.3f s, %.2f million quadrature-point updates/s (%.2f million per core); "
                "CPU %.3f s, %.2f million per core-second\n",
                n_ranks, parallel.wall_seconds, updates / parallel.wall_seconds * million,
                updates / parallel.wall_seconds * million / n_ranks, parallel.cpu_seconds,
                updates / parallel.cpu_seconds * million);
    std::printf("  speed-up on %u ranks: wall %.2f; from CPU time %.2f\n", n_ranks,
                serial.wall_seconds / parallel.wall_seconds,
                n_ranks * serial.cpu_seconds / parallel.cpu_seconds);
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int cells = argc > 1 ? std::stoul(argv[1]) : 256;
  const unsigned int steps = argc > 2 ? std::stoul(argv[2]) : 100;
  benchmark<2>(cells, steps);
  const auto cells_3d = static_cast<unsigned int>(std::lround(std::cbrt(0.5 * cells * cells)));
  benchmark<3>(std::max(1u, cells_3d), steps);
  return 0;
}
