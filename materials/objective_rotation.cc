#include "materials/objective_rotation.h"

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace penetrator::materials
{
  dealii::Tensor<2, 3> midpoint_increment_gradient(const dealii::Tensor<2, 3> &deformation_gradient_old,
                                                   const dealii::Tensor<2, 3> &deformation_gradient_new)
  {
    const dealii::Tensor<2, 3> midpoint = 0.5 * (deformation_gradient_old + deformation_gradient_new);
    return (deformation_gradient_new - deformation_gradient_old) * dealii::invert(midpoint);
  }

  // With F_mid = F_start + Delta F / 2 = F_end - Delta F / 2 and
  // h_x = Delta F F_x^{-1}: F_x F_mid^{-1} = (I +- h_x / 2)^{-1}.
  dealii::Tensor<2, 3> midpoint_gradient_from_start(const dealii::Tensor<2, 3> &increment_gradient_on_start)
  {
    return increment_gradient_on_start *
           dealii::invert(dealii::Tensor<2, 3>(dealii::unit_symmetric_tensor<3>()) +
                          0.5 * increment_gradient_on_start);
  }

  dealii::Tensor<2, 3> midpoint_gradient_from_end(const dealii::Tensor<2, 3> &increment_gradient_on_end)
  {
    return increment_gradient_on_end *
           dealii::invert(dealii::Tensor<2, 3>(dealii::unit_symmetric_tensor<3>()) -
                          0.5 * increment_gradient_on_end);
  }
} // namespace penetrator::materials
