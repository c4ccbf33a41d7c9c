#pragma once

#include <deal.II/base/tensor.h>

namespace penetrator::materials
{
  /**
   * The Hughes–Winget rotation of a step: R = (I - W/2)^{-1} (I + W/2) with
   * W = skew(increment_gradient). Exactly orthogonal, so rotating a stress with
   * it keeps the invariants; with the gradient taken on the midpoint
   * configuration it equals the rotation of a rigid-body step. Inline because
   * the stress update calls it at every quadrature point.
   */
  inline dealii::Tensor<2, 3> hughes_winget_rotation(const dealii::Tensor<2, 3> &increment_gradient)
  {
    // With A = W/2 and its axial vector a, the Cayley transform is
    // I + 2 / (1 + |a|^2) (A + A^2).
    const double a_0 = 0.25 * (increment_gradient[2][1] - increment_gradient[1][2]);
    const double a_1 = 0.25 * (increment_gradient[0][2] - increment_gradient[2][0]);
    const double a_2 = 0.25 * (increment_gradient[1][0] - increment_gradient[0][1]);
    const double factor = 2.0 / (1.0 + a_0 * a_0 + a_1 * a_1 + a_2 * a_2);

    dealii::Tensor<2, 3> rotation;
    // A = [[0, -a_2, a_1], [a_2, 0, -a_0], [-a_1, a_0, 0]]; A^2 = a a^T - |a|^2 I.
    const double a[3] = {a_0, a_1, a_2};
    const double a_squared = a_0 * a_0 + a_1 * a_1 + a_2 * a_2;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        rotation[i][j] = factor * (a[i] * a[j] - (i == j ? a_squared : 0.0));
    rotation[0][1] -= factor * a_2;
    rotation[1][0] += factor * a_2;
    rotation[0][2] += factor * a_1;
    rotation[2][0] -= factor * a_1;
    rotation[1][2] -= factor * a_0;
    rotation[2][1] += factor * a_0;
    for (unsigned int i = 0; i < 3; ++i)
      rotation[i][i] += 1.0;
    return rotation;
  }

  /**
   * grad(Delta u) with respect to the midpoint configuration from the
   * deformation gradients at the start and the end of the step:
   * (F_new - F_old) ((F_old + F_new) / 2)^{-1}.
   */
  dealii::Tensor<2, 3> midpoint_increment_gradient(const dealii::Tensor<2, 3> &deformation_gradient_old,
                                                   const dealii::Tensor<2, 3> &deformation_gradient_new);

  /**
   * The same from grad(Delta u) taken on the configuration at the START of
   * the step (x^n): h_mid = h_start (I + h_start / 2)^{-1}, exact.
   */
  dealii::Tensor<2, 3> midpoint_gradient_from_start(const dealii::Tensor<2, 3> &increment_gradient_on_start);

  /**
   * The same from grad(Delta u) taken on the configuration at the END of the
   * step (x^{n+1}, where an explicit solver evaluates its forces):
   * h_mid = h_end (I - h_end / 2)^{-1}, exact.
   */
  dealii::Tensor<2, 3> midpoint_gradient_from_end(const dealii::Tensor<2, 3> &increment_gradient_on_end);
} // namespace penetrator::materials
