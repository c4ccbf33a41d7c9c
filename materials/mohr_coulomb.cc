#include "materials/mohr_coulomb.h"

#include "materials/objective_rotation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace penetrator::materials
{
  namespace
  {
    /** R sigma R^T. */
    dealii::SymmetricTensor<2, 3> rotated(const dealii::SymmetricTensor<2, 3> &stress,
                                          const dealii::Tensor<2, 3> &rotation)
    {
      double r_sigma[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          r_sigma[i][j] =
              rotation[i][0] * stress[0][j] + rotation[i][1] * stress[1][j] + rotation[i][2] * stress[2][j];
      dealii::SymmetricTensor<2, 3> result;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          result[i][j] = r_sigma[i][0] * rotation[j][0] + r_sigma[i][1] * rotation[j][1] +
                         r_sigma[i][2] * rotation[j][2];
      return result;
    }

    bool has_principal_axis_2(const dealii::SymmetricTensor<2, 3> &stress)
    {
      return stress[0][2] == 0.0 && stress[1][2] == 0.0;
    }

    /** Sorted principal values when axis 2 is principal: the in-plane pair from a 2x2 problem and the hoop
     * value. */
    std::array<double, 3> planar_principal_values(const dealii::SymmetricTensor<2, 3> &stress, double &radius)
    {
      const double mean = 0.5 * (stress[0][0] + stress[1][1]);
      const double half_difference = 0.5 * (stress[0][0] - stress[1][1]);
      radius = std::sqrt(half_difference * half_difference + stress[0][1] * stress[0][1]);
      const double major_value = mean + radius;
      const double minor_value = mean - radius;
      const double hoop_value = stress[2][2];
      if (hoop_value >= major_value)
        return {{hoop_value, major_value, minor_value}};
      if (hoop_value >= minor_value)
        return {{major_value, hoop_value, minor_value}};
      return {{major_value, minor_value, hoop_value}};
    }

    /** The directions belonging to planar_principal_values(). */
    std::array<dealii::Tensor<1, 3>, 3>
    planar_principal_directions(const dealii::SymmetricTensor<2, 3> &stress, const double radius)
    {
      // The major in-plane direction at angle theta, from cos 2 theta and sin 2 theta.
      double cos_2theta = 1.0;
      double sin_2theta = 0.0;
      if (radius > 0.0)
        {
          cos_2theta = 0.5 * (stress[0][0] - stress[1][1]) / radius;
          sin_2theta = stress[0][1] / radius;
        }
      const double cos_theta = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos_2theta)));
      const double sin_theta = std::copysign(std::sqrt(std::max(0.0, 0.5 * (1.0 - cos_2theta))), sin_2theta);
      dealii::Tensor<1, 3> major;
      major[0] = cos_theta;
      major[1] = sin_theta;
      dealii::Tensor<1, 3> minor;
      minor[0] = -sin_theta;
      minor[1] = cos_theta;
      dealii::Tensor<1, 3> hoop;
      hoop[2] = 1.0;

      const double hoop_value = stress[2][2];
      const double mean = 0.5 * (stress[0][0] + stress[1][1]);
      if (hoop_value >= mean + radius)
        return {{hoop, major, minor}};
      if (hoop_value >= mean - radius)
        return {{major, hoop, minor}};
      return {{major, minor, hoop}};
    }
  } // namespace

  MohrCoulomb::MohrCoulomb(const MohrCoulombParameters &parameters)
      : parameters_(parameters)
      , principal_return_(parameters)
  {
  }

  dealii::SymmetricTensor<2, 3> MohrCoulomb::elastic_stress(const dealii::SymmetricTensor<2, 3> &strain) const
  {
    return principal_return_.lame_lambda() * dealii::trace(strain) * dealii::unit_symmetric_tensor<3>() +
           2.0 * principal_return_.shear_modulus() * strain;
  }

  double MohrCoulomb::yield_function(const dealii::SymmetricTensor<2, 3> &stress) const
  {
    double radius;
    return principal_return_.yield_function(
        has_principal_axis_2(stress) ? planar_principal_values(stress, radius) : dealii::eigenvalues(stress));
  }

  StressUpdateResult MohrCoulomb::update(const dealii::Tensor<2, 3> &increment_gradient,
                                         MaterialPointState &state) const
  {
    const dealii::SymmetricTensor<2, 3> strain_increment = dealii::symmetrize(increment_gradient);
    state.stress =
        rotated(state.stress, hughes_winget_rotation(increment_gradient)) + elastic_stress(strain_increment);
    return return_to_yield_surface(state);
  }

  StressUpdateResult MohrCoulomb::return_to_yield_surface(MaterialPointState &state) const
  {
    state.yielded_in_step = false;
    StressUpdateResult result;
    const bool planar = has_principal_axis_2(state.stress);
    double radius = 0.0;
    std::array<double, 3> trial =
        planar ? planar_principal_values(state.stress, radius) : dealii::eigenvalues(state.stress);
    std::array<double, 3> principal_stress = trial;
    result.return_type = principal_return_.return_map(principal_stress);
    if (result.return_type == ReturnType::elastic)
      return result;

    // Directions are needed only now, after the cheap elastic check.
    std::array<dealii::Tensor<1, 3>, 3> directions;
    if (planar)
      directions = planar_principal_directions(state.stress, radius);
    else
      {
        // Return the eigenvalues that belong to the eigenvectors; the quick
        // ones above may differ in the last digits.
        const auto pairs =
            dealii::eigenvectors(state.stress, dealii::SymmetricTensorEigenvectorMethod::hybrid);
        for (unsigned int i = 0; i < 3; ++i)
          {
            trial[i] = pairs[i].first;
            directions[i] = pairs[i].second;
          }
        principal_stress = trial;
        result.return_type = principal_return_.return_map(principal_stress);
      }

    const std::array<double, 3> corrector = {
        {trial[0] - principal_stress[0], trial[1] - principal_stress[1], trial[2] - principal_stress[2]}};
    for (unsigned int k = 0; k < 3; ++k)
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          state.stress[i][j] -= corrector[k] * directions[k][i] * directions[k][j];

    const std::array<double, 3> plastic_strain = principal_return_.strain_from_stress(corrector);
    state.equivalent_plastic_strain +=
        std::sqrt(2.0 / 3.0 *
                  (plastic_strain[0] * plastic_strain[0] + plastic_strain[1] * plastic_strain[1] +
                   plastic_strain[2] * plastic_strain[2]));
    state.plastic_volumetric_strain += plastic_strain[0] + plastic_strain[1] + plastic_strain[2];
    state.yielded_in_step = true;
    result.plastic_dissipation = principal_stress[0] * plastic_strain[0] +
                                 principal_stress[1] * plastic_strain[1] +
                                 principal_stress[2] * plastic_strain[2];
    return result;
  }
} // namespace penetrator::materials
