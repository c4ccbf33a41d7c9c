#pragma once

#include <string>

namespace penetrator::geometry
{
  /**
   * Throws std::invalid_argument with the project's message for a parameter a
   * user got wrong, "<name> = <value> <unit> is outside the allowed range
   * <range>", unless @p in_range. @p name is the entry as spelled in the
   * parameter file, e.g. "Mesh/Size near the axis".
   */
  void require_in_range(bool in_range, const std::string &name, double value, const std::string &unit,
                        const std::string &range);

  /** The range text "(lower, upper) m" (or with other brackets) for messages. */
  std::string range_text(char open, double lower, double upper, char close, const std::string &unit);
} // namespace penetrator::geometry
