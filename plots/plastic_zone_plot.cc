#include "plots/plastic_zone_plot.h"

#include "plots/gnuplot_plot.h"

#include <filesystem>

namespace penetrator::plots
{
  std::string plot_plastic_zone(const std::string &output_directory, const std::string &format)
  {
    const bool with_mechanism = std::filesystem::exists(std::filesystem::path(output_directory) /
                                                        "closed_form_failure_mechanism.csv");
    return run_gnuplot_script(output_directory, "plastic_zone", format, [&](std::ostream &out) {
      out << "# The plastic zone (cells whose mean equivalent plastic strain reaches Output/Plastic strain\n"
          << "# threshold) against the blow number"
          << (with_mechanism ? ", beside the closed form's failure mechanism at the same tip depth" : "")
          << ".\n"
          << "if (!exists('zone_table')) zone_table = 'plastic_zone_solver.csv'\n"
          << "mechanism_table = 'closed_form_failure_mechanism.csv'\n"
          << "set grid\n"
          << "set key top left Left reverse\n"
          << "# Fixed margins line the three panels up, the last one having a right-hand axis.\n"
          << "set lmargin 12\n"
          << "set rmargin 12\n"
          << "set multiplot layout 3,1 title 'Plastic zone of the finite-element run, blow by blow'\n"
          << "set format x ''\n";
      // One panel a measure: the zone table's column, its label, its scale to the plotted unit and
      // the mechanism table's column (one further right: that table has the tip depth as well).
      const struct
      {
        int column;
        const char *label;
        const char *scale;
      } panels[] = {
          {2, "depth below tip (mm)", "1000"}, {3, "radius (mm)", "1000"}, {4, "volume (cm^3)", "1e6"}};
      for (const auto &panel : panels)
        {
          const bool last = panel.column == 4;
          if (last)
            out << "set format x '%g'\n"
                << "set xlabel 'blow number'\n";
          if (panel.column == 3)
            out << "unset key\n";
          out << "set ylabel '" << panel.label << "'\n";
          if (last && with_mechanism)
            out << "set y2label 'closed form (litre)'\n"
                << "set y2tics\n"
                << "set ytics nomirror\n";
          out << "plot zone_table using 1:($" << panel.column << "*" << panel.scale
              << ") skip 1 with linespoints pt 7 ps 0.5 lw 2 lc rgb '#d62728' title 'finite-element plastic "
                 "zone'";
          if (with_mechanism)
            {
              if (last)
                out << ", \\\n     mechanism_table using 1:($5*1000) skip 1 axes x1y2";
              else
                out << ", \\\n     mechanism_table using 1:($" << panel.column + 1 << "*" << panel.scale
                    << ") skip 1";
              out << " with lines dt 2 lw 2 lc rgb '#1f77b4' title 'closed-form failure mechanism (regions "
                     "I-III)'";
            }
          out << "\n";
        }
      out << "unset multiplot\n";
    });
  }
} // namespace penetrator::plots
