#include "closed_form/closed_form_outputs.h"

#include "base/atomic_file.h"

#include <ostream>

namespace penetrator::closed_form
{
  void write_impact_sequence_csv(const std::string &path, const std::vector<ImpactRecord> &records)
  {
    base::write_file_atomically(path, [&](std::ostream &out) {
      out.precision(12);
      out << "blow,depth_m,increment_m,stage\n";
      for (const auto &record : records)
        out << record.blow << ',' << record.depth << ',' << record.increment << ','
            << static_cast<int>(record.stage) << '\n';
    });
  }

  void write_resistance_csv(const std::string &path, const ClosedFormPenetrationModel &model,
                            const double maximum_depth, const unsigned int number_of_points)
  {
    base::write_file_atomically(path, [&](std::ostream &out) {
      out.precision(12);
      out << "depth_m,nose_resistance_N,shell_resistance_N,total_resistance_N\n";
      for (unsigned int i = 0; i < number_of_points; ++i)
        {
          const double depth = maximum_depth * i / (number_of_points - 1);
          const double nose = model.nose_resistance(depth);
          const double shell = model.shell_resistance(depth);
          out << depth << ',' << nose << ',' << shell << ',' << nose + shell << '\n';
        }
    });
  }

  void write_sweep_csv(const std::string &path, const std::string &parameter,
                       const std::vector<SweepResult> &rows)
  {
    base::write_file_atomically(path, [&](std::ostream &out) {
      out.precision(12);
      out << "parameter,value,depth_after_impacts_m,impacts_to_target_depth\n";
      for (const auto &row : rows)
        out << '"' << parameter << "\"," << row.value << ',' << row.final_depth << ','
            << row.impacts_to_target << '\n';
    });
  }
} // namespace penetrator::closed_form
