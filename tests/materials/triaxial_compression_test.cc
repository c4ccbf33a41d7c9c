// Drained triaxial compression of one material point with the single-point
// driver: axial strain prescribed, radial and hoop stress held.

#include "material_test_support.h"
#include "materials/material_point_state.h"
#include "materials/mohr_coulomb.h"
#include "materials/single_point_driver.h"

#include <cmath>
#include <gtest/gtest.h>

namespace
{
  using namespace penetrator::materials;
  using penetrator::materials::test_support::degree;

  struct TriaxialCase
  {
    double friction_angle_deg;
    double dilatancy_angle_deg;
    double cohesion;
    double confining_pressure;
  };

  class DrainedTriaxialCompression : public ::testing::TestWithParam<TriaxialCase>
  {
  };

  // Oracles: (1) Hooke's law before failure: with constant lateral stress the
  // axial stress rises with slope E; (2) the Mohr–Coulomb failure criterion
  // sigma_1 = sigma_3 N_phi + 2 c sqrt(N_phi) (compression positive, sigma_1
  // axial, sigma_3 the confining pressure); (3) the flow rule on the
  // triaxial-compression edge: at constant stress the plastic volumetric
  // strain grows with the axial strain as d eps_v / (-d eps_axial) =
  // 2 sin(psi) / (1 - sin(psi)) (dilation positive); (4) the plastic work of
  // that flow in closed form (see below). Tolerances are round-off of a few
  // thousand increments of stresses of order 1e5 Pa (relative 1e-9).
  TEST_P(DrainedTriaxialCompression, FailureStressAndDilatancy)
  {
    const TriaxialCase c = GetParam();
    MohrCoulombParameters p;
    p.youngs_modulus = 20.0e6;
    p.poissons_ratio = 0.3;
    p.cohesion = c.cohesion;
    p.friction_angle = c.friction_angle_deg * degree;
    p.dilatancy_angle = c.dilatancy_angle_deg * degree;
    const MohrCoulomb soil(p);

    MaterialPointState initial;
    initial.stress = -c.confining_pressure * dealii::unit_symmetric_tensor<3>();
    SinglePointDriver driver(soil, initial);

    const double n_phi = (1.0 + std::sin(p.friction_angle)) / (1.0 - std::sin(p.friction_angle));
    const double failure_stress = c.confining_pressure * n_phi + 2.0 * c.cohesion * std::sqrt(n_phi);
    const double step = -1.0e-5;

    // Elastic branch: the first step is far below failure.
    StressUpdateResult result = driver.apply_triaxial_step(step, -c.confining_pressure);
    EXPECT_EQ(result.return_type, ReturnType::elastic);
    EXPECT_NEAR((driver.state().stress[1][1] + c.confining_pressure) / step, p.youngs_modulus,
                1e-9 * p.youngs_modulus);

    // Load until well past failure, never exceeding the failure stress.
    double largest_axial_compression = 0.0;
    unsigned int n_steps = 1;
    StressUpdateResult onset;
    while (n_steps < 20000 && !driver.state().yielded_in_step)
      {
        onset = driver.apply_triaxial_step(step, -c.confining_pressure);
        ++n_steps;
        largest_axial_compression = std::max(largest_axial_compression, -driver.state().stress[1][1]);
      }
    ASSERT_TRUE(driver.state().yielded_in_step) << "no failure after " << n_steps << " steps";
    for (unsigned int i = 0; i < 200; ++i)
      {
        result = driver.apply_triaxial_step(step, -c.confining_pressure);
        largest_axial_compression = std::max(largest_axial_compression, -driver.state().stress[1][1]);
      }
    EXPECT_EQ(result.return_type, ReturnType::compression_edge);
    EXPECT_NEAR(-driver.state().stress[1][1], failure_stress, 1e-9 * failure_stress);
    EXPECT_LE(largest_axial_compression, failure_stress * (1.0 + 1e-9));
    EXPECT_NEAR(driver.state().stress[0][0], -c.confining_pressure, 1e-9 * c.confining_pressure);
    EXPECT_NEAR(driver.state().stress[2][2], -c.confining_pressure, 1e-9 * c.confining_pressure);

    // Plastic flow at constant stress over further steps.
    const double volumetric_before = driver.state().plastic_volumetric_strain;
    const unsigned int n_plastic_steps = 100;
    double dissipation = 0.0;
    for (unsigned int i = 0; i < n_plastic_steps; ++i)
      dissipation += driver.apply_triaxial_step(step, -c.confining_pressure).plastic_dissipation;
    const double dilatancy_ratio =
        (driver.state().plastic_volumetric_strain - volumetric_before) / (-step * n_plastic_steps);
    const double sin_psi = std::sin(p.dilatancy_angle);
    EXPECT_NEAR(dilatancy_ratio, 2.0 * sin_psi / (1.0 - sin_psi), 1e-9);

    // Oracle (4): at constant stress the elastic strain is constant, so the
    // plastic strain increment is the whole one: axially the prescribed step,
    // and, by the flow rule on the edge (oracle 3), d eps_v = -step 2 sin(psi)
    // / (1 - sin(psi)) = -step (N_psi - 1) shared equally by the radial and
    // hoop directions, each -step N_psi / 2 (tension positive). With the
    // stress (-sigma_3, -sigma_1, -sigma_3) of the edge the plastic work per
    // unit volume and step is
    //   w = -sigma_1 step + 2 (-sigma_3) (-step N_psi / 2) = -step (sigma_1 - N_psi sigma_3),
    // positive since N_psi <= N_phi. It holds for the end-of-step stress and
    // for the midpoint stress alike, the two being equal at steady flow.
    // Tolerance: the stress is steady to the driver's lateral tolerance of
    // 1e-12 of the stresses, whose elastic strain changes telescope over the
    // steps, and each plastic strain comes from a corrector of E |step| =
    // 200 Pa taken from stresses of 1e5 Pa (a relative error of some 1e-13,
    // 2e-13 measured); relative 1e-10 leaves a margin of several hundred.
    const double n_psi = (1.0 + sin_psi) / (1.0 - sin_psi);
    const double work_per_step = -step * (failure_stress - n_psi * c.confining_pressure);
    ASSERT_GT(work_per_step, 0.0) << "test construction";
    EXPECT_NEAR(dissipation, n_plastic_steps * work_per_step, 1e-10 * n_plastic_steps * work_per_step);

    // Across the onset of yield at most the whole step is plastic: axially
    // step minus the elastic part d sigma_zz / E, of the same sign (all of it
    // when the elastic branch ends exactly at failure, as for c = 0 here),
    // with the lateral parts in the flow-rule proportion. The work of that
    // step lies in (0, w] (for the midpoint stress too, whose axial
    // compression is within E |step| = 200 Pa of the failure stress and so
    // above N_psi sigma_3 in these soils); tolerance as above.
    EXPECT_EQ(onset.return_type, ReturnType::compression_edge);
    EXPECT_GT(onset.plastic_dissipation, 0.0);
    EXPECT_LE(onset.plastic_dissipation, work_per_step * (1.0 + 1e-10));
  }

  INSTANTIATE_TEST_SUITE_P(Soils, DrainedTriaxialCompression,
                           ::testing::Values(TriaxialCase{45.0, 15.0, 8.0e3, 50.0e3},
                                             TriaxialCase{30.0, 0.0, 0.0, 100.0e3},
                                             TriaxialCase{20.0, 20.0, 20.0e3, 10.0e3}));
} // namespace
