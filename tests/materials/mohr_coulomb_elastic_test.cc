// Elastic part of the Mohr–Coulomb update and the parameter validation.

#include "material_test_support.h"
#include "materials/material_point_state.h"
#include "materials/mohr_coulomb.h"

#include <cmath>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>

namespace
{
  using namespace penetrator::materials;
  using namespace penetrator::materials::test_support;

  // Oracle: Hooke's law sigma = lambda tr(eps) I + 2 mu eps with lambda, mu
  // computed here from E and nu; the tolerance is round-off of a few
  // operations on stresses of order E * 1e-5.
  TEST(MohrCoulombElastic, SmallStrainFromZeroStressIsHookesLaw)
  {
    const MohrCoulombParameters p = reference_soil();
    const MohrCoulomb soil(p);
    dealii::Tensor<2, 3> h;
    h[0][0] = -1.0e-5;
    h[1][1] = -2.0e-5;
    h[2][2] = -1.0e-5;
    MaterialPointState state;
    const StressUpdateResult result = soil.update(h, state);
    EXPECT_EQ(result.return_type, ReturnType::elastic);
    EXPECT_FALSE(state.yielded_in_step);
    const double lambda =
        p.youngs_modulus * p.poissons_ratio / ((1 + p.poissons_ratio) * (1 - 2 * p.poissons_ratio));
    const double mu = p.youngs_modulus / (2 * (1 + p.poissons_ratio));
    EXPECT_NEAR(state.stress[0][0], lambda * -4.0e-5 + 2 * mu * -1.0e-5, 1e-8);
    EXPECT_NEAR(state.stress[1][1], lambda * -4.0e-5 + 2 * mu * -2.0e-5, 1e-8);
    EXPECT_EQ(state.equivalent_plastic_strain, 0.0);
  }
} // namespace
