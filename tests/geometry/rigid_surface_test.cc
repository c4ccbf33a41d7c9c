#include "geometry/rigid_surface.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace
{
  using namespace penetrator::geometry;
  using dealii::Point;

  const PenetratorShape reference_shape(0.0175, 2.0, 0.325);

  struct ExactProjection
  {
    double signed_distance;
    Point<2> closest_point;
  };

  Point<2> closest_on_segment(const Point<2> &p, const Point<2> &a, const Point<2> &b)
  {
    const dealii::Tensor<1, 2> ab = b - a;
    const double t = std::clamp((p - a) * ab / ab.norm_square(), 0.0, 1.0);
    return a + t * ab;
  }

  // The analytic oracle: distance from (r, z), r >= 0, to the exact
  // meridian (camber arc, shell, top), signed by whether the point is in the
  // body of revolution.
  ExactProjection exact_projection(const Point<2> &p)
  {
    const auto &nose = reference_shape.nose;
    const double S = nose.camber_radius();
    const double R = nose.shell_radius();
    const double l = nose.length();
    const double top = l + reference_shape.shell_length;
    const Point<2> centre(S, 0.0);
    const Point<2> tip(0.0, 0.0);
    const Point<2> shoulder(R, l);

    // Arc points are centre + S (-sin b, cos b), b in [beta0, pi/2].
    const dealii::Tensor<1, 2> q = p - centre;
    const double beta = std::atan2(-q[0], q[1]);
    Point<2> on_arc;
    if (beta >= nose.shoulder_angle() && beta <= M_PI / 2)
      on_arc = centre + (S / q.norm()) * q;
    else
      on_arc = p.distance(tip) < p.distance(shoulder) ? tip : shoulder;

    Point<2> closest = on_arc;
    for (const Point<2> &candidate : {closest_on_segment(p, shoulder, Point<2>(R, top)),
                                      closest_on_segment(p, Point<2>(R, top), Point<2>(0.0, top))})
      if (p.distance(candidate) < p.distance(closest))
        closest = candidate;

    const bool inside = p[0] < R && ((p[1] > 0.0 && p[1] <= l && q.norm() > S) || (p[1] > l && p[1] < top));
    return {(inside ? -1.0 : 1.0) * p.distance(closest), closest};
  }

  // Points where contact is decided: inside the body, just outside the nose,
  // around the tip and around the shoulder, in (r, z).
  std::vector<Point<2>> test_points()
  {
    std::mt19937 generator(42);
    const auto &nose = reference_shape.nose;
    const double R = nose.shell_radius();
    const double l = nose.length();
    const auto uniform = [&](const double a, const double b) {
      return std::uniform_real_distribution<double>(a, b)(generator);
    };
    std::vector<Point<2>> points;
    for (unsigned int i = 0; i < 200; ++i)
      {
        const double z_nose = uniform(0.005, l);
        const double r_nose = nose.radius_at_height(z_nose);
        points.emplace_back(uniform(0.0, 0.9 * r_nose), z_nose);
        points.emplace_back(uniform(0.0, 0.9 * R), uniform(l + 0.005, l + 0.05));
        points.emplace_back(r_nose + uniform(0.0005, 0.01), z_nose);
        points.emplace_back(uniform(0.0, 0.003), uniform(-0.003, 0.003));
        points.emplace_back(R + uniform(-0.003, 0.003), l + uniform(-0.003, 0.003));
      }
    return points;
  }

  Point<3> revolved(const Point<2> &p, const double angle)
  {
    return Point<3>(p[0] * std::cos(angle), p[0] * std::sin(angle), p[1]);
  }

  struct Errors
  {
    double largest_distance_error = 0.0;
    unsigned int wrong_signs = 0;
    double largest_normal_angle = 0.0;
  };

  // Signs are compared where the point is farther from the exact surface
  // than @p sign_margin: closer points may lie between the exact and the
  // meshed surface, where the two legitimately disagree.
  template <int dim>
  Errors compare_with_exact(const RigidSurface<dim> &surface, const double sign_margin)
  {
    Errors errors;
    const double tip_height = -0.1;
    std::mt19937 generator(3);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
    for (const Point<2> &p : test_points())
      {
        const ExactProjection exact = exact_projection(p);
        Point<dim> soil_point;
        if constexpr (dim == 2)
          soil_point = p;
        else
          soil_point = revolved(p, angle(generator));
        soil_point[dim - 1] += tip_height;
        const SurfaceProjection<dim> projection = surface.project(soil_point, tip_height);

        errors.largest_distance_error = std::max(
            errors.largest_distance_error, std::abs(projection.signed_distance - exact.signed_distance));
        if (std::abs(exact.signed_distance) > sign_margin &&
            (projection.signed_distance > 0.0) != (exact.signed_distance > 0.0))
          ++errors.wrong_signs;
        if (exact.signed_distance > 0.001)
          {
            // The gradient of the exact signed distance outside the body.
            const dealii::Tensor<1, 2> exact_normal = (p - exact.closest_point) / exact.signed_distance;
            dealii::Tensor<1, 2> meridian_normal;
            if constexpr (dim == 2)
              meridian_normal = projection.outward_normal;
            else
              meridian_normal = dealii::Tensor<1, 2>(
                  {std::hypot(projection.outward_normal[0], projection.outward_normal[1]) *
                       (soil_point[0] * projection.outward_normal[0] +
                                    soil_point[1] * projection.outward_normal[1] >=
                                0
                            ? 1.0
                            : -1.0),
                   projection.outward_normal[2]});
            errors.largest_normal_angle =
                std::max(errors.largest_normal_angle,
                         std::acos(std::clamp(meridian_normal * exact_normal, -1.0, 1.0)));
          }
      }
    return errors;
  }

  // Meshes at h and h / 2 compared with the exact surface: the largest
  // distance error falls by >= 3 (4 for second order; 3 allows for the
  // non-nested gmsh meshes), stays below @p fine_error_bound, no sign is
  // wrong, and normals are within @p normal_angle_bound of the exact ones.
  template <int dim, typename Mesher>
  void expect_convergence_with_correct_signs(const Mesher &mesher, const double coarse_size,
                                             const double sign_margin, const double fine_error_bound,
                                             const double normal_angle_bound)
  {
    const Errors coarse =
        compare_with_exact(RigidSurface<dim>(mesher(reference_shape, coarse_size)), sign_margin);
    const Errors fine =
        compare_with_exact(RigidSurface<dim>(mesher(reference_shape, coarse_size / 2)), sign_margin);
    EXPECT_LT(fine.largest_distance_error, coarse.largest_distance_error / 3.0)
        << coarse.largest_distance_error << " -> " << fine.largest_distance_error;
    EXPECT_LT(fine.largest_distance_error, fine_error_bound);
    EXPECT_EQ(coarse.wrong_signs, 0u);
    EXPECT_EQ(fine.wrong_signs, 0u);
    EXPECT_LT(fine.largest_normal_angle, normal_angle_bound);
  }

  // Oracle: the analytic distance to the arc and the cylinder. Chords of
  // length h deviate from the arc by h^2 / (8 S) = 1.8e-6 m at h = 1 mm;
  // signs are compared 10 um away from the surface; chord normals are
  // O(h / S) = 0.014 rad off.
  TEST(RigidSurface, MeridianDistanceConvergesToTheAnalyticDistanceWithCorrectSigns)
  {
    expect_convergence_with_correct_signs<2>(mesh_penetrator_meridian, 0.002, 1e-5, 1e-5, 0.02);
  }

  // Same oracle on the surface of revolution. Faceting in the hoop direction
  // adds O(s^2 / r) near the tip, where gmsh's sizes s shrink with r, so the
  // convergence is still second order; signs are compared 0.1 mm away from
  // the exact surface, beyond the largest faceting error at h = 4 mm.
  TEST(RigidSurface, SurfaceDistanceConvergesToTheAnalyticDistanceWithCorrectSigns)
  {
    expect_convergence_with_correct_signs<3>(mesh_penetrator_surface, 0.004, 1e-4, 1e-4, 0.1);
  }

  // Oracle: the independent exhaustive search over all elements. Both apply
  // the same arithmetic to the closest element, so distances agree exactly;
  // where two elements tie (a shared vertex or edge) either may be chosen,
  // and their closest points differ by round-off.
  TEST(RigidSurface, IndexedSearchFindsTheSameClosestPointAsTheExhaustiveSearch)
  {
    const RigidSurface<3> surface(mesh_penetrator_surface(reference_shape, 0.004));
    std::mt19937 generator(5);
    std::uniform_real_distribution<double> across(-0.04, 0.04);
    std::uniform_real_distribution<double> along(-0.02, 0.1);
    for (unsigned int i = 0; i < 300; ++i)
      {
        const Point<3> p(across(generator), across(generator), along(generator));
        const auto indexed = surface.project(p, 0.0);
        const auto exhaustive = surface.project_by_exhaustive_search(p, 0.0);
        EXPECT_EQ(indexed.signed_distance, exhaustive.signed_distance);
        EXPECT_LT(indexed.closest_point.distance(exhaustive.closest_point), 1e-15);
      }
  }

  // Oracle: rigid translation along the axis (and, in 2D, the mirror symmetry
  // about it) leaves distances unchanged and moves closest points with the
  // penetrator, to round-off.
  TEST(RigidSurface, QueryFollowsThePenetratorAlongTheAxisWithoutRemeshing)
  {
    const RigidSurface<2> surface(mesh_penetrator_meridian(reference_shape, 0.002));
    for (const Point<2> &p : test_points())
      {
        const auto at_origin = surface.project(p, 0.0);
        const double tip_height = -0.123;
        const auto moved = surface.project(p + dealii::Tensor<1, 2>({0.0, tip_height}), tip_height);
        EXPECT_NEAR(moved.signed_distance, at_origin.signed_distance, 1e-15);
        EXPECT_NEAR(moved.closest_point[1] - tip_height, at_origin.closest_point[1], 1e-15);
        const auto mirrored = surface.project(Point<2>(-p[0], p[1]), 0.0);
        EXPECT_EQ(mirrored.signed_distance, at_origin.signed_distance);
        EXPECT_EQ(mirrored.outward_normal[0], -at_origin.outward_normal[0]);
      }
  }

  // Oracle: a point below the tip on the axis is outside, at its height from
  // the tip (a mesh vertex), with the normal pointing down the axis.
  TEST(RigidSurface, PointBelowTheTipIsOutsideWithADownwardNormal)
  {
    const RigidSurface<2> meridian(mesh_penetrator_meridian(reference_shape, 0.002));
    const auto below = meridian.project(Point<2>(0.0, -0.01), 0.0);
    EXPECT_NEAR(below.signed_distance, 0.01, 1e-15);
    EXPECT_NEAR(below.outward_normal[1], -1.0, 1e-12);
    const RigidSurface<3> surface(mesh_penetrator_surface(reference_shape, 0.004));
    const auto below_3d = surface.project(Point<3>(0.0, 0.0, -0.01), 0.0);
    EXPECT_NEAR(below_3d.signed_distance, 0.01, 1e-15);
    EXPECT_NEAR(below_3d.outward_normal[2], -1.0, 1e-12);
    EXPECT_EQ(below_3d.part, PenetratorPart::nose);
  }
} // namespace
