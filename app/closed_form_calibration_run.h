#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace penetrator::app
{
  /**
   * The tip depth after blow 0 (the settling), 1, 2, ..., m: the blow and
   * depth_m columns of a finite-element run's depth_vs_impact.csv. Throws
   * std::invalid_argument naming the file (and the line) when it cannot be
   * read, lacks either column, holds a field that is not a number, or its
   * blows are not 0, 1, 2, ... in order.
   */
  std::vector<double> read_finite_element_depths(const std::string &path);

  /**
   * `penetrator --calibrate RUN_DIR [FILE.prm]`: fits the closed form's
   * nose and shell factors (closed_form_calibration.h) to the finite-element
   * curve RUN_DIR/depth_vs_impact.csv of a finished (or interrupted) run,
   * with the run's parameters from @p parameter_file or, when it is empty,
   * from the parameter section of RUN_DIR/run.log. Writes into RUN_DIR
   * - calibration.csv: `quantity,value,standard_uncertainty,unit`, the
   *   factors, their correlation, the residuals, the calibrated impacts to
   *   Impacts/Target depth and depth after Impacts/Number of impacts;
   * - calibrated_curve.csv: `blow,fe_depth_m,fe_increment_m,
   *   one_blow_increment_m,calibrated_depth_m,calibrated_increment_m,
   *   uncalibrated_depth_m` for blows 0..max(FE blows, Impacts/Number of
   *   impacts), the FE fields empty past the FE run's last blow; the
   *   calibrated and uncalibrated closed-form curves start from the FE
   *   run's blow-0 depth;
   * - calibrated_curve.<Output/Plot format> with its gnuplot script,
   * and reports the results with units on @p log.
   *
   * Throws std::invalid_argument naming the directory, file or value for a
   * missing run directory, an unreadable or malformed file and too few blows.
   */
  void run_closed_form_calibration(const std::string &run_directory, const std::string &parameter_file,
                                   std::ostream &log);
} // namespace penetrator::app
