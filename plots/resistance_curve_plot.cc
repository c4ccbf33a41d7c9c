#include "plots/resistance_curve_plot.h"

#include "plots/gnuplot_plot.h"

namespace penetrator::plots
{
  std::string plot_resistance_curve(const std::string &output_directory, const std::string &format)
  {
    return run_gnuplot_script(output_directory, "fe_resistance", format, [](std::ostream &out) {
      out << "# Axial resistance against tip depth: the finite-element push (fe_resistance.csv) and the\n"
          << "# closed form (resistance.csv), over the depths the push reached.\n"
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
  }
} // namespace penetrator::plots
