#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace penetrator::plots
{
  /**
   * Writes the gnuplot script `<name>.gp` into @p output_directory (its
   * header lines from @p write_plot_commands, after the terminal, the output
   * and the CSV separator are set) and runs it there into `<name>.<format>`
   * (png or svg). gnuplot writes to a temporary name that is renamed once it
   * has finished, so an interrupted plot never leaves a truncated image, and
   * the script stays beside the image so that the plot can be restyled.
   *
   * Returns a one-line description of what was done, including why the plot
   * was skipped (format "none", or gnuplot not installed). Throws
   * std::runtime_error when gnuplot is present but fails.
   */
  std::string run_gnuplot_script(const std::string &output_directory, const std::string &name,
                                 const std::string &format,
                                 const std::function<void(std::ostream &)> &write_plot_commands);
} // namespace penetrator::plots
