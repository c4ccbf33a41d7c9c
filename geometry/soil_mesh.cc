#include "geometry/soil_mesh.h"

#include "base/parameter_range_check.h"
#include "geometry/gmsh_node_table.h"
#include "geometry/gmsh_session.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <gmsh.h>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace penetrator::geometry
{
  namespace
  {
    // deal.II's lexicographic vertex i is gmsh's vertex map[i] (gmsh numbers
    // the corners of a quadrilateral, and of each hexahedron face, cyclically).
    constexpr std::array<unsigned int, 4> dealii_from_gmsh_quad{{0, 1, 3, 2}};
    constexpr std::array<unsigned int, 8> dealii_from_gmsh_hex{{0, 1, 3, 2, 4, 5, 7, 6}};

    constexpr int gmsh_line = 1;
    constexpr int gmsh_quadrangle = 3;
    constexpr int gmsh_hexahedron = 5;

    double signed_area(const SoilOutline &outline)
    {
      double twice_area = 0.0;
      const std::size_t n = outline.vertices.size();
      for (std::size_t i = 0; i < n; ++i)
        {
          const auto &a = outline.vertices[i];
          const auto &b = outline.vertices[(i + 1) % n];
          twice_area += a[0] * b[1] - a[1] * b[0];
        }
      return 0.5 * twice_area;
    }

    void check_outline(const SoilOutline &outline)
    {
      if (outline.vertices.size() < 3 || outline.segment_boundary_ids.size() != outline.vertices.size())
        throw std::invalid_argument(
            "Soil outline: needs at least 3 vertices and one boundary id per segment");
      if (!(signed_area(outline) > 0.0))
        throw std::invalid_argument("Soil outline: the vertices must run counter-clockwise around the soil");
    }

    std::array<double, 2> outline_extent(const SoilOutline &outline)
    {
      dealii::Point<2> low = outline.vertices[0];
      dealii::Point<2> high = outline.vertices[0];
      for (const auto &v : outline.vertices)
        for (unsigned int d = 0; d < 2; ++d)
          {
            low[d] = std::min(low[d], v[d]);
            high[d] = std::max(high[d], v[d]);
          }
      return {{high[0] - low[0], high[1] - low[1]}};
    }

    struct GmshOutlineSurface
    {
      int surface;
      std::vector<int> curves;
    };

    // The outline as a plane surface of gmsh's built-in kernel in the plane
    // z = 0 (r as x, the soil's z as y), set to be recombined into quads.
    GmshOutlineSurface add_outline_surface(const SoilOutline &outline, const double point_size)
    {
      namespace geo = gmsh::model::geo;
      std::vector<int> points;
      for (const auto &v : outline.vertices)
        points.push_back(geo::addPoint(v[0], v[1], 0.0, point_size));
      GmshOutlineSurface result;
      for (std::size_t i = 0; i < points.size(); ++i)
        result.curves.push_back(geo::addLine(points[i], points[(i + 1) % points.size()]));
      result.surface = geo::addPlaneSurface({geo::addCurveLoop(result.curves)});
      geo::mesh::setRecombine(2, result.surface);
      return result;
    }

    // Sizes from the fine zone alone (not from the outline's points, which the
    // remeshing path places at the old mesh's boundary vertices), with a
    // linear transition of Grading length outside the zone.
    void set_graded_size_field(const SoilMeshParameters &parameters, const double guide_rod_radius,
                               const double extent, const double size_factor)
    {
      namespace field = gmsh::model::mesh::field;
      const int box = field::add("Box");
      field::setNumber(box, "VIn", size_factor * parameters.size_near_axis);
      field::setNumber(box, "VOut", size_factor * parameters.size_far_away);
      field::setNumber(box, "XMin", -extent);
      field::setNumber(box, "XMax", guide_rod_radius + parameters.fine_zone_width);
      field::setNumber(box, "YMin", -parameters.fine_zone_depth);
      field::setNumber(box, "YMax", extent);
      field::setNumber(box, "ZMin", -extent);
      field::setNumber(box, "ZMax", extent);
      field::setNumber(box, "Thickness", parameters.grading_length);
      field::setAsBackgroundMesh(box);
      gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
      // Frontal-Delaunay (6) with blossom recombination; gmsh 4.8.4's
      // Frontal-Delaunay for quads (8) crashes on recombined rectangles.
      gmsh::option::setNumber("Mesh.Algorithm", 6);
      gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);
    }

    std::vector<std::size_t> element_nodes(const int element_type, const int entity_tag)
    {
      std::vector<std::size_t> element_tags;
      std::vector<std::size_t> node_tags;
      gmsh::model::mesh::getElementsByType(element_type, element_tags, node_tags, entity_tag);
      return node_tags;
    }

    // The size the graded field asks for at point p, as gmsh's Box field
    // computes it: constant inside the zone, linear over the thickness.
    double graded_size(const SoilMeshParameters &parameters, const double guide_rod_radius,
                       const dealii::Point<2> &p)
    {
      const double beyond_width = std::max(0.0, p[0] - (guide_rod_radius + parameters.fine_zone_width));
      const double below_depth = std::max(0.0, -parameters.fine_zone_depth - p[1]);
      const double distance = std::hypot(beyond_width, below_depth);
      return parameters.size_near_axis + (parameters.size_far_away - parameters.size_near_axis) *
                                             std::min(1.0, distance / parameters.grading_length);
    }

    void require_only(const int element_type, const int dim, const int entity_tag, const char *what)
    {
      std::vector<int> types;
      gmsh::model::mesh::getElementTypes(types, dim, entity_tag);
      for (const int type : types)
        if (type != element_type)
          {
            std::ostringstream message;
            message << "gmsh left " << element_nodes(type, entity_tag).size()
                    << " nodes of cells of gmsh type " << type << " besides the " << what
                    << " in the soil mesh: its recombination failed";
            throw std::runtime_error(message.str());
          }
    }

    template <std::size_t n>
    std::vector<std::array<unsigned int, n>> renumbered(const std::vector<std::size_t> &gmsh_nodes,
                                                        const std::array<unsigned int, n> &dealii_from_gmsh,
                                                        GmshNodeTable &nodes)
    {
      std::vector<std::array<unsigned int, n>> result(gmsh_nodes.size() / n);
      for (std::size_t e = 0; e < result.size(); ++e)
        for (unsigned int i = 0; i < n; ++i)
          result[e][i] = nodes.index(gmsh_nodes[n * e + dealii_from_gmsh[i]]);
      return result;
    }

    template <int dim, std::size_t n>
    void append_boundary_faces(SoilMesh<dim> &mesh, const std::vector<std::array<unsigned int, n>> &faces,
                               const unsigned int boundary_id)
    {
      mesh.boundary_faces.insert(mesh.boundary_faces.end(), faces.begin(), faces.end());
      mesh.boundary_face_ids.insert(mesh.boundary_face_ids.end(), faces.size(), boundary_id);
    }
  } // namespace

  SoilOutline rectangle_outline(const SoilDomain &domain)
  {
    const double r0 = domain.guide_rod_radius;
    const double r1 = domain.outer_radius;
    const double bottom = -domain.depth;
    SoilOutline outline;
    outline.vertices = {dealii::Point<2>(r0, bottom), dealii::Point<2>(r1, bottom), dealii::Point<2>(r1, 0.0),
                        dealii::Point<2>(r0, 0.0)};
    outline.segment_boundary_ids = {soil_boundary_id::bottom, soil_boundary_id::outer_side,
                                    soil_boundary_id::top_surface, soil_boundary_id::axis_or_guide_rod};
    return outline;
  }

  SoilOutline thin_outline(const SoilOutline &outline, const SoilMeshParameters &parameters,
                           const double guide_rod_radius)
  {
    const std::size_t n = outline.vertices.size();
    const auto vertex = [&](const std::size_t i) -> const dealii::Point<2> & {
      return outline.vertices[i % n];
    };
    // Where the boundary id changes the vertex always stays; where the
    // outline only turns, it stays if it is at least half a local size from
    // its kept neighbours, so that the crinkles of a deformed surface (a few
    // tenths of a cell) do not leave tiny boundary edges beside large cells.
    std::vector<bool> id_changes(n, false), turns(n, false);
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::size_t previous = (i + n - 1) % n;
        const dealii::Tensor<1, 2> in = vertex(i) - vertex(previous);
        const dealii::Tensor<1, 2> out = vertex(i + 1) - vertex(i);
        id_changes[i] = outline.segment_boundary_ids[previous] != outline.segment_boundary_ids[i];
        turns[i] = in * out < std::cos(10.0 * M_PI / 180.0) * in.norm() * out.norm();
      }
    std::size_t start = 0;
    while (start < n && !id_changes[start])
      ++start;
    if (start == n)
      for (start = 0; start < n && !turns[start];)
        ++start;
    start %= n;

    SoilOutline result;
    for (std::size_t k = 0; k < n; ++k)
      {
        const std::size_t i = (start + k) % n;
        const double size = graded_size(parameters, guide_rod_radius, vertex(i));
        const double from_last = result.vertices.empty() ? std::numeric_limits<double>::max()
                                                         : result.vertices.back().distance(vertex(i));
        std::size_t next_fixed = i + 1;
        while (!id_changes[next_fixed % n] && next_fixed < i + n)
          ++next_fixed;
        const double to_next_fixed = vertex(next_fixed).distance(vertex(i));
        const bool far_enough = from_last >= 1.5 * size;
        const bool closes_too_short_a_gap = vertex(start).distance(vertex(i)) < 0.75 * size;
        const bool kept_turn = turns[i] && from_last >= 0.5 * size && to_next_fixed >= 0.5 * size;
        if (k == 0 || id_changes[i] || kept_turn || (far_enough && !closes_too_short_a_gap))
          {
            result.vertices.push_back(vertex(i));
            result.segment_boundary_ids.push_back(outline.segment_boundary_ids[i]);
          }
      }
    return result;
  }

  SoilMesh<2> mesh_soil_outline(const SoilOutline &given_outline, const SoilMeshParameters &mesh_parameters,
                                const double guide_rod_radius)
  {
    check_outline(given_outline);
    const auto extent = outline_extent(given_outline);
    mesh_parameters.check(extent[0], extent[1]);
    const SoilOutline outline = thin_outline(given_outline, mesh_parameters, guide_rod_radius);

    return rethrowing_gmsh_errors([&] {
      const GmshSession session("soil_outline");
      const GmshOutlineSurface surface = add_outline_surface(outline, mesh_parameters.size_far_away);
      gmsh::model::geo::synchronize();
      // Blossom recombination of an arbitrary outline's triangles leaves some
      // unpaired; subdividing the recombined mesh (each quad into 4, each
      // triangle into 3 quads) gives quadrilaterals only, from a mesh of twice
      // the requested sizes.
      set_graded_size_field(mesh_parameters, guide_rod_radius, 10.0 * (extent[0] + extent[1]), 2.0);
      gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 1);
      // Segments up to 1.5 times the doubled size stay one element each: gmsh
      // would split one a little longer than the size in two, refining the
      // boundary on every remeshing.
      for (std::size_t i = 0; i < surface.curves.size(); ++i)
        {
          const auto &a = outline.vertices[i];
          const auto &b = outline.vertices[(i + 1) % outline.vertices.size()];
          if (a.distance(b) < 3.0 * graded_size(mesh_parameters, guide_rod_radius, 0.5 * (a + b)))
            gmsh::model::mesh::setTransfiniteCurve(surface.curves[i], 2);
        }
      gmsh::model::mesh::generate(2);
      require_only(gmsh_quadrangle, 2, surface.surface, "quadrilaterals");

      SoilMesh<2> mesh;
      GmshNodeTable nodes;
      mesh.cells = renumbered(element_nodes(gmsh_quadrangle, surface.surface), dealii_from_gmsh_quad, nodes);
      for (std::size_t i = 0; i < surface.curves.size(); ++i)
        append_boundary_faces(mesh,
                              renumbered(element_nodes(gmsh_line, surface.curves[i]),
                                         std::array<unsigned int, 2>{{0, 1}}, nodes),
                              outline.segment_boundary_ids[i]);
      for (const auto &x : nodes.used_coordinates())
        mesh.vertices.emplace_back(x[0], x[1]);
      return mesh;
    });
  }

  SoilMesh<2> mesh_axisymmetric_soil(const SoilDomain &domain, const SoilMeshParameters &mesh_parameters,
                                     const double penetrator_shell_radius)
  {
    domain.check(penetrator_shell_radius);
    return mesh_soil_outline(rectangle_outline(domain), mesh_parameters, domain.guide_rod_radius);
  }

  namespace
  {
    /**
     * The hollow cylinder's part 0 <= azimuth <= quarter_turns pi / 2 about
     * the z axis, from the plane y = 0 on, revolved a quarter turn at a time
     * (gmsh's built-in kernel makes no arc of pi or more).
     */
    SoilMesh<3> mesh_revolved_soil(const SoilDomain &domain, const SoilMeshParameters &mesh_parameters,
                                   const double penetrator_shell_radius, const unsigned int quarter_turns)
    {
      domain.check(penetrator_shell_radius);
      base::require_in_range(
          domain.guide_rod_radius > 0.0, "Soil domain/Guide-rod radius", domain.guide_rod_radius, "m",
          base::range_text('(', 0.0, penetrator_shell_radius, ')', "m for the 3D soil mesh"));
      const SoilOutline outline = rectangle_outline(domain);
      mesh_parameters.check(domain.outer_radius - domain.guide_rod_radius, domain.depth);

      return rethrowing_gmsh_errors([&] {
        const GmshSession session("soil_revolved");
        const GmshOutlineSurface surface = add_outline_surface(outline, mesh_parameters.size_far_away);
        const int layers = std::max(
            2, static_cast<int>(std::ceil(0.5 * M_PI * domain.outer_radius / mesh_parameters.size_far_away)));
        // Revolving the plane (x = r, y = z) about the y axis by -pi/2 sweeps
        // it into z >= 0; the coordinates are permuted below so that the axis
        // becomes z and z >= 0 becomes y >= 0. Per swept surface gmsh returns
        // the turned copy, the volume, then one surface per boundary curve in
        // the curve loop's order.
        std::vector<gmsh::vectorpair> turns(quarter_turns);
        int section = surface.surface;
        for (gmsh::vectorpair &swept : turns)
          {
            gmsh::model::geo::revolve({{2, section}}, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -0.5 * M_PI, swept,
                                      {layers}, {}, true);
            if (swept.size() != surface.curves.size() + 2 || swept[1].first != 3)
              throw std::logic_error("gmsh's revolution of the soil section returned unexpected entities");
            section = swept[0].second;
          }
        gmsh::model::geo::synchronize();
        set_graded_size_field(mesh_parameters, domain.guide_rod_radius,
                              10.0 * (domain.outer_radius + domain.depth), 1.0);
        gmsh::model::mesh::generate(3);

        SoilMesh<3> mesh;
        GmshNodeTable nodes;
        for (const gmsh::vectorpair &swept : turns)
          {
            require_only(gmsh_hexahedron, 3, swept[1].second, "hexahedra");
            const auto cells =
                renumbered(element_nodes(gmsh_hexahedron, swept[1].second), dealii_from_gmsh_hex, nodes);
            mesh.cells.insert(mesh.cells.end(), cells.begin(), cells.end());
          }
        const auto add_surface = [&](const int tag, const unsigned int boundary_id) {
          append_boundary_faces(mesh,
                                renumbered(element_nodes(gmsh_quadrangle, tag), dealii_from_gmsh_quad, nodes),
                                boundary_id);
        };
        add_surface(surface.surface, soil_boundary_id::symmetry_plane_y);
        // The last turned copy: the plane x = 0 after a quarter turn, y = 0 (x < 0) after a half.
        add_surface(section, quarter_turns == 1 ? soil_boundary_id::symmetry_plane_x
                                                : soil_boundary_id::symmetry_plane_y);
        for (const gmsh::vectorpair &swept : turns)
          for (std::size_t i = 0; i < surface.curves.size(); ++i)
            add_surface(swept[2 + i].second, outline.segment_boundary_ids[i]);
        for (const auto &x : nodes.used_coordinates())
          mesh.vertices.emplace_back(x[0], x[2], x[1]);
        return mesh;
      });
    }
  } // namespace

  SoilMesh<3> mesh_quarter_cylinder_soil(const SoilDomain &domain, const SoilMeshParameters &mesh_parameters,
                                         const double penetrator_shell_radius)
  {
    return mesh_revolved_soil(domain, mesh_parameters, penetrator_shell_radius, 1);
  }

  SoilMesh<3> mesh_half_cylinder_soil(const SoilDomain &domain, const SoilMeshParameters &mesh_parameters,
                                      const double penetrator_shell_radius)
  {
    return mesh_revolved_soil(domain, mesh_parameters, penetrator_shell_radius, 2);
  }

  namespace
  {
    template <std::size_t n>
    void flatten(const std::vector<std::array<unsigned int, n>> &lists, std::vector<unsigned int> &out)
    {
      out.push_back(static_cast<unsigned int>(lists.size()));
      for (const auto &list : lists)
        out.insert(out.end(), list.begin(), list.end());
    }

    template <std::size_t n>
    std::size_t unflatten(const std::vector<unsigned int> &in, std::size_t position,
                          std::vector<std::array<unsigned int, n>> &lists)
    {
      lists.resize(in[position++]);
      for (auto &list : lists)
        for (auto &entry : list)
          entry = in[position++];
      return position;
    }
  } // namespace

  template <int dim>
  SoilMesh<dim> generate_on_root_and_broadcast(const std::function<SoilMesh<dim>()> &generate,
                                               const MPI_Comm communicator)
  {
    const bool root = dealii::Utilities::MPI::this_mpi_process(communicator) == 0;
    SoilMesh<dim> mesh;
    // 0: success, 1: a user error (std::invalid_argument), 2: anything else.
    std::pair<int, std::string> failure{0, ""};
    if (root)
      {
        try
          {
            mesh = generate();
          }
        catch (const std::invalid_argument &error)
          {
            failure = {1, error.what()};
          }
        catch (const std::exception &error)
          {
            failure = {2, error.what()};
          }
        catch (...)
          {
            failure = {2, "unknown exception while generating the soil mesh"};
          }
      }
    failure = dealii::Utilities::MPI::broadcast(communicator, failure, 0);
    if (failure.first == 1)
      throw std::invalid_argument(failure.second);
    if (failure.first == 2)
      throw std::runtime_error(failure.second);

    std::vector<double> coordinates;
    std::vector<unsigned int> topology;
    if (root)
      {
        for (const auto &v : mesh.vertices)
          for (unsigned int d = 0; d < dim; ++d)
            coordinates.push_back(v[d]);
        flatten(mesh.cells, topology);
        flatten(mesh.boundary_faces, topology);
        topology.insert(topology.end(), mesh.boundary_face_ids.begin(), mesh.boundary_face_ids.end());
      }
    coordinates = dealii::Utilities::MPI::broadcast(communicator, coordinates, 0);
    topology = dealii::Utilities::MPI::broadcast(communicator, topology, 0);
    if (!root)
      {
        mesh.vertices.resize(coordinates.size() / dim);
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
          for (unsigned int d = 0; d < dim; ++d)
            mesh.vertices[i][d] = coordinates[dim * i + d];
        std::size_t position = unflatten(topology, 0, mesh.cells);
        position = unflatten(topology, position, mesh.boundary_faces);
        mesh.boundary_face_ids.assign(topology.begin() + position, topology.end());
      }
    return mesh;
  }

  template <int dim>
  void create_triangulation(const SoilMesh<dim> &mesh, dealii::Triangulation<dim, dim> &triangulation)
  {
    std::vector<dealii::Point<dim>> vertices = mesh.vertices;
    std::vector<dealii::CellData<dim>> cells(mesh.cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c)
      {
        cells[c].vertices.assign(mesh.cells[c].begin(), mesh.cells[c].end());
        cells[c].material_id = 0;
      }
    dealii::SubCellData boundary;
    for (std::size_t f = 0; f < mesh.boundary_faces.size(); ++f)
      {
        dealii::CellData<dim - 1> face;
        face.vertices.assign(mesh.boundary_faces[f].begin(), mesh.boundary_faces[f].end());
        face.boundary_id = static_cast<dealii::types::boundary_id>(mesh.boundary_face_ids[f]);
        if constexpr (dim == 2)
          boundary.boundary_lines.push_back(face);
        else
          boundary.boundary_quads.push_back(face);
      }
    dealii::GridTools::invert_all_negative_measure_cells(vertices, cells);
    dealii::GridTools::consistently_order_cells(cells);
    triangulation.create_triangulation(vertices, cells, boundary);
  }

  SoilOutline extract_outline(const dealii::Triangulation<2, 2> &triangulation)
  {
    return extract_outline(triangulation, triangulation.get_vertices());
  }

  SoilOutline extract_outline(const dealii::Triangulation<2, 2> &triangulation,
                              const std::vector<dealii::Point<2>> &vertex_positions)
  {
    if (triangulation.n_levels() > 1)
      throw std::invalid_argument("extract_outline: the triangulation is refined; it needs the coarse mesh");
    if (vertex_positions.size() != triangulation.n_vertices())
      throw std::invalid_argument("extract_outline: " + std::to_string(vertex_positions.size()) +
                                  " vertex positions for a triangulation of " +
                                  std::to_string(triangulation.n_vertices()) + " vertices");
    // Boundary edge a -> b with the soil on its left, keyed by a.
    std::map<unsigned int, std::pair<unsigned int, unsigned int>> next_vertex_and_id;
    std::map<unsigned int, dealii::Point<2>> position;
    for (auto cell = triangulation.begin(0); cell != triangulation.end(0); ++cell)
      {
        dealii::Point<2> centre;
        for (const unsigned int v : cell->vertex_indices())
          centre += vertex_positions[cell->vertex_index(v)] / double(cell->n_vertices());
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto face = cell->face(f);
              unsigned int a = face->vertex_index(0);
              unsigned int b = face->vertex_index(1);
              dealii::Point<2> pa = vertex_positions[a];
              dealii::Point<2> pb = vertex_positions[b];
              const dealii::Tensor<1, 2> along = pb - pa;
              const dealii::Tensor<1, 2> inward = centre - pa;
              if (along[0] * inward[1] - along[1] * inward[0] < 0.0)
                {
                  std::swap(a, b);
                  std::swap(pa, pb);
                }
              next_vertex_and_id[a] = {b, face->boundary_id()};
              position[a] = pa;
            }
      }
    if (next_vertex_and_id.empty())
      throw std::invalid_argument("extract_outline: the triangulation has no boundary");

    SoilOutline outline;
    const unsigned int start = next_vertex_and_id.begin()->first;
    unsigned int current = start;
    do
      {
        const auto step = next_vertex_and_id.find(current);
        if (step == next_vertex_and_id.end() || outline.vertices.size() > next_vertex_and_id.size())
          throw std::runtime_error("extract_outline: the boundary is not one closed curve");
        outline.vertices.push_back(position[current]);
        outline.segment_boundary_ids.push_back(step->second.second);
        current = step->second.first;
      }
    while (current != start);
    if (outline.vertices.size() != next_vertex_and_id.size())
      throw std::runtime_error("extract_outline: the boundary is not one closed curve");
    return outline;
  }

  template SoilMesh<2> generate_on_root_and_broadcast(const std::function<SoilMesh<2>()> &, MPI_Comm);
  template SoilMesh<3> generate_on_root_and_broadcast(const std::function<SoilMesh<3>()> &, MPI_Comm);
  template void create_triangulation(const SoilMesh<2> &, dealii::Triangulation<2, 2> &);
  template void create_triangulation(const SoilMesh<3> &, dealii::Triangulation<3, 3> &);
} // namespace penetrator::geometry
