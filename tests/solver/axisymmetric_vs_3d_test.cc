// Axisymmetric versus 3D for the same elastic problem. Oracle: an independent
// discretisation: the 3D engine on a hexahedral cylinder (no hoop terms, no
// r-weighting) against the axisymmetric engine on the r-z half-plane. A bar
// fixed at one end takes a pressure pulse on the other; with free sides the
// wave is dispersive and engages radial motion and the hoop stress.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

  constexpr double radius = 0.2, length = 1.0, end_time = 12e-3; // before the reflection returns
  constexpr double sample_interval = 2.5e-4;
  // One time step for every model, well below all their stable steps (200
  // steps per pulse), so that the comparison measures the spatial
  // formulations, not the different time steps their meshes allow.
  constexpr double time_step = 1e-5;

  double pulse(const double t)
  {
    const double duration = 2e-3;
    if (t <= 0.0 || t >= duration)
      return 0.0;
    const double s = std::sin(M_PI * t / duration);
    return 1e3 * s * s;
  }

  struct Histories
  {
    std::vector<double> kinetic; // J, sampled every sample_interval
    double energy_input;         // J, work of the pulse
  };

  template <int dim>
  Histories record(ExplicitDynamics<dim> &engine)
  {
    Histories histories;
    double previous_time = 0.0, previous_value = 0.0;
    while (engine.time() < end_time)
      {
        engine.advance(time_step);
        const double value = engine.energy_balance().kinetic;
        for (double t = histories.kinetic.size() * sample_interval; t <= engine.time();
             t = histories.kinetic.size() * sample_interval)
          histories.kinetic.push_back(previous_value + (value - previous_value) * (t - previous_time) /
                                                           (engine.time() - previous_time));
        previous_time = engine.time();
        previous_value = value;
      }
    histories.energy_input = engine.energy_balance().external_work;
    return histories;
  }

  Histories axisymmetric(const unsigned int n_radial)
  {
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {n_radial, 5 * n_radial}, Point<2>(0.0, 0.0),
                                              Point<2>(radius, length), true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.fixed_boundary_ids = {support::boundary::bottom};
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    engine.add_boundary_traction(support::boundary::top, [](const double t, const Point<2> &) {
      return Tensor<1, 2>({0.0, -pulse(t)});
    });
    return record(engine);
  }

  /// Element size along the axis 0.05 m as in axisymmetric(4); 80 cells in the cross-section.
  Histories three_dimensional()
  {
    // deal.II's cylinder has its axis along x, from -length/2 (id 1) to +length/2 (id 2), hull id 0.
    Triangulation<3> mesh;
    GridGenerator::subdivided_cylinder(mesh, 5, radius, 0.5 * length);
    mesh.refine_global(2);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.fixed_boundary_ids = {1};
    ExplicitDynamics<3> engine(mesh, parameters, support::elastic_soil());
    engine.add_boundary_traction(2, [](const double t, const Point<3> &) {
      return Tensor<1, 3>({-pulse(t), 0.0, 0.0});
    });
    return record(engine);
  }

} // namespace

TEST(AxisymmetricVs3D, SameProblemAgreesWithinDiscretisationError)
{
  const Histories coarse = axisymmetric(4), fine = axisymmetric(8), solid = three_dimensional();
  const double input_discretisation = std::abs(coarse.energy_input - fine.energy_input) / fine.energy_input;
  const double input_difference = std::abs(solid.energy_input - coarse.energy_input) / coarse.energy_input;
  const double kinetic_discretisation = support::relative_difference(fine.kinetic, coarse.kinetic);
  const double kinetic_difference = support::relative_difference(coarse.kinetic, solid.kinetic);
  std::printf("energy input: axi h vs h/2 %.4f, 3D vs axi h %.2e; kinetic history: axi h vs h/2 %.4f, "
              "3D vs axi h %.4f\n",
              input_discretisation, input_difference, kinetic_discretisation, kinetic_difference);

  // The discretisation error of the axisymmetric model at h is estimated by
  // its change under refinement (measured: 6.4 % for the energy input, 7.8 %
  // rms for the kinetic history, which carries the ringing of the free end);
  // "agreement within discretisation error" means the 3D model differs from
  // it by less (measured 2.2 % and 3.5 %). With every model on the same small
  // time step the energy input is not sensitive to the hoop force (dropping
  // it changes the input difference to 1.4 %), but the kinetic history is:
  // without the hoop force it differs by 15.8 %, so the fixed bound of 7.5 %
  // sits between.
  EXPECT_LT(input_difference, input_discretisation);
  EXPECT_LT(kinetic_difference, 0.075);
  EXPECT_LT(kinetic_difference, 2.5 * kinetic_discretisation);
}
