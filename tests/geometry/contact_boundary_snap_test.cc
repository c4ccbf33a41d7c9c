// snap_contact_boundary_to_penetrator(): a remeshed boundary goes back onto
// the penetrator where the old soil touched it, and wherever it lies inside
// it by at most the largest inward move; nowhere else. The oracle
// is the RigidSurface itself (the contact's own signed distance): a moved
// vertex ends on the surface to round-off; the vertices that must stay are
// bit for bit unchanged.

#include "geometry/contact_boundary_snap.h"
#include "geometry/penetrator_surface_mesh.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace
{
  using namespace penetrator::geometry;
  using dealii::Point;

  // The reference penetrator (R = 17.5 mm, psi = 2), its tip 30 mm deep.
  const PenetratorShape reference_shape(0.0175, 2.0, 0.325);
  constexpr double tip_height = -0.030; // m
  constexpr double largest_move = 4e-4;        // m, a tenth of the coarse case's 4 mm near the axis
  constexpr double largest_inward_move = 1e-3; // m, a quarter of it

  class ContactBoundarySnapTest : public ::testing::Test
  {
  protected:
    ContactBoundarySnapTest()
        : surface(mesh_penetrator_meridian(reference_shape, 0.002))
    {
    }

    /// The point of the meshed nose closest to (r, tip + height), m.
    Point<2> on_nose(const double r, const double height) const
    {
      return surface.project(Point<2>(r, tip_height + height), tip_height).closest_point;
    }

    /// The surface's outward normal at a point on it.
    dealii::Tensor<1, 2> normal_at(const Point<2> &point) const
    {
      return surface.project(point, tip_height).outward_normal;
    }

    double signed_distance(const Point<2> &point) const
    {
      return surface.project(point, tip_height).signed_distance;
    }

    RigidSurface<2> surface;
  };

  TEST_F(ContactBoundarySnapTest, PutsTheBoundaryInContactOnTheSurfaceAndLeavesTheRest)
  {
    constexpr double penetration = 3e-6; // m, an old node's penalty penetration
    // The old boundary: three nodes in contact 4 mm apart up the nose, then
    // the free surface beside the shell, 1 mm off it.
    const Point<2> low = on_nose(0.004, 0.024), middle = on_nose(0.006, 0.028), high = on_nose(0.009, 0.032);
    SoilOutline old_outline;
    for (const Point<2> &on_surface : {low, middle, high})
      old_outline.vertices.push_back(on_surface - penetration * normal_at(on_surface));
    old_outline.vertices.push_back(Point<2>(0.0185, tip_height + 0.050));
    old_outline.vertices.push_back(Point<2>(0.0200, tip_height + 0.050));
    old_outline.segment_boundary_ids.assign(old_outline.vertices.size(), soil_boundary_id::top_surface);
    for (std::size_t i = 0; i < 3; ++i)
      ASSERT_LT(signed_distance(old_outline.vertices[i]), 0.0) << "old node " << i << " is in contact";

    // The new boundary, as a remesh that kept every other old vertex leaves it.
    SoilMesh<2> mesh;
    // 0: the chord's middle between the kept low and high nodes, off the concave nose.
    mesh.vertices.push_back(0.5 * (old_outline.vertices[0] + old_outline.vertices[2]));
    // 1: a kept node, inside by the old penetration.
    mesh.vertices.push_back(old_outline.vertices[2]);
    // 2: on the free surface, 0.2 mm off the shell: the soil did not touch it there.
    const Point<2> beside_shell(0.0177, tip_height + 0.050);
    mesh.vertices.push_back(beside_shell);
    // 3: off the nose by more than the largest move.
    const Point<2> far_off = middle + 1e-3 * normal_at(middle);
    mesh.vertices.push_back(far_off);
    // 4: on the far boundary, which never touches the penetrator, however close.
    const Point<2> on_outer_side = middle + 1e-4 * normal_at(middle);
    mesh.vertices.push_back(on_outer_side);
    // 5: inside the shell by 0.6 mm, beyond the largest move, where the old
    // soil was free (a chord across the heave): the soil cannot be there.
    const Point<2> inside_shell(0.0175 - 6e-4, tip_height + 0.049);
    mesh.vertices.push_back(inside_shell);
    // 6: inside the shell deeper than the largest inward move: left for the contact to refuse.
    const Point<2> deep_inside(0.0175 - 2e-3, tip_height + 0.049);
    mesh.vertices.push_back(deep_inside);
    mesh.boundary_faces = {{{0, 1}}, {{1, 2}}, {{2, 3}}, {{3, 4}}, {{2, 5}}, {{5, 6}}};
    mesh.boundary_face_ids = {soil_boundary_id::top_surface, soil_boundary_id::top_surface,
                              soil_boundary_id::axis_or_guide_rod, soil_boundary_id::outer_side,
                              soil_boundary_id::top_surface, soil_boundary_id::top_surface};
    ASSERT_NEAR(signed_distance(inside_shell), -6e-4, 1e-12) << "test construction: on the shell";
    ASSERT_LT(signed_distance(deep_inside), -largest_inward_move) << "test construction";

    const double standoff = signed_distance(mesh.vertices[0]);
    // The concave nose: the chord of 8 mm stands off by its sagitta, about (8 mm)^2 / (8 rho).
    ASSERT_GT(standoff, 5e-5);
    ASSERT_LT(standoff, largest_move);

    const ContactBoundarySnap snap =
        snap_contact_boundary_to_penetrator(mesh, old_outline, surface, tip_height, largest_move,
                                            largest_inward_move);
    EXPECT_EQ(snap.vertices_moved, 3u);
    EXPECT_NEAR(snap.largest_move, 6e-4, 1e-12);
    EXPECT_NEAR(signed_distance(mesh.vertices[0]), 0.0, 1e-12);
    EXPECT_NEAR(signed_distance(mesh.vertices[1]), 0.0, 1e-12);
    EXPECT_NEAR(signed_distance(mesh.vertices[5]), 0.0, 1e-12);
    EXPECT_EQ(mesh.vertices[6], deep_inside);
    EXPECT_EQ(mesh.vertices[2], beside_shell);
    EXPECT_EQ(mesh.vertices[3], far_off);
    EXPECT_EQ(mesh.vertices[4], on_outer_side);
  }

  TEST_F(ContactBoundarySnapTest, RefusesANegativeLargestMove)
  {
    SoilMesh<2> mesh;
    const SoilOutline old_outline;
    EXPECT_THROW(snap_contact_boundary_to_penetrator(mesh, old_outline, surface, tip_height, -1e-4, 1e-4),
                 std::invalid_argument);
    EXPECT_THROW(snap_contact_boundary_to_penetrator(mesh, old_outline, surface, tip_height, 1e-4, -1e-4),
                 std::invalid_argument);
  }
} // namespace
