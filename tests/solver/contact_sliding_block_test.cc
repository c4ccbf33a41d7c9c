// A rigid box sliding under gravity on a thin elastic soil layer (3D), and
// the contact's action = reaction and no-tension properties on the same set-up.

#include "geometry/rigid_surface.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/contact_test_support.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <cstdio>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double gravity = 9.81;
  constexpr double block_mass = 1.0;
  // Box faces between soil node rows (spacing 10 mm), so no node sits on an edge of the box.
  constexpr double block_half_width = 0.045, block_height = 0.03;
  constexpr unsigned int bottom_id = 4; // colorized hyper-rectangle: z = min

  ExplicitDynamicsParameters layer_parameters()
  {
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.fixed_boundary_ids = {bottom_id};
    // Waves the sliding sends along the layer leave it instead of ringing.
    parameters.absorbing_boundary_ids = {0, 1, 2, 3};
    return parameters;
  }

  /// Soil [-0.07, 0.09] x [-0.07, 0.07] x [-0.02, 0] m in 10 mm cells: 25 mm around the block, more ahead.
  struct SoilLayer
  {
    SoilLayer()
    {
      GridGenerator::subdivided_hyper_rectangle(mesh, {16, 14, 2}, Point<3>(-0.07, -0.07, -0.02),
                                                Point<3>(0.09, 0.07, 0.0), true);
    }
    Triangulation<3> mesh;
  };

  /// The soil layer, bottom fixed, and a block free in every direction on it.
  struct BlockOnLayer
  {
    BlockOnLayer(const ContactParameters &contact_parameters, const double delta,
                 const double gravity_on_block, const RigidBodyState<3> &start)
        : engine(layer.mesh, parameters, support::elastic_soil())
        , surface(support::box_surface(block_half_width, block_half_width, block_height))
        , contact(engine, MPI_COMM_SELF, surface, 0.0, contact_parameters, delta,
                  parameters.cfl_safety_factor, free_block(gravity_on_block), start)
    {
    }

    static RigidBody<3> free_block(const double gravity_on_block)
    {
      RigidBody<3> block;
      block.mass = block_mass;
      block.gravity = gravity_on_block;
      block.free_directions = {{true, true, true}};
      return block;
    }

    const ExplicitDynamicsParameters parameters = layer_parameters();
    const SoilLayer layer;
    ExplicitDynamics<3> engine;
    const geometry::RigidSurface<3> surface;
    PenetratorContact<3> contact;
  };

  /// Final x position of a block launched along x at `speed` on soil with interface friction angle `delta`.
  double sliding_distance(const double delta, const double speed, const double duration)
  {
    RigidBodyState<3> start;
    start.velocity[0] = speed;
    start.acceleration[2] = -gravity;
    // A soft penalty: the contact nodes' frequency sqrt(alpha) omega stays far
    // below the mesh's highest one, so the sliding does not make them chatter
    // in and out of contact (at alpha = 0.5 they do, and the block slides 3 %
    // too far, 9 % at 20 deg, with friction lost in the gaps).
    ContactParameters soft;
    soft.penalty_factor = 0.005;
    BlockOnLayer run(soft, delta, gravity, start);
    ExplicitDynamics<3> &engine = run.engine;
    const PenetratorContact<3> &contact = run.contact;
    while (engine.time() < duration)
      engine.advance();
    std::printf("delta %.0f deg: %u steps, slid %.4f mm, still moving at %.2e m/s\n", delta * 180.0 / M_PI,
                engine.step_number(), contact.body_state().position[0] * 1e3,
                contact.body_state().velocity[0]);
    return contact.body_state().position[0];
  }
} // namespace

