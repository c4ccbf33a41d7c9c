#include "impact/command_line.h"

namespace penetrator::impact
{
  std::string command_line_usage()
  {
    return "usage: penetrator [--print-parameters] [--output-directory DIR] FILE.prm\n"
           "  --print-parameters      write a complete, commented parameter file with the defaults to\n"
           "                          standard output and exit\n"
           "  --output-directory DIR  write the results into DIR (overrides Output/Output directory)\n"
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
        else if (argument.rfind("--", 0) == 0)
          throw CommandLineError("unknown option '" + argument + "'");
        else if (!options.parameter_file.empty())
          throw CommandLineError("more than one parameter file given ('" + options.parameter_file + "', '" +
                                 argument + "')");
        else
          options.parameter_file = argument;
      }
    if (!options.print_parameters && options.parameter_file.empty())
      throw CommandLineError("no parameter file given");
    return options;
  }
} // namespace penetrator::impact
