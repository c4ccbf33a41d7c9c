// RevolvedSurface (the 3D penetrator queried through its meridian) against
// the triangulated RigidSurface<3> of the same shape. Oracle: the
// triangulation's R-tree query, an independent implementation; the two
// differ by the faceting of each mesh, which is measured here against the
// exact shape (camber arc, cylinder, flat top) and is the tolerance.

#include "geometry/revolved_surface.h"
#include "geometry/rigid_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace
{
  using namespace penetrator::geometry;
  using dealii::Point;
  using dealii::Tensor;

  const PenetratorShape reference_shape(0.0175, 2.0, 0.325);
  /// Mesh/Penetrator surface mesh size of the coarse and reference cases.
  constexpr double mesh_size = 0.002;

  /// The exact surface near a point of a mesh element of the given part, in the meridian plane (r, z).
  struct ExactSurface
  {
    double deviation(const Point<2> &p, const PenetratorPart part) const
    {
      switch (part)
        {
        case PenetratorPart::nose:
          return std::abs(p.distance(camber_centre) - camber_radius);
        case PenetratorPart::shell:
          return std::abs(p[0] - shell_radius);
        default:
          return std::abs(p[1] - top);
        }
    }
    Tensor<1, 2> outward_normal(const Point<2> &p, const PenetratorPart part) const
    {
      switch (part)
        {
        case PenetratorPart::nose:
          return (camber_centre - p) / camber_centre.distance(p);
        case PenetratorPart::shell:
          return Tensor<1, 2>({1.0, 0.0});
        default:
          return Tensor<1, 2>({0.0, 1.0});
        }
    }

    Point<2> camber_centre{reference_shape.nose.camber_radius(), 0.0};
    double camber_radius = reference_shape.nose.camber_radius();
    double shell_radius = reference_shape.nose.shell_radius();
    double top = reference_shape.nose.length() + reference_shape.shell_length;
  };

  Point<2> meridian_plane(const Point<3> &x)
  {
    return Point<2>(std::hypot(x[0], x[1]), x[2]);
  }

  Tensor<1, 3> azimuthal(const Tensor<1, 2> &meridian_vector, const Point<3> &x)
  {
    const double r = std::hypot(x[0], x[1]);
    return Tensor<1, 3>({meridian_vector[0] * x[0] / r, meridian_vector[0] * x[1] / r, meridian_vector[1]});
  }

  double angle_between(const Tensor<1, 3> &a, const Tensor<1, 3> &b)
  {
    return std::acos(std::clamp(a * b / (a.norm() * b.norm()), -1.0, 1.0));
  }

  /**
   * The faceting of each mesh: its largest distance from the exact surface
   * (sampled on a grid of 1/8 of each element), and per element the largest
   * angle between its normal and the exact normal (at its vertices off the
   * axis and its centre), for local normal tolerances.
   */
  struct Faceting
  {
    double largest_deviation = 0.0;
    std::vector<double> normal_error;
  };

  Faceting faceting(const PenetratorBoundaryMesh<2> &meridian)
  {
    const ExactSurface exact;
    Faceting result;
    for (unsigned int e = 0; e < meridian.elements.size(); ++e)
      {
        const Point<2> &a = meridian.vertices[meridian.elements[e][0]];
        const Point<2> &b = meridian.vertices[meridian.elements[e][1]];
        const PenetratorPart part = meridian.element_parts[e];
        const Tensor<1, 2> t = b - a;
        const Tensor<1, 2> normal = Tensor<1, 2>({t[1], -t[0]}) / t.norm();
        double normal_error = 0.0;
        for (unsigned int k = 0; k <= 8; ++k)
          {
            const Point<2> p = a + (k / 8.0) * t;
            result.largest_deviation = std::max(result.largest_deviation, exact.deviation(p, part));
            normal_error = std::max(normal_error,
                                    std::acos(std::clamp(normal * exact.outward_normal(p, part), -1.0, 1.0)));
          }
        result.normal_error.push_back(normal_error);
      }
    return result;
  }

  Faceting faceting(const PenetratorBoundaryMesh<3> &surface)
  {
    const ExactSurface exact;
    Faceting result;
    for (unsigned int e = 0; e < surface.elements.size(); ++e)
      {
        const Point<3> &a = surface.vertices[surface.elements[e][0]];
        const Point<3> &b = surface.vertices[surface.elements[e][1]];
        const Point<3> &c = surface.vertices[surface.elements[e][2]];
        const PenetratorPart part = surface.element_parts[e];
        const Tensor<1, 3> normal = cross_product_3d(b - a, c - a);
        double normal_error = 0.0;
        for (unsigned int i = 0; i <= 8; ++i)
          for (unsigned int j = 0; i + j <= 8; ++j)
            {
              const Point<3> p = a + (i / 8.0) * (b - a) + (j / 8.0) * (c - a);
              const Point<2> q = meridian_plane(p);
              result.largest_deviation = std::max(result.largest_deviation, exact.deviation(q, part));
              // Vertices, edge midpoints and the centre, off the axis (no azimuth there).
              const bool sampled_for_normal = (i % 4 == 0 && j % 4 == 0) || (i == 3 && j == 3);
              if (sampled_for_normal && q[0] > 0.0)
                normal_error = std::max(normal_error,
                                        angle_between(normal, azimuthal(exact.outward_normal(q, part), p)));
            }
        result.normal_error.push_back(normal_error);
      }
    return result;
  }

  /// The largest normal error of the elements with a vertex within @p radius of @p x.
  template <int dim>
  double local_normal_error(const PenetratorBoundaryMesh<dim> &mesh, const Faceting &facets,
                            const Point<dim> &x, const double radius)
  {
    double result = 0.0;
    for (unsigned int e = 0; e < mesh.elements.size(); ++e)
      for (const unsigned int v : mesh.elements[e])
        if (mesh.vertices[v].distance(x) <= radius)
          {
            result = std::max(result, facets.normal_error[e]);
            break;
          }
    return result;
  }

  /**
   * Points where contact is decided: on the exact nose, shell and top at a
   * random azimuth, moved along the exact normal from 0.3 mm inside (less
   * than any local radius of the body off the tip, so the closest point
   * stays on the same part of the surface) to 3 mm outside.
   */
  std::vector<Point<3>> points_near_the_surface()
  {
    const ExactSurface exact;
    const auto &nose = reference_shape.nose;
    std::mt19937 generator(18);
    const auto uniform = [&](const double a, const double b) {
      return std::uniform_real_distribution<double>(a, b)(generator);
    };
    std::vector<Point<3>> points;
    for (unsigned int i = 0; i < 300; ++i)
      {
        const double z_nose = uniform(0.0, nose.length());
        const double z_shell = uniform(nose.length(), exact.top);
        const std::array<std::pair<Point<2>, PenetratorPart>, 3> on_surface{
            {{Point<2>(nose.radius_at_height(z_nose), z_nose), PenetratorPart::nose},
             {Point<2>(exact.shell_radius, z_shell), PenetratorPart::shell},
             {Point<2>(uniform(0.0, exact.shell_radius), exact.top), PenetratorPart::top}}};
        for (const auto &[surface_point, part] : on_surface)
          {
            const double inside_limit = std::min(3e-4, 0.5 * surface_point[0]);
            const Point<2> q =
                surface_point + uniform(-inside_limit, 3e-3) * exact.outward_normal(surface_point, part);
            const double azimuth = uniform(0.0, 2.0 * M_PI);
            points.emplace_back(q[0] * std::cos(azimuth), q[0] * std::sin(azimuth), q[1]);
          }
      }
    return points;
  }

  TEST(RevolvedSurface, AgreesWithTheTriangulatedSurfaceWithinTheFacetingOfBothMeshes)
  {
    const PenetratorBoundaryMesh<2> meridian = mesh_penetrator_meridian(reference_shape, mesh_size);
    const PenetratorBoundaryMesh<3> triangles = mesh_penetrator_surface(reference_shape, mesh_size);
    const RevolvedSurface revolved(meridian);
    const RigidSurface<3> triangulated(triangles);
    const Faceting meridian_faceting = faceting(meridian);
    const Faceting triangle_faceting = faceting(triangles);

    // Tolerances. The signed distances to two surfaces differ at any point by
    // at most the surfaces' (Hausdorff) distance apart. Both meshes have their
    // vertices on the exact surface, so each lies within its own faceting
    // error of it (and the exact surface within that of each mesh): the two
    // lie within the sum of the two errors. Measured at h = 2 mm: the
    // meridian 6.8 um off the camber arc (chords h^2 / (8 S) = 7 um, S = 70
    // mm), the triangles 36 um off the shell's hoop circle (a chord h gives
    // h^2 / (8 R) = 29 um; gmsh's edges are somewhat longer than h). The
    // largest difference of the two distances is 27 um of the 43 um.
    const double distance_tolerance =
        meridian_faceting.largest_deviation + triangle_faceting.largest_deviation;
    // Normals: each query's normal is its closest facet's (or a blend of
    // adjacent facets' at an edge or vertex), so it is off the exact normal
    // by at most the facets' own normal error near the closest point; the
    // two queries differ by at most the sum of the errors of the facets
    // within a mesh size of their closest points. On the shell this bound
    // is reached (measured 0.996 of it): the revolved normal is exact there,
    // a triangle's is off by up to about h / (2 R) = 0.05 rad at its corners.
    // Closest points: both are p - d n, so they differ by at most
    // |d| |n_1 - n_2| + |d_1 - d_2|.
    const double tip_height = -0.042;
    double largest_distance_difference = 0.0, largest_normal_ratio = 0.0, largest_closest_point_ratio = 0.0;
    unsigned int n_points = 0;
    for (Point<3> p : points_near_the_surface())
      {
        p[2] += tip_height;
        const SurfaceProjection<3> a = revolved.project(p, tip_height);
        const SurfaceProjection<3> b = triangulated.project(p, tip_height);
        Point<3> closest_in_body_frame = b.closest_point;
        closest_in_body_frame[2] -= tip_height;
        Point<2> meridian_closest = meridian_plane(a.closest_point);
        meridian_closest[1] -= tip_height;
        // Inside the body the normals of a facet's region fan out from the
        // axis beyond the facet's own azimuths, by the fraction |d| / r of
        // them (r the hoop radius there): the facet's normal error, sampled
        // over the facet, grows by that fraction.
        const double inside_fan = a.signed_distance < 0.0 ? -a.signed_distance / meridian_closest[0] : 0.0;
        const double normal_tolerance =
            (1.0 + inside_fan) *
                local_normal_error(triangles, triangle_faceting, closest_in_body_frame, mesh_size) +
            local_normal_error(meridian, meridian_faceting, meridian_closest, mesh_size);
        const double normal_difference = angle_between(a.outward_normal, b.outward_normal);
        const double closest_point_tolerance =
            std::abs(a.signed_distance) * 2.0 * std::sin(0.5 * normal_tolerance) + distance_tolerance;

        const double distance_difference = std::abs(a.signed_distance - b.signed_distance);
        EXPECT_LE(distance_difference, distance_tolerance) << p;
        EXPECT_LE(normal_difference, normal_tolerance)
            << p << ": " << a.outward_normal << " vs " << b.outward_normal;
        EXPECT_LE(a.closest_point.distance(b.closest_point), closest_point_tolerance) << p;
        largest_distance_difference = std::max(largest_distance_difference, distance_difference);
        largest_normal_ratio = std::max(largest_normal_ratio, normal_difference / normal_tolerance);
        largest_closest_point_ratio = std::max(
            largest_closest_point_ratio, a.closest_point.distance(b.closest_point) / closest_point_tolerance);
        ++n_points;
      }
    std::printf(
        "%u points; faceting: meridian %.2e m, triangles %.2e m; distance difference %.2e m of %.2e m; "
        "normal angle up to %.2f, closest point up to %.2f of its local tolerance\n",
        n_points, meridian_faceting.largest_deviation, triangle_faceting.largest_deviation,
        largest_distance_difference, distance_tolerance, largest_normal_ratio, largest_closest_point_ratio);
  }

  // Oracle: the meridian query itself. In the half-plane y = 0, x > 0 the
  // revolved query is the 2D query, to the last bit; turned about the axis,
  // the answer turns with the point, to round-off.
  TEST(RevolvedSurface, IsTheMeridianQueryTurnedIntoThePointsAzimuth)
  {
    const PenetratorBoundaryMesh<2> meridian = mesh_penetrator_meridian(reference_shape, mesh_size);
    const RigidSurface<2> planar(meridian);
    const RevolvedSurface revolved(meridian);
    const double angle = 2.1;
    for (const Point<3> &p : points_near_the_surface())
      {
        const Point<2> q(std::hypot(p[0], p[1]), p[2]);
        const SurfaceProjection<2> expected = planar.project(q, 0.0);
        const SurfaceProjection<3> in_plane = revolved.project(Point<3>(q[0], 0.0, q[1]), 0.0);
        EXPECT_EQ(in_plane.signed_distance, expected.signed_distance);
        EXPECT_EQ(in_plane.outward_normal[0], expected.outward_normal[0]);
        EXPECT_EQ(in_plane.outward_normal[1], 0.0);
        EXPECT_EQ(in_plane.outward_normal[2], expected.outward_normal[1]);
        EXPECT_EQ(in_plane.closest_point[0], expected.closest_point[0]);
        EXPECT_EQ(in_plane.part, expected.part);

        const SurfaceProjection<3> turned =
            revolved.project(Point<3>(q[0] * std::cos(angle), q[0] * std::sin(angle), q[1]), 0.0);
        EXPECT_NEAR(turned.signed_distance, expected.signed_distance, 1e-15);
        EXPECT_NEAR(turned.outward_normal[0], expected.outward_normal[0] * std::cos(angle), 1e-14);
        EXPECT_NEAR(turned.outward_normal[1], expected.outward_normal[0] * std::sin(angle), 1e-14);
        EXPECT_NEAR(turned.closest_point[1], expected.closest_point[0] * std::sin(angle), 1e-15);
      }
  }

  // Oracle: the geometry of the axis. Below the tip the answer is unique:
  // the tip, straight down. Inside the shell on the axis every point of the
  // ring r = R is closest; the documented choice is the one at azimuth +x.
  TEST(RevolvedSurface, OnTheAxisTakesTheAzimuthPlusX)
  {
    const RevolvedSurface revolved(mesh_penetrator_meridian(reference_shape, mesh_size));
    const SurfaceProjection<3> below = revolved.project(Point<3>(0.0, 0.0, -0.01), 0.0);
    EXPECT_NEAR(below.signed_distance, 0.01, 1e-15);
    EXPECT_NEAR(below.outward_normal[2], -1.0, 1e-12);
    EXPECT_NEAR(below.closest_point.norm(), 0.0, 1e-15);

    const double R = reference_shape.nose.shell_radius();
    const double z = reference_shape.nose.length() + 0.1;
    const SurfaceProjection<3> inside = revolved.project(Point<3>(0.0, 0.0, z), 0.0);
    EXPECT_NEAR(inside.signed_distance, -R, 1e-15);
    EXPECT_NEAR(inside.outward_normal[0], 1.0, 1e-15);
    EXPECT_NEAR(inside.closest_point.distance(Point<3>(R, 0.0, z)), 0.0, 1e-15);
    EXPECT_EQ(inside.part, PenetratorPart::shell);

    const auto [lower, upper] = revolved.bounding_box();
    EXPECT_EQ(lower, Point<3>(-R, -R, 0.0));
    EXPECT_NEAR(upper.distance(Point<3>(R, R, reference_shape.nose.length() + reference_shape.shell_length)),
                0.0, 1e-15);
  }
} // namespace
