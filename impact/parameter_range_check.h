#pragma once

#include <limits>
#include <string>

namespace penetrator::impact
{
  /** An interval of allowed values, each end open or closed. */
  struct AllowedRange
  {
    double lower = -std::numeric_limits<double>::infinity();
    bool lower_included = false;
    double upper = std::numeric_limits<double>::infinity();
    bool upper_included = false;

    bool contains(double value) const;
    /** "(0, 90)", "[0.5, inf)", ... */
    std::string to_string() const;
  };

  AllowedRange positive();
  AllowedRange non_negative();

  /**
   * Throws std::invalid_argument with the project's one-line message
   * "<entry> = <value> <unit> is outside the allowed range <range> <unit>"
   * (geometry::require_in_range) unless value is finite and in range. entry is the parameter-file path,
   * e.g. "Soil/Friction angle"; value and range are given in the unit of the
   * parameter file.
   */
  void check_parameter_range(const std::string &entry, double value, const std::string &unit,
                             const AllowedRange &range);
} // namespace penetrator::impact
