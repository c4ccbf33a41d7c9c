#pragma once

// An independent oracle for the associated return mapping: the closest point
// of the admissible set to a trial stress in the elastic energy norm, found by
// Dykstra's alternating projections onto the half-spaces of the six
// Mohr–Coulomb planes (every ordering of the principal stresses, so no
// sorting and no edge or apex logic) and the three tension cut-off planes.

#include <array>

namespace penetrator::materials::oracles
{
  struct ClosestPointProblem
  {
    double lame_lambda;
    double shear_modulus;
    double n_phi;
    double cohesion_term;
    double tension_cutoff;
  };

  /**
   * Minimises (s - trial)^T C (s - trial), C the elastic compliance in
   * principal space, over the admissible principal stresses s. Iterates until
   * a sweep moves the point by less than tolerance (in Pa).
   */
  std::array<double, 3> closest_admissible_point(const ClosestPointProblem &problem,
                                                 const std::array<double, 3> &trial, double tolerance);
} // namespace penetrator::materials::oracles
