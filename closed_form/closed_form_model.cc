#include "closed_form/closed_form_model.h"

#include "closed_form/numerics/adaptive_quadrature.h"
#include "closed_form/numerics/bracketed_root.h"
#include "closed_form/numerics/sin_cos_power_integral.h"
#include "materials/soil_mechanics_coefficients.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace penetrator::closed_form
{
  namespace
  {
    constexpr double half_pi = 1.57079632679489661923;

    // Quadrature and root tolerances: well below the 1e-10 to which the
    // closed forms are checked against quadrature of their definitions.
    constexpr double quadrature_relative_tolerance = 1e-13;
    constexpr double root_relative_tolerance = 1e-13;
  } // namespace

  const double ClosedFormPenetrationModel::maximum_caliber_radius_head = 10.0;

  ClosedFormPenetrationModel::ClosedFormPenetrationModel(const geometry::ConcaveArcNose &nose,
                                                         const double shell_length, const double moving_mass,
                                                         const double weight_acceleration,
                                                         const ClosedFormSoil &soil,
                                                         const ResistanceFactors &factors)
      : nose_(nose)
      , shell_length_(shell_length)
      , moving_mass_(moving_mass)
      , weight_acceleration_(weight_acceleration)
      , weight_(moving_mass * weight_acceleration)
      , soil_(soil)
      , factors_(factors)
      , friction_coefficient_(std::tan(soil.interface_friction_angle))
      , passive_coefficient_(materials::rankine_passive_coefficient(soil.friction_angle))
      , nq_(materials::bearing_capacity_factor_nq(soil.friction_angle))
      , nc_(materials::bearing_capacity_factor_nc(soil.friction_angle))
      , buried_nose_(buried_nose_resistance())
  {
    check_inputs(soil);
    const double l = nose_.length();
    const double L = shell_length_;
    energy_scale_ = resistance(l) * l;

    // Static sinkage: F is increasing from F(0) = 0, so F - M g_w changes
    // sign once; widen the bracket until it does.
    static_sinkage_ = 0.0;
    if (weight_ > 0.0)
      {
        double upper = l;
        while (resistance(upper) < weight_)
          upper *= 2.0;
        static_sinkage_ = find_bracketed_root([this](const double D) { return resistance(D) - weight_; }, 0.0,
                                              upper, root_relative_tolerance);
      }

    const double nose_slope = buried_nose_.slope;
    const double two_pi_r_mu = factors_.shell * 2.0 * M_PI * nose_.shell_radius() * friction_coefficient_;
    const double sqrt_kp = std::sqrt(passive_coefficient_);

    // Stage 2, t = D - l: shell buried over h in [0, t].
    stage_two_energy_.origin = l;
    stage_two_energy_.coefficients = {{stage_one_energy(l), resistance(l) - weight_,
                                       0.5 * nose_slope + two_pi_r_mu * soil_.cohesion * sqrt_kp,
                                       two_pi_r_mu * soil_.unit_weight * passive_coefficient_ / 6.0}};

    // Stage 3, t = D - l - L: shell buried over its whole length L.
    stage_three_energy_.origin = l + L;
    stage_three_energy_.coefficients = {
        {stage_two_energy_.value(l + L), resistance(l + L) - weight_,
         0.5 * (nose_slope + two_pi_r_mu * soil_.unit_weight * passive_coefficient_ * L), 0.0}};
  }

  ClosedFormPenetrationModel
  ClosedFormPenetrationModel::with_resistance_factors(const ResistanceFactors &factors) const
  {
    return ClosedFormPenetrationModel(nose_, shell_length_, moving_mass_, weight_acceleration_, soil_,
                                      factors);
  }

  void ClosedFormPenetrationModel::check_inputs(const ClosedFormSoil &soil) const
  {
    std::ostringstream message;
    // Written as !(x > 0) so that a NaN factor is refused too.
    if (!(factors_.nose > 0.0) || !(factors_.shell >= 0.0))
      message << "resistance factors nose = " << factors_.nose << ", shell = " << factors_.shell
              << " of the closed-form model are outside their ranges (0, inf) and [0, inf)";
    else if (nose_.caliber_radius_head() > maximum_caliber_radius_head)
      message << "Penetrator/Caliber radius head = " << nose_.caliber_radius_head()
              << " is outside the range [0.5, " << maximum_caliber_radius_head
              << "] of the closed-form model (beyond it the closed-form coefficients of the buried nose "
                 "lose more than 1e-10 to cancellation)";
    else if (!std::isfinite(nq_) || !std::isfinite(nc_))
      message << "Soil/Friction angle = " << soil.friction_angle * 180.0 / M_PI
              << " deg is too close to 90 deg for the closed-form model: Nq = exp(pi tan phi) Kp overflows";
    else if (soil.unit_weight == 0.0 && soil.cohesion == 0.0)
      message << "Soil/Cohesion = 0 Pa with a weightless soil (Environment/Gravity = 0 m/s^2) has no "
                 "strength: the closed-form resistance is zero at every depth";
    if (!message.str().empty())
      throw std::invalid_argument(message.str());
  }

  double ClosedFormPenetrationModel::bearing_stress(const double overburden_depth) const
  {
    return soil_.unit_weight * overburden_depth * nq_ + soil_.cohesion * nc_;
  }

  double ClosedFormPenetrationModel::passive_stress(const double overburden_depth) const
  {
    return soil_.unit_weight * overburden_depth * passive_coefficient_ +
           2.0 * soil_.cohesion * std::sqrt(passive_coefficient_);
  }

  double ClosedFormPenetrationModel::nose_face_pressure(const double beta,
                                                        const double overburden_depth) const
  {
    const double c = std::cos(beta);
    const double s = std::sin(beta);
    return bearing_stress(overburden_depth) * c * c + passive_stress(overburden_depth) * s * s;
  }

  ClosedFormPenetrationModel::LinearInDepth ClosedFormPenetrationModel::buried_nose_resistance() const
  {
    const double S = nose_.camber_radius();
    const double mu = friction_coefficient_;
    const double beta0 = nose_.shoulder_angle();
    const auto J = [beta0](const unsigned int m, const unsigned int n) {
      return sin_cos_power_integral(m, n, beta0, half_pi);
    };
    // Integrals over [beta0, pi/2] of cos^2 w, sin^2 w, cos^3 w and
    // cos sin^2 w, with w = (1 - sin)(cos + mu sin) expanded into monomials.
    const double cos2_w = J(0, 3) + mu * J(1, 2) - J(1, 3) - mu * J(2, 2);
    const double sin2_w = J(2, 1) + mu * J(3, 0) - J(3, 1) - mu * J(4, 0);
    const double cos3_w = J(0, 4) + mu * J(1, 3) - J(1, 4) - mu * J(2, 3);
    const double cos_sin2_w = J(2, 2) + mu * J(3, 1) - J(3, 2) - mu * J(4, 1);

    // p w with overburden h = D - S cos(beta): the overburden parts of
    // sigma_v and sigma_h are linear in h, the cohesive parts constant.
    const double kp = passive_coefficient_;
    const double gamma = soil_.unit_weight;
    const double area_factor = factors_.nose * 2.0 * M_PI * S * S;
    return {area_factor * gamma * (nq_ * cos2_w + kp * sin2_w),
            area_factor * (soil_.cohesion * (nc_ * cos2_w + 2.0 * std::sqrt(kp) * sin2_w) -
                           gamma * S * (nq_ * cos3_w + kp * cos_sin2_w))};
  }

  double ClosedFormPenetrationModel::nose_resistance(const double depth) const
  {
    if (depth <= 0.0)
      return 0.0;
    if (depth >= nose_.length())
      return buried_nose_.slope * depth + buried_nose_.intercept;

    // Stage 1: the buried arc [beta_c, pi/2] shrinks towards the tip, where
    // the closed-form moments would be differences of nearly equal numbers;
    // a Gauss rule on the smooth integrand p w keeps full precision.
    const double S = nose_.camber_radius();
    const double mu = friction_coefficient_;
    const auto p_times_w = [&](const double beta) {
      const double s = std::sin(beta);
      const double c = std::cos(beta);
      // 1 - sin(beta) = 2 sin^2((pi/2 - beta) / 2), free of cancellation at the tip.
      const double one_minus_sin = 2.0 * std::pow(std::sin(0.5 * (half_pi - beta)), 2);
      return nose_face_pressure(beta, depth - S * c) * one_minus_sin * (c + mu * s);
    };
    return factors_.nose * 2.0 * M_PI * S * S *
           integrate_gauss_legendre(p_times_w, std::acos(depth / S), half_pi);
  }

  double ClosedFormPenetrationModel::shell_resistance(const double depth) const
  {
    const double l = nose_.length();
    const double h1 = std::max(0.0, depth - l - shell_length_);
    const double h2 = std::max(0.0, depth - l);
    const double kp = passive_coefficient_;
    return factors_.shell * 2.0 * M_PI * nose_.shell_radius() * friction_coefficient_ *
           (0.5 * soil_.unit_weight * kp * (h2 * h2 - h1 * h1) +
            2.0 * soil_.cohesion * std::sqrt(kp) * (h2 - h1));
  }

  double ClosedFormPenetrationModel::resistance(const double depth) const
  {
    return nose_resistance(depth) + shell_resistance(depth);
  }

  PenetrationStage ClosedFormPenetrationModel::stage(const double depth) const
  {
    if (depth < nose_.length())
      return PenetrationStage::nose_partly_buried;
    if (depth < nose_.length() + shell_length_)
      return PenetrationStage::shell_partly_buried;
    return PenetrationStage::fully_buried;
  }

  double ClosedFormPenetrationModel::stage_one_energy(const double depth) const
  {
    return integrate_adaptively([this](const double x) { return nose_resistance(x) - weight_; }, 0.0, depth,
                                quadrature_relative_tolerance, quadrature_relative_tolerance * energy_scale_);
  }

  double ClosedFormPenetrationModel::energy_function(const double depth) const
  {
    switch (stage(depth))
      {
      case PenetrationStage::nose_partly_buried:
        return stage_one_energy(std::max(depth, 0.0));
      case PenetrationStage::shell_partly_buried:
        return stage_two_energy_.value(depth);
      case PenetrationStage::fully_buried:
        return stage_three_energy_.value(depth);
      }
    return 0.0;
  }

  double ClosedFormPenetrationModel::initial_depth(const double initial_embedment) const
  {
    return std::max(initial_embedment, static_sinkage_);
  }

  double ClosedFormPenetrationModel::depth_at_energy(const double energy) const
  {
    const double l = nose_.length();
    const double end_of_stage_two = l + shell_length_;
    const double D_s = static_sinkage_;

    if (D_s < l && energy <= stage_two_energy_.value(l))
      return find_bracketed_root([&](const double D) { return stage_one_energy(D) - energy; }, D_s, l,
                                 root_relative_tolerance);

    if (D_s < end_of_stage_two && energy <= stage_two_energy_.value(end_of_stage_two))
      return stage_two_energy_.solve_increasing(energy, std::max(D_s, l), end_of_stage_two,
                                                root_relative_tolerance);

    const double lower = std::max(D_s, end_of_stage_two);
    double upper = lower + std::max(l, shell_length_);
    while (stage_three_energy_.value(upper) < energy)
      upper = lower + 2.0 * (upper - lower);
    return stage_three_energy_.solve_increasing(energy, lower, upper, root_relative_tolerance);
  }

  std::vector<ImpactRecord>
  ClosedFormPenetrationModel::impact_sequence(const double initial_depth, const double impact_energy,
                                              const unsigned int number_of_impacts) const
  {
    std::vector<ImpactRecord> records;
    records.reserve(number_of_impacts + 1);
    records.push_back({0, initial_depth, 0.0, stage(initial_depth)});
    const double initial_energy = energy_function(initial_depth);
    for (unsigned int blow = 1; blow <= number_of_impacts; ++blow)
      {
        const double depth = depth_at_energy(initial_energy + blow * impact_energy);
        records.push_back({blow, depth, depth - records.back().depth, stage(depth)});
      }
    return records;
  }

  double ClosedFormPenetrationModel::impacts_to_reach(const double target_depth, const double initial_depth,
                                                      const double impact_energy) const
  {
    if (target_depth <= initial_depth)
      return 0.0;
    return (energy_function(target_depth) - energy_function(initial_depth)) / impact_energy;
  }
} // namespace penetrator::closed_form
