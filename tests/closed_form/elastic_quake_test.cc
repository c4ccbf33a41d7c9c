// The closed form with an elastic quake (closed_form/elastic_quake.h).
//
// Oracles: Sneddon's flat-punch compliance evaluated by hand; the model's
// own impact_sequence() at zero quake; the blow's energy balance
// G(D_N) + C F(D_N)^2 / 2 = G(D_{N-1}) + W evaluated with the model's G and
// F; and, independently of G's inverse, the set of a small blow to first
// order, s = (W - C F^2 / 2) / (F - M g).

#include "closed_form/closed_form_model.h"
#include "closed_form/elastic_quake.h"
#include "geometry/concave_arc_nose.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace penetrator;
using namespace penetrator::closed_form;

namespace
{
  constexpr double degree = M_PI / 180.0;
  constexpr double mass = 0.42, gravity = 9.81, impact_energy = 1.0;

  /// The reference case of docs/design.md.
  ClosedFormPenetrationModel reference_model()
  {
    const geometry::ConcaveArcNose nose(0.0175, 2.0);
    return ClosedFormPenetrationModel(nose, 0.325 - nose.length(), mass, gravity,
                                      ClosedFormSoil{1800.0 * gravity, 8000.0, 45.0 * degree, 30.0 * degree});
  }

  /// The reference soil's E and nu under the shell's radius.
  double reference_compliance()
  {
    return flat_punch_compliance(20.0e6, 0.3, 0.0175);
  }
} // namespace

TEST(ElasticQuake, SneddonsCompliance)
{
  // (1 - 0.09) / (2 x 20 MPa x 17.5 mm) = 1.3e-6 m/N: about 1 mm at 800 N.
  EXPECT_NEAR(reference_compliance(), 0.91 / 7.0e5, 1e-18);
  EXPECT_THROW(flat_punch_compliance(0.0, 0.3, 0.0175), std::invalid_argument);
  EXPECT_THROW(flat_punch_compliance(20.0e6, 0.5, 0.0175), std::invalid_argument);
  EXPECT_THROW(flat_punch_compliance(20.0e6, 0.3, -1.0), std::invalid_argument);
}

TEST(ElasticQuake, WithoutQuakeItIsTheClosedForm)
{
  const ClosedFormPenetrationModel model = reference_model();
  const double start = model.initial_depth(0.0);
  const auto rigid_plastic = model.impact_sequence(start, impact_energy, 100);
  const auto no_quake = quake_corrected_impact_sequence(model, start, impact_energy, 100, 0.0);
  ASSERT_EQ(no_quake.size(), rigid_plastic.size());
  // The model inverts G(D_0) + N W, the quake blow by blow: round-off of G's inversion.
  for (std::size_t n = 0; n < rigid_plastic.size(); ++n)
    EXPECT_NEAR(no_quake[n].depth, rigid_plastic[n].depth, 1e-11 * rigid_plastic[n].depth) << "blow " << n;
}

TEST(ElasticQuake, EachBlowPaysTheElasticEnergyOfItsPeakForce)
{
  const ClosedFormPenetrationModel model = reference_model();
  const double compliance = reference_compliance();
  const auto blows = quake_corrected_impact_sequence(model, model.initial_depth(0.0), impact_energy, 100, compliance);
  ASSERT_EQ(blows.size(), 101u);
  for (std::size_t n = 1; n < blows.size(); ++n)
    {
      const double before = blows[n - 1].depth, after = blows[n].depth;
      const double force = model.resistance(after);
      const double balance = model.energy_function(after) + 0.5 * compliance * force * force -
                             model.energy_function(before) - impact_energy;
      // The root is found to 1e-12 of the depth: times F of about 1 kN, 1e-10 J.
      EXPECT_NEAR(balance, 0.0, 1e-9 * impact_energy) << "blow " << n;
      // A sign error in the elastic share (taking the quake's energy as a
      // gift) would be off by C F^2: 0.04 J at blow 1, 0.1 J and more from blow 2 on.
      EXPECT_GT(compliance * force * force, (n == 1 ? 0.04 : 0.1) * impact_energy) << "blow " << n;
      EXPECT_LT(after - before, model.depth_at_energy(model.energy_function(before) + impact_energy) - before);
      EXPECT_NEAR(blows[n].increment, after - before, 1e-15);
    }
  // Deep in, a blow's set is small against F / F': the first-order set
  // (W - C F^2 / 2) / (F - M g) with F at the blow's start holds to the
  // growth of F over the set, F' s / F, a few per cent.
  const double before = blows[99].depth, set = blows[100].depth - before;
  const double force = model.resistance(before);
  const double first_order = (impact_energy - 0.5 * compliance * force * force) / (force - mass * gravity);
  EXPECT_NEAR(set, first_order, 0.05 * first_order);
}

TEST(ElasticQuake, ABlowThatCannotPayTheQuakeSetsNothing)
{
  const ClosedFormPenetrationModel model = reference_model();
  const double start = model.initial_depth(0.0);
  // A compliance so large that C F(D_0)^2 / 2 exceeds the blow's 1 J.
  const double force = model.resistance(start);
  const double compliance = 4.0 * impact_energy / (force * force);
  const auto blows = quake_corrected_impact_sequence(model, start, impact_energy, 3, compliance);
  for (const ImpactRecord &blow : blows)
    EXPECT_EQ(blow.depth, start);
  EXPECT_THROW(quake_corrected_impact_sequence(model, start, impact_energy, 3, -1e-6), std::invalid_argument);
  EXPECT_THROW(quake_corrected_impact_sequence(model, start, 0.0, 3, compliance), std::invalid_argument);
}
