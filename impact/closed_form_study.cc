#include "impact/closed_form_study.h"

#include "impact/closed_form_outputs.h"
#include "impact/depth_curve_plot.h"

#include <cmath>
#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <stdexcept>

namespace penetrator::impact
{
  namespace
  {
    // A sweep entry "Subsection/Entry" split at its last '/'.
    std::pair<std::vector<std::string>, std::string> split_entry_path(const std::string &path)
    {
      std::vector<std::string> subsections;
      std::size_t start = 0;
      for (std::size_t slash = path.find('/'); slash != std::string::npos; slash = path.find('/', start))
        {
          subsections.push_back(path.substr(start, slash - start));
          start = slash + 1;
        }
      return {subsections, path.substr(start)};
    }

    // Sets the entry at path to value and returns its previous value.
    // Throws std::invalid_argument naming the sweep parameter when the entry
    // does not exist or does not take a real number.
    std::string set_entry(dealii::ParameterHandler &prm, const std::string &path, const std::string &value)
    {
      const auto [subsections, entry] = split_entry_path(path);
      for (const auto &subsection : subsections)
        prm.enter_subsection(subsection);
      std::string previous;
      std::string error;
      try
        {
          previous = prm.get(entry);
          prm.set(entry, value);
        }
      catch (const dealii::ParameterHandler::ExcEntryUndeclared &)
        {
          error = "Parameter sweep/Parameter = '" + path +
                  "' is not an entry of the parameter file (write it as 'Subsection/Entry', e.g. "
                  "'Penetrator/Caliber radius head')";
        }
      catch (const dealii::ParameterHandler::ExcValueDoesNotMatchPattern &)
        {
          error = "Parameter sweep/Values: '" + value + "' is not an allowed value of " + path;
        }
      for (std::size_t i = 0; i < subsections.size(); ++i)
        prm.leave_subsection();
      if (!error.empty())
        throw std::invalid_argument(error);
      return previous;
    }

    struct ClosedFormResult
    {
      std::vector<ImpactRecord> records;
      double impacts_to_target;
    };

    ClosedFormResult evaluate(const ClosedFormPenetrationModel &model, const RunParameters &parameters)
    {
      const auto &impacts = parameters.impacts;
      const double initial_depth = model.initial_depth(impacts.initial_embedment);
      return {model.impact_sequence(initial_depth, impacts.impact_energy, impacts.number_of_impacts),
              model.impacts_to_reach(impacts.target_depth, initial_depth, impacts.impact_energy)};
    }

    // Every sweep configuration, parsed and checked before any output.
    std::vector<RunParameters> sweep_configurations(dealii::ParameterHandler &prm,
                                                    const SweepParameters &sweep)
    {
      std::vector<RunParameters> configurations;
      if (sweep.entry.empty())
        return configurations;
      const std::string original = set_entry(prm, sweep.entry, sweep.values.front());
      try
        {
          for (const auto &value : sweep.values)
            {
              set_entry(prm, sweep.entry, value);
              configurations.push_back(parse_run_parameters(prm));
            }
        }
      catch (...)
        {
          set_entry(prm, sweep.entry, original);
          throw;
        }
      set_entry(prm, sweep.entry, original);
      return configurations;
    }
  } // namespace

  ClosedFormPenetrationModel make_closed_form_model(const RunParameters &parameters)
  {
    const auto &penetrator = parameters.penetrator;
    const auto &soil = parameters.soil;
    const geometry::ConcaveArcNose nose(penetrator.shell_radius, penetrator.caliber_radius_head);
    const ClosedFormSoil closed_form_soil{soil.density * parameters.gravity, soil.cohesion,
                                          soil.friction_angle, soil.interface_friction_angle};
    return ClosedFormPenetrationModel(nose, penetrator.total_length - nose.length(), penetrator.mass,
                                      parameters.impacts.include_weight ? parameters.gravity : 0.0,
                                      closed_form_soil);
  }

  ClosedFormStudy::ClosedFormStudy(dealii::ParameterHandler &prm, const RunParameters &parameters)
      : parameters_(parameters)
      , sweep_(sweep_configurations(prm, parameters.sweep))
  {
  }

  void ClosedFormStudy::write(std::ostream &log) const
  {
    const std::filesystem::path directory(parameters_.output.directory);
    const ClosedFormPenetrationModel model = make_closed_form_model(parameters_);
    const ClosedFormResult result = evaluate(model, parameters_);
    const auto &nose = model.nose();
    const auto &impacts = parameters_.impacts;

    log << "Closed-form soil-failure model (CLOSED_FORM.md)\n"
        << "  nose length l = R sqrt(4 psi - 1)  = " << nose.length() * 1e3 << " mm\n"
        << "  shell length L = total length - l   = " << model.shell_length() * 1e3 << " mm\n"
        << "  Kp = " << model.passive_coefficient() << ", Nq = " << model.bearing_factor_nq()
        << ", Nc = " << model.bearing_factor_nc() << " (friction angle "
        << parameters_.soil.friction_angle * 180 / M_PI << " deg)\n"
        << "  static sinkage D_s                  = " << model.static_sinkage() * 1e3 << " mm\n"
        << "  initial depth D_0                   = " << result.records.front().depth * 1e3 << " mm\n"
        << "  depth after " << impacts.number_of_impacts << " impacts of " << impacts.impact_energy
        << " J  = " << result.records.back().depth * 1e3 << " mm (stage "
        << static_cast<int>(result.records.back().stage) << ")\n"
        << "  impacts to reach the target depth " << impacts.target_depth
        << " m = " << result.impacts_to_target << " (" << std::ceil(result.impacts_to_target)
        << " whole impacts)\n";

    write_impact_sequence_csv((directory / "closed_form.csv").string(), result.records);
    write_resistance_csv((directory / "resistance.csv").string(), model,
                         parameters_.closed_form.resistance_curve_depth,
                         parameters_.closed_form.resistance_curve_points);
    log << "  wrote " << (directory / "closed_form.csv").string() << ", "
        << (directory / "resistance.csv").string() << "\n";
    log << "  " << plot_depth_curve(directory.string(), parameters_.output.plot_format) << "\n";

    if (!sweep_.empty())
      {
        std::vector<SweepResult> rows;
        log << "Parameter sweep over " << parameters_.sweep.entry << "\n";
        for (std::size_t i = 0; i < sweep_.size(); ++i)
          {
            const ClosedFormResult swept = evaluate(make_closed_form_model(sweep_[i]), sweep_[i]);
            rows.push_back(
                {parameters_.sweep.values[i], swept.records.back().depth, swept.impacts_to_target});
            log << "  " << parameters_.sweep.values[i] << ": depth after "
                << sweep_[i].impacts.number_of_impacts << " impacts = " << rows.back().final_depth * 1e3
                << " mm, impacts to " << sweep_[i].impacts.target_depth
                << " m = " << rows.back().impacts_to_target << "\n";
          }
        write_sweep_csv((directory / "sweep.csv").string(), parameters_.sweep.entry, rows);
        log << "  wrote " << (directory / "sweep.csv").string() << "\n";
      }
  }
} // namespace penetrator::impact