// Oracle: Coulomb friction on a rigid block, mu M g, stops a block launched at
// v0 after d = v0^2 / (2 mu g), mu = tan(delta). The model adds compliances
// in series with that rigid-plastic picture, each shifting the block by its
// elastic travel: the stick springs, mu N / k_t per node = mu (static
// penetration ~ 15 um) / ratio ~ 5 um; the soil layer's shear, tau H / G ~
// 0.5 um. Against d = 11.6 mm: 5e-4. The normal force rings (the weight is
// dropped from zero penetration, only the side dashpots damp) but enters
// linearly: over the ~15 ring periods of the slide its mean is M g to a few
// 1e-3. Measured: 0.2 % (10 deg) and 0.05 % (20 deg); tolerance 1 %. The
// second run checks the dependence on delta: d scales as 1 / tan(delta).
TEST(ContactSlidingBlock, StopsAfterCoulombDistance)
{
  const double speed = 0.2; // m/s
  const double delta = 10.0 * M_PI / 180.0;
  const double expected = speed * speed / (2.0 * std::tan(delta) * gravity);
  const double stop_time = speed / (std::tan(delta) * gravity);
  const double distance = sliding_distance(delta, speed, 1.2 * stop_time);
  EXPECT_NEAR(distance / expected, 1.0, 0.01);

  const double doubled = sliding_distance(2.0 * delta, speed, 0.7 * stop_time);
  // About half as far: tan(delta) / tan(2 delta) = 0.485 by Coulomb's law; 2 % as above, for both runs.
  EXPECT_NEAR(doubled / distance / (std::tan(delta) / std::tan(2.0 * delta)), 1.0, 0.02);
}

// Oracle: Newton's third law and the unilateral contact condition. The forces
// handed to the soil are summed here, outside the contact, and must be minus
// what the body received, in every step (1e-12: the only difference is the
// order of summation). A weightless block dropped on the soil bounces off;
// the force on it must never pull it down (F_z >= 0: the bottom face is flat,
// its normal is z, friction acts in x-y), and once every soil node is below
// the bottom face (measured here from the node positions) it must be zero.
TEST(ContactSlidingBlock, ActionEqualsReactionAndNoTension)
{
  RigidBodyState<3> start;
  start.velocity = Tensor<1, 3>({0.05, 0.0, -0.05});
  BlockOnLayer run(ContactParameters(), 20.0 * M_PI / 180.0, 0.0, start);
  ExplicitDynamics<3> &engine = run.engine;
  PenetratorContact<3> &contact = run.contact;

  Tensor<1, 3> force_on_soil;
  double highest_node = 0.0;
  engine.set_nodal_force_callback([&](const double time, const std::vector<Point<3>> &positions,
                                      const std::vector<Tensor<1, 3>> &velocities,
                                      std::vector<Tensor<1, 3>> &forces) {
    contact.apply(time, positions, velocities, forces);
    force_on_soil = Tensor<1, 3>();
    for (const Tensor<1, 3> &force : forces)
      force_on_soil += force;
    highest_node = -1.0;
    for (const Point<3> &x : positions)
      if (std::abs(x[0] - contact.body_state().position[0]) < block_half_width &&
          std::abs(x[1] - contact.body_state().position[1]) < block_half_width)
        highest_node = std::max(highest_node, x[2]);
  });

  unsigned int steps_in_contact = 0, steps_separated = 0;
  double largest_force = 0.0;
  while (engine.time() < 0.02)
    {
      engine.advance();
      const Tensor<1, 3> on_body = contact.contact_force_on_body();
      largest_force = std::max(largest_force, on_body.norm());
      ASSERT_LE((force_on_soil + on_body).norm(), 1e-12 * std::max(1.0, largest_force))
          << "step " << engine.step_number();
      ASSERT_GE(on_body[2], 0.0) << "step " << engine.step_number();
      if (highest_node < contact.tip_height())
        {
          ++steps_separated;
          ASSERT_EQ(on_body.norm(), 0.0) << "step " << engine.step_number();
          ASSERT_EQ(contact.n_active_contact_nodes(), 0u);
        }
      else if (contact.n_active_contact_nodes() > 0)
        ++steps_in_contact;
    }
  std::printf("%u steps in contact, %u separated, largest force %.3f N, rebound velocity %.4f m/s\n",
              steps_in_contact, steps_separated, largest_force, contact.axial_velocity());
  // The test means something only if the block touched, pushed, and left.
  EXPECT_GT(steps_in_contact, 10u);
  EXPECT_GT(steps_separated, 10u);
  EXPECT_GT(contact.axial_velocity(), 0.0);
}
