// P-wave pulse in a laterally confined column (1D strain), axisymmetric engine.
// Oracle: d'Alembert's solution of the 1D wave equation. A pressure pulse p(t)
// on the top travels down at c = sqrt(M / rho) (M the P-wave modulus) without
// changing shape, with particle velocity v_z(d, t) = -p(t - d / c) / (rho c)
// at depth d, until it meets the bottom.

#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <algorithm>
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

  constexpr double column_height = 1.0;   // m
  constexpr double pulse_pressure = 1e3;  // Pa: strain 4e-5, geometric nonlinearity negligible
  constexpr double pulse_duration = 2e-3; // s: a wavelength of 0.24 m

  /// sin^4: three continuous derivatives, so pointwise errors converge at the scheme's full order.
  constexpr double observation_depth = 0.5;

  double pulse(const double t)
  {
    if (t <= 0.0 || t >= pulse_duration)
      return 0.0;
    const double s = std::sin(M_PI * t / pulse_duration);
    return pulse_pressure * s * s * s * s;
  }

  struct WaveErrors
  {
    double waveform;  // max |v - v_exact| over the history, relative to the peak velocity
    double amplitude; // relative error of the peak velocity
    double arrival;   // error of the time of the peak, relative to the travel time
  };

  WaveErrors run_column(const unsigned int n_cells)
  {
    const double h = column_height / n_cells;
    Triangulation<2> mesh;
    GridGenerator::subdivided_hyper_rectangle(mesh, {1U, n_cells}, Point<2>(0.0, 0.0),
                                              Point<2>(h, column_height), true);
    ExplicitDynamicsParameters parameters = support::undamped_parameters();
    parameters.roller_boundary_ids = {support::boundary::outer};
    parameters.fixed_boundary_ids = {support::boundary::bottom};
    ExplicitDynamics<2> engine(mesh, parameters, support::elastic_soil());
    engine.add_boundary_traction(support::boundary::top, [](const double t, const Point<2> &) {
      return Tensor<1, 2>({0.0, -pulse(t)});
    });

    const double c = support::p_wave_speed();
    const double peak_velocity = pulse_pressure / (support::density * c);
    const double travel_time = observation_depth / c;
    const Point<2> observer(0.0, column_height - observation_depth);
    // Stop before the reflection from the bottom comes back.
    const double end_time = travel_time + pulse_duration + 0.5e-3;

    WaveErrors errors{0.0, 0.0, 0.0};
    double largest = 0.0, time_of_largest = 0.0;
    while (engine.time() < end_time)
      {
        const double dt = engine.stable_time_step();
        engine.advance(dt);
        // The stored velocity is the half-step one, v^{n+1/2}.
        const double t = engine.time() - 0.5 * dt;
        const double v = engine.velocity_at(observer)[1];
        const double exact = -pulse(t - travel_time) / (support::density * c);
        errors.waveform = std::max(errors.waveform, std::abs(v - exact) / peak_velocity);
        if (-v > largest)
          {
            largest = -v;
            time_of_largest = t;
          }
      }
    errors.amplitude = std::abs(largest - peak_velocity) / peak_velocity;
    errors.arrival = std::abs(time_of_largest - (travel_time + 0.5 * pulse_duration)) / travel_time;
    return errors;
  }
} // namespace

TEST(PWaveColumn, MatchesDAlembertAndConvergesUnderRefinement)
{
  const WaveErrors coarse = run_column(100);
  const WaveErrors fine = run_column(200);
  std::printf("waveform error %.4f -> %.4f, amplitude %.4f -> %.4f, arrival %.5f -> %.5f\n", coarse.waveform,
              fine.waveform, coarse.amplitude, fine.amplitude, coarse.arrival, fine.arrival);

  // Central differences with lumped mass are second-order accurate: halving h
  // must cut the errors by well over the 0.35 allowed here (measured: 4.2x
  // for the waveform, 4.1x for the amplitude). On the fine mesh (48 elements
  // per wavelength) the measured errors are 0.9 % (waveform) and 0.18 %
  // (amplitude); the bounds leave a factor 1.7-2.8 for platform noise while
  // failing for a wrong wave speed (5 % off would move the arrival by 5 % and
  // the waveform by tens of per cent). The arrival is resolved to one sampled
  // step (dt / travel time ~ 0.6 %), hence 1 %.
  EXPECT_LT(fine.waveform, 0.35 * coarse.waveform);
  EXPECT_LT(fine.amplitude, 0.35 * coarse.amplitude);
  EXPECT_LT(fine.waveform, 0.015);
  EXPECT_LT(fine.amplitude, 0.005);
  EXPECT_LT(fine.arrival, 0.01);
}

// Study (ctest -L study): the observed order of convergence over four
// refinements. Central differences with lumped mass are second order;
// measured 2.06, 2.07, 2.25, required above 1.8 between the finest meshes.
TEST(PWaveColumn, DISABLED_StudyConvergenceOrder)
{
  double previous = 0.0;
  for (const unsigned int n : {100U, 200U, 400U, 800U})
    {
      const WaveErrors errors = run_column(n);
      std::printf("%4u cells: waveform %.5f amplitude %.5f arrival %.5f", n, errors.waveform,
                  errors.amplitude, errors.arrival);
      if (previous > 0.0)
        std::printf("  order %.2f", std::log2(previous / errors.waveform));
      std::printf("\n");
      if (n == 800U)
        {
          EXPECT_GT(std::log2(previous / errors.waveform), 1.8);
        }
      previous = errors.waveform;
    }
}
