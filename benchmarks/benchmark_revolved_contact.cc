// Cost of the penetrator contact in 2D and 3D: the axisymmetric contact
// against the meshed meridian (RigidSurface<2>), and the 3D contact on the
// quarter-cylinder soil against the same penetrator queried through its
// meridian (RevolvedSurface) or through its triangulated surface
// (RigidSurface<3>, R-tree). The case is the coarse one
// (parameter_files/coarse_five_blows.prm: container 0.15 m x 0.2 m, guide rod
// 2 mm, 4 mm cells near the axis, 2 mm penetrator mesh), struck at
// V = sqrt(2 W / M) from where the nose meets the soil, for the same
// simulated time in every model. CPU time (std::clock), so that the load of
// other jobs on a shared machine matters less than for wall-clock figures.
//
//   ./benchmark_revolved_contact [simulated time in ms, default 1]

#include "geometry/penetrator_surface_mesh.h"
#include "geometry/revolved_surface.h"
#include "geometry/rigid_surface.h"
#include "geometry/rigid_surface_query.h"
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
#include <string>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;

  constexpr double penetrator_mass = 0.42, impact_energy = 1.0, gravity = 9.81;

  double cpu_seconds_since(const std::clock_t start)
  {
    return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  }

  geometry::SoilDomain coarse_domain()
  {
    geometry::SoilDomain domain;
    domain.outer_radius = 0.15;
    domain.depth = 0.2;
    domain.guide_rod_radius = 0.002;
    return domain;
  }

  geometry::SoilMeshParameters coarse_sizes()
  {
    geometry::SoilMeshParameters sizes;
    sizes.size_near_axis = 0.004;
    sizes.size_far_away = 0.03;
    sizes.fine_zone_width = 0.03;
    sizes.fine_zone_depth = 0.06;
    sizes.grading_length = 0.06;
    sizes.penetrator_surface_size = 0.002;
    return sizes;
  }

  /** Height above the tip at which the meshed nose reaches @p radius. */
  double nose_height_at(const geometry::PenetratorBoundaryMesh<2> &meridian, const double radius)
  {
    for (const auto &segment : meridian.elements)
      {
        const Point<2> &a = meridian.vertices[segment[0]], &b = meridian.vertices[segment[1]];
        if (a[0] <= radius && b[0] > radius)
          return a[1] + (radius - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
      }
    return 0.0;
  }

  template <int dim>
  void measure(const char *name, const geometry::RigidSurfaceQuery<dim> &surface, const double simulated_time,
               const double tip_start)
  {
    const geometry::PenetratorShape shape(0.0175, 2.0, 0.325);
    const geometry::SoilDomain domain = coarse_domain();
    Triangulation<dim> mesh;
    if constexpr (dim == 2)
      geometry::create_triangulation(geometry::mesh_axisymmetric_soil(domain, coarse_sizes(), 0.0175), mesh);
    else
      geometry::create_triangulation(geometry::mesh_quarter_cylinder_soil(domain, coarse_sizes(), 0.0175),
                                     mesh);

    ExplicitDynamicsParameters parameters;
    parameters.density = 1800.0;
    parameters.gravity = gravity;
    parameters.mean_dilatation = true;
    parameters.absorbing_boundary_ids = {geometry::soil_boundary_id::bottom,
                                         geometry::soil_boundary_id::outer_side};
    parameters.far_field_stiffness_factor = 1.0;
    if constexpr (dim == 3)
      parameters.roller_boundary_ids = {geometry::soil_boundary_id::symmetry_plane_y,
                                        geometry::soil_boundary_id::symmetry_plane_x};
    const materials::MohrCoulombParameters soil;
    ExplicitDynamics<dim> engine(mesh, parameters, soil);
    engine.set_geostatic_stress(1.0 - std::sin(soil.friction_angle));

    // A quarter of the body in 3D (solver-level 3D blow: tests/solver/solver_level_blows.h).
    RigidBody<dim> penetrator;
    penetrator.mass = (dim == 2 ? 1.0 : 0.25) * penetrator_mass;
    penetrator.gravity = gravity;
    RigidBodyState<dim> start;
    start.position[dim - 1] = tip_start;
    start.velocity[dim - 1] = -std::sqrt(2.0 * impact_energy / penetrator_mass);
    start.acceleration[dim - 1] = -gravity;
    PenetratorContact<dim> contact(engine, MPI_COMM_SELF, surface, domain.guide_rod_radius,
                                   ContactParameters(), 30.0 * M_PI / 180.0, parameters.cfl_safety_factor,
                                   penetrator, start);

    double callback_seconds = 0.0;
    unsigned long long queried_nodes = 0;
    std::vector<Point<dim>> last_positions;
    const auto [box_lower, box_upper] = surface.bounding_box();
    engine.set_nodal_force_callback([&](const double time, const std::vector<Point<dim>> &positions,
                                        const std::vector<Tensor<1, dim>> &velocities,
                                        std::vector<Tensor<1, dim>> &forces) {
      const std::clock_t callback_start = std::clock();
      contact.apply(time, positions, velocities, forces);
      callback_seconds += cpu_seconds_since(callback_start);
      // The nodes the contact projects: those in the penetrator's bounding box.
      for (const Point<dim> &x : positions)
        {
          bool inside = true;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double coordinate = d + 1 == dim ? x[d] - contact.tip_height() : x[d];
              inside = inside && coordinate >= box_lower[d] && coordinate <= box_upper[d];
            }
          queried_nodes += inside;
        }
      last_positions = positions;
    });

    unsigned int steps = 0;
    const std::clock_t run_start = std::clock();
    while (engine.time() < simulated_time)
      {
        engine.advance();
        ++steps;
      }
    const double run_seconds = cpu_seconds_since(run_start);

    // The query alone: every node projected once.
    const std::clock_t query_start = std::clock();
    double checksum = 0.0;
    for (const Point<dim> &x : last_positions)
      checksum += surface.project(x, contact.tip_height()).signed_distance;
    const double all_queries_seconds = cpu_seconds_since(query_start);

    std::printf("%-22s %6zu nodes, %5u steps, %7.1f nodes queried a step, %4u in contact at the end; "
                "CPU per step: engine with contact %8.1f us, contact %7.1f us (%4.1f %%); "
                "contact per queried node %.3f us; one query %.3f us (checksum %.3e)\n",
                name, last_positions.size(), steps, static_cast<double>(queried_nodes) / steps,
                contact.n_active_contact_nodes(), 1e6 * run_seconds / steps, 1e6 * callback_seconds / steps,
                100.0 * callback_seconds / run_seconds, 1e6 * callback_seconds / queried_nodes,
                1e6 * all_queries_seconds / last_positions.size(), checksum);
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double simulated_time = 1e-3 * (argc > 1 ? std::atof(argv[1]) : 1.0);

  const geometry::PenetratorShape shape(0.0175, 2.0, 0.325);
  const double surface_size = coarse_sizes().penetrator_surface_size;
  const geometry::PenetratorBoundaryMesh<2> meridian =
      geometry::mesh_penetrator_meridian(shape, surface_size);
  const geometry::PenetratorBoundaryMesh<3> triangles =
      geometry::mesh_penetrator_surface(shape, surface_size);
  std::printf(
      "penetrator: %zu meridian segments, %zu triangles; %.2f ms simulated after the nose meets the soil\n",
      meridian.elements.size(), triangles.elements.size(), simulated_time * 1e3);
  const double tip_start = -nose_height_at(meridian, coarse_domain().guide_rod_radius);

  measure<2>("2D axisymmetric", geometry::RigidSurface<2>(meridian), simulated_time, tip_start);
  measure<3>("3D revolved meridian", geometry::RevolvedSurface(meridian), simulated_time, tip_start);
  measure<3>("3D triangulated", geometry::RigidSurface<3>(triangles), simulated_time, tip_start);
  return 0;
}
