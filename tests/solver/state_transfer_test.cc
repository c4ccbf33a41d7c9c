// Quadrature-point states handed to a new engine, as remeshing will do.
// Oracle: identity. A yielded run's states, given to a fresh engine on the
// same mesh by position, must arrive unchanged (stress and plastic history),
// and the fresh engine must take their elastic energy as its reference.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>
#include <map>
#include <utility>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
  using penetrator::materials::MaterialPointState;

  std::pair<double, double> key(const Point<2> &x)
  {
    return {x[0], x[1]};
  }
} // namespace

TEST(StateTransfer, StatesArriveUnchanged)
{
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {8U, 8U}, Point<2>(0.0, 0.0), Point<2>(1.0, 1.0), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  const penetrator::materials::MohrCoulombParameters soil;
  ExplicitDynamics<2> source(mesh, parameters, soil);
  source.add_boundary_traction(support::boundary::top, [](const double, const Point<2> &x) {
    return Tensor<1, 2>({0.0, x[0] < 0.25 ? -2e5 : 0.0});
  });
  for (unsigned int n = 0; n < 50; ++n)
    source.advance();

  // Positions in the reference configuration of the new engine: map by the source's reference points,
  // which for the same mesh are the new engine's current ones.
  std::map<std::pair<double, double>, MaterialPointState> states;
  unsigned int n_yielded = 0;
  ExplicitDynamics<2> reference_positions(mesh, parameters, soil);
  std::vector<Point<2>> points;
  reference_positions.for_each_quadrature_point(
      [&](const Point<2> &x, const MaterialPointState &) { points.push_back(x); });
  unsigned int k = 0;
  source.for_each_quadrature_point([&](const Point<2> &, const MaterialPointState &state) {
    states[key(points[k++])] = state;
    n_yielded += state.equivalent_plastic_strain > 0.0;
  });
  ASSERT_GT(n_yielded, 0U) << "the source run must have yielded somewhere";

  ExplicitDynamics<2> target(mesh, parameters, soil);
  target.set_quadrature_point_states([&](const Point<2> &x) { return states.at(key(x)); });
  unsigned int n_compared = 0;
  target.for_each_quadrature_point([&](const Point<2> &x, const MaterialPointState &state) {
    const MaterialPointState &expected = states.at(key(x));
    EXPECT_EQ((state.stress - expected.stress).norm(), 0.0);
    EXPECT_EQ(state.equivalent_plastic_strain, expected.equivalent_plastic_strain);
    EXPECT_EQ(state.plastic_volumetric_strain, expected.plastic_volumetric_strain);
    ++n_compared;
  });
  EXPECT_EQ(n_compared, states.size());
  EXPECT_EQ(target.energy_balance().elastic_energy_change, 0.0);
}
