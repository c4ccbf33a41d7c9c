#pragma once

#include <exception>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace penetrator::app
{
  /**
   * Reads a .prm file into prm. Throws std::invalid_argument with a one-line
   * message for a missing or unreadable file, an undeclared entry or
   * subsection, and a value that does not match its entry's pattern (e.g. a
   * malformed number).
   */
  void read_parameter_file(dealii::ParameterHandler &prm, const std::string &path);

  /**
   * The message of an exception on one line: deal.II exceptions are reduced
   * to their own description (without the source-location banner) with
   * runs of white space folded.
   */
  std::string one_line_message(const std::exception &error);
} // namespace penetrator::app
