#include "geometry/mesh_quality.h"
#include "geometry/soil_mesh.h"

#include <algorithm>
#include <cmath>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <map>
#include <set>

namespace
{
  using namespace penetrator::geometry;

  constexpr double shell_radius = 0.0175;

  // Coarser than the reference sizes so the tests take seconds; the grading
  // ratio (far / near = 6) is what matters for the checks.
  SoilMeshParameters test_sizes()
  {
    SoilMeshParameters sizes;
    sizes.size_near_axis = 0.005;
    sizes.size_far_away = 0.03;
    sizes.fine_zone_width = 0.02;
    sizes.fine_zone_depth = 0.1;
    sizes.grading_length = 0.05;
    return sizes;
  }

  SoilDomain test_domain()
  {
    SoilDomain domain;
    domain.outer_radius = 0.2;
    domain.depth = 0.3;
    domain.guide_rod_radius = 0.002;
    return domain;
  }

  template <int dim>
  std::map<unsigned int, double> boundary_measure_by_id(const dealii::Triangulation<dim> &triangulation)
  {
    std::map<unsigned int, double> measure;
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          measure[cell->face(f)->boundary_id()] += cell->face(f)->measure();
    return measure;
  }

  // Oracle: the rectangle's geometry. Straight-sided cells tile a polygon
  // exactly, so area and boundary lengths hold to round-off (1e-12).
  TEST(SoilMesh, AxisymmetricMeshCoversTheRectangleWithBoundaryIdsOnTheRightSides)
  {
    const SoilDomain domain = test_domain();
    dealii::Triangulation<2> triangulation;
    create_triangulation(mesh_axisymmetric_soil(domain, test_sizes(), shell_radius), triangulation);
    const double r0 = domain.guide_rod_radius;
    const double width = domain.outer_radius - r0;
    EXPECT_NEAR(dealii::GridTools::volume(triangulation), width * domain.depth, 1e-12);

    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const auto face = cell->face(f);
            for (const unsigned int v : face->vertex_indices())
              {
                const dealii::Point<2> &x = face->vertex(v);
                switch (face->boundary_id())
                  {
                  case soil_boundary_id::axis_or_guide_rod:
                    EXPECT_NEAR(x[0], r0, 1e-12);
                    break;
                  case soil_boundary_id::top_surface:
                    EXPECT_NEAR(x[1], 0.0, 1e-12);
                    break;
                  case soil_boundary_id::bottom:
                    EXPECT_NEAR(x[1], -domain.depth, 1e-12);
                    break;
                  case soil_boundary_id::outer_side:
                    EXPECT_NEAR(x[0], domain.outer_radius, 1e-12);
                    break;
                  default:
                    ADD_FAILURE() << "boundary face with id " << face->boundary_id();
                  }
              }
          }
    const auto lengths = boundary_measure_by_id(triangulation);
    ASSERT_EQ(lengths.size(), 4u);
    EXPECT_NEAR(lengths.at(soil_boundary_id::axis_or_guide_rod), domain.depth, 1e-12);
    EXPECT_NEAR(lengths.at(soil_boundary_id::top_surface), width, 1e-12);
    EXPECT_NEAR(lengths.at(soil_boundary_id::bottom), width, 1e-12);
    EXPECT_NEAR(lengths.at(soil_boundary_id::outer_side), domain.depth, 1e-12);
  }

  // Oracle: the requested sizes. In the fine zone cells are about
  // Size near the axis (gmsh's quads from recombined triangles reach ~1.5 h
  // in diameter / sqrt 2); beyond the grading they are much coarser.
  // Quality: a scaled Jacobian of 0.3 (corner angles within 17..163 deg) is
  // a conservative floor for blossom-recombined Frontal-Delaunay quads.
  TEST(SoilMesh, AxisymmetricMeshIsGradedAndOfBoundedQuality)
  {
    const SoilDomain domain = test_domain();
    const SoilMeshParameters sizes = test_sizes();
    dealii::Triangulation<2> triangulation;
    create_triangulation(mesh_axisymmetric_soil(domain, sizes, shell_radius), triangulation);
    double largest_fine = 0.0;
    double largest_far = 0.0;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        const auto c = cell->center();
        const double side = std::sqrt(cell->measure());
        if (c[0] < domain.guide_rod_radius + sizes.fine_zone_width && c[1] > -sizes.fine_zone_depth)
          largest_fine = std::max(largest_fine, side);
        if (c[0] > domain.guide_rod_radius + sizes.fine_zone_width + sizes.grading_length)
          largest_far = std::max(largest_far, side);
      }
    EXPECT_LT(largest_fine, 1.5 * sizes.size_near_axis);
    EXPECT_GT(largest_far, 0.7 * sizes.size_far_away);

    const MeshQuality quality = compute_mesh_quality(triangulation);
    EXPECT_EQ(quality.n_cells, triangulation.n_active_cells());
    EXPECT_GT(quality.min_scaled_jacobian, 0.3) << quality;
    EXPECT_GT(quality.mean_scaled_jacobian, 0.8) << quality;
    EXPECT_LT(quality.max_aspect_ratio, 5.0) << quality;
  }

  /// The small container the revolved meshes are tested on.
  SoilDomain revolved_test_domain()
  {
    SoilDomain domain = test_domain();
    domain.outer_radius = 0.1;
    domain.depth = 0.15;
    domain.guide_rod_radius = 0.004;
    return domain;
  }

  SoilMeshParameters revolved_test_sizes()
  {
    SoilMeshParameters sizes = test_sizes();
    sizes.size_near_axis = 0.01;
    sizes.fine_zone_depth = 0.05;
    return sizes;
  }

  /**
   * The exact volume of the hexahedra revolved over @p sweep in @p layers
   * layers of angle d = sweep / layers: their straight hoop edges are
   * chords, so the volume is layers sin(d) (R1^2 - r0^2) depth / 2.
   */
  double chord_volume(const SoilDomain &domain, const unsigned int layers, const double sweep)
  {
    const double r0 = domain.guide_rod_radius, r1 = domain.outer_radius;
    return layers * std::sin(sweep / layers) * (r1 * r1 - r0 * r0) * domain.depth / 2.0;
  }

  // Oracle: the chords' volume (chord_volume), to round-off.
  TEST(SoilMesh, QuarterCylinderHasTheVolumeOfItsChordsAndBoundaryIdsOnTheRightFaces)
  {
    const SoilDomain domain = revolved_test_domain();
    dealii::Triangulation<3> triangulation;
    create_triangulation(mesh_quarter_cylinder_soil(domain, revolved_test_sizes(), shell_radius),
                         triangulation);

    std::set<long> outer_angles;
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const auto face = cell->face(f);
            for (const unsigned int v : face->vertex_indices())
              {
                const dealii::Point<3> &x = face->vertex(v);
                const double r = std::hypot(x[0], x[1]);
                switch (face->boundary_id())
                  {
                  case soil_boundary_id::axis_or_guide_rod:
                    EXPECT_NEAR(r, domain.guide_rod_radius, 1e-12);
                    break;
                  case soil_boundary_id::top_surface:
                    EXPECT_NEAR(x[2], 0.0, 1e-12);
                    break;
                  case soil_boundary_id::bottom:
                    EXPECT_NEAR(x[2], -domain.depth, 1e-12);
                    break;
                  case soil_boundary_id::outer_side:
                    EXPECT_NEAR(r, domain.outer_radius, 1e-12);
                    outer_angles.insert(std::lround(1e6 * std::atan2(x[1], x[0])));
                    break;
                  case soil_boundary_id::symmetry_plane_y:
                    EXPECT_NEAR(x[1], 0.0, 1e-12);
                    EXPECT_GT(x[0], 0.0);
                    break;
                  case soil_boundary_id::symmetry_plane_x:
                    EXPECT_NEAR(x[0], 0.0, 1e-12);
                    EXPECT_GT(x[1], 0.0);
                    break;
                  default:
                    ADD_FAILURE() << "boundary face with id " << face->boundary_id();
                  }
              }
          }
    EXPECT_EQ(boundary_measure_by_id(triangulation).size(), 6u);
    const unsigned int layers = outer_angles.size() - 1;
    ASSERT_GE(layers, 2u);
    const double volume = chord_volume(domain, layers, 0.5 * M_PI);
    EXPECT_NEAR(dealii::GridTools::volume(triangulation), volume, 1e-12 * volume);

    // Revolved quads of bounded quality stay so, and the hoop edges near the
    // rod are short: the aspect ratio is large there, by construction.
    const MeshQuality quality = compute_mesh_quality(triangulation);
    EXPECT_GT(quality.min_scaled_jacobian, 0.3) << quality;
  }

  // The half cylinder is two quarter turns: the volume of its chords over
  // pi, both cut faces in the plane y = 0 (x > 0 and x < 0) with the id of
  // that plane, and no face left inside between the turns.
  TEST(SoilMesh, HalfCylinderHasTheVolumeOfItsChordsAndBothCutFacesInThePlaneYZero)
  {
    const SoilDomain domain = revolved_test_domain();
    dealii::Triangulation<3> triangulation;
    create_triangulation(mesh_half_cylinder_soil(domain, revolved_test_sizes(), shell_radius), triangulation);

    std::set<long> outer_angles;
    double cut_area_at_positive_x = 0.0, cut_area_at_negative_x = 0.0;
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const auto face = cell->face(f);
            const double r = std::hypot(face->center()[0], face->center()[1]);
            switch (face->boundary_id())
              {
              case soil_boundary_id::symmetry_plane_y:
                for (const unsigned int v : face->vertex_indices())
                  EXPECT_NEAR(face->vertex(v)[1], 0.0, 1e-12);
                (face->center()[0] > 0.0 ? cut_area_at_positive_x : cut_area_at_negative_x) +=
                    face->measure();
                break;
              case soil_boundary_id::outer_side:
                for (const unsigned int v : face->vertex_indices())
                  outer_angles.insert(std::lround(1e6 * std::atan2(face->vertex(v)[1], face->vertex(v)[0])));
                break;
              case soil_boundary_id::axis_or_guide_rod:
                EXPECT_LT(r, domain.guide_rod_radius);
                break;
              case soil_boundary_id::top_surface:
              case soil_boundary_id::bottom:
                break;
              default:
                ADD_FAILURE() << "boundary face with id " << face->boundary_id() << " at " << face->center();
              }
          }
    const double cut_area = (domain.outer_radius - domain.guide_rod_radius) * domain.depth;
    EXPECT_NEAR(cut_area_at_positive_x, cut_area, 1e-12 * cut_area);
    EXPECT_NEAR(cut_area_at_negative_x, cut_area, 1e-12 * cut_area);
    const unsigned int layers = outer_angles.size() - 1;
    ASSERT_GE(layers, 4u);
    const double volume = chord_volume(domain, layers, M_PI);
    EXPECT_NEAR(dealii::GridTools::volume(triangulation), volume, 1e-12 * volume);
  }

  double polygon_area(const SoilOutline &outline)
  {
    double twice = 0.0;
    for (std::size_t i = 0; i < outline.vertices.size(); ++i)
      {
        const auto &a = outline.vertices[i];
        const auto &b = outline.vertices[(i + 1) % outline.vertices.size()];
        twice += a[0] * b[1] - a[1] * b[0];
      }
    return 0.5 * twice;
  }

  // The remeshing path: the outline taken from an undeformed mesh gives back
  // the same domain. Oracles: the rectangle's area and side lengths (to
  // round-off), its corners, a cell count within 15 % (same sizes, another
  // but equivalent gmsh run) and the same quality floor.
  TEST(SoilMesh, RemeshingTheOutlineOfAnUndeformedMeshReproducesTheDomain)
  {
    const SoilDomain domain = test_domain();
    const SoilMeshParameters sizes = test_sizes();
    dealii::Triangulation<2> original;
    create_triangulation(mesh_axisymmetric_soil(domain, sizes, shell_radius), original);
    const SoilOutline outline = extract_outline(original);

    dealii::Triangulation<2> remeshed;
    create_triangulation(mesh_soil_outline(outline, sizes, domain.guide_rod_radius), remeshed);
    EXPECT_NEAR(dealii::GridTools::volume(remeshed), dealii::GridTools::volume(original), 1e-12);
    const auto original_lengths = boundary_measure_by_id(original);
    const auto remeshed_lengths = boundary_measure_by_id(remeshed);
    ASSERT_EQ(remeshed_lengths.size(), original_lengths.size());
    for (const auto &[id, length] : original_lengths)
      EXPECT_NEAR(remeshed_lengths.at(id), length, 1e-12) << "boundary id " << id;

    // The rectangle's corners, where boundary ids change, are kept exactly.
    const SoilOutline outline_again = extract_outline(remeshed);
    for (const auto &corner : rectangle_outline(domain).vertices)
      EXPECT_EQ(std::count_if(outline_again.vertices.begin(), outline_again.vertices.end(),
                              [&](const dealii::Point<2> &p) { return p.distance(corner) < 1e-12; }),
                1)
          << corner;
    const double cell_ratio = double(remeshed.n_active_cells()) / original.n_active_cells();
    EXPECT_NEAR(cell_ratio, 1.0, 0.15);
    EXPECT_GT(compute_mesh_quality(remeshed).min_scaled_jacobian, 0.3);
  }

  // A deformed outline (the top surface heaved by a bump, the guide rod's
  // side pushed out) is meshed to exactly the area of its thinned polygon
  // (shoelace oracle, round-off), with its boundary ids kept; thinning keeps
  // every corner where the boundary id changes and, here, the area within
  // 0.2 % (it drops bump vertices where sizes are ~4 times their spacing).
  TEST(SoilMesh, DeformedOutlineIsMeshedToItsPolygonArea)
  {
    const SoilDomain domain = test_domain();
    SoilOutline outline;
    const double r0 = domain.guide_rod_radius;
    const double r1 = domain.outer_radius;
    outline.vertices.emplace_back(r0, -domain.depth);
    outline.segment_boundary_ids.push_back(soil_boundary_id::bottom);
    outline.vertices.emplace_back(r1, -domain.depth);
    outline.segment_boundary_ids.push_back(soil_boundary_id::outer_side);
    for (unsigned int i = 0; i <= 40; ++i)
      {
        const double r = r1 - i * (r1 - 0.03) / 40;
        outline.vertices.emplace_back(r, 0.01 * std::exp(-std::pow((r - 0.05) / 0.02, 2)));
        outline.segment_boundary_ids.push_back(soil_boundary_id::top_surface);
      }
    outline.segment_boundary_ids.back() = soil_boundary_id::axis_or_guide_rod;
    outline.vertices.emplace_back(0.02, -0.05);
    outline.segment_boundary_ids.push_back(soil_boundary_id::axis_or_guide_rod);
    outline.vertices.emplace_back(r0, -0.1);
    outline.segment_boundary_ids.push_back(soil_boundary_id::axis_or_guide_rod);

    dealii::Triangulation<2> triangulation;
    create_triangulation(mesh_soil_outline(outline, test_sizes(), r0), triangulation);
    const SoilOutline thinned = thin_outline(outline, test_sizes(), r0);
    EXPECT_NEAR(dealii::GridTools::volume(triangulation), polygon_area(thinned), 1e-12);
    EXPECT_NEAR(polygon_area(thinned), polygon_area(outline), 2e-3 * polygon_area(outline));
    const std::size_t n = outline.vertices.size();
    for (std::size_t i = 0; i < n; ++i)
      {
        if (outline.segment_boundary_ids[i] != outline.segment_boundary_ids[(i + n - 1) % n])
          {
            EXPECT_EQ(std::count(thinned.vertices.begin(), thinned.vertices.end(), outline.vertices[i]), 1);
          }
      }
    EXPECT_EQ(boundary_measure_by_id(triangulation).size(), 4u);
    EXPECT_GT(compute_mesh_quality(triangulation).min_scaled_jacobian, 0.2);
  }
} // namespace
