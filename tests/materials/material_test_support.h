#pragma once

// Soils, principal-space vectors and rotations shared by the materials tests.

#include "materials/mohr_coulomb_parameters.h"
#include "materials/mohr_coulomb_return.h"

#include <array>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <utility>
#include <vector>

namespace penetrator::materials::test_support
{
  using Vector3 = std::array<double, 3>;

  constexpr double degree = 3.14159265358979323846 / 180.0;

  /** E = 20 MPa, nu = 0.3, c = 8 kPa and the given friction and dilatancy angles in degrees. */
  MohrCoulombParameters soil_with_angles(double friction_angle_deg, double dilatancy_angle_deg);

  /** The reference soil of docs/design.md: phi = 45 deg, psi = 15 deg. */
  MohrCoulombParameters reference_soil();

  /** (1 + sin a) / (1 - sin a). */
  double flow_number(double angle);

  /** Gradient of the plastic potential N_psi s_major - s_minor of one ordering of the principal stresses. */
  Vector3 potential_gradient(double n_psi, unsigned int major, unsigned int minor);

  Vector3 unit_vector(unsigned int i);

  /** (multiplier, potential gradient) pairs: a plastic strain sum_k multiplier_k gradient_k. */
  using PlasticFlow = std::vector<std::pair<double, Vector3>>;

  /**
   * The trial stress whose return, if the flow is that of the feature point
   * lies on, is point: point + D (sum of the plastic strains).
   */
  Vector3 trial_from_flow(const MohrCoulombReturn &model, const Vector3 &point, const PlasticFlow &flow);

  /** Rotation by angle (rad) about axis (any length), Rodrigues' formula. */
  dealii::Tensor<2, 3> rotation(const dealii::Tensor<1, 3> &axis, double angle);

  /** q s q^T. */
  dealii::SymmetricTensor<2, 3> rotated(const dealii::SymmetricTensor<2, 3> &s,
                                        const dealii::Tensor<2, 3> &q);
} // namespace penetrator::materials::test_support
