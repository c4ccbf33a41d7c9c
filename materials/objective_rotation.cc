#include "materials/objective_rotation.h"

#include <deal.II/base/tensor.h>

namespace penetrator::materials
{
  dealii::Tensor<2, 3> midpoint_increment_gradient(const dealii::Tensor<2, 3> &deformation_gradient_old,
                                                   const dealii::Tensor<2, 3> &deformation_gradient_new)
  {
    const dealii::Tensor<2, 3> midpoint = 0.5 * (deformation_gradient_old + deformation_gradient_new);
    return (deformation_gradient_new - deformation_gradient_old) * dealii::invert(midpoint);
  }
} // namespace penetrator::materials
