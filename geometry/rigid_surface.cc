#include "geometry/rigid_surface.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/bounding_box.h>
#include <deal.II/numerics/rtree.h>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace penetrator::geometry
{
  namespace
  {
    using dealii::Point;
    using dealii::Tensor;

    /** Which part of an element the closest point lies on. */
    enum class FeatureKind
    {
      element_interior,
      edge,
      vertex
    };

    template <int dim>
    struct Candidate
    {
      double distance_squared = std::numeric_limits<double>::infinity();
      Point<dim> point;
      unsigned int element = 0;
      FeatureKind kind = FeatureKind::element_interior;
      // Local vertex for FeatureKind::vertex, local edge k (from vertex k to
      // k + 1) for FeatureKind::edge.
      unsigned int local_index = 0;
    };

    template <int dim>
    Tensor<1, dim> normalized(const Tensor<1, dim> &t)
    {
      const double norm = t.norm();
      return norm > 0.0 ? t / norm : t;
    }

    // Closest point of segment [a, b]; the end points are features of their own
    // so that the sign there uses the vertex pseudo-normal.
    Candidate<2> closest_on_segment(const Point<2> &p, const Point<2> &a, const Point<2> &b)
    {
      const Tensor<1, 2> ab = b - a;
      const double t = (p - a) * ab / ab.norm_square();
      Candidate<2> candidate;
      if (t <= 0.0)
        {
          candidate.point = a;
          candidate.kind = FeatureKind::vertex;
          candidate.local_index = 0;
        }
      else if (t >= 1.0)
        {
          candidate.point = b;
          candidate.kind = FeatureKind::vertex;
          candidate.local_index = 1;
        }
      else
        candidate.point = a + t * ab;
      candidate.distance_squared = p.distance_square(candidate.point);
      return candidate;
    }

    // Closest point of triangle (a, b, c) by its Voronoi regions (vertex, edge,
    // interior), in barycentric terms.
    Candidate<3> closest_on_triangle(const Point<3> &p, const Point<3> &a, const Point<3> &b,
                                     const Point<3> &c)
    {
      Candidate<3> candidate;
      const auto finish = [&](const Point<3> &x, const FeatureKind kind, const unsigned int local_index) {
        candidate.point = x;
        candidate.kind = kind;
        candidate.local_index = local_index;
        candidate.distance_squared = p.distance_square(x);
        return candidate;
      };
      const Tensor<1, 3> ab = b - a;
      const Tensor<1, 3> ac = c - a;
      const Tensor<1, 3> ap = p - a;
      const double d1 = ab * ap;
      const double d2 = ac * ap;
      if (d1 <= 0.0 && d2 <= 0.0)
        return finish(a, FeatureKind::vertex, 0);

      const Tensor<1, 3> bp = p - b;
      const double d3 = ab * bp;
      const double d4 = ac * bp;
      if (d3 >= 0.0 && d4 <= d3)
        return finish(b, FeatureKind::vertex, 1);

      const double vc = d1 * d4 - d3 * d2;
      if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return finish(a + (d1 / (d1 - d3)) * ab, FeatureKind::edge, 0);

      const Tensor<1, 3> cp = p - c;
      const double d5 = ab * cp;
      const double d6 = ac * cp;
      if (d6 >= 0.0 && d5 <= d6)
        return finish(c, FeatureKind::vertex, 2);

      const double vb = d5 * d2 - d1 * d6;
      if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return finish(a + (d2 / (d2 - d6)) * ac, FeatureKind::edge, 2);

      const double va = d3 * d6 - d5 * d4;
      if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return finish(b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), FeatureKind::edge, 1);

      const double denominator = 1.0 / (va + vb + vc);
      return finish(a + (vb * denominator) * ab + (vc * denominator) * ac, FeatureKind::element_interior, 0);
    }

    Candidate<2> closest_on_element(const PenetratorBoundaryMesh<2> &mesh, const unsigned int e,
                                    const Point<2> &p)
    {
      const auto &element = mesh.elements[e];
      Candidate<2> candidate = closest_on_segment(p, mesh.vertices[element[0]], mesh.vertices[element[1]]);
      candidate.element = e;
      return candidate;
    }

    Candidate<3> closest_on_element(const PenetratorBoundaryMesh<3> &mesh, const unsigned int e,
                                    const Point<3> &p)
    {
      const auto &element = mesh.elements[e];
      Candidate<3> candidate = closest_on_triangle(p, mesh.vertices[element[0]], mesh.vertices[element[1]],
                                                   mesh.vertices[element[2]]);
      candidate.element = e;
      return candidate;
    }

    template <int dim>
    double distance_squared_to_box(const dealii::BoundingBox<dim> &box, const Point<dim> &p)
    {
      const auto &[low, high] = box.get_boundary_points();
      double result = 0.0;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double outside = std::max({0.0, low[d] - p[d], p[d] - high[d]});
          result += outside * outside;
        }
      return result;
    }
  } // namespace

  template <int dim>
  struct RigidSurface<dim>::Implementation
  {
    explicit Implementation(PenetratorBoundaryMesh<dim> boundary_mesh);

    Tensor<1, dim> pseudo_normal(const Candidate<dim> &candidate) const;
    SurfaceProjection<dim> finish(const Candidate<dim> &candidate, const Point<dim> &local_point,
                                  bool mirrored, double tip_height) const;
    void compute_pseudo_normals();

    PenetratorBoundaryMesh<dim> mesh;
    std::vector<Tensor<1, dim>> element_normals;
    std::vector<Tensor<1, dim>> vertex_normals;
    // dim = 3 only: per triangle, the pseudo-normal of its edge k.
    std::vector<std::array<Tensor<1, dim>, 3>> edge_normals;
    dealii::RTree<std::pair<dealii::BoundingBox<dim>, unsigned int>> tree;
    double length_scale = 0.0;
    std::pair<Point<dim>, Point<dim>> extent;
  };

  template <>
  void RigidSurface<2>::Implementation::compute_pseudo_normals()
  {
    element_normals.resize(mesh.elements.size());
    vertex_normals.assign(mesh.vertices.size(), Tensor<1, 2>());
    std::vector<unsigned int> segments_at_vertex(mesh.vertices.size(), 0);
    for (unsigned int e = 0; e < mesh.elements.size(); ++e)
      {
        const Tensor<1, 2> t = mesh.vertices[mesh.elements[e][1]] - mesh.vertices[mesh.elements[e][0]];
        element_normals[e] = normalized(Tensor<1, 2>({t[1], -t[0]}));
        for (const unsigned int v : mesh.elements[e])
          {
            vertex_normals[v] += element_normals[e];
            ++segments_at_vertex[v];
          }
      }
    // An end of the meridian lies on the axis; its other neighbour is the
    // mirror image of its one segment.
    for (unsigned int v = 0; v < mesh.vertices.size(); ++v)
      if (segments_at_vertex[v] == 1)
        {
          if (std::abs(mesh.vertices[v][0]) > 1e-9 * length_scale)
            throw std::invalid_argument("RigidSurface: the meridian must start and end on the axis");
          vertex_normals[v][0] = 0.0;
        }
    for (auto &normal : vertex_normals)
      normal = normalized(normal);
  }

  template <>
  void RigidSurface<3>::Implementation::compute_pseudo_normals()
  {
    element_normals.resize(mesh.elements.size());
    edge_normals.resize(mesh.elements.size());
    vertex_normals.assign(mesh.vertices.size(), Tensor<1, 3>());
    std::map<std::pair<unsigned int, unsigned int>, Tensor<1, 3>> normal_sum_of_edge;
    for (unsigned int e = 0; e < mesh.elements.size(); ++e)
      {
        const auto &element = mesh.elements[e];
        const Point<3> &a = mesh.vertices[element[0]];
        element_normals[e] = normalized(
            dealii::cross_product_3d(mesh.vertices[element[1]] - a, mesh.vertices[element[2]] - a));
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int v = element[k];
            const Tensor<1, 3> to_next = mesh.vertices[element[(k + 1) % 3]] - mesh.vertices[v];
            const Tensor<1, 3> to_previous = mesh.vertices[element[(k + 2) % 3]] - mesh.vertices[v];
            const double cosine = normalized(to_next) * normalized(to_previous);
            vertex_normals[v] += std::acos(std::clamp(cosine, -1.0, 1.0)) * element_normals[e];
            normal_sum_of_edge[std::minmax(v, element[(k + 1) % 3])] += element_normals[e];
          }
      }
    for (unsigned int e = 0; e < mesh.elements.size(); ++e)
      for (unsigned int k = 0; k < 3; ++k)
        edge_normals[e][k] =
            normalized(normal_sum_of_edge[std::minmax(mesh.elements[e][k], mesh.elements[e][(k + 1) % 3])]);
    for (auto &normal : vertex_normals)
      normal = normalized(normal);
  }

  template <int dim>
  RigidSurface<dim>::Implementation::Implementation(PenetratorBoundaryMesh<dim> boundary_mesh)
      : mesh(std::move(boundary_mesh))
  {
    if (mesh.elements.empty())
      throw std::invalid_argument("RigidSurface: the penetrator boundary mesh has no elements");
    std::vector<std::pair<dealii::BoundingBox<dim>, unsigned int>> boxes;
    boxes.reserve(mesh.elements.size());
    for (unsigned int e = 0; e < mesh.elements.size(); ++e)
      {
        std::vector<Point<dim>> corners;
        for (const unsigned int v : mesh.elements[e])
          corners.push_back(mesh.vertices[v]);
        boxes.emplace_back(dealii::BoundingBox<dim>(corners), e);
      }
    const dealii::BoundingBox<dim> whole(mesh.vertices);
    extent = whole.get_boundary_points();
    length_scale = extent.first.distance(extent.second);
    tree = dealii::pack_rtree(boxes);
    compute_pseudo_normals();
  }

  template <int dim>
  Tensor<1, dim> RigidSurface<dim>::Implementation::pseudo_normal(const Candidate<dim> &candidate) const
  {
    switch (candidate.kind)
      {
      case FeatureKind::vertex:
        return vertex_normals[mesh.elements[candidate.element][candidate.local_index]];
      case FeatureKind::edge:
        return edge_normals[candidate.element][candidate.local_index];
      default:
        return element_normals[candidate.element];
      }
  }

  template <int dim>
  SurfaceProjection<dim>
  RigidSurface<dim>::Implementation::finish(const Candidate<dim> &candidate, const Point<dim> &local_point,
                                            const bool mirrored, const double tip_height) const
  {
    const Tensor<1, dim> surface_normal = pseudo_normal(candidate);
    const Tensor<1, dim> offset = local_point - candidate.point;
    const double distance = std::sqrt(candidate.distance_squared);
    const double sign = offset * surface_normal >= 0.0 ? 1.0 : -1.0;

    SurfaceProjection<dim> projection;
    projection.signed_distance = sign * distance;
    // On the surface the offset has no direction: the feature's normal is the
    // limit from either side.
    projection.outward_normal = distance > 1e-12 * length_scale ? (sign / distance) * offset : surface_normal;
    projection.closest_point = candidate.point;
    projection.closest_point[dim - 1] += tip_height;
    projection.part = mesh.element_parts[candidate.element];
    if (mirrored)
      {
        projection.closest_point[0] = -projection.closest_point[0];
        projection.outward_normal[0] = -projection.outward_normal[0];
      }
    return projection;
  }

  template <int dim>
  RigidSurface<dim>::RigidSurface(PenetratorBoundaryMesh<dim> mesh)
      : implementation_(std::make_unique<Implementation>(std::move(mesh)))
  {
  }

  template <int dim>
  RigidSurface<dim>::~RigidSurface() = default;

  template <int dim>
  RigidSurface<dim>::RigidSurface(RigidSurface &&) noexcept = default;

  template <int dim>
  RigidSurface<dim> &RigidSurface<dim>::operator=(RigidSurface &&) noexcept = default;

  template <int dim>
  const PenetratorBoundaryMesh<dim> &RigidSurface<dim>::mesh() const
  {
    return implementation_->mesh;
  }

  template <int dim>
  std::pair<Point<dim>, Point<dim>> RigidSurface<dim>::bounding_box() const
  {
    return implementation_->extent;
  }

  template <int dim>
  const PenetratorBoundaryMesh<2> *RigidSurface<dim>::meridian() const
  {
    if constexpr (dim == 2)
      return &implementation_->mesh;
    else
      return nullptr;
  }

  namespace
  {
    // The query point in the penetrator's frame; in 2D a point with r < 0 is
    // reflected onto the meridian's half-plane.
    template <int dim>
    Point<dim> to_penetrator_frame(const Point<dim> &point, const double tip_height, bool &mirrored)
    {
      Point<dim> local = point;
      local[dim - 1] -= tip_height;
      mirrored = dim == 2 && local[0] < 0.0;
      if (mirrored)
        local[0] = -local[0];
      return local;
    }
  } // namespace

  template <int dim>
  SurfaceProjection<dim> RigidSurface<dim>::project(const Point<dim> &point, const double tip_height) const
  {
    namespace bgi = boost::geometry::index;
    bool mirrored;
    const Point<dim> local = to_penetrator_frame(point, tip_height, mirrored);
    const auto &tree = implementation_->tree;
    const auto &mesh = implementation_->mesh;
    // The k nearest boxes hold the closest element when the farthest of them
    // is no nearer than the best element found among them: every other box,
    // and so its element, is at least that far. Near the surface this is the
    // common case. Otherwise (e.g. points near the axis, equidistant from a
    // whole ring of elements) the best distance so far bounds the search to
    // the boxes meeting the cube of that half-width around the point.
    constexpr unsigned int k = 8;
    Candidate<dim> best;
    double farthest_box_squared = 0.0;
    unsigned int n_returned = 0;
    for (auto box = tree.qbegin(bgi::nearest(local, k)); box != tree.qend(); ++box)
      {
        ++n_returned;
        farthest_box_squared = std::max(farthest_box_squared, distance_squared_to_box(box->first, local));
        const Candidate<dim> candidate = closest_on_element(mesh, box->second, local);
        if (candidate.distance_squared < best.distance_squared)
          best = candidate;
      }
    if (n_returned == k && farthest_box_squared < best.distance_squared)
      {
        const double radius = std::sqrt(best.distance_squared);
        Point<dim> low = local;
        Point<dim> high = local;
        for (unsigned int d = 0; d < dim; ++d)
          {
            low[d] -= radius;
            high[d] += radius;
          }
        const dealii::BoundingBox<dim> search_box(std::make_pair(low, high));
        for (auto box = tree.qbegin(bgi::intersects(search_box)); box != tree.qend(); ++box)
          if (distance_squared_to_box(box->first, local) < best.distance_squared)
            {
              const Candidate<dim> candidate = closest_on_element(mesh, box->second, local);
              if (candidate.distance_squared < best.distance_squared)
                best = candidate;
            }
      }
    return implementation_->finish(best, local, mirrored, tip_height);
  }

  template <int dim>
  SurfaceProjection<dim> RigidSurface<dim>::project_by_exhaustive_search(const Point<dim> &point,
                                                                         const double tip_height) const
  {
    bool mirrored;
    const Point<dim> local = to_penetrator_frame(point, tip_height, mirrored);
    Candidate<dim> best;
    for (unsigned int e = 0; e < implementation_->mesh.elements.size(); ++e)
      {
        const Candidate<dim> candidate = closest_on_element(implementation_->mesh, e, local);
        if (candidate.distance_squared < best.distance_squared)
          best = candidate;
      }
    return implementation_->finish(best, local, mirrored, tip_height);
  }

  template class RigidSurface<2>;
  template class RigidSurface<3>;
} // namespace penetrator::geometry
