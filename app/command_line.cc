#include "app/command_line.h"

namespace penetrator::app
{
  std::string command_line_usage()
  {
    return "usage: penetrator [--print-parameters] [--output-directory DIR] FILE.prm\n"
           "       penetrator --calibrate RUN_DIR [FILE.prm]\n"
           "       penetrator --resume RUN_DIR [FILE.prm]\n"
           "  --print-parameters      write a complete, commented parameter file with the defaults to\n"
           "                          standard output and exit\n"
           "  --output-directory DIR  write the results into DIR (overrides Output/Output directory)\n"
           "  --calibrate RUN_DIR     fit the closed form's nose and shell factors to the finite-element\n"
           "                          curve RUN_DIR/depth_vs_impact.csv, with the run's parameters from\n"
           "                          FILE.prm or else RUN_DIR/run.log; writes RUN_DIR/calibration.csv,\n"
           "                          RUN_DIR/calibrated_curve.csv and its plot\n"
           "  --resume RUN_DIR        continue the interrupted blow sequence in RUN_DIR from its last\n"
           "                          checkpoint (RUN_DIR/checkpoints), on as many MPI ranks as it ran on,\n"
           "                          with its own parameters; a FILE.prm given is checked against them\n"
           "                          and may change only Impacts/Number of impacts (upwards) and\n"
           "                          Output/Plot format\n"
           "  FILE.prm                the run's parameter file (deal.II ParameterHandler format)\n";
  }

  CommandLineOptions parse_command_line(const int argc, const char *const *argv)
  {
    CommandLineOptions options;
    for (int i = 1; i < argc; ++i)
      {
        const std::string argument = argv[i];
        if (argument == "--print-parameters")
          options.print_parameters = true;
        else if (argument == "--output-directory")
          {
            if (i + 1 >= argc)
              throw CommandLineError("--output-directory needs a directory name");
            options.output_directory = argv[++i];
          }
        else if (argument == "--calibrate")
          {
            if (i + 1 >= argc)
              throw CommandLineError("--calibrate needs the directory of a finite-element run");
            options.calibration_directory = argv[++i];
          }
        else if (argument == "--resume")
          {
            if (i + 1 >= argc)
              throw CommandLineError("--resume needs the directory of an interrupted run");
            options.resume_directory = argv[++i];
          }
        else if (argument.rfind("--", 0) == 0)
          throw CommandLineError("unknown option '" + argument + "'");
        else if (!options.parameter_file.empty())
          throw CommandLineError("more than one parameter file given ('" + options.parameter_file + "', '" +
                                 argument + "')");
        else
          options.parameter_file = argument;
      }
    if (options.calibration_directory && options.output_directory)
      throw CommandLineError("--output-directory cannot be combined with --calibrate, which writes into the "
                             "run directory '" +
                             *options.calibration_directory + "'");
    if (options.resume_directory && options.output_directory)
      throw CommandLineError(
          "--output-directory cannot be combined with --resume, which goes on writing into the "
          "run directory '" +
          *options.resume_directory + "'");
    if (options.resume_directory && options.calibration_directory)
      throw CommandLineError(
          "--calibrate and --resume cannot be combined: calibrate a run once it has finished");
    if (!options.print_parameters && !options.calibration_directory && !options.resume_directory &&
        options.parameter_file.empty())
      throw CommandLineError("no parameter file given");
    return options;
  }
} // namespace penetrator::app
