#include "blow_sequence/finite_element_penetration_implementation.h"
#include "geometry/contact_boundary_snap.h"
#include "geometry/mesh_quality.h"
#include "geometry/soil_mesh.h"
#include "solver/current_mesh_quality.h"
#include "solver/state_transfer.h"

#include <algorithm>
#include <chrono>
#include <deal.II/base/mpi.h>
#include <limits>
#include <vector>

// FiniteElementPenetration::remesh: the RITSS step of a large-deformation
// run (remesh, interpolate the state, small strain again), between blows.
namespace penetrator::blow_sequence
{
  namespace
  {
    /**
     * The soil triangulation's vertices at their current positions, on every
     * rank: each rank knows those of its own cells, the maximum over the
     * ranks fills in the rest.
     */
    std::vector<dealii::Point<2>> current_vertex_positions(const dealii::Triangulation<2, 2> &triangulation,
                                                           const solver::ExplicitDynamics<2> &soil,
                                                           MPI_Comm communicator)
    {
      std::vector<double> coordinates(2 * triangulation.n_vertices(), std::numeric_limits<double>::lowest());
      auto cell = triangulation.begin_active();
      const auto next_owned_cell = [&] {
        while (cell != triangulation.end() && !cell->is_locally_owned())
          ++cell;
      };
      next_owned_cell();
      soil.for_each_cell_state([&](const solver::ExplicitDynamics<2>::CellState &state) {
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int d = 0; d < 2; ++d)
            coordinates[2 * cell->vertex_index(v) + d] = state.vertices[v][d];
        ++cell;
        next_owned_cell();
      });
      MPI_Allreduce(MPI_IN_PLACE, coordinates.data(), coordinates.size(), MPI_DOUBLE, MPI_MAX, communicator);
      std::vector<dealii::Point<2>> positions(triangulation.n_vertices());
      for (std::size_t i = 0; i < positions.size(); ++i)
        positions[i] = dealii::Point<2>(coordinates[2 * i], coordinates[2 * i + 1]);
      return positions;
    }
  } // namespace

  RemeshRecord FiniteElementPenetration::remesh(const unsigned int blow)
  {
    Implementation &m = *impl;
    const auto wall_start = std::chrono::steady_clock::now();
    RemeshRecord record;
    record.blow = blow;
    record.cells_before = m.triangulation->n_global_active_cells();
    const geometry::MeshQuality quality_before =
        solver::compute_current_mesh_quality(*m.soil, m.communicator);
    record.min_scaled_jacobian_before = quality_before.min_scaled_jacobian;
    record.max_aspect_ratio_before = quality_before.max_aspect_ratio;
    record.axial_force_before = m.contact->axial_contact_force();

    const geometry::SoilOutline outline = geometry::extract_outline(
        *m.triangulation, current_vertex_positions(*m.triangulation, *m.soil, m.communicator));
    geometry::SoilMeshParameters sizes = m.parameters.mesh;
    sizes.fine_zone_depth = std::max(sizes.fine_zone_depth,
                                     tip_depth() + m.parameters.blow_sequence.remeshing.fine_zone_below_tip);
    const double rod_radius = m.parameters.soil_domain.guide_rod_radius;
    geometry::SoilMesh<2> mesh = geometry::generate_on_root_and_broadcast<2>(
        [&] { return geometry::mesh_soil_outline(outline, sizes, rod_radius); }, m.communicator);
    // Where the old soil touched the penetrator the new boundary starts on
    // its surface: neither off it on a chord of the concave nose (struck by
    // the next blow, it rattles against the nose) nor inside it (a spring
    // loaded without work). A tenth of the near-axis size (0.4 mm in the
    // coarse case) covers the moves measured there, up to 0.27 mm.
    const geometry::ContactBoundarySnap snap = geometry::snap_contact_boundary_to_penetrator(
        mesh, outline, *m.surface, m.contact->tip_height(), 0.1 * m.parameters.mesh.size_near_axis);
    record.contact_vertices_moved = snap.vertices_moved;
    record.largest_contact_move = snap.largest_move;
    auto triangulation = std::make_unique<dealii::parallel::distributed::Triangulation<2>>(m.communicator);
    geometry::create_triangulation(mesh, *triangulation);
    // The engine starts on its triangulation's vertices, so this is the new
    // engine's current quality too.
    const geometry::MeshQuality quality_after = geometry::compute_mesh_quality(*triangulation);
    record.cells_after = triangulation->n_global_active_cells();
    record.min_scaled_jacobian_after = quality_after.min_scaled_jacobian;
    record.max_aspect_ratio_after = quality_after.max_aspect_ratio;
    if (m.parameters.blow_sequence.remeshing.reject_worse_mesh &&
        quality_after.min_scaled_jacobian < quality_before.min_scaled_jacobian)
      {
        // A remesh is for a better mesh: a worse one is not worth the
        // transfer's smoothing of the state. The current state is at rest.
        record.accepted = false;
        record.stored_energy_before = record.stored_energy_after = m.soil->stored_elastic_energy();
        record.mass_before = record.projected_mass = record.mass_after = m.soil->total_mass();
        record.axial_force_after = record.axial_force_before;
        record.wall_time =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        return record;
      }
    auto soil = std::make_unique<solver::ExplicitDynamics<2>>(*triangulation, m.parameters.engine,
                                                              m.parameters.soil.mohr_coulomb);

    const double bottom_displacement =
        m.soil->mean_boundary_displacement(geometry::soil_boundary_id::bottom, 1);
    const solver::StateTransferReport transfer = solver::transfer_state(
        *m.soil, *m.triangulation, *soil, m.parameters.soil.mohr_coulomb, m.communicator);
    record.stored_energy_before = transfer.old_stored_energy;
    record.stored_energy_after = transfer.new_stored_energy;
    record.mass_before = transfer.old_mass;
    record.projected_mass = transfer.projected_mass;
    record.mass_after = transfer.new_mass;
    record.points_pulled_inside = transfer.points_pulled_inside;
    record.returned_energy = transfer.returned_energy;
    record.points_returned = transfer.points_returned;
    record.remeshing_energy =
        soil->energy_balance().remeshing_energy - m.soil->energy_balance().remeshing_energy;

    // The contact holds the old engine: it goes first, then the engine, then its mesh.
    const solver::RigidBodyState<2> body = m.contact->body_state();
    m.contact.reset();
    m.soil = std::move(soil);
    m.triangulation = std::move(triangulation);
    m.soil_mesh = mesh;
    m.bottom_displacement_offset += bottom_displacement;
    // The boundary in contact now lies on the penetrator's surface; a vertex
    // inside it where the old soil was out of contact may start up to the
    // same tenth of the near-axis size inside, and a broken outline is still
    // refused.
    m.contact = m.make_contact(body, 0.1 * m.parameters.mesh.size_near_axis);

    record.reequilibration = m.run_until_rest(blow, m.energy_totals(), {}, true);
    record.axial_force_after = m.contact->axial_contact_force();
    record.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return record;
  }
} // namespace penetrator::blow_sequence
