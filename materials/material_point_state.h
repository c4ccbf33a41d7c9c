#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <type_traits>

namespace penetrator::materials
{
  /**
   * What the solver stores per quadrature point and remeshing transfers: the
   * Cauchy stress and the plastic history of the Mohr–Coulomb soil.
   */
  struct MaterialPointState
  {
    /** Cauchy stress in Pa, tension positive, axes (r, z, theta) in the axisymmetric case. */
    dealii::SymmetricTensor<2, 3, double> stress;
    /** Accumulated sum of sqrt(2/3 d_eps_p : d_eps_p) over the steps (Abaqus' PEEQ). */
    double equivalent_plastic_strain = 0.0;
    /** Accumulated trace of the plastic strain increments; positive is dilation. */
    double plastic_volumetric_strain = 0.0;
    /** Whether the last update returned to the yield surface. */
    bool yielded_in_step = false;
  };

  static_assert(std::is_trivially_copyable_v<MaterialPointState>,
                "the solver and remeshing copy states as raw memory");
} // namespace penetrator::materials
