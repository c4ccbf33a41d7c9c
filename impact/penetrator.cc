// The penetrator executable: reads a parameter file and runs the models it
// describes, writing their results into the output directory.

#include "impact/blow_sequence.h"
#include "impact/closed_form_calibration_run.h"
#include "impact/closed_form_study.h"
#include "impact/command_line.h"
#include "impact/parameter_file.h"
#include "impact/resistance_curve_run.h"
#include "impact/run_parameters.h"
#include "impact/tee_stream.h"
#include "solver/atomic_file.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <system_error>

namespace
{
  using namespace penetrator;

  // Rank 0 creates the directory; every rank learns the outcome, so that an
  // uncreatable directory stops all ranks alike and none writes into nothing.
  void create_output_directory(const std::string &directory, const MPI_Comm communicator)
  {
    std::string failure;
    if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
      {
        std::error_code error;
        std::filesystem::create_directories(directory, error);
        if (error || !std::filesystem::is_directory(directory))
          failure = "Output/Output directory = '" + directory +
                    "' cannot be created: " + (error ? error.message() : "not a directory");
      }
    failure = dealii::Utilities::MPI::broadcast(communicator, failure, 0);
    if (!failure.empty())
      throw std::invalid_argument(failure);
  }

  void write_run_log(const dealii::ParameterHandler &prm, const std::string &directory,
                     const std::string &results)
  {
    solver::write_file_atomically(
        (std::filesystem::path(directory) / "run.log").string(), [&](std::ostream &out) {
          out << "# Parameters used by this run\n";
          prm.print_parameters(
              out, dealii::ParameterHandler::OutputStyle(dealii::ParameterHandler::ShortPRM |
                                                         dealii::ParameterHandler::KeepDeclarationOrder));
          out << "\n# Results\n" << results;
        });
  }

  void run(const impact::CommandLineOptions &options, const MPI_Comm communicator)
  {
    const bool is_root = dealii::Utilities::MPI::this_mpi_process(communicator) == 0;
    dealii::ParameterHandler prm;
    impact::declare_run_parameters(prm);

    if (options.print_parameters)
      {
        if (is_root)
          prm.print_parameters(
              std::cout, dealii::ParameterHandler::OutputStyle(
                             dealii::ParameterHandler::PRM | dealii::ParameterHandler::KeepDeclarationOrder));
        return;
      }

    if (options.calibration_directory)
      {
        // A cheap serial fit: rank 0 does it, and its error reaches main() on rank 0.
        if (is_root)
          impact::run_closed_form_calibration(*options.calibration_directory, options.parameter_file,
                                              std::cout);
        return;
      }

    impact::read_parameter_file(prm, options.parameter_file);
    if (options.output_directory)
      {
        prm.enter_subsection("Output");
        prm.set("Output directory", *options.output_directory);
        prm.leave_subsection();
      }
    const impact::RunParameters parameters = impact::parse_run_parameters(prm);
    // Every rank computes the cheap closed-form model, so that a value it
    // refuses stops every rank before any output.
    const impact::ClosedFormStudy closed_form_study(prm, parameters);
    create_output_directory(parameters.output.directory, communicator);

    std::ostringstream discarded;
    impact::TeeStream log(is_root ? std::cout : discarded);
    log << "penetrator: parameter file " << options.parameter_file << ", output directory "
        << parameters.output.directory << "\n";
    if (is_root)
      closed_form_study.write(log);

    const std::string &directory = parameters.output.directory;
    if (parameters.blow_sequence.run_finite_element_model)
      {
        try
          {
            if (parameters.blow_sequence.run_mode ==
                impact::BlowSequenceParameters::RunMode::resistance_curve)
              impact::run_resistance_curve(parameters, communicator, log);
            else
              impact::run_blow_sequence(parameters, closed_form_study.model(),
                                        closed_form_study.impact_records(), communicator, log);
          }
        catch (const std::exception &error)
          {
            // The terminal gets the error from main(); the log keeps it beside the results.
            if (is_root)
              write_run_log(prm, directory, log.copy() + "error: " + impact::one_line_message(error) + "\n");
            throw;
          }
      }
    if (is_root)
      {
        write_run_log(prm, directory, log.copy());
        std::cout << "  wrote " << (std::filesystem::path(directory) / "run.log").string() << std::endl;
      }
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool is_root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  try
    {
      run(impact::parse_command_line(argc, argv), MPI_COMM_WORLD);
    }
  catch (const impact::CommandLineError &error)
    {
      if (is_root)
        std::cerr << "penetrator: error: " << error.what() << "\n" << impact::command_line_usage();
      return 1;
    }
  catch (const std::exception &error)
    {
      if (is_root)
        std::cerr << "penetrator: error: " << impact::one_line_message(error) << std::endl;
      return 1;
    }
  return 0;
}
