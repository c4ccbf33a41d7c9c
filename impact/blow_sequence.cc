#include "impact/blow_sequence.h"

#include "base/checkpoint_directory.h"
#include "closed_form/closed_form_outputs.h"
#include "closed_form/elastic_quake.h"
#include "impact/finite_element_outputs.h"
#include "impact/finite_element_penetration.h"
#include "impact/remeshing_table.h"
#include "materials/mohr_coulomb.h"
#include "plots/depth_curve_plot.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace penetrator::impact
{
  namespace
  {
    std::string duration_text(const double seconds)
    {
      std::ostringstream text;
      text << std::fixed << std::setprecision(seconds < 100 ? 1 : 0);
      if (seconds < 120)
        text << seconds << " s";
      else if (seconds < 7200)
        text << seconds / 60 << " min";
      else
        text << seconds / 3600 << " h";
      return text.str();
    }

    void report_blow(std::ostream &log, const BlowRecord &record, const unsigned int n_blows,
                     const double reference_energy, const double wall_seconds, const double seconds_left,
                     const double lowest_density)
    {
      std::ostringstream line;
      line << std::fixed << std::setprecision(3);
      if (record.blow == 0)
        line << "  settling under the weight: depth " << record.depth * 1e3 << " mm";
      else
        line << "  blow " << record.blow << " of " << n_blows << ": depth " << record.depth * 1e3 << " mm (+"
             << record.increment * 1e3 << " mm), peak force " << std::setprecision(1) << record.peak_force
             << " N, energy residual " << std::setprecision(2)
             << 100.0 * record.energy_residual / reference_energy << " % of W";
      line << std::setprecision(2) << ", " << record.steps << " steps (" << record.simulated_time * 1e3
           << " ms) in " << duration_text(wall_seconds);
      // How far the soil has loosened: what sets the wave speed, and what Soil/Minimum density bounds.
      line << std::setprecision(0) << ", lowest density " << lowest_density << " kg/m^3";
      if (record.phases.rest_method == RestMethod::static_solve ||
          record.phases.rest_method == RestMethod::damped_settling_then_static_solve)
        line << ", static rest in " << record.phases.rest_iterations << " iterations ("
             << duration_text(record.phases.rest_wall_time) << ")";
      if (record.blow > 0 && record.blow < n_blows)
        line << ", about " << duration_text(seconds_left) << " left";
      log << line.str() << std::endl;
      if (record.phases.rest_method == RestMethod::damped_settling && !record.rest_failure.empty())
        log << "    the static solve after the damped settling failed after " << record.phases.rest_iterations
            << " iterations, the blow keeps the damped settling's rest: " << record.rest_failure << std::endl;
      if (record.phases.rest_method == RestMethod::damped_settling_after_static_solve)
        log << "    the static rest failed after " << record.phases.rest_iterations
            << " iterations, the blow came to rest by the damped settling: " << record.rest_failure << std::endl;
    }

    /**
     * Where the run's wall time went, over the blows and remeshes of this
     * invocation (a resumed run counts from where it resumed): the blows'
     * steps and static rest solves, the remeshes, the output, the
     * checkpoints.
     */
    void report_where_the_time_went(std::ostream &log, const std::vector<BlowRecord> &records,
                                    const unsigned int first_blow, const std::vector<RemeshRecord> &remeshes,
                                    const std::size_t first_remesh, const double blow_seconds,
                                    const double output_seconds, const double checkpoint_seconds,
                                    const double total_seconds)
    {
      unsigned long long penetration_steps = 0, settling_steps = 0;
      double rest_seconds = 0.0, remesh_seconds = 0.0;
      unsigned int static_rests = 0;
      for (const BlowRecord &record : records)
        if (record.blow >= first_blow)
          {
            penetration_steps += record.phases.penetration_steps;
            settling_steps += record.phases.settling_steps;
            rest_seconds += record.phases.rest_wall_time;
            static_rests += record.phases.rest_method == RestMethod::static_solve ||
                            record.phases.rest_method == RestMethod::damped_settling_then_static_solve;
          }
      // The remeshes within the blows are part of the blows' time.
      for (std::size_t k = first_remesh; k < remeshes.size(); ++k)
        if (!remeshes[k].within_blow)
          remesh_seconds += remeshes[k].wall_time;
      std::ostringstream line;
      line << std::fixed << std::setprecision(1) << "  where the time went: " << total_seconds
           << " s in all; stepping the blows " << blow_seconds - rest_seconds << " s (" << penetration_steps
           << " penetration and " << settling_steps << " settling steps), static rest solves " << rest_seconds
           << " s (" << static_rests << " rests), remeshes between blows " << remesh_seconds << " s, output "
           << output_seconds << " s, checkpoints " << checkpoint_seconds << " s";
      log << line.str() << std::endl;
    }

    // The cost of a nearly incompressible soil, where the run log shows it.
    void warn_about_nearly_incompressible_soil(std::ostream &log, const RunParameters &parameters,
                                               const double stable_time_step)
    {
      const auto &soil = parameters.soil.mohr_coulomb;
      const double nu = soil.poissons_ratio;
      if (!(nu > poissons_ratio_warning_threshold))
        return;
      const double p_wave_modulus = materials::MohrCoulomb(soil).p_wave_modulus();
      const double p_wave_speed = std::sqrt(p_wave_modulus / parameters.soil.density);
      std::ostringstream line;
      line << "  warning: Soil/Poisson's ratio = " << nu << " is above " << poissons_ratio_warning_threshold
           << " (allowed (-1, 0.5)): the P-wave modulus M = E (1 - nu) / ((1 + nu) (1 - 2 nu)) = "
           << std::setprecision(4) << p_wave_modulus
           << " Pa gives the P-wave speed sqrt(M / rho) = " << p_wave_speed
           << " m/s and, on the smallest cell size h = "
           << stable_time_step * p_wave_speed / parameters.engine.cfl_safety_factor
           << " m, the stable time step Time stepping/CFL safety factor * h / sqrt(M / rho) = "
           << stable_time_step << " s: about " << std::setprecision(3) << 1e-3 / stable_time_step
           << " steps per simulated millisecond";
      log << line.str() << std::endl;
    }

    /**
     * Fault injection for the tests of interrupted runs
     * (tests/impact/resume_run_test.cc): with the environment variable
     * PENETRATOR_KILL_DURING_CHECKPOINT=N the process kills itself with
     * SIGKILL halfway through writing checkpoint N (the model's files
     * written, the run's not, the checkpoint not committed), the moment a
     * timed kill from outside can hardly hit.
     */
    void kill_if_asked_to(const unsigned int checkpoint_number)
    {
      const char *const number = std::getenv("PENETRATOR_KILL_DURING_CHECKPOINT");
      if (number != nullptr && std::to_string(checkpoint_number) == number)
        std::raise(SIGKILL);
    }
  } // namespace

  void run_blow_sequence(const RunParameters &parameters, const std::string &parameter_text,
                         const closed_form::ClosedFormPenetrationModel &closed_form_model,
                         const std::vector<closed_form::ImpactRecord> &closed_form, MPI_Comm communicator,
                         base::TeeStream &log, const std::optional<RunCheckpoint> &resume)
  {
    using clock = std::chrono::steady_clock;
    const bool is_root = dealii::Utilities::MPI::this_mpi_process(communicator) == 0;
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(communicator);
    const std::filesystem::path directory(parameters.output.directory);
    const unsigned int n_blows = parameters.impacts.number_of_impacts;
    const auto &sequence = parameters.blow_sequence;
    const RemeshingParameters &remeshing = sequence.remeshing;

    std::vector<BlowRecord> records;
    std::vector<RemeshRecord> remeshes;
    unsigned int frame = 0;
    unsigned int checkpoint_number = 0;
    std::unique_ptr<FiniteElementPenetration> model;
    if (resume)
      {
        model = std::make_unique<FiniteElementPenetration>(parameters, communicator, resume->directory);
        const BlowSequenceProgress &progress = resume->progress;
        records = progress.records;
        remeshes = progress.remeshes;
        frame = progress.frames_written;
        checkpoint_number = resume->number;
        log << "Finite-element model resumed from " << resume->directory.string() << " (after blow "
            << records.back().blow
            << (progress.stage == CheckpointStage::after_remesh ? " and its remesh" : "") << "; "
            << geometry::geometry_name(parameters.soil_domain.geometry) << ", " << model->n_cells()
            << " soil cells, " << n_ranks << " MPI rank(s))" << std::endl;
      }
    else
      {
        model = std::make_unique<FiniteElementPenetration>(parameters, communicator);
        log << "Finite-element model (" << geometry::geometry_name(parameters.soil_domain.geometry)
            << ", explicit dynamics, " << model->n_cells() << " soil cells, " << n_ranks << " MPI rank(s))"
            << std::endl;
        log << "  the guide rod (radius " << parameters.soil_domain.guide_rod_radius * 1e3
            << " mm) hides the lowest " << nose_height_hidden_by_guide_rod(parameters) * 1e3
            << " mm of the nose from the soil" << std::endl;
        warn_about_nearly_incompressible_soil(log, parameters, model->stable_time_step());
        // Not the curve or the checkpoints of an earlier run in the same directory.
        if (is_root)
          {
            std::filesystem::remove(directory / "closed_form_from_fe_start.csv");
            std::filesystem::remove(directory / "remeshing.csv");
            std::filesystem::remove_all(directory / "checkpoints");
          }
      }

    // The closed form with the elastic quake of Sneddon's punch of the shell's
    // radius on the FE model's elastic soil.
    const std::vector<closed_form::ImpactRecord> closed_form_with_quake =
        closed_form::quake_corrected_impact_sequence(
            closed_form_model, closed_form.front().depth, parameters.impacts.impact_energy, n_blows,
            closed_form::flat_punch_compliance(parameters.soil.mohr_coulomb.youngs_modulus,
                                               parameters.soil.mohr_coulomb.poissons_ratio,
                                               parameters.penetrator.shell_radius));
    // The closed-form curve from the FE settled depth, once blow 0 is done.
    std::vector<closed_form::ImpactRecord> closed_form_from_fe_start;
    const auto start_closed_form_from_fe_settling = [&] {
      closed_form_from_fe_start = closed_form_from_finite_element_start(
          closed_form_model, records.front(), parameters.impacts.impact_energy, n_blows);
      if (is_root)
        closed_form::write_impact_sequence_csv((directory / "closed_form_from_fe_start.csv").string(),
                                               closed_form_from_fe_start);
    };
    std::string plot_message;
    const auto write_results = [&] {
      if (!is_root)
        return;
      write_depth_vs_impact_csv((directory / "depth_vs_impact.csv").string(), records);
      write_comparison_csv((directory / "comparison.csv").string(), records, closed_form,
                           closed_form_from_fe_start, closed_form_with_quake);
      plot_message = plots::plot_depth_curve(directory.string(), parameters.output.plot_format, true);
      // The zone's plot needs a frame, the first written at the end of blow 0.
      if (!records.empty())
        plot_message += "\n  " + write_plastic_zone_outputs(parameters, records);
      if (!remeshes.empty())
        write_remeshing_csv((directory / "remeshing.csv").string(), remeshes);
    };

    // Where this run's wall time went, for the summary at its end (s).
    double blow_seconds = 0.0, output_seconds = 0.0, checkpoint_seconds = 0.0;
    const auto seconds_since = [](const clock::time_point since) {
      return std::chrono::duration<double>(clock::now() - since).count();
    };
    base::CheckpointWriter checkpoints(directory, communicator);
    const auto write_checkpoint = [&](const CheckpointStage stage) {
      const auto checkpoint_start = clock::now();
      RunCheckpoint checkpoint;
      checkpoint.number = ++checkpoint_number;
      checkpoint.directory = checkpoints.begin(checkpoint.number);
      model->save_checkpoint(checkpoint.directory);
      kill_if_asked_to(checkpoint.number);
      std::string failure;
      if (is_root)
        try
          {
            checkpoint.parameter_text = parameter_text;
            checkpoint.n_ranks = n_ranks;
            checkpoint.progress = {records, remeshes, frame, stage, log.copy()};
            write_run_checkpoint_files(checkpoint);
          }
        catch (const std::exception &error)
          {
            failure = error.what();
          }
      failure = dealii::Utilities::MPI::broadcast(communicator, failure, 0);
      if (!failure.empty())
        throw std::runtime_error("writing checkpoint " + std::to_string(checkpoint.number) +
                                 " failed: " + failure);
      checkpoints.commit();
      const double seconds = std::chrono::duration<double>(clock::now() - checkpoint_start).count();
      checkpoint_seconds += seconds;
      const std::filesystem::path written = base::checkpoint_path(directory, checkpoint.number);
      if (is_root)
        {
          std::ostringstream line;
          line << "  checkpoint " << checkpoint.number << " (after blow " << records.back().blow
               << (stage == CheckpointStage::after_remesh ? " and its remesh" : "") << "): " << std::fixed
               << std::setprecision(2) << directory_size(written) / 1e6 << " MB in " << seconds << " s, "
               << written.string();
          log << line.str() << std::endl;
        }
    };
    const auto remesh_after = [&](const unsigned int blow, const bool take_a_worse_mesh) {
      remeshes.push_back(model->remesh(blow, take_a_worse_mesh));
      report_remesh(log, remeshes.back());
      if (is_root)
        write_remeshing_csv((directory / "remeshing.csv").string(), remeshes);
      write_checkpoint(CheckpointStage::after_remesh);
    };
    const auto remesh_if_due = [&](const unsigned int blow) {
      const double stable_step_fraction = model->stable_time_step() / model->fresh_mesh_stable_time_step();
      if (blow < n_blows && remeshing.due_after(blow, records.back().min_scaled_jacobian,
                                                records.back().max_aspect_ratio, stable_step_fraction))
        remesh_after(blow, false);
    };
    // A blow the mesh could not follow (UnsoundMeshError) starts again from
    // the state after the previous blow, remeshed: the checkpoint written
    // after that blow. A mesh just made that cannot follow one blow, or no
    // remeshing, ends the run there, with the blows before it kept.
    const auto strike_on_a_sound_mesh = [&](const unsigned int blow,
                                            const std::function<void(double)> &sub_blow_frame) {
      const unsigned int frames_before = frame;
      try
        {
          return model->strike(blow, sub_blow_frame);
        }
      catch (const UnsoundMeshError &error)
        {
          if (!remeshing.enabled)
            throw std::runtime_error(std::string(error.what()) +
                                     ": the fixed mesh cannot follow the penetration further; set "
                                     "Remeshing/Enable remeshing = true to go on");
          // A mesh made within the previous blow is not the one its state at rest would be remeshed to.
          if (!remeshes.empty() && remeshes.back().blow == blow - 1 && !remeshes.back().within_blow &&
              remeshes.back().accepted())
            throw std::runtime_error(std::string(error.what()) +
                                     ": the mesh made after the previous blow cannot follow this one either; "
                                     "refine Mesh near the penetrator or shorten the blow (Impacts)");
          log << "  " << error.what() << ": blow " << blow << " again from the state after blow " << blow - 1
              << ", remeshed" << std::endl;
        }
      model = std::make_unique<FiniteElementPenetration>(parameters, communicator,
                                                         base::checkpoint_path(directory, checkpoint_number));
      frame = frames_before;
      // Any new mesh is better than one that cannot follow the blow.
      remesh_after(blow - 1, true);
      if (!remeshes.back().accepted())
        throw std::runtime_error("blow " + std::to_string(blow) +
                                 ": the mesh cannot follow this blow and the remesh "
                                 "before it failed: " +
                                 remeshes.back().refusal_reason);
      return model->strike(blow, sub_blow_frame);
    };

    const auto start = clock::now();
    const unsigned int first_blow = records.empty() ? 0 : records.back().blow + 1;
    const std::size_t first_remesh = remeshes.size();
    unsigned int blow = first_blow;
    try
      {
        if (resume)
          {
            start_closed_form_from_fe_settling();
            // The tables as the checkpoint has them: rows an interrupted run wrote after it are not kept.
            if (is_root && remeshes.empty())
              std::filesystem::remove(directory / "remeshing.csv");
            write_results();
            if (resume->progress.stage == CheckpointStage::after_blow)
              {
                blow = records.back().blow; // a failing remesh follows this blow
                remesh_if_due(blow);
                blow = first_blow;
              }
          }
        for (; blow <= n_blows; ++blow)
          {
            const auto blow_start = clock::now();
            const auto sub_blow_frame = [&](const double time_in_blow) {
              model->write_frame(frame++, blow - 1.0 + time_in_blow / sequence.maximum_blow_duration);
            };
            const auto stepping_start = clock::now();
            records.push_back(blow == 0 ? model->settle() : strike_on_a_sound_mesh(blow, sub_blow_frame));
            blow_seconds += seconds_since(stepping_start);
            // Those of a blow struck again went with the model they were made on.
            for (RemeshRecord &remesh : model->take_remeshes_within_blows())
              {
                report_remesh(log, remesh);
                remeshes.push_back(std::move(remesh));
              }
            if (blow == 0)
              start_closed_form_from_fe_settling();
            const auto output_start = clock::now();
            model->write_frame(frame++, blow);
            write_results();
            output_seconds += seconds_since(output_start);

            const double wall = std::chrono::duration<double>(clock::now() - blow_start).count();
            const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
            const double seconds_left = blow > 0 ? elapsed / (blow - first_blow + 1) * (n_blows - blow) : 0.0;
            report_blow(log, records.back(), n_blows, parameters.impacts.impact_energy, wall, seconds_left,
                        model->lowest_soil_density());

            write_checkpoint(CheckpointStage::after_blow);
            remesh_if_due(blow);
          }
      }
    catch (const std::exception &error)
      {
        // The blows done are kept; a plot that fails as well must not hide why the run stopped.
        std::string results_message;
        try
          {
            write_results();
          }
        catch (const std::exception &writing_error)
          {
            results_message = "; writing the results failed too: " + std::string(writing_error.what());
          }
        const std::string done = records.empty()
                                     ? std::string("no blow was completed")
                                     : "blows 0 to " + std::to_string(records.back().blow) + " are in " +
                                           (directory / "depth_vs_impact.csv").string();
        throw std::runtime_error(
            "finite-element run stopped in " +
            (blow == 0 ? std::string("the settling under the weight") : "blow " + std::to_string(blow)) +
            ": " + error.what() + " (" + done + ")" + results_message);
      }

    const BlowRecord &last = records.back();
    const double reference = closed_form.at(std::min<std::size_t>(last.blow, closed_form.size() - 1)).depth;
    log << "  depth after " << last.blow << " blows: finite-element " << last.depth * 1e3
        << " mm, closed-form " << reference * 1e3 << " mm (ratio " << last.depth / reference << ")";
    if (remeshing.enabled)
      {
        const auto count = [&](const RemeshOutcome outcome) {
          return std::count_if(remeshes.begin(), remeshes.end(),
                               [&](const RemeshRecord &remesh) { return remesh.outcome == outcome; });
        };
        log << ", " << count(RemeshOutcome::accepted) << " remesh(es)";
        if (remeshing.within_blow)
          log << " (" << std::count_if(remeshes.begin(), remeshes.end(), [](const RemeshRecord &remesh) {
            return remesh.within_blow && remesh.accepted();
          }) << " within a blow)";
        if (const auto worse = count(RemeshOutcome::worse_mesh); worse > 0)
          log << " and " << worse << " rejected as worse";
        for (const RemeshOutcome failed : {RemeshOutcome::meshing_failed, RemeshOutcome::transfer_failed,
                                           RemeshOutcome::reequilibration_failed})
          if (const auto n = count(failed); n > 0)
            log << ", " << n << " " << to_string(failed);
        log << " (" << (directory / "remeshing.csv").string() << ")";
      }
    log << "\n";
    report_where_the_time_went(log, records, first_blow, remeshes, first_remesh, blow_seconds, output_seconds,
                               checkpoint_seconds, seconds_since(start));
    log << "  wrote " << (directory / "depth_vs_impact.csv").string() << ", "
        << (directory / "comparison.csv").string() << ", " << (directory / "solution.pvd").string() << "\n  "
        << plot_message << std::endl;
  }
} // namespace penetrator::impact
