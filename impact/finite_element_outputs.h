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
   * min_scaled_jacobian, the guide rod's rod_work_J,peak_rod_force_N, and
   * the far field's bottom_displacement_m,bottom_drift_m, the settling's
   * damping_work_J, and where the steps went (BlowPhases): first_stop_depth_m,
   * penetration_steps,penetration_time_s,settling_steps,settling_time_s,
   * flight_time_s. Blow 0 is the settling under the weight.
   */
  void write_depth_vs_impact_csv(const std::string &path, const std::vector<BlowRecord> &records);

  /**
   * comparison.csv: blow,fe_depth_m,closed_form_depth_m,ratio (FE over
   * closed form) for the blows both models have, from blow 1.
   */
  void write_comparison_csv(const std::string &path, const std::vector<BlowRecord> &finite_element,
                            const std::vector<ImpactRecord> &closed_form);
} // namespace penetrator::impact
