// Prints stress updates per second of MohrCoulomb::update() on one core for
// an elastic-only and a mostly-plastic strain history, on the axisymmetric
// path (the production case) and on the general 3D path. Each case runs
// several times; the fastest run is the one least disturbed by other
// processes on the machine, the slowest shows how much they disturbed it.

#include "materials/material_point_state.h"
#include "materials/mohr_coulomb.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deal.II/base/tensor.h>
#include <vector>

namespace
{
  using penetrator::materials::MaterialPointState;
  using penetrator::materials::MohrCoulomb;
  using penetrator::materials::MohrCoulombParameters;
  using penetrator::materials::ReturnType;

  constexpr unsigned int n_points = 4096;

  struct Measurement
  {
    double updates_per_second;
    double plastic_fraction;
    double checksum;
  };

  /**
   * Every point starts from a geostatic stress (vertical 20 kPa compression,
   * K0 = 1 - sin phi, or the 3D equivalent) and receives the increment
   * gradient of the given history at every step; the points differ by a
   * small phase so that they do not all take the same branch at once.
   */
  template <typename History>
  Measurement measure(const MohrCoulomb &soil, const bool three_dimensional, const unsigned int n_steps,
                      const History &increment_gradient)
  {
    std::vector<MaterialPointState> states(n_points);
    const double vertical = -20.0e3;
    const double horizontal = (1.0 - std::sin(soil.parameters().friction_angle)) * vertical;
    for (unsigned int p = 0; p < n_points; ++p)
      {
        states[p].stress[0][0] = horizontal;
        states[p].stress[1][1] = vertical;
        states[p].stress[2][2] = horizontal;
        if (three_dimensional)
          states[p].stress[0][2] = 1.0e3 * (p % 7) / 7.0;
      }

    std::vector<dealii::Tensor<2, 3>> gradients(n_points);
    unsigned long n_plastic = 0;
    double seconds = 0.0;
    for (unsigned int step = 0; step < n_steps; ++step)
      {
        for (unsigned int p = 0; p < n_points; ++p)
          gradients[p] = increment_gradient(step, p);
        const auto start = std::chrono::steady_clock::now();
        for (unsigned int p = 0; p < n_points; ++p)
          n_plastic += soil.update(gradients[p], states[p]).return_type != ReturnType::elastic;
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
    double checksum = 0.0;
    for (const MaterialPointState &state : states)
      checksum += state.stress[1][1] + state.equivalent_plastic_strain;
    const double n_updates = double(n_points) * n_steps;
    return {n_updates / seconds, n_plastic / n_updates, checksum};
  }

  template <typename History>
  void report(const char *name, const MohrCoulomb &soil, const bool three_dimensional,
              const unsigned int n_steps, const History &increment_gradient)
  {
    constexpr unsigned int n_runs = 5;
    Measurement fastest = measure(soil, three_dimensional, n_steps, increment_gradient);
    double slowest = fastest.updates_per_second;
    for (unsigned int run = 1; run < n_runs; ++run)
      {
        const Measurement m = measure(soil, three_dimensional, n_steps, increment_gradient);
        slowest = std::min(slowest, m.updates_per_second);
        if (m.updates_per_second > fastest.updates_per_second)
          fastest = m;
      }
    std::printf(
        "%-30s %10.3e updates/s (slowest of %u runs %9.3e)   plastic fraction %5.3f   (checksum %.6e)\n",
        name, fastest.updates_per_second, n_runs, slowest, fastest.plastic_fraction, fastest.checksum);
  }
} // namespace

int main()
{
  // The reference soil of docs/design.md.
  MohrCoulombParameters parameters;
  parameters.youngs_modulus = 20.0e6;
  parameters.poissons_ratio = 0.3;
  parameters.cohesion = 8.0e3;
  parameters.friction_angle = 45.0 * M_PI / 180.0;
  parameters.dilatancy_angle = 15.0 * M_PI / 180.0;
  const MohrCoulomb soil(parameters);
  const unsigned int n_steps = 1000;

  // Small oscillating shear, volumetric and hoop increments with a spin:
  // amplitude 1e-6 keeps the stress far inside the surface.
  const auto elastic_history = [](const bool three_dimensional) {
    return [three_dimensional](const unsigned int step, const unsigned int p) {
      const double phase = 0.01 * step + 0.001 * p;
      dealii::Tensor<2, 3> h;
      h[0][0] = 1.0e-6 * std::sin(phase);
      h[1][1] = -1.0e-6 * std::cos(phase);
      h[0][1] = 2.0e-6 * std::sin(2.0 * phase);
      h[1][0] = -1.0e-6 * std::cos(3.0 * phase);
      h[2][2] = 0.5e-6 * std::sin(phase);
      if (three_dimensional)
        {
          h[0][2] = 1.0e-6 * std::cos(phase);
          h[2][1] = 1.0e-6 * std::sin(phase);
        }
      return h;
    };
  };
  // Vertical compression with the lateral expansion of steady flow on the
  // triaxial-compression edge, d_eps_lateral = -N_psi / 2 d_eps_vertical,
  // varied by 10 % and sheared: once failed the soil keeps flowing with a
  // near-constant stress instead of hardening by confinement.
  const double sin_psi = std::sin(parameters.dilatancy_angle);
  const double lateral_flow_ratio = 0.5 * (1.0 + sin_psi) / (1.0 - sin_psi);
  const auto plastic_history = [lateral_flow_ratio](const bool three_dimensional) {
    return [three_dimensional, lateral_flow_ratio](const unsigned int step, const unsigned int p) {
      const double phase = 0.01 * step + 0.001 * p;
      const double vertical_rate = -1.0e-4;
      dealii::Tensor<2, 3> h;
      h[1][1] = vertical_rate;
      h[0][0] = -lateral_flow_ratio * vertical_rate * (1.0 + 0.1 * std::sin(phase));
      h[2][2] = -lateral_flow_ratio * vertical_rate * (1.0 - 0.1 * std::sin(phase));
      h[0][1] = 1.0e-5 * std::cos(phase);
      if (three_dimensional)
        {
          h[0][2] = 1.0e-5 * std::sin(phase);
          h[1][2] = 0.5e-5 * std::cos(phase);
        }
      return h;
    };
  };

  std::printf("MohrCoulomb::update on one core, %u points x %u steps per case\n", n_points, n_steps);
  report("axisymmetric, elastic history", soil, false, n_steps, elastic_history(false));
  report("axisymmetric, mostly plastic", soil, false, n_steps, plastic_history(false));
  report("3D, elastic history", soil, true, n_steps, elastic_history(true));
  report("3D, mostly plastic", soil, true, n_steps, plastic_history(true));
  return 0;
}
