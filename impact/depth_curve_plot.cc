#include "impact/depth_curve_plot.h"

#include "solver/atomic_file.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace penetrator::impact
{
  namespace
  {
    bool gnuplot_available()
    {
      return std::system("command -v gnuplot > /dev/null 2>&1") == 0;
    }

    // Single-quoted for the shell: directory names may hold spaces.
    std::string shell_quoted(const std::string &text)
    {
      std::string quoted = "'";
      for (const char c : text)
        quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
      return quoted + "'";
    }
  } // namespace

  std::string plot_depth_curve(const std::string &output_directory, const std::string &format,
                               const bool with_finite_element_curve)
  {
    if (format == "none")
      return "plot: not requested (Output/Plot format = none)";
    if (!gnuplot_available())
      return "plot: skipped, gnuplot is not installed (Debian package gnuplot-nox; scripts/setup.sh installs "
             "it)";

    const std::string image = "depth_vs_impact." + format;
    const std::string partial_image = image + ".partial";
    const std::string terminal = format == "svg" ? "svg size 900,600 dynamic" : "pngcairo size 900,600";
    const std::filesystem::path directory(output_directory);

    solver::write_file_atomically((directory / "depth_vs_impact.gp").string(), [&](std::ostream &out) {
      out << "# Depth versus impacts; regenerate with: gnuplot depth_vs_impact.gp\n"
          << "set terminal " << terminal << "\n"
          << "if (!exists('output_file')) output_file = '" << image << "'\n"
          << "set output output_file\n"
          << "set datafile separator ','\n"
          << "set key bottom right\n"
          << "set grid\n"
          << "set xlabel 'impact number N'\n"
          << "set ylabel 'tip depth D_N (mm)'\n"
          << "set title 'Penetration of the concave arc nose: depth versus impacts'\n"
          << "plot 'closed_form.csv' using 1:($2*1000) skip 1 with linespoints pt 7 ps 0.4 lw 2 "
          << "title 'closed-form soil-failure model'";
      if (with_finite_element_curve)
        out << ", \\\n     'depth_vs_impact.csv' using 1:($2*1000) skip 1 with linespoints pt 5 ps 0.5 lw 2 "
            << "title 'finite-element model'";
      if (with_finite_element_curve && std::filesystem::exists(directory / "closed_form_from_fe_start.csv"))
        out << ", \\\n     'closed_form_from_fe_start.csv' using 1:($2*1000) skip 1 with linespoints "
            << "pt 9 ps 0.6 lw 2 dt 2 title 'closed-form model started from the finite-element settled "
               "depth'";
      out << "\n";
    });

    // gnuplot writes to a temporary name that is renamed once it has
    // finished, so an interrupted plot never leaves a truncated image.
    const std::string command = "cd " + shell_quoted(output_directory) + " && gnuplot -e \"output_file='" +
                                partial_image + "'\" depth_vs_impact.gp > gnuplot.log 2>&1";
    if (std::system(command.c_str()) != 0)
      throw std::runtime_error("gnuplot failed on " + (directory / "depth_vs_impact.gp").string() + ", see " +
                               (directory / "gnuplot.log").string());
    std::filesystem::remove(directory / "gnuplot.log");
    std::filesystem::rename(directory / partial_image, directory / image);
    return "plot: " + (directory / image).string();
  }
} // namespace penetrator::impact
