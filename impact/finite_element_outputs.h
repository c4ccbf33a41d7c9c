#pragma once

#include "impact/closed_form_model.h"
#include "impact/finite_element_penetration.h"

#include <string>
#include <vector>

namespace penetrator::impact
{
  /**
   * depth_vs_impact.csv: blow,depth_m,increment_m,peak_force_N,plastic_work_J,
   * friction_work_J,absorbed_J,energy_residual_J, then the audit's other
   * terms (impact_energy_J,elastic_energy_change_J,kinetic_energy_change_J,
   * gravity_work_J,viscous_work_J) and simulated_time_s,steps,
   * min_scaled_jacobian. Blow 0 is the settling under the weight.
   */
  void write_depth_vs_impact_csv(const std::string &path, const std::vector<BlowRecord> &records);

  /**
   * comparison.csv: blow,fe_depth_m,closed_form_depth_m,ratio (FE over
   * closed form) for the blows both models have, from blow 1.
   */
  void write_comparison_csv(const std::string &path, const std::vector<BlowRecord> &finite_element,
                            const std::vector<ImpactRecord> &closed_form);
} // namespace penetrator::impact
