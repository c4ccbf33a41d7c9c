#include "impact/resistance_curve_plot.h"

#include "solver/atomic_file.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace penetrator::impact
{
  namespace
  {
    // For the shell: single quotes, with any single quote of the text closed, escaped and reopened.
    std::string quoted_for_shell(const std::string &text)
    {
      std::string result = "'";
      for (const char c : text)
        if (c == '\'')
          result += "'\\''";
        else
          result += c;
      return result + "'";
    }
  } // namespace

  std::string plot_resistance_curve(const std::string &output_directory, const std::string &format)
  {
    if (format == "none")
      return "plot: not requested (Output/Plot format = none)";
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
      return "plot: skipped, gnuplot is not installed (Debian package gnuplot-nox; scripts/setup.sh installs "
             "it)";

    const std::filesystem::path directory(output_directory);
    const std::string image = "fe_resistance." + format;
    const std::string partial_image = image + ".partial";
    const std::string terminal = format == "svg" ? "svg size 900,600 dynamic" : "pngcairo size 900,600";

    solver::write_file_atomically((directory / "fe_resistance.gp").string(), [&](std::ostream &out) {
      out << "# Axial resistance against tip depth: the finite-element push (fe_resistance.csv) and the\n"
          << "# closed form (resistance.csv), over the depths the push reached; regenerate with:\n"
          << "# gnuplot fe_resistance.gp\n"
          << "set terminal " << terminal << "\n"
          << "if (!exists('output_file')) output_file = '" << image << "'\n"
          << "set output output_file\n"
          << "set datafile separator ','\n"
          << "stats 'fe_resistance.csv' using ($1*1000) nooutput\n"
          << "deepest = STATS_max > 0 ? STATS_max : 1\n"
          << "set xrange [0:deepest]\n"
          << "set key top left\n"
          << "set grid\n"
          << "set xlabel 'tip depth D (mm)'\n"
          << "set ylabel 'axial resistance F (N)'\n"
          << "set title 'Static resistance of the concave arc nose: finite-element push and closed form'\n"
          << "plot 'resistance.csv' using ($1*1000):4 skip 1 with lines lw 2 lc rgb '#1f77b4' "
          << "title 'closed form, total', \\\n"
          << "     'resistance.csv' using ($1*1000):2 skip 1 with lines lw 1 dt 2 lc rgb '#1f77b4' "
          << "title 'closed form, nose', \\\n"
          << "     'resistance.csv' using ($1*1000):3 skip 1 with lines lw 1 dt 3 lc rgb '#1f77b4' "
          << "title 'closed form, shell', \\\n"
          << "     'fe_resistance.csv' using ($1*1000):4 skip 1 with linespoints pt 7 ps 0.4 lw 2 "
          << "lc rgb '#d62728' title 'finite element, total', \\\n"
          << "     'fe_resistance.csv' using ($1*1000):2 skip 1 with lines lw 1 dt 2 lc rgb '#d62728' "
          << "title 'finite element, nose', \\\n"
          << "     'fe_resistance.csv' using ($1*1000):3 skip 1 with lines lw 1 dt 3 lc rgb '#d62728' "
          << "title 'finite element, shell'\n";
    });

    const std::string command = "cd " + quoted_for_shell(output_directory) + " && gnuplot -e \"output_file='" +
                                partial_image + "'\" fe_resistance.gp > fe_resistance_gnuplot.log 2>&1";
    if (std::system(command.c_str()) != 0)
      throw std::runtime_error("gnuplot failed on " + (directory / "fe_resistance.gp").string() + ", see " +
                               (directory / "fe_resistance_gnuplot.log").string());
    std::filesystem::remove(directory / "fe_resistance_gnuplot.log");
    std::filesystem::rename(directory / partial_image, directory / image);
    return "plot: " + (directory / image).string();
  }
} // namespace penetrator::impact
