#pragma once

#include <string>

namespace penetrator::plots
{
  /**
   * Plots the finite-element resistance curve fe_resistance.csv (total, nose
   * and shell force against depth) beside the closed form's static
   * resistance curve resistance.csv, both in output_directory, with gnuplot
   * into fe_resistance.<format> (png or svg), over the depths the
   * finite-element run reached, and leaves the gnuplot script
   * fe_resistance.gp beside it. The image is written under a temporary name
   * and renamed when gnuplot has finished.
   *
   * Returns a one-line description of what was done, including why the plot
   * was skipped (format none, gnuplot not installed). Throws
   * std::runtime_error when gnuplot is present but fails.
   */
  std::string plot_resistance_curve(const std::string &output_directory, const std::string &format);
} // namespace penetrator::plots
