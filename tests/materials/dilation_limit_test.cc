// The dilation limit (MohrCoulombParameters::dilation_limit, the
// "Soil/Minimum density" of a run): a point that has dilated plastically to
// the limit flows isochorically from then on.
//
// Oracles, on drained triaxial compression at steady flow on the compression
// edge (sigma_1 = N_phi sigma_3 + 2 c sqrt(N_phi), compression positive):
// (1) below the limit the limited soil is the unlimited one, to the bit;
// (2) the plastic volumetric strain grows at 2 sin(psi) / (1 - sin(psi)) per
//     unit axial strain, so the limit is overshot by at most one step's share;
// (3) beyond it the flow rule with psi = 0 gives no volume change and the
//     plastic work -step (sigma_1 - sigma_3) per step;
// (4) the unlimited soil on the same path goes far past the limit, so the
//     checks of (2) and (3) fail without the feature.

#include "materials/material_point_state.h"
#include "materials/mohr_coulomb.h"
#include "materials/single_point_driver.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>

namespace
{
  using namespace penetrator::materials;

  constexpr double degree = M_PI / 180.0;

  MohrCoulombParameters dense_regolith()
  {
    MohrCoulombParameters p;
    p.youngs_modulus = 20.0e6;
    p.poissons_ratio = 0.3;
    p.cohesion = 8.0e3;
    p.friction_angle = 45.0 * degree;
    p.dilatancy_angle = 15.0 * degree;
    return p;
  }

  TEST(DilationLimit, DilationStopsAtTheLimitAndTheFlowTurnsIsochoric)
  {
    const double confining_pressure = 50.0e3;
    const double limit = 0.01;
    MohrCoulombParameters limited_parameters = dense_regolith();
    limited_parameters.dilation_limit = limit;
    const MohrCoulomb limited_soil(limited_parameters);
    const MohrCoulomb unlimited_soil(dense_regolith());

    MaterialPointState initial;
    initial.stress = -confining_pressure * dealii::unit_symmetric_tensor<3>();
    SinglePointDriver limited(limited_soil, initial);
    SinglePointDriver unlimited(unlimited_soil, initial);

    const double step = -1.0e-5;
    const double sin_psi = std::sin(limited_parameters.dilatancy_angle);
    const double dilation_per_step = -step * 2.0 * sin_psi / (1.0 - sin_psi);
    // (1) and (2): side by side until the limited point reaches the limit.
    unsigned int n_steps = 0;
    while (limited.state().plastic_volumetric_strain < limit && n_steps < 100000)
      {
        ASSERT_EQ(limited.state().plastic_volumetric_strain, unlimited.state().plastic_volumetric_strain);
        ASSERT_EQ(limited.state().stress, unlimited.state().stress);
        limited.apply_triaxial_step(step, -confining_pressure);
        unlimited.apply_triaxial_step(step, -confining_pressure);
        ++n_steps;
      }
    ASSERT_GE(limited.state().plastic_volumetric_strain, limit) << "the limit was not reached";
    // Round-off of the flow direction is some 1e-13 of a step's dilation.
    EXPECT_LE(limited.state().plastic_volumetric_strain, limit + dilation_per_step * (1.0 + 1e-9));

    // (3): further steady flow.
    const double n_phi = (1.0 + std::sin(limited_parameters.friction_angle)) /
                         (1.0 - std::sin(limited_parameters.friction_angle));
    const double failure_stress = confining_pressure * n_phi + 2.0 * limited_parameters.cohesion * std::sqrt(n_phi);
    const double at_limit = limited.state().plastic_volumetric_strain;
    const unsigned int n_isochoric_steps = 2000;
    double dissipation = 0.0;
    for (unsigned int i = 0; i < n_isochoric_steps; ++i)
      {
        const StressUpdateResult result = limited.apply_triaxial_step(step, -confining_pressure);
        EXPECT_EQ(result.return_type, ReturnType::compression_edge);
        dissipation += result.plastic_dissipation;
        unlimited.apply_triaxial_step(step, -confining_pressure);
      }
    // The strength is the same surface; psi = 0 makes the plastic strain's
    // trace vanish up to the round-off of the corrector (some 1e-13 of a
    // step's 2e-5 axial strain each step).
    EXPECT_NEAR(-limited.state().stress[1][1], failure_stress, 1e-9 * failure_stress);
    EXPECT_NEAR(limited.state().plastic_volumetric_strain, at_limit, 1e-12 * n_isochoric_steps);
    const double isochoric_work_per_step = -step * (failure_stress - confining_pressure);
    EXPECT_NEAR(dissipation, n_isochoric_steps * isochoric_work_per_step,
                1e-10 * n_isochoric_steps * isochoric_work_per_step);

    // (4): without the limit the same path dilates on, past what (2) and (3) allow.
    EXPECT_GT(unlimited.state().plastic_volumetric_strain,
              limit + 0.5 * n_isochoric_steps * dilation_per_step);
  }

  TEST(DilationLimit, ANonPositiveOrNaNLimitIsRefused)
  {
    for (const double bad : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN()})
      {
        MohrCoulombParameters p = dense_regolith();
        p.dilation_limit = bad;
        EXPECT_THROW(validate(p), std::invalid_argument) << bad;
      }
    MohrCoulombParameters unlimited = dense_regolith();
    EXPECT_NO_THROW(validate(unlimited));
  }
} // namespace
