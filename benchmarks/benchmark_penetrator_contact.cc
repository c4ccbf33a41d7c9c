// Cost of the penetrator contact in a reference impact (axisymmetric, the
// reference penetrator at V = sqrt(2 W / M) into the reference regolith, the
// default soil mesh): CPU time per step of the engine with the contact, of
// the contact's callback alone, and what projecting every soil node on the
// penetrator surface would cost instead of the bounding-box prefilter. CPU
// time (std::clock), so that the load of other jobs on a shared machine
// matters less than for wall-clock figures.
//
//   ./benchmark_penetrator_contact [steps]

#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface.h"
#include "geometry/soil_domain.h"
#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;

  double cpu_seconds_since(const std::clock_t start)
  {
    return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int steps = argc > 1 ? std::atoi(argv[1]) : 1000;

  const geometry::PenetratorShape shape(0.0175, 2.0, 0.325);
  const geometry::SoilDomain domain;
  const geometry::SoilMeshParameters sizes;
  Triangulation<2> mesh;
  geometry::create_triangulation(geometry::mesh_axisymmetric_soil(domain, sizes, shape.nose.shell_radius()),
                                 mesh);

  ExplicitDynamicsParameters parameters;
  parameters.density = 1800.0;
  parameters.gravity = 9.81;
  parameters.absorbing_boundary_ids = {geometry::soil_boundary_id::bottom,
                                       geometry::soil_boundary_id::outer_side};
  const materials::MohrCoulombParameters soil;
  ExplicitDynamics<2> engine(mesh, parameters, soil);
  engine.set_geostatic_stress(1.0 - std::sin(soil.friction_angle));

  const geometry::PenetratorBoundaryMesh<2> meridian =
      geometry::mesh_penetrator_meridian(shape, sizes.penetrator_surface_size);
  const geometry::RigidSurface<2> surface(meridian);
  RigidBody<2> penetrator;
  penetrator.mass = 0.42;
  penetrator.gravity = parameters.gravity;
  RigidBodyState<2> start;
  // The nose meets the soil where it is as wide as the rod.
  for (const auto &segment : meridian.elements)
    {
      const Point<2> &a = meridian.vertices[segment[0]], &b = meridian.vertices[segment[1]];
      if (a[0] <= domain.guide_rod_radius && b[0] > domain.guide_rod_radius)
        start.position[1] = -(a[1] + (domain.guide_rod_radius - a[0]) / (b[0] - a[0]) * (b[1] - a[1]));
    }
  start.velocity[1] = -std::sqrt(2.0 * 1.0 / penetrator.mass);
  start.acceleration[1] = -penetrator.gravity;
  PenetratorContact<2> contact(engine, MPI_COMM_SELF, surface, domain.guide_rod_radius, ContactParameters(),
                               30.0 * M_PI / 180.0, parameters.cfl_safety_factor, penetrator, start);

  double callback_seconds = 0.0;
  std::vector<Point<2>> last_positions;
  engine.set_nodal_force_callback([&](const double time, const std::vector<Point<2>> &positions,
                                      const std::vector<Tensor<1, 2>> &velocities,
                                      std::vector<Tensor<1, 2>> &forces) {
    const std::clock_t callback_start = std::clock();
    contact.apply(time, positions, velocities, forces);
    callback_seconds += cpu_seconds_since(callback_start);
    last_positions = positions;
  });

  const std::clock_t run_start = std::clock();
  for (unsigned int n = 0; n < steps; ++n)
    engine.advance();
  const double run_seconds = cpu_seconds_since(run_start);

  // What the prefilter saves: one exact query for every node.
  const std::clock_t query_start = std::clock();
  double checksum = 0.0;
  for (const Point<2> &x : last_positions)
    checksum += surface.project(x, contact.tip_height()).signed_distance;
  const double all_queries_seconds = cpu_seconds_since(query_start);

  std::printf("%zu soil nodes, %u quadrature points, %u steps, tip %.3f mm, %u nodes in contact\n",
              last_positions.size(), static_cast<unsigned int>(engine.n_quadrature_points()), steps,
              contact.tip_height() * 1e3, contact.n_active_contact_nodes());
  std::printf("CPU per step: engine with contact %.1f us, contact callback %.2f us (%.1f %%)\n",
              1e6 * run_seconds / steps, 1e6 * callback_seconds / steps,
              100.0 * callback_seconds / run_seconds);
  std::printf("projecting every node instead: %.1f us per step (checksum %.3e)\n", 1e6 * all_queries_seconds,
              checksum);
  return 0;
}
