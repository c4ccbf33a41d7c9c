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

  /**
   * A default value as a parameter file shows it, in the shortest form that
   * reads back the same ("0.06", "1e-05"): for declarations whose defaults
   * come from a struct's members.
   */
  std::string default_value_text(double value);

  /** The range text "(lower, upper) m" (or with other brackets) for messages. */
  std::string range_text(char open, double lower, double upper, char close, const std::string &unit);
} // namespace penetrator::geometry
