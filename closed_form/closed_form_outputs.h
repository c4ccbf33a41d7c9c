#pragma once

#include "closed_form/closed_form_model.h"

#include <string>
#include <vector>

namespace penetrator::closed_form
{
  /** closed_form.csv: blow,depth_m,increment_m,stage. */
  void write_impact_sequence_csv(const std::string &path, const std::vector<ImpactRecord> &records);

  /**
   * resistance.csv: depth_m,nose_resistance_N,shell_resistance_N,total_resistance_N
   * at number_of_points equally spaced depths in [0, maximum_depth].
   */
  void write_resistance_csv(const std::string &path, const ClosedFormPenetrationModel &model,
                            double maximum_depth, unsigned int number_of_points);

  /** One value of a parameter sweep and what the closed-form model gives for it. */
  struct SweepResult
  {
    std::string value;
    double final_depth;       ///< m, after the configured number of impacts
    double impacts_to_target; ///< impacts to reach the target depth
  };

  /** sweep.csv: parameter,value,depth_after_impacts_m,impacts_to_target_depth. */
  void write_sweep_csv(const std::string &path, const std::string &parameter,
                       const std::vector<SweepResult> &rows);
} // namespace penetrator::closed_form
