#include "geometry/parameter_check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace penetrator::geometry
{
  void require_in_range(const bool in_range, const std::string &name, const double value,
                        const std::string &unit, const std::string &range)
  {
    if (in_range && std::isfinite(value))
      return;
    std::ostringstream message;
    message << name << " = " << value << (unit.empty() ? "" : " ") << unit << " is outside the allowed range "
            << range;
    throw std::invalid_argument(message.str());
  }

  std::string default_value_text(const double value)
  {
    std::ostringstream text;
    text << value;
    return text.str();
  }

  std::string range_text(const char open, const double lower, const double upper, const char close,
                         const std::string &unit)
  {
    std::ostringstream text;
    text << open << lower << ", " << upper << close << (unit.empty() ? "" : " ") << unit;
    return text.str();
  }
} // namespace penetrator::geometry
