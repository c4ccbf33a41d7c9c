#pragma once

#include "closed_form/closed_form_model.h"

#include <vector>

namespace penetrator::closed_form
{
  /**
   * Sneddon's compliance of a rigid flat circular punch of radius @p radius
   * (m) on an elastic half-space of Young's modulus @p youngs_modulus (Pa)
   * and Poisson's ratio @p poissons_ratio: the punch sinks by
   * C F = F (1 - nu^2) / (2 E a) under a force F. In m/N. Throws
   * std::invalid_argument for E or a not positive or nu outside (-1, 0.5).
   */
  double flat_punch_compliance(double youngs_modulus, double poissons_ratio, double radius);

  /**
   * The closed form's blows with an elastic quake, the pile-driving reading
   * of a blow (Smith's soil model): the soil resists elastically up to F(D)
   * over the quake C F(D) and plastically beyond, so a blow of energy W that
   * ends at the peak depth stores the elastic energy C F(D_N)^2 / 2, which
   * the rebound gives back; only the rest does plastic work:
   *   G(D_N) + C F(D_N)^2 / 2 = G(D_{N-1}) + W,
   * solved blow by blow for D_N >= D_{N-1} (the permanent set). At C = 0 it
   * is the model's impact_sequence(). A blow whose elastic energy at D_{N-1}
   * already exceeds W sets nothing (refusal): D_N = D_{N-1}. Blows
   * 0..@p number_of_impacts from @p initial_depth (m), @p impact_energy W
   * (J, > 0), @p compliance C (m/N, >= 0). Throws std::invalid_argument for
   * W or C out of range.
   */
  std::vector<ImpactRecord> quake_corrected_impact_sequence(const ClosedFormPenetrationModel &model,
                                                            double initial_depth, double impact_energy,
                                                            unsigned int number_of_impacts, double compliance);
} // namespace penetrator::closed_form
