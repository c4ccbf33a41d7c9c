// Viscous (Lysmer-Kuhlemeyer) absorbing boundaries, axisymmetric engine.
// Oracle: energy accounting. A pulse put in through the top surface must
// leave through the dashpots: after it has had time to reach the boundary and
// any reflection to come back, the energy still in the domain (kinetic plus
// stored elastic) must be below 5 % of the work put in (issue bound).

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;

  constexpr double pulse_duration = 2e-3; // s

  double pulse(const double t, const double amplitude)
  {
    if (t <= 0.0 || t >= pulse_duration)
      return 0.0;
    const double s = std::sin(M_PI * t / pulse_duration);
    return amplitude * s * s;
  }

  /// Energy left in the domain over the energy put in, at `end_time`.
  double energy_left(Triangulation<2> &mesh, ExplicitDynamicsParameters parameters,
                     const double loaded_radius, const double end_time)
  {
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    engine.add_boundary_traction(support::boundary::top, [&](const double t, const Point<2> &x) {
      return Tensor<1, 2>({0.0, x[0] <= loaded_radius ? -pulse(t, 1e3) : 0.0});
    });
    while (engine.time() < end_time)
      engine.advance();
    const EnergyBalance e = engine.energy_balance();
    std::printf("input %.4e J, absorbed %.4e J, left %.4e J, audit residual %.2e J\n", e.external_work,
                e.absorbed, e.kinetic + e.elastic_energy_change, e.residual());
    return (e.kinetic + e.elastic_energy_change) / e.external_work;
  }
} // namespace

TEST(AbsorbingBoundary, PlaneWaveAtNormalIncidenceLeaves)
{
  // Laterally confined column: a plane P wave hits the bottom dashpots
  // head-on, where they are exact for the continuum.
  constexpr double height = 1.0, h = 0.01;
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {1U, 100U}, Point<2>(0.0, 0.0), Point<2>(h, height), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.roller_boundary_ids = {support::boundary::outer};
  parameters.absorbing_boundary_ids = {support::boundary::bottom};
  // By then the pulse has passed the bottom and a reflection would be 0.5 m back up.
  const double end_time = (height + 0.5) / support::p_wave_speed() + pulse_duration;
  const double left = energy_left(mesh, parameters, 1.0, end_time);
  std::printf("plane wave: %.4f of the input energy left\n", left);
  EXPECT_LT(left, 0.05);

  // Negative control: a fixed bottom reflects everything.
  Triangulation<2> same_mesh;
  same_mesh.copy_triangulation(mesh);
  parameters.absorbing_boundary_ids.clear();
  parameters.fixed_boundary_ids = {support::boundary::bottom};
  EXPECT_GT(energy_left(same_mesh, parameters, 1.0, end_time), 0.9);
}

TEST(AbsorbingBoundary, SurfaceLoadWavesLeaveThroughBottomAndSide)
{
  // A pressure pulse on a disc at the surface of a block: spherical P and S
  // waves and a Rayleigh wave reach the bottom and the side at all angles.
  constexpr double size = 2.0;
  Triangulation<2> mesh;
  GridGenerator::subdivided_hyper_rectangle(mesh, {40U, 40U}, Point<2>(0.0, 0.0), Point<2>(size, size), true);
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.absorbing_boundary_ids = {support::boundary::outer, support::boundary::bottom};
  const double shear_speed =
      std::sqrt(0.5 * support::youngs_modulus / (1.0 + support::poissons_ratio) / support::density);
  // The slowest waves (Rayleigh, S) have crossed the block diagonal 1.5 times.
  const double end_time = 1.5 * std::sqrt(2.0) * size / shear_speed;
  const double left = energy_left(mesh, parameters, 0.2, end_time);
  std::printf("surface load: %.4f of the input energy left\n", left);
  EXPECT_LT(left, 0.05);
}
