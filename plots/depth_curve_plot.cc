#include "plots/depth_curve_plot.h"

#include "plots/gnuplot_plot.h"

#include <filesystem>

namespace penetrator::plots
{
  std::string plot_depth_curve(const std::string &output_directory, const std::string &format,
                               const bool with_finite_element_curve)
  {
    const std::filesystem::path directory(output_directory);
    return run_gnuplot_script(output_directory, "depth_vs_impact", format, [&](std::ostream &out) {
      out << "set key bottom right\n"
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
  }
} // namespace penetrator::plots
