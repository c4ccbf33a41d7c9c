// Bad soil input is rejected with a message naming the parameter-file entry,
// the value with its unit and the allowed range.

#include "material_test_support.h"
#include "materials/mohr_coulomb.h"
#include "materials/mohr_coulomb_parameters.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
  using penetrator::materials::apex_stress;
  using penetrator::materials::MohrCoulomb;
  using penetrator::materials::MohrCoulombParameters;
  using penetrator::materials::validate;
  using penetrator::materials::test_support::degree;
  using penetrator::materials::test_support::reference_soil;

  /** The message validate() throws for the soil after change, or "" if it accepts it. */
  std::string message_for(const std::function<void(MohrCoulombParameters &)> &change)
  {
    MohrCoulombParameters p = reference_soil();
    change(p);
    try
      {
        validate(p);
      }
    catch (const std::invalid_argument &error)
      {
        return error.what();
      }
    return "";
  }

  TEST(MohrCoulombParameters, ReferenceSoilAndLimitsAreAccepted)
  {
    EXPECT_NO_THROW(validate(reference_soil()));
    EXPECT_EQ(message_for([](MohrCoulombParameters &p) { p.cohesion = 0.0; }), "");
    EXPECT_EQ(message_for([](MohrCoulombParameters &p) { p.dilatancy_angle = 0.0; }), "");
    EXPECT_EQ(message_for([](MohrCoulombParameters &p) { p.dilatancy_angle = p.friction_angle; }), "");
    EXPECT_EQ(message_for([](MohrCoulombParameters &p) { p.tension_cutoff = 0.0; }), "");
    EXPECT_EQ(message_for([](MohrCoulombParameters &p) { p.tension_cutoff = apex_stress(p); }), "");
    EXPECT_EQ(message_for([](MohrCoulombParameters &p) { p.poissons_ratio = -0.99; }), "");
  }

  TEST(MohrCoulombParameters, MessagesNameEntryValueUnitAndRange)
  {
    struct Case
    {
      std::function<void(MohrCoulombParameters &)> change;
      std::vector<std::string> expected_parts;
    };
    const std::vector<Case> cases = {
        {[](MohrCoulombParameters &p) { p.youngs_modulus = 0.0; },
         {"Soil/Young's modulus = 0 Pa", "(0, inf)"}},
        {[](MohrCoulombParameters &p) { p.youngs_modulus = -5.0e6; }, {"Soil/Young's modulus = -5e+06 Pa"}},
        {[](MohrCoulombParameters &p) { p.poissons_ratio = 0.5; },
         {"Soil/Poisson's ratio = 0.5 is outside the allowed range (-1, 0.5)"}},
        {[](MohrCoulombParameters &p) { p.poissons_ratio = -1.0; },
         {"Soil/Poisson's ratio = -1", "(-1, 0.5)"}},
        {[](MohrCoulombParameters &p) { p.cohesion = -1.0; }, {"Soil/Cohesion = -1 Pa", "[0, inf)"}},
        {[](MohrCoulombParameters &p) { p.friction_angle = 95.0 * degree; },
         {"Soil/Friction angle = 95 deg is outside the allowed range (0, 90) deg"}},
        {[](MohrCoulombParameters &p) { p.friction_angle = 0.0; },
         {"Soil/Friction angle = 0 deg", "(0, 90) deg"}},
        {[](MohrCoulombParameters &p) { p.friction_angle = 90.0 * degree; },
         {"Soil/Friction angle = 90 deg"}},
        {[](MohrCoulombParameters &p) { p.dilatancy_angle = 50.0 * degree; },
         {"Soil/Dilatancy angle = 50 deg", "[0, 45]", "deg"}},
        {[](MohrCoulombParameters &p) { p.dilatancy_angle = -1.0 * degree; },
         {"Soil/Dilatancy angle = -1 deg"}},
        {[](MohrCoulombParameters &p) { p.tension_cutoff = 1.1 * apex_stress(p); },
         {"Soil/Tension cut-off = 8800 Pa", "[0, 8000]", "Pa"}},
        {[](MohrCoulombParameters &p) { p.tension_cutoff = -1.0; }, {"Soil/Tension cut-off = -1 Pa"}},
        {[](MohrCoulombParameters &p) { p.youngs_modulus = std::nan(""); },
         {"Soil/Young's modulus = nan Pa"}}};
    for (const Case &c : cases)
      {
        const std::string message = message_for(c.change);
        EXPECT_NE(message, "") << "accepted bad input expected to give: " << c.expected_parts[0];
        for (const std::string &part : c.expected_parts)
          EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nmissing: " << part;
      }
  }

  TEST(MohrCoulombParameters, ModelConstructorValidates)
  {
    MohrCoulombParameters p = reference_soil();
    p.poissons_ratio = 0.7;
    EXPECT_THROW(MohrCoulomb model(p), std::invalid_argument);
  }
} // namespace
