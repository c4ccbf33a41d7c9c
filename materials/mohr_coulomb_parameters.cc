#include "materials/mohr_coulomb_parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace penetrator::materials
{
  namespace
  {
    constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

    /** unit is empty for a dimensionless parameter; note, if any, explains the range. */
    [[noreturn]] void throw_out_of_range(const std::string &entry, const double value,
                                         const std::string &unit, const std::string &range,
                                         const std::string &note = "")
    {
      const std::string unit_suffix = unit.empty() ? "" : " " + unit;
      std::ostringstream message;
      message << entry << " = " << value << unit_suffix << " is outside the allowed range " << range
              << unit_suffix;
      if (!note.empty())
        message << " (" << note << ')';
      throw std::invalid_argument(message.str());
    }
  } // namespace

  double apex_stress(const MohrCoulombParameters &parameters)
  {
    return parameters.cohesion / std::tan(parameters.friction_angle);
  }

  double effective_tension_cutoff(const MohrCoulombParameters &parameters)
  {
    return parameters.tension_cutoff == MohrCoulombParameters::tension_cutoff_at_apex
               ? apex_stress(parameters)
               : parameters.tension_cutoff;
  }

  void validate(const MohrCoulombParameters &parameters)
  {
    // The negated comparisons also reject NaN.
    if (!(parameters.youngs_modulus > 0.0 && std::isfinite(parameters.youngs_modulus)))
      throw_out_of_range("Soil/Young's modulus", parameters.youngs_modulus, "Pa", "(0, inf)");
    if (!(parameters.poissons_ratio > -1.0 && parameters.poissons_ratio < 0.5))
      throw_out_of_range("Soil/Poisson's ratio", parameters.poissons_ratio, "", "(-1, 0.5)");
    if (!(parameters.cohesion >= 0.0 && std::isfinite(parameters.cohesion)))
      throw_out_of_range("Soil/Cohesion", parameters.cohesion, "Pa", "[0, inf)");

    const double friction_angle_degrees = parameters.friction_angle * degrees_per_radian;
    if (!(parameters.friction_angle > 0.0 && friction_angle_degrees < 90.0))
      throw_out_of_range("Soil/Friction angle", friction_angle_degrees, "deg", "(0, 90)");

    if (!(parameters.dilatancy_angle >= 0.0 && parameters.dilatancy_angle <= parameters.friction_angle))
      {
        std::ostringstream range;
        range << "[0, " << friction_angle_degrees << "]";
        throw_out_of_range("Soil/Dilatancy angle", parameters.dilatancy_angle * degrees_per_radian, "deg",
                           range.str(), "at most Soil/Friction angle");
      }

    if (!(parameters.dilation_limit > 0.0))
      throw_out_of_range("The plastic dilation limit ln(Soil/Density / Soil/Minimum density)",
                         parameters.dilation_limit, "", "(0, inf]", "Soil/Minimum density below Soil/Density");

    if (parameters.tension_cutoff != MohrCoulombParameters::tension_cutoff_at_apex)
      {
        const double apex = apex_stress(parameters);
        // A cut-off computed by the user as c cot(phi) may differ from ours in the last digits.
        const double round_off_allowance = 1e-12 * apex;
        if (!(parameters.tension_cutoff >= 0.0 && parameters.tension_cutoff <= apex + round_off_allowance))
          {
            std::ostringstream range;
            range << "[0, " << apex << "]";
            throw_out_of_range("Soil/Tension cut-off", parameters.tension_cutoff, "Pa", range.str(),
                               "at most the apex stress Soil/Cohesion * cot(Soil/Friction angle)");
          }
      }
  }
} // namespace penetrator::materials
