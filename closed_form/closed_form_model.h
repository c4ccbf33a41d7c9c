#pragma once

#include "closed_form/numerics/cubic_polynomial.h"
#include "geometry/concave_arc_nose.h"

#include <vector>

namespace penetrator::closed_form
{
  /** Soil properties the closed-form model uses (SI units, angles in rad). */
  struct ClosedFormSoil
  {
    double unit_weight;              ///< gamma = rho g, N/m^3
    double cohesion;                 ///< c, Pa
    double friction_angle;           ///< phi, rad, in (0, pi/2)
    double interface_friction_angle; ///< delta, rad, in [0, pi/2)
  };

  /**
   * Efficiency factors on the two resistances of docs/closed_form_model.md section 3,
   * an extension for calibrating the closed form to another model
   * (closed_form/closed_form_calibration.h); both 1, the default, give the
   * specification exactly. With them the resistance is
   *   F(D) = nose F_n(D) + shell F_s(D),
   * and the energy function G, the static sinkage and every depth follow
   * from this F as in sections 3-4. A factor scales the whole of its
   * resistance, cohesive and overburden parts alike and the friction on the
   * face with them: it is an efficiency of the assumed failure mechanism,
   * not a change of one soil parameter.
   */
  struct ResistanceFactors
  {
    double nose = 1.0;  ///< on F_n, dimensionless, > 0 (without the nose nothing stops the penetrator)
    double shell = 1.0; ///< on F_s, dimensionless, >= 0 (0: a shell without friction)
  };

  /** The three stages of docs/closed_form_model.md section 3, by tip depth D. */
  enum class PenetrationStage
  {
    nose_partly_buried = 1,  ///< D < l
    shell_partly_buried = 2, ///< l <= D < l + L
    fully_buried = 3         ///< D >= l + L
  };

  /** One row of the depth-versus-impact curve. */
  struct ImpactRecord
  {
    unsigned int blow;
    double depth;     ///< D_N, m
    double increment; ///< D_N - D_{N-1}, m (0 for blow 0)
    PenetrationStage stage;
  };

  /**
   * The closed-form soil-failure model of docs/closed_form_model.md, implemented as
   * specified there: static resistance F(D) = F_n(D) + F_s(D), the energy
   * function G(D) = Integral_0^D (F - M g_w), and the impact sequence
   * D_N = G^{-1}(G(D_0) + N W).
   *
   * For D >= l, F_n is linear in D with coefficients in closed form (sums of
   * integrals of powers of sin and cos over [beta0, pi/2]) and G is a cubic
   * polynomial per stage; in stage 1, F_n is a Gauss quadrature over the
   * buried arc and G an adaptive quadrature of F.
   */
  class ClosedFormPenetrationModel
  {
  public:
    /**
     * The slenderest nose the model accepts: the closed-form coefficients of
     * the buried nose are differences of antiderivatives over [beta0, pi/2],
     * an interval that shrinks as psi grows, and they stay within 1e-10 of
     * quadrature up to this psi (tested).
     */
    static const double maximum_caliber_radius_head;

    /**
     * @param shell_length L, m, > 0.
     * @param moving_mass M, kg, > 0.
     * @param weight_acceleration g_w, m/s^2: g when the penetrator's weight
     *        is included, 0 when it is not.
     *
     * @param factors efficiency factors on F_n and F_s (default 1 and 1:
     *        the specification).
     *
     * Throws std::invalid_argument, naming the parameter-file entry, for a
     * psi above maximum_caliber_radius_head, a factor out of its range, a friction angle so close to
     * 90 deg that Nq overflows, and a soil without strength (no cohesion and
     * no weight), for which no depth would stop the penetrator.
     */
    ClosedFormPenetrationModel(const geometry::ConcaveArcNose &nose, double shell_length, double moving_mass,
                               double weight_acceleration, const ClosedFormSoil &soil,
                               const ResistanceFactors &factors = {});

    /** The same penetrator, soil and weight with other resistance factors. */
    ClosedFormPenetrationModel with_resistance_factors(const ResistanceFactors &factors) const;

    const geometry::ConcaveArcNose &nose() const { return nose_; }
    double shell_length() const { return shell_length_; }
    const ResistanceFactors &resistance_factors() const { return factors_; }

    double passive_coefficient() const { return passive_coefficient_; }
    double bearing_factor_nq() const { return nq_; }
    double bearing_factor_nc() const { return nc_; }

    /** sigma_v(h) = q Nq + c Nc, Pa: stress carried by the compacted region I. */
    double bearing_stress(double overburden_depth) const;

    /** sigma_h(h) = q Kp + 2 c sqrt(Kp), Pa: Rankine passive stress. */
    double passive_stress(double overburden_depth) const;

    /** p(beta, h) = sigma_v cos^2 beta + sigma_h sin^2 beta, Pa. */
    double nose_face_pressure(double beta, double overburden_depth) const;

    /** F_n(D), N: axial resistance of the nose at tip depth D >= 0, times the nose factor. */
    double nose_resistance(double depth) const;

    /** F_s(D), N: shell friction at tip depth D >= 0, times the shell factor. */
    double shell_resistance(double depth) const;

    /** F(D) = F_n(D) + F_s(D), N. */
    double resistance(double depth) const;

    PenetrationStage stage(double depth) const;

    /** G(D) = Integral_0^D (F(x) - M g_w) dx, J. */
    double energy_function(double depth) const;

    /** D_s >= 0 with F(D_s) = M g_w, m (0 when g_w = 0). */
    double static_sinkage() const { return static_sinkage_; }

    /** D_0 = max(initial embedment, D_s), m. */
    double initial_depth(double initial_embedment) const;

    /**
     * G^{-1}(energy) on the increasing branch D >= D_s, for
     * energy >= G(D_s): a root of the stage's polynomial in stages 2-3
     * (to 1e-12 relative), a bracketed root of the quadrature in stage 1.
     */
    double depth_at_energy(double energy) const;

    /** Blows 0..number_of_impacts of impact_energy W each, from D_0. */
    std::vector<ImpactRecord> impact_sequence(double initial_depth, double impact_energy,
                                              unsigned int number_of_impacts) const;

    /** N(D) = (G(D) - G(D_0)) / W, impacts to reach the tip depth D (0 if D <= D_0). */
    double impacts_to_reach(double target_depth, double initial_depth, double impact_energy) const;

  private:
    void check_inputs(const ClosedFormSoil &soil) const;

    struct LinearInDepth
    {
      double slope;     ///< N/m
      double intercept; ///< N
    };

    // F_n(D) = slope D + intercept for D >= l, from closed-form integrals
    // of powers of sin and cos over [beta0, pi/2].
    LinearInDepth buried_nose_resistance() const;

    // G(D) for D <= l by adaptive quadrature of F - M g_w.
    double stage_one_energy(double depth) const;

    geometry::ConcaveArcNose nose_;
    double shell_length_;
    double moving_mass_;
    double weight_acceleration_;
    double weight_;
    ClosedFormSoil soil_;
    ResistanceFactors factors_;
    double friction_coefficient_;
    double passive_coefficient_;
    double nq_;
    double nc_;
    LinearInDepth buried_nose_;

    double energy_scale_; ///< F(l) l, J: sets the absolute quadrature tolerance
    double static_sinkage_;
    CubicPolynomial stage_two_energy_;
    CubicPolynomial stage_three_energy_;
  };
} // namespace penetrator::closed_form
