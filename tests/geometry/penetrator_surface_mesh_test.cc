#include "geometry/penetrator_surface_mesh.h"

#include <cmath>
#include <gtest/gtest.h>

namespace
{
  using namespace penetrator::geometry;

  const PenetratorShape reference_shape(0.0175, 2.0, 0.325);

  // Distance of a meridian point (r, z) from the camber circle, centre (S, 0).
  double distance_from_camber_circle(const double r, const double z)
  {
    const double S = reference_shape.nose.camber_radius();
    return std::abs(std::hypot(r - S, z) - S);
  }

  template <int dim>
  double meridian_radius(const dealii::Point<dim> &p)
  {
    return dim == 2 ? p[0] : std::hypot(p[0], p[1]);
  }

  // Oracle: the analytic profile. gmsh places the nodes on the exact
  // curves, so only round-off (1e-12 relative) is allowed.
  template <int dim>
  void expect_vertices_on_the_profile(const PenetratorBoundaryMesh<dim> &mesh)
  {
    const double R = reference_shape.nose.shell_radius();
    const double l = reference_shape.nose.length();
    const double top = l + reference_shape.shell_length;
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      for (const unsigned int v : mesh.elements[e])
        {
          const auto &p = mesh.vertices[v];
          const double r = meridian_radius(p);
          const double z = p[dim - 1];
          switch (mesh.element_parts[e])
            {
            case PenetratorPart::nose:
              EXPECT_LT(distance_from_camber_circle(r, z), 1e-12 * top);
              EXPECT_GE(z, -1e-12 * top);
              EXPECT_LE(z, l + 1e-12 * top);
              break;
            case PenetratorPart::shell:
              EXPECT_NEAR(r, R, 1e-12 * top);
              break;
            case PenetratorPart::top:
              EXPECT_NEAR(z, top, 1e-12 * top);
              break;
            }
        }
  }

  TEST(PenetratorSurfaceMesh, MeridianVerticesLieOnTheProfileAndNormalsPointOutward)
  {
    const auto mesh = mesh_penetrator_meridian(reference_shape, 0.002);
    expect_vertices_on_the_profile(mesh);
    // Oracle: the analytic outward normal (sin b, -cos b) of the camber; a
    // chord's normal is the arc's normal at the chord's middle angle, so the
    // two agree to O(h / S) = 0.03 in angle.
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      if (mesh.element_parts[e] == PenetratorPart::nose)
        {
          const auto &a = mesh.vertices[mesh.elements[e][0]];
          const auto &b = mesh.vertices[mesh.elements[e][1]];
          const dealii::Tensor<1, 2> t = b - a;
          const dealii::Point<2> middle = 0.5 * (a + b);
          const double beta = reference_shape.nose.angle_at_height(middle[1]);
          const auto n = reference_shape.nose.outward_normal(beta);
          EXPECT_GT((t[1] * n[0] - t[0] * n[1]) / t.norm(), std::cos(0.03));
        }
  }

  TEST(PenetratorSurfaceMesh, SurfaceVerticesLieOnTheProfileAndEncloseThePenetrator)
  {
    const auto mesh = mesh_penetrator_surface(reference_shape, 0.004);
    expect_vertices_on_the_profile(mesh);
    // Oracle: the divergence theorem on the oriented, closed triangulation
    // gives the enclosed volume, nose plus cylinder; faceting makes it
    // smaller by O(h^2 / R^2), 2 % at h = 4 mm, R = 17.5 mm. A wrong or
    // inconsistent orientation would change it by O(1).
    double volume = 0.0;
    for (const auto &t : mesh.elements)
      {
        const auto &a = mesh.vertices[t[0]];
        const auto &b = mesh.vertices[t[1]];
        const auto &c = mesh.vertices[t[2]];
        volume += a * dealii::cross_product_3d(b, c) / 6.0;
      }
    const double R = reference_shape.nose.shell_radius();
    const double exact = reference_shape.nose.volume() + M_PI * R * R * reference_shape.shell_length;
    EXPECT_NEAR(volume, exact, 0.02 * exact);
    EXPECT_LT(volume, exact);
  }

  // Observed order of convergence from the errors at h and h / 2.
  double observed_order(const double coarse_error, const double fine_error)
  {
    return std::log2(std::abs(coarse_error) / std::abs(fine_error));
  }

  template <int dim, typename Mesher>
  void expect_second_order_convergence(const Mesher &mesher, const std::array<double, 3> &sizes)
  {
    std::array<double, 3> volume_errors;
    std::array<double, 3> area_errors;
    for (unsigned int i = 0; i < sizes.size(); ++i)
      {
        const PenetratorBoundaryMesh<dim> mesh = mesher(reference_shape, sizes[i]);
        volume_errors[i] = meshed_nose_volume(mesh) - reference_shape.nose.volume();
        area_errors[i] = meshed_nose_lateral_area(mesh) - reference_shape.nose.lateral_area();
      }
    // Oracle: the closed forms of docs/closed_form_model.md section 1. Flat elements
    // approximate a smooth surface with O(h^2) error; gmsh's meshes at
    // different h are not nested, so the observed order fluctuates (1.94 to
    // 2.11 measured at these sizes): >= 1.75 on both halvings separates
    // second from first order (1.0) or the h^1.5 a uniform size gives near
    // the tip.
    for (unsigned int i = 0; i + 1 < sizes.size(); ++i)
      {
        EXPECT_GE(observed_order(volume_errors[i], volume_errors[i + 1]), 1.75) << "h = " << sizes[i + 1];
        EXPECT_GE(observed_order(area_errors[i], area_errors[i + 1]), 1.75) << "h = " << sizes[i + 1];
      }
    // And the finest mesh is close in absolute terms: within (h / R)^2
    // relative (measured: about a tenth of that).
    const double relative = std::pow(sizes[2] / reference_shape.nose.shell_radius(), 2);
    EXPECT_LT(std::abs(volume_errors[2]), relative * reference_shape.nose.volume());
    EXPECT_LT(std::abs(area_errors[2]), relative * reference_shape.nose.lateral_area());
  }

  TEST(PenetratorSurfaceMesh, MeridianNoseVolumeAndAreaConvergeAtSecondOrder)
  {
    expect_second_order_convergence<2>(mesh_penetrator_meridian, {{0.004, 0.002, 0.001}});
  }

  TEST(PenetratorSurfaceMesh, SurfaceNoseVolumeAndAreaConvergeAtSecondOrder)
  {
    expect_second_order_convergence<3>(mesh_penetrator_surface, {{0.004, 0.002, 0.001}});
  }
} // namespace
