#include "materials/single_point_driver.h"

#include <cmath>
#include <stdexcept>

namespace penetrator::materials
{
  namespace
  {
    dealii::Tensor<2, 3> triaxial_gradient(const double axial, const double lateral)
    {
      dealii::Tensor<2, 3> gradient;
      gradient[0][0] = lateral;
      gradient[1][1] = axial;
      gradient[2][2] = lateral;
      return gradient;
    }
  } // namespace

  SinglePointDriver::SinglePointDriver(const MohrCoulomb &soil, const MaterialPointState &initial_state)
      : soil_(soil)
      , state_(initial_state)
  {
  }

  StressUpdateResult SinglePointDriver::apply(const dealii::Tensor<2, 3> &increment_gradient)
  {
    accumulated_strain_ += dealii::symmetrize(increment_gradient);
    return soil_.update(increment_gradient, state_);
  }

  StressUpdateResult SinglePointDriver::apply_triaxial_step(const double axial_strain_increment,
                                                            const double lateral_stress)
  {
    // The radial stress is a continuous, increasing, piecewise linear function
    // of the lateral strain increment with slopes at most the elastic one, so
    // a secant iteration started from the elastic prediction converges in a
    // few steps.
    const auto residual = [&](const double lateral_strain_increment) {
      MaterialPointState trial = state_;
      soil_.update(triaxial_gradient(axial_strain_increment, lateral_strain_increment), trial);
      return trial.stress[0][0] - lateral_stress;
    };
    // d sigma_rr / d eps_lateral with eps_rr = eps_thetatheta = eps_lateral: 2 (lambda + mu).
    const double elastic_slope = 2.0 * (soil_.p_wave_modulus() - soil_.shear_modulus());
    const double tolerance = 1e-12 * (std::abs(lateral_stress) + std::abs(state_.stress[1][1]) + 1.0);

    double previous = 0.0;
    double previous_residual = residual(previous);
    double current = -previous_residual / elastic_slope;
    for (unsigned int iteration = 0; iteration < 100; ++iteration)
      {
        const double current_residual = residual(current);
        if (std::abs(current_residual) <= tolerance)
          return apply(triaxial_gradient(axial_strain_increment, current));
        const double slope = current != previous
                                 ? (current_residual - previous_residual) / (current - previous)
                                 : elastic_slope;
        previous = current;
        previous_residual = current_residual;
        current -= current_residual / (slope > 0.0 ? slope : elastic_slope);
      }
    throw std::runtime_error("SinglePointDriver: the lateral strain of a triaxial step did not converge");
  }
} // namespace penetrator::materials
