#include "material_test_support.h"

#include <cmath>

namespace penetrator::materials::test_support
{
  MohrCoulombParameters soil_with_angles(const double friction_angle_deg, const double dilatancy_angle_deg)
  {
    MohrCoulombParameters p;
    p.youngs_modulus = 20.0e6;
    p.poissons_ratio = 0.3;
    p.cohesion = 8.0e3;
    p.friction_angle = friction_angle_deg * degree;
    p.dilatancy_angle = dilatancy_angle_deg * degree;
    return p;
  }

  MohrCoulombParameters reference_soil()
  {
    return soil_with_angles(45.0, 15.0);
  }

  double flow_number(const double angle)
  {
    return (1.0 + std::sin(angle)) / (1.0 - std::sin(angle));
  }

  Vector3 potential_gradient(const double n_psi, const unsigned int major, const unsigned int minor)
  {
    Vector3 g = {{0.0, 0.0, 0.0}};
    g[major] = n_psi;
    g[minor] = -1.0;
    return g;
  }

  Vector3 unit_vector(const unsigned int i)
  {
    Vector3 e = {{0.0, 0.0, 0.0}};
    e[i] = 1.0;
    return e;
  }

  Vector3 trial_from_flow(const MohrCoulombReturn &model, const Vector3 &point, const PlasticFlow &flow)
  {
    Vector3 plastic_strain = {{0.0, 0.0, 0.0}};
    for (const auto &[multiplier, gradient] : flow)
      for (unsigned int i = 0; i < 3; ++i)
        plastic_strain[i] += multiplier * gradient[i];
    const Vector3 correction = model.stress_from_strain(plastic_strain);
    return {{point[0] + correction[0], point[1] + correction[1], point[2] + correction[2]}};
  }

  dealii::Tensor<2, 3> rotation(const dealii::Tensor<1, 3> &axis, const double angle)
  {
    const dealii::Tensor<1, 3> n = axis / axis.norm();
    dealii::Tensor<2, 3> cross;
    cross[0][1] = -n[2];
    cross[0][2] = n[1];
    cross[1][0] = n[2];
    cross[1][2] = -n[0];
    cross[2][0] = -n[1];
    cross[2][1] = n[0];
    return dealii::Tensor<2, 3>(dealii::unit_symmetric_tensor<3>()) + std::sin(angle) * cross +
           (1.0 - std::cos(angle)) * cross * cross;
  }

  dealii::SymmetricTensor<2, 3> rotated(const dealii::SymmetricTensor<2, 3> &s, const dealii::Tensor<2, 3> &q)
  {
    return dealii::symmetrize(dealii::Tensor<2, 3>(q * dealii::Tensor<2, 3>(s) * dealii::transpose(q)));
  }
} // namespace penetrator::materials::test_support
