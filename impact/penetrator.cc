// The penetrator executable: reads a parameter file and runs the models it
// describes, writing their results into the output directory.

#include "impact/closed_form_study.h"
#include "impact/command_line.h"
#include "impact/parameter_file.h"
#include "impact/run_parameters.h"
#include "impact/tee_stream.h"
#include "solver/atomic_file.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <iostream>
#include <system_error>

namespace
{
  using namespace penetrator;

  void create_output_directory(const std::string &directory)
  {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error || !std::filesystem::is_directory(directory))
      throw std::invalid_argument("Output/Output directory = '" + directory +
                                  "' cannot be created: " + (error ? error.message() : "not a directory"));
  }

  void run(const impact::CommandLineOptions &options, const bool is_root)
  {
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

    impact::read_parameter_file(prm, options.parameter_file);
    if (options.output_directory)
      {
        prm.enter_subsection("Output");
        prm.set("Output directory", *options.output_directory);
        prm.leave_subsection();
      }
    const impact::RunParameters parameters = impact::parse_run_parameters(prm);
    const impact::ClosedFormStudy closed_form_study(prm, parameters);

    // The closed-form model is serial and cheap: rank 0 runs it and writes.
    if (!is_root)
      return;
    create_output_directory(parameters.output.directory);

    impact::TeeStream log(std::cout);
    log << "penetrator: parameter file " << options.parameter_file << ", output directory "
        << parameters.output.directory << "\n";
    closed_form_study.write(log);

    const std::filesystem::path directory(parameters.output.directory);
    solver::write_file_atomically((directory / "run.log").string(), [&](std::ostream &out) {
      out << "# Parameters used by this run\n";
      prm.print_parameters(
          out, dealii::ParameterHandler::OutputStyle(dealii::ParameterHandler::ShortPRM |
                                                     dealii::ParameterHandler::KeepDeclarationOrder));
      out << "\n# Results\n" << log.copy();
    });
    std::cout << "  wrote " << (directory / "run.log").string() << std::endl;
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool is_root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  try
    {
      run(impact::parse_command_line(argc, argv), is_root);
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
