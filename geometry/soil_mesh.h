#pragma once

#include "geometry/soil_domain.h"

#include <array>
#include <deal.II/base/point.h>
#include <functional>
#include <mpi.h>
#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace penetrator::geometry
{
  /** Boundary ids of the soil meshes (also what deal.II's cells carry). */
  namespace soil_boundary_id
  {
    /** r = r0: the guide rod, or the axis of symmetry when r0 = 0. */
    constexpr unsigned int axis_or_guide_rod = 1;
    constexpr unsigned int top_surface = 2;
    constexpr unsigned int bottom = 3;
    constexpr unsigned int outer_side = 4;
    /** Quarter cylinder (3D) only: the symmetry planes y = 0 and x = 0. */
    constexpr unsigned int symmetry_plane_y = 5;
    constexpr unsigned int symmetry_plane_x = 6;
  } // namespace soil_boundary_id

  /**
   * A quadrilateral (dim = 2, (r, z)) or hexahedral (dim = 3, (x, y, z)) soil
   * mesh in the soil frame of SoilDomain, as gmsh made it: cells and boundary
   * faces list vertex indices in deal.II's lexicographic order.
   */
  template <int dim>
  struct SoilMesh
  {
    std::vector<dealii::Point<dim>> vertices;
    std::vector<std::array<unsigned int, 1 << dim>> cells;
    std::vector<std::array<unsigned int, 1 << (dim - 1)>> boundary_faces;
    std::vector<unsigned int> boundary_face_ids;
  };

  /**
   * The closed boundary of a 2D (r, z) soil domain, counter-clockwise: segment
   * i runs from vertex i to vertex i + 1 (the last back to the first) and
   * carries segment_boundary_ids[i], one of soil_boundary_id.
   */
  struct SoilOutline
  {
    std::vector<dealii::Point<2>> vertices;
    std::vector<unsigned int> segment_boundary_ids;
  };

  /** The undeformed container: the rectangle [r0, outer radius] x [-depth, 0]. */
  SoilOutline rectangle_outline(const SoilDomain &domain);

  /**
   * Meshes any outline (the undeformed rectangle, or the deformed soil the
   * large-deformation solver remeshes) with quadrilaterals only (blossom
   * recombination, then one subdivision), graded: Size near the axis inside
   * the fine zone {r <= r0 + Fine zone width, z >= -Fine zone depth},
   * growing linearly over Grading length to Size far away.
   *
   * Outline vertices closer than the local size to the previous one are
   * dropped unless the boundary id changes or the outline turns by more than
   * 10 degrees there, so that remeshing an old mesh's boundary does not
   * refine it; the kept vertices are mesh vertices, the boundary of the new
   * mesh lies on the outline's segments between them.
   */
  SoilMesh<2> mesh_soil_outline(const SoilOutline &outline, const SoilMeshParameters &mesh_parameters,
                                double guide_rod_radius);

  /**
   * The outline without the vertices a coarser boundary does not need, as
   * mesh_soil_outline() uses it: a vertex stays if a boundary id changes
   * there; if the outline turns there by more than 10 degrees and it is at
   * least half a local size from the last vertex kept and from the next
   * change of boundary id (a crinkle of a deformed surface, a few tenths of
   * a cell, would leave a tiny edge beside large cells); or if it is at
   * least 1.5 local sizes from the last vertex kept. An old mesh's boundary,
   * at spacing h, thus keeps every other vertex of its straight runs, which
   * the doubled-then-subdivided mesh gives back at spacing h; straight runs
   * lose vertices without changing the domain, and remeshing does not refine
   * the boundary blow after blow.
   */
  SoilOutline thin_outline(const SoilOutline &outline, const SoilMeshParameters &mesh_parameters,
                           double guide_rod_radius);

  /** mesh_soil_outline() of the rectangle, after checking the parameters against R. */
  SoilMesh<2> mesh_axisymmetric_soil(const SoilDomain &domain, const SoilMeshParameters &mesh_parameters,
                                     double penetrator_shell_radius);

  /**
   * The 3D counterpart: a quarter of the hollow cylinder (x, y >= 0,
   * r0 <= r <= outer radius) with symmetry planes y = 0 and x = 0,
   * hexahedra from revolving the graded 2D mesh by pi/2 in layers of about
   * Size far away at the outer radius. Needs r0 > 0.
   */
  SoilMesh<3> mesh_quarter_cylinder_soil(const SoilDomain &domain, const SoilMeshParameters &mesh_parameters,
                                         double penetrator_shell_radius);

  /**
   * The half of the hollow cylinder y >= 0, revolved by pi in the same
   * layers: both its cut faces lie in the plane y = 0 (symmetry_plane_y).
   */
  SoilMesh<3> mesh_half_cylinder_soil(const SoilDomain &domain, const SoilMeshParameters &mesh_parameters,
                                      double penetrator_shell_radius);

  /**
   * Calls @p generate on rank 0 of @p communicator only (gmsh is serial and
   * keeps global state) and broadcasts the mesh, so that every rank holds the
   * identical coarse mesh a distributed triangulation needs. An exception on
   * rank 0 is rethrown on every rank (std::invalid_argument stays one).
   * Collective.
   */
  template <int dim>
  SoilMesh<dim> generate_on_root_and_broadcast(const std::function<SoilMesh<dim>()> &generate,
                                               MPI_Comm communicator);

  /**
   * Creates @p triangulation (serial or parallel::distributed, empty) from
   * the mesh, with the boundary ids of soil_boundary_id and material id 0.
   * For a distributed triangulation, every rank must pass the same mesh.
   */
  template <int dim>
  void create_triangulation(const SoilMesh<dim> &mesh, dealii::Triangulation<dim, dim> &triangulation);

  /**
   * The boundary of a 2D soil triangulation in its current vertex positions,
   * as the outline to remesh. Needs every cell (a serial triangulation or the
   * coarse mesh of a distributed one).
   */
  SoilOutline extract_outline(const dealii::Triangulation<2, 2> &triangulation);

  /**
   * The same outline with the vertices at `vertex_positions` (indexed as
   * triangulation.get_vertices(), e.g. the current configuration of a
   * deformed soil). Reads the coarse cells, artificial ones included, so
   * that every rank of an unrefined distributed triangulation gets the whole
   * outline; throws std::invalid_argument for a refined triangulation.
   */
  SoilOutline extract_outline(const dealii::Triangulation<2, 2> &triangulation,
                              const std::vector<dealii::Point<2>> &vertex_positions);
} // namespace penetrator::geometry
