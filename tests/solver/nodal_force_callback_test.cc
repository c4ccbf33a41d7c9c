// The hook for contact and driven bodies: nodal forces handed in by a
// callback. Oracle: an independent implementation of the same load: a
// uniform pressure on the top of an axisymmetric column applied by the
// engine's boundary traction, versus the consistent nodal loads computed by
// hand, 2 pi p h^2 / 6 on the axis node and 2 pi p h^2 / 3 on the outer node
// (integral of the linear shape function times 2 pi r over [0, h]).

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double height = 1.0, h = 0.01;

  double pressure(const double t)
  {
    const double s = std::sin(M_PI * std::min(t / 2e-3, 1.0));
    return 1e3 * s * s;
  }

  struct Record
  {
    std::vector<double> velocities;
    EnergyBalance energy;
  };

  Record run(const bool through_callback)
  {
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {1U, 100U}, Point<2>(0.0, 0.0), Point<2>(h, height),
                                              true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.roller_boundary_ids = {support::boundary::outer};
    parameters.fixed_boundary_ids = {support::boundary::bottom};
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    if (through_callback)
      engine.set_nodal_force_callback([](const double t, const std::vector<Point<2>> &positions,
                                         const std::vector<Tensor<1, 2>> &,
                                         std::vector<Tensor<1, 2>> &forces) {
        for (unsigned int n = 0; n < positions.size(); ++n)
          if (std::abs(positions[n][1] - height) < 1e-3 * h)
            forces[n][1] = -2.0 * M_PI * pressure(t) * h * h / (positions[n][0] < 0.5 * h ? 6.0 : 3.0);
      });
    else
      engine.add_boundary_traction(support::boundary::top, [](const double t, const Point<2> &) {
        return Tensor<1, 2>({0.0, -pressure(t)});
      });
    Record record;
    for (unsigned int n = 0; n < 300; ++n)
      {
        engine.advance();
        record.velocities.push_back(engine.velocity_at(Point<2>(0.0, 0.5 * height))[1]);
      }
    record.energy = engine.energy_balance();
    return record;
  }
} // namespace

TEST(NodalForceCallback, ActsLikeTheEquivalentTraction)
{
  const Record traction = run(false), callback = run(true);
  double largest = 0.0;
  for (const double v : traction.velocities)
    largest = std::max(largest, std::abs(v));
  ASSERT_GT(largest, 0.0);
  // Same forces up to the order of floating-point sums: round-off only.
  for (unsigned int k = 0; k < traction.velocities.size(); ++k)
    ASSERT_NEAR(callback.velocities[k], traction.velocities[k], 1e-10 * largest) << "step " << k;
  EXPECT_NEAR(callback.energy.external_work, traction.energy.external_work,
              1e-10 * traction.energy.external_work);
  EXPECT_GT(callback.energy.external_work, 0.0);
}
