#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace penetrator::impact
{
  /** What the penetrator executable was asked to do. */
  struct CommandLineOptions
  {
    bool print_parameters = false;
    std::optional<std::string> output_directory; ///< overrides Output/Output directory
    /// With --calibrate RUN_DIR: the finished run to calibrate the closed form to, instead of a run.
    std::optional<std::string> calibration_directory;
    std::string parameter_file; ///< with --calibrate optional: empty reads RUN_DIR/run.log
  };

  /** A command line that cannot be understood; the usage text should follow the message. */
  class CommandLineError : public std::invalid_argument
  {
  public:
    using std::invalid_argument::invalid_argument;
  };

  /** The usage text of the executable. */
  std::string command_line_usage();

  /**
   * Parses `penetrator [--print-parameters] [--output-directory DIR] FILE.prm`
   * or `penetrator --calibrate RUN_DIR [FILE.prm]`.
   * Throws CommandLineError for an unknown option, a missing option
   * value, --output-directory with --calibrate (the calibration writes
   * into RUN_DIR) or a missing parameter file (not needed with
   * --print-parameters or --calibrate).
   */
  CommandLineOptions parse_command_line(int argc, const char *const *argv);
} // namespace penetrator::impact
