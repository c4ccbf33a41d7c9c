#pragma once

#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface.h"
#include "geometry/soil_domain.h"
#include "geometry/soil_mesh.h"
#include "materials/mohr_coulomb_parameters.h"
#include "solver/contact_parameters.h"
#include "solver/explicit_dynamics.h"
#include "solver/explicit_dynamics_parameters.h"
#include "solver/penetrator_contact.h"

#include <cmath>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>
#include <optional>

namespace penetrator::solver::testing
{
  /**
   * The closed surface of the box [-half_x, half_x] x [-half_y, half_y] x
   * [0, height]: 12 triangles, counter-clockwise seen from outside.
   */
  inline geometry::PenetratorBoundaryMesh<3> box_surface(const double half_x, const double half_y,
                                                         const double height)
  {
    geometry::PenetratorBoundaryMesh<3> mesh;
    // Vertex k has x = +half_x if bit 0 of k is set, y = +half_y for bit 1, z = height for bit 2.
    for (unsigned int k = 0; k < 8; ++k)
      mesh.vertices.emplace_back((k & 1) ? half_x : -half_x, (k & 2) ? half_y : -half_y,
                                 (k & 4) ? height : 0.0);
    // Each face as a quadrilateral in counter-clockwise order seen from outside.
    const unsigned int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                      {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto &face : faces)
      {
        mesh.elements.push_back({{face[0], face[1], face[2]}});
        mesh.elements.push_back({{face[0], face[2], face[3]}});
        mesh.element_parts.insert(mesh.element_parts.end(), 2, geometry::PenetratorPart::shell);
      }
    return mesh;
  }

  /** Meridian of a flat-ended cylinder of radius `radius` and length `length`, tip face at z = 0. */
  inline geometry::PenetratorBoundaryMesh<2> flat_punch_meridian(const double radius, const double length)
  {
    geometry::PenetratorBoundaryMesh<2> mesh;
    mesh.vertices = {dealii::Point<2>(0.0, 0.0), dealii::Point<2>(radius, 0.0),
                     dealii::Point<2>(radius, length), dealii::Point<2>(0.0, length)};
    mesh.elements = {{{0, 1}}, {{1, 2}}, {{2, 3}}};
    mesh.element_parts = {geometry::PenetratorPart::nose, geometry::PenetratorPart::shell,
                          geometry::PenetratorPart::top};
    return mesh;
  }

  /**
   * The reference penetrator (R = 17.5 mm, psi = 2, M = 0.42 kg) hitting the
   * reference regolith (Mohr-Coulomb, geostatic, weight on) through a guide
   * rod of 2 mm, in a small container (r <= 0.1 m, depth 0.15 m) with
   * absorbing bottom and side, on a coarse mesh: a short impact for tests.
   */
  namespace nose_impact
  {
    constexpr double gravity = 9.81;
    constexpr double penetrator_mass = 0.42;
    constexpr double interface_friction_angle = 30.0 * M_PI / 180.0;
    constexpr double guide_rod_radius = 0.002;

    inline geometry::PenetratorShape shape()
    {
      return geometry::PenetratorShape(0.0175, 2.0, 0.325);
    }

    inline geometry::SoilMesh<2> soil_mesh()
    {
      geometry::SoilDomain domain;
      domain.outer_radius = 0.1;
      domain.depth = 0.15;
      domain.guide_rod_radius = guide_rod_radius;
      geometry::SoilMeshParameters sizes;
      sizes.size_near_axis = 0.0025;
      sizes.size_far_away = 0.01;
      sizes.fine_zone_width = 0.03;
      sizes.fine_zone_depth = 0.05;
      sizes.grading_length = 0.05;
      return geometry::mesh_axisymmetric_soil(domain, sizes, shape().nose.shell_radius());
    }

    inline ExplicitDynamicsParameters engine_parameters()
    {
      ExplicitDynamicsParameters parameters;
      parameters.density = 1800.0;
      parameters.gravity = gravity;
      parameters.absorbing_boundary_ids = {geometry::soil_boundary_id::bottom,
                                           geometry::soil_boundary_id::outer_side};
      return parameters;
    }

    inline RigidBody<2> penetrator()
    {
      RigidBody<2> body;
      body.mass = penetrator_mass;
      body.gravity = gravity;
      return body;
    }

    /**
     * Height above the tip at which the meshed nose reaches the rod radius:
     * with the tip that deep, the nose just meets the soil (r >= r0, z <= 0).
     */
    inline double nose_height_at(const geometry::PenetratorBoundaryMesh<2> &meridian, const double radius)
    {
      for (const auto &segment : meridian.elements)
        {
          const dealii::Point<2> &a = meridian.vertices[segment[0]], &b = meridian.vertices[segment[1]];
          if (a[0] <= radius && b[0] > radius)
            return a[1] + (radius - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
        }
      return 0.0;
    }

    /**
     * The engine (geostatic start), the penetrator surface and the contact of
     * the case on `mesh`, the penetrator moving down at `speed` from
     * `tip_height`, by default the height at which the nose meets the soil at the rod.
     */
    struct Setup
    {
      Setup(const dealii::Triangulation<2> &mesh, MPI_Comm communicator, const double speed,
            const std::optional<double> tip_height = std::nullopt,
            const ContactParameters &contact_parameters = ContactParameters())
          : engine(mesh, parameters, soil)
          , meridian(geometry::mesh_penetrator_meridian(shape(), 0.001))
          , surface(meridian)
          , contact(engine, communicator, surface, guide_rod_radius, contact_parameters,
                    interface_friction_angle, parameters.cfl_safety_factor, penetrator(),
                    start(speed, tip_height))
      {
        engine.set_geostatic_stress(1.0 - std::sin(soil.friction_angle));
        contact.update_penalty();
      }

      RigidBodyState<2> start(const double speed, const std::optional<double> tip_height) const
      {
        RigidBodyState<2> state;
        state.position[1] = tip_height ? *tip_height : -nose_height_at(meridian, guide_rod_radius);
        state.velocity[1] = -speed;
        state.acceleration[1] = -gravity;
        return state;
      }

      const ExplicitDynamicsParameters parameters = engine_parameters();
      const materials::MohrCoulombParameters soil;
      ExplicitDynamics<2> engine;
      const geometry::PenetratorBoundaryMesh<2> meridian;
      const geometry::RigidSurface<2> surface;
      PenetratorContact<2> contact;
    };
  } // namespace nose_impact
} // namespace penetrator::solver::testing
