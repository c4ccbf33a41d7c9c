// Contact/Penalty frequency: a soil node's penalty spring is scaled with the
// stable step of its own cells (node), not with the mesh's (mesh), so that a
// small cell elsewhere does not stiffen it.
//
// Oracle: the penalty rule of ContactParameters, k_i = alpha m_i (2 f / dt)^2,
// applied to a node pressed a known depth p into a flat punch: its force is
// k_i p along the punch's normal. The mesh has h-cells under the punch and a
// column of cells h/16 wide at the far side, which sets the mesh's step, so
// the two rules give springs that differ by (dt_i / dt_mesh)^2, more than 9
// times here. Tolerance: round-off of the force, 1e-12 relative.

#include "geometry/rigid_surface.h"
#include "solver/contact_parameters.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double h = 0.01, rod_radius = 1e-3, depth = 1e-5;

  struct PressedNode
  {
    double force;          // N, the punch's downward force on the node at r = r0 + h
    double mass;           // kg, its lumped mass
    double node_step;      // s, the stable step of its own cells
    double mesh_step;      // s, the mesh's stable step
    double safety_factor;  // f
    double penalty_factor; // alpha
  };

  /// The top nodes within 1.5 h of the rod pressed `depth` into a flat punch.
  PressedNode press(const ContactParameters::PenaltyFrequency frequency)
  {
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {{h, h, h, 0.0625 * h}, {h, h}}, Point<2>(rod_radius, -2 * h),
                                              Point<2>(rod_radius + 3.0625 * h, 0.0), true);
    const ExplicitDynamicsParameters parameters = support::undamped_parameters();
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    const geometry::RigidSurface<2> punch(support::flat_punch_meridian(rod_radius + 1.5 * h, 0.1));
    ContactParameters contact_parameters;
    contact_parameters.penalty_frequency = frequency;
    contact_parameters.initial_penetration_tolerance = 1.0; // pressed in on purpose
    RigidBody<2> body;
    body.mass = 1.0;
    RigidBodyState<2> state;
    state.position[1] = -depth;
    PenetratorContact<2> contact(engine, MPI_COMM_SELF, punch, rod_radius, contact_parameters, 0.0,
                                 parameters.cfl_safety_factor, body, state);
    contact.update_penalty();

    // The owned nodes' positions, in the contact's order, from one step at rest without contact.
    std::vector<Point<2>> positions;
    std::vector<Tensor<1, 2>> velocities;
    engine.set_nodal_force_callback([&](const double, const std::vector<Point<2>> &x,
                                        const std::vector<Tensor<1, 2>> &v,
                                        std::vector<Tensor<1, 2>> &) {
      positions = x;
      velocities = v;
    });
    engine.advance();
    std::vector<Tensor<1, 2>> forces(positions.size());
    contact.apply(engine.time(), positions, velocities, forces);

    const std::vector<double> masses = engine.owned_node_masses();
    const std::vector<double> steps = engine.owned_node_stable_time_steps();
    PressedNode pressed{0.0, 0.0, 0.0, engine.stable_time_step(), parameters.cfl_safety_factor,
                        contact_parameters.penalty_factor};
    for (std::size_t i = 0; i < positions.size(); ++i)
      if (positions[i].distance(Point<2>(rod_radius + h, 0.0)) < 1e-9)
        pressed = {-forces[i][1], masses[i], steps[i], engine.stable_time_step(), parameters.cfl_safety_factor,
                   contact_parameters.penalty_factor};
    return pressed;
  }

  double penalty_force(const PressedNode &node, const double step)
  {
    const double omega = 2.0 * node.safety_factor / step;
    return node.penalty_factor * node.mass * omega * omega * depth;
  }
} // namespace

TEST(ContactPenaltyFrequency, EachNodeSpringFollowsItsOwnCells)
{
  const PressedNode node = press(ContactParameters::PenaltyFrequency::node);
  ASSERT_GT(node.mass, 0.0) << "the node at r0 + h was not found";
  // The far column sets the mesh's step, well below the node's own.
  ASSERT_GT(node.node_step, 3.0 * node.mesh_step) << "test construction";
  EXPECT_NEAR(node.force, penalty_force(node, node.node_step), 1e-12 * node.force);
}

TEST(ContactPenaltyFrequency, TheMeshRuleStiffensEverySpringWithTheSmallestCell)
{
  const PressedNode node = press(ContactParameters::PenaltyFrequency::mesh);
  ASSERT_GT(node.mass, 0.0) << "the node at r0 + h was not found";
  EXPECT_NEAR(node.force, penalty_force(node, node.mesh_step), 1e-12 * node.force);
  // The two rules differ here: the node rule's force would fail this check.
  EXPECT_GT(node.force, 9.0 * penalty_force(node, node.node_step));
}
