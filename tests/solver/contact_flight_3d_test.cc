// The ballistic flight of a rebounding penetrator (PenetratorContact::
// fly_freely) in 3D, through the RevolvedSurface's meridian. Oracle: the
// surface query itself, an independent path (the flight casts rays from the
// nodes up to the meridian; the query projects the nodes on the surface): a
// flight ends where the penetrator's surface first reaches a soil node, so
// afterwards the smallest signed distance of the nodes is zero, to
// round-off; and the body's energy audit stays closed over the flight.

#include "geometry/penetrator_surface_mesh.h"
#include "geometry/revolved_surface.h"
#include "geometry/rigid_surface.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetrator_contact.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <limits>
#include <mpi.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  const geometry::PenetratorShape reference_shape(0.0175, 2.0, 0.325);
  constexpr double gravity = 9.81;

  /**
   * A block of soil off the axis, below and beside the nose (x, y in
   * [1, 30] mm, so most nodes are at an azimuth other than 0 or pi/2), a
   * rebounding penetrator 5 mm above it moving up at 0.5 m/s: one step,
   * then the flight and one more step. Returns the smallest signed distance
   * of the nodes to the surface right after the flight, the flight time
   * through @p flight and the body's audit after the step through @p body_residual.
   */
  double smallest_distance_after_flight(const geometry::RigidSurfaceQuery<3> &surface, double &flight,
                                        double &body_residual)
  {
    Triangulation<3> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {7, 7, 3}, Point<3>(0.001, 0.001, -0.01),
                                              Point<3>(0.03, 0.03, 0.0), true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.fixed_boundary_ids = {4}; // z = -0.01
    ExplicitDynamics<3> engine(mesh, parameters, support::elastic_soil());

    RigidBody<3> body;
    body.mass = 0.105;
    body.gravity = gravity;
    RigidBodyState<3> start;
    start.position[2] = 0.005;
    start.velocity[2] = 0.5;
    start.acceleration[2] = -gravity;
    PenetratorContact<3> contact(engine, MPI_COMM_WORLD, surface, 0.0, ContactParameters(), 0.5,
                                 parameters.cfl_safety_factor, body, start);
    std::vector<Point<3>> positions;
    engine.set_nodal_force_callback([&](const double time, const std::vector<Point<3>> &x,
                                        const std::vector<Tensor<1, 3>> &v, std::vector<Tensor<1, 3>> &f) {
      contact.apply(time, x, v, f);
      positions = x;
    });
    engine.advance();
    flight = contact.fly_freely(10.0);

    double smallest = std::numeric_limits<double>::infinity();
    for (const Point<3> &x : positions)
      smallest = std::min(smallest, surface.project(x, contact.tip_height()).signed_distance);
    // The body's kinetic energy is evaluated by the next step's contact.
    engine.advance();
    body_residual = contact.energies().body_residual();
    return smallest;
  }
} // namespace

TEST(ContactFlight3D, RevolvedPenetratorFliesUntilItsSurfaceReachesTheFirstNode)
{
  const geometry::RevolvedSurface surface(geometry::mesh_penetrator_meridian(reference_shape, 0.002));
  double flight, body_residual;
  const double smallest = smallest_distance_after_flight(surface, flight, body_residual);
  // Up 0.5 m/s and down again past the 5 mm start: longer than the 0.1 s of the return alone.
  EXPECT_GT(flight, 2.0 * 0.5 / gravity);
  EXPECT_NEAR(smallest, 0.0, 1e-12);
  // Round-off of the body's kinetic energy, 0.105 kg at ~0.6 m/s: ~0.02 J.
  EXPECT_NEAR(body_residual, 0.0, 1e-12);
}

TEST(ContactFlight3D, TriangulatedSurfaceWithoutMeridianDoesNotFly)
{
  const geometry::RigidSurface<3> surface(geometry::mesh_penetrator_surface(reference_shape, 0.004));
  double flight, body_residual;
  smallest_distance_after_flight(surface, flight, body_residual);
  EXPECT_EQ(flight, 0.0);
}
