// The penetrator's nose pressed slowly into an elastic soil: the force-
// penetration curve of the first millimetre. The concave nose through a
// guide rod has no closed-form elastic contact, so the oracle is
// convergence (issue 6): the force at 1 mm must change less from the 2 mm
// to the 1 mm mesh than from the 4 mm to the 2 mm mesh, and less from
// penalty factor 0.25 to 0.5 than from 0.125 to 0.25. The penalty's
// compliance (the nodes sink into the nose by F / k_n) is not small at 1 mm:
// measured 38.9 / 30.2 / 25.2 N on the 4 / 2 / 1 mm meshes and 21.6 / 26.7 /
// 30.2 N at alpha = 0.125 / 0.25 / 0.5 on the 2 mm mesh, which extrapolates
// (F = F_inf / (1 + c / alpha)) to about 35 N, 13 % above alpha = 0.5
// (figures before the guide rod became frictionless). The extrapolated
// rigid-contact force must lie below Sneddon's flat-punch bound.
//
// The body is heavy (100 kg) and driven at 0.05 m/s, so it hardly slows
// (less than 1e-3 of its speed over the test) and the soil's inertia is
// negligible: 0.05 m/s is 4e-4 of the P-wave speed.

#include "geometry/soil_mesh.h"
#include "tests/solver/contact_test_support.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <iostream>

namespace
{
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
  namespace impact = penetrator::solver::testing::nose_impact;

  constexpr double speed = 0.05;

  // Axial contact force (N) when the tip has gone `depth` below the height at
  // which the nose first meets the soil at the rod.
  double force_at_depth(const double size_near_axis, const double penalty_factor, const double depth)
  {
    geometry::SoilDomain domain;
    domain.outer_radius = 0.1;
    domain.depth = 0.15;
    domain.guide_rod_radius = impact::guide_rod_radius;
    geometry::SoilMeshParameters sizes;
    sizes.size_near_axis = size_near_axis;
    sizes.size_far_away = 0.02;
    sizes.fine_zone_width = 0.03;
    sizes.fine_zone_depth = 0.03;
    sizes.grading_length = 0.05;
    dealii::Triangulation<2> mesh;
    geometry::create_triangulation(geometry::mesh_axisymmetric_soil(domain, sizes, 0.0175), mesh);

    ExplicitDynamicsParameters parameters = impact::engine_parameters();
    parameters.gravity = 0.0;
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    const geometry::PenetratorBoundaryMesh<2> meridian =
        geometry::mesh_penetrator_meridian(impact::shape(), 0.5 * size_near_axis);
    const geometry::RigidSurface<2> surface(meridian);
    ContactParameters contact_parameters;
    contact_parameters.penalty_factor = penalty_factor;
    RigidBody<2> body;
    body.mass = 100.0;
    body.gravity = 0.0;
    RigidBodyState<2> start;
    const double first_touch = -impact::nose_height_at(meridian, impact::guide_rod_radius);
    start.position[1] = first_touch;
    start.velocity[1] = -speed;
    PenetratorContact<2> contact(engine, MPI_COMM_SELF, surface, impact::guide_rod_radius, contact_parameters,
                                 impact::interface_friction_angle, parameters.cfl_safety_factor, body, start);
    contact.update_penalty();

    double previous_depth = 0.0, previous_force = 0.0;
    for (;;)
      {
        engine.advance();
        const double reached = first_touch - contact.tip_height();
        const double force = contact.axial_contact_force();
        if (reached >= depth)
          return previous_force +
                 (force - previous_force) * (depth - previous_depth) / (reached - previous_depth);
        previous_depth = reached;
        previous_force = force;
      }
  }
} // namespace

TEST(ContactNoseIndentation, ForcePenetrationConvergesWithMeshAndPenalty)
{
  const double depth = 1e-3;
  const double coarse = force_at_depth(0.004, 0.5, depth);
  const double medium = force_at_depth(0.002, 0.5, depth);
  const double fine = force_at_depth(0.001, 0.5, depth);
  const double softest = force_at_depth(0.002, 0.125, depth);
  const double soft = force_at_depth(0.002, 0.25, depth);
  std::cout << "force at 1 mm: h = 4 mm " << coarse << " N, 2 mm " << medium << " N, 1 mm " << fine
            << " N; on the 2 mm mesh, penalty 0.125: " << softest << " N, 0.25: " << soft << " N\n";

  EXPECT_GT(fine, 0.0);
  EXPECT_LT(std::abs(fine - medium), std::abs(medium - coarse));
  EXPECT_LT(std::abs(medium - soft), std::abs(soft - softest));
  // A softer penalty lets the nodes sink further into the nose: less force at the same depth.
  EXPECT_LT(softest, soft);
  EXPECT_LT(soft, medium);

  // The penalty's compliance in series with the soil's, F = F_inf / (1 + c /
  // alpha), i.e. 1 / F linear in 1 / alpha: fitted to alpha = 0.25 and 0.5,
  // it must predict alpha = 0.125 (3 %: the compliance is not exactly in
  // series where nodes enter contact one by one).
  const double slope = (1.0 / soft - 1.0 / medium) / (4.0 - 2.0);
  const double rigid_contact = 1.0 / (1.0 / medium - 2.0 * slope);
  const double predicted_softest = 1.0 / (1.0 / rigid_contact + 8.0 * slope);
  // Sneddon's bound: of all rigid indenters of contact radius a pressed a
  // depth delta into an elastic half-space, the flat punch needs the most
  // force, 2 E a delta / (1 - nu^2); the hole of the guide rod only softens
  // the soil. The nose meets the surface at r0 and, 1 mm deeper, at its
  // radius 1 mm above that height, which bounds a.
  const geometry::PenetratorShape shape = impact::shape();
  const double first_touch_height = std::sqrt(2.0 * shape.nose.camber_radius() * impact::guide_rod_radius -
                                              impact::guide_rod_radius * impact::guide_rod_radius);
  const double contact_radius = shape.nose.radius_at_height(first_touch_height + depth);
  const double sneddon_bound = 2.0 * support::youngs_modulus * contact_radius * depth /
                               (1.0 - support::poissons_ratio * support::poissons_ratio);
  std::cout << "extrapolated to a rigid contact: " << rigid_contact << " N (predicts " << predicted_softest
            << " N at alpha = 0.125); Sneddon's flat-punch bound " << sneddon_bound << " N\n";
  EXPECT_NEAR(predicted_softest, softest, 0.03 * softest);
  EXPECT_GT(rigid_contact, medium);
  EXPECT_LT(rigid_contact, sneddon_bound);
}
