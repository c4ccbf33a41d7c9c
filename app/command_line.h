#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace penetrator::app
{
  /** What the penetrator executable was asked to do. */
  struct CommandLineOptions
  {
    bool print_parameters = false;
    std::optional<std::string> output_directory; ///< overrides Output/Output directory
    /// With --calibrate RUN_DIR: the finished run to calibrate the closed form to, instead of a run.
    std::optional<std::string> calibration_directory;
    /// With --resume RUN_DIR: the interrupted run to continue from its last checkpoint.
    std::optional<std::string> resume_directory;
    /// With --calibrate optional (empty reads RUN_DIR/run.log); with --resume optional (checked against the
    /// run's).
    std::string parameter_file;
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
   * Parses `penetrator [--print-parameters] [--output-directory DIR] FILE.prm`,
   * `penetrator --calibrate RUN_DIR [FILE.prm]` or `penetrator --resume RUN_DIR
   * [FILE.prm]`. Throws CommandLineError for an unknown option, a missing
   * option value, --output-directory with --calibrate or --resume (both
   * write into RUN_DIR), --calibrate with --resume, or a missing parameter
   * file (not needed with --print-parameters, --calibrate or --resume).
   */
  CommandLineOptions parse_command_line(int argc, const char *const *argv);
} // namespace penetrator::app
