// Makes a short run directory for the ParaView test, as the penetrator run
// lays it out: solution.pvd (the soil, time values 0, 1, 2, 3), penetrator.pvd
// (the surface at its tip height for the same time values) and
// plastic_zone_solver.csv (the solver's own plastic-zone measure).
//
// The soil is an axisymmetric block of the reference Mohr-Coulomb soil under
// gravity; a rigid flat punch of the penetrator's radius (prescribed
// velocity on the top nodes it covers) is pushed down in three strokes, the
// "blows", each ending in a frame. The plastic zone under the punch grows from
// stroke to stroke. The penetrator is drawn with its tip at the punch's depth:
// a picture of where it is, not the shape that loads the soil here.
//
//   make_plastic_zone_run RUN_DIRECTORY STRAIN_THRESHOLD
// Runs on any number of MPI ranks.

#include "geometry/penetrator_surface_mesh.h"
#include "materials/mohr_coulomb_parameters.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_surface_output.h"
#include "solver/plastic_zone.h"

#include <cmath>
#include <cstdio>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <exception>
#include <filesystem>
#include <string>

namespace
{
  using namespace dealii;
  using namespace penetrator;

  constexpr double punch_radius = 0.0175;       // m, the reference penetrator's
  constexpr double block_size = 0.1;            // m, radius and depth of the soil block
  constexpr unsigned int n_cells_per_side = 20; // 5 mm cells
  constexpr double stroke = 1.5e-3;             // m per blow
  constexpr double punch_speed = 0.2;           // m/s, a tenth of a blow's impact speed
  constexpr unsigned int n_blows = 3;

  /// Boundary ids of GridGenerator::subdivided_hyper_rectangle with colorize = true.
  constexpr types::boundary_id outer_boundary = 1, bottom_boundary = 2;

  void make_run(const std::string &directory, const double strain_threshold)
  {
    parallel::distributed::Triangulation<2> mesh(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_rectangle(mesh, {n_cells_per_side, n_cells_per_side},
                                              Point<2>(0.0, -block_size), Point<2>(block_size, 0.0), true);
    const materials::MohrCoulombParameters soil; // the reference soil of DESIGN.md
    solver::ExplicitDynamicsParameters parameters;
    parameters.gravity = 9.81;
    parameters.fixed_boundary_ids = {bottom_boundary};
    parameters.roller_boundary_ids = {outer_boundary};
    solver::ExplicitDynamics<2> engine(mesh, parameters, soil);
    engine.set_geostatic_stress(1.0 - std::sin(soil.friction_angle));

    const double stroke_time = stroke / punch_speed;
    // Each stroke starts and stops smoothly, so that the soil is near rest at each frame.
    engine.prescribe_velocity(
        [](const Point<2> &x) { return std::abs(x[1]) < 1e-12 && x[0] <= punch_radius * (1.0 + 1e-9); }, 1,
        [&](const double t) {
          const double phase = std::fmod(t, 2.0 * stroke_time);
          return t < 2.0 * n_blows * stroke_time && phase < stroke_time
                     ? -punch_speed * (1.0 - std::cos(2.0 * M_PI * phase / stroke_time))
                     : 0.0;
        });

    const geometry::PenetratorShape shape(punch_radius, 2.0, 0.08);
    solver::PenetratorSurfaceOutput<2> penetrator_output(geometry::mesh_penetrator_meridian(shape, 0.002),
                                                         MPI_COMM_WORLD);
    solver::PlasticZoneTable table(directory + "/plastic_zone_solver.csv", MPI_COMM_WORLD);
    const auto write_frame = [&](const unsigned int blow) {
      const double tip_height = engine.displacement_at(Point<2>(0.0, 0.0))[1];
      engine.write_output(directory, "solution", blow, blow);
      penetrator_output.write(directory, "penetrator", blow, blow, tip_height);
      table.add(blow, solver::measure_plastic_zone(engine, strain_threshold, tip_height, MPI_COMM_WORLD));
    };
    write_frame(0);
    for (unsigned int blow = 1; blow <= n_blows; ++blow)
      {
        // The stroke, then as long again at rest.
        while (engine.time() < 2.0 * blow * stroke_time)
          engine.advance(
              std::min(engine.stable_time_step(), 2.0 * blow * stroke_time - engine.time() + 1e-12));
        write_frame(blow);
      }
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 3)
    {
      std::fprintf(stderr, "usage: %s RUN_DIRECTORY STRAIN_THRESHOLD\n", argv[0]);
      return 2;
    }
  try
    {
      const std::string directory = argv[1];
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::filesystem::create_directories(directory);
      MPI_Barrier(MPI_COMM_WORLD);
      make_run(directory, std::stod(argv[2]));
    }
  catch (const std::exception &error)
    {
      std::fprintf(stderr, "make_plastic_zone_run: %s\n", error.what());
      return 1;
    }
  return 0;
}
