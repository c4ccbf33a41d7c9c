#include "impact/parameter_range_check.h"

#include "geometry/parameter_check.h"

#include <cmath>
#include <sstream>

namespace penetrator::impact
{
  namespace
  {
    std::string format_bound(const double value)
    {
      if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
      std::ostringstream stream;
      stream << value;
      return stream.str();
    }
  } // namespace

  bool AllowedRange::contains(const double value) const
  {
    const bool above_lower = lower_included ? value >= lower : value > lower;
    const bool below_upper = upper_included ? value <= upper : value < upper;
    return above_lower && below_upper;
  }

  std::string AllowedRange::to_string() const
  {
    return (lower_included ? "[" : "(") + format_bound(lower) + ", " + format_bound(upper) +
           (upper_included ? "]" : ")");
  }

  AllowedRange positive()
  {
    return {0.0, false, std::numeric_limits<double>::infinity(), false};
  }

  AllowedRange non_negative()
  {
    return {0.0, true, std::numeric_limits<double>::infinity(), false};
  }

  void check_parameter_range(const std::string &entry, const double value, const std::string &unit,
                             const AllowedRange &range)
  {
    geometry::require_in_range(range.contains(value), entry, value, unit,
                               range.to_string() + (unit.empty() ? "" : " " + unit));
  }
} // namespace penetrator::impact
