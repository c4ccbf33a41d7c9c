// docs/closed_form_model.md section 6: checks of the closed-form soil-failure model.
//
// Oracles: the definitions of sections 2-4 evaluated here by the tests' own
// quadrature (composite Gauss, not the model's adaptive rule) and bisection
// (not the model's polynomial Newton or Illinois), tabulated coefficients,
// and the energy balance of section 4.

#include "closed_form/closed_form_model.h"
#include "geometry/concave_arc_nose.h"
#include "materials/soil_mechanics_coefficients.h"
#include "support/composite_gauss.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace penetrator;
using closed_form::ClosedFormPenetrationModel;
using closed_form::ClosedFormSoil;
using closed_form::PenetrationStage;
using test::composite_gauss;

namespace
{
  constexpr double degree = M_PI / 180.0;

  // The reference case of docs/design.md.
  struct Case
  {
    double shell_radius = 0.0175;
    double psi = 2.0;
    double total_length = 0.325;
    double mass = 0.42;
    double gravity = 9.81;
    double density = 1800.0;
    double cohesion = 8000.0;
    double friction_angle = 45.0 * degree;
    double interface_friction_angle = 30.0 * degree;

    ClosedFormPenetrationModel model() const
    {
      const geometry::ConcaveArcNose nose(shell_radius, psi);
      return ClosedFormPenetrationModel(
          nose, total_length - nose.length(), mass, gravity,
          ClosedFormSoil{density * gravity, cohesion, friction_angle, interface_friction_angle});
    }
  };

  Case case_with_psi(const double psi)
  {
    Case c;
    c.psi = psi;
    return c;
  }

  // The definitions, written out independently of the model's code.
  struct Definitions
  {
    explicit Definitions(const Case &c)
        : c(c)
        , nose(c.shell_radius, c.psi)
        , gamma(c.density * c.gravity)
        , mu(std::tan(c.interface_friction_angle))
        , kp(std::pow(std::tan(M_PI / 4 + c.friction_angle / 2), 2))
        , nq(std::exp(M_PI * std::tan(c.friction_angle)) * kp)
        , nc((nq - 1) / std::tan(c.friction_angle))
    {
    }

    double sigma_v(const double h) const { return gamma * h * nq + c.cohesion * nc; }
    double sigma_h(const double h) const { return gamma * h * kp + 2 * c.cohesion * std::sqrt(kp); }

    double nose_resistance(const double D) const
    {
      const double S = nose.camber_radius();
      const double beta_c = std::acos(std::min(D, nose.length()) / S);
      const auto integrand = [&](const double beta) {
        const double h = D - S * std::cos(beta);
        const double p = sigma_v(h) * std::pow(std::cos(beta), 2) + sigma_h(h) * std::pow(std::sin(beta), 2);
        const double w = (1 - std::sin(beta)) * (std::cos(beta) + mu * std::sin(beta));
        return p * w;
      };
      return 2 * M_PI * S * S * composite_gauss(integrand, beta_c, M_PI / 2);
    }

    // Passive pressure on the buried shell, times the friction coefficient,
    // integrated over the buried shell area.
    double shell_resistance(const double D) const
    {
      const double l = nose.length();
      const double L = c.total_length - l;
      const double h1 = std::max(0.0, D - l - L);
      const double h2 = std::max(0.0, D - l);
      if (h2 <= h1)
        return 0.0;
      return 2 * M_PI * c.shell_radius * mu *
             composite_gauss([&](const double h) { return sigma_h(h); }, h1, h2);
    }

    double resistance(const double D) const { return nose_resistance(D) + shell_resistance(D); }

    // G(D), with the outer integral split where F has kinks in slope.
    double energy(const double D) const
    {
      const double l = nose.length();
      const double L = c.total_length - l;
      const auto integrand = [&](const double x) { return resistance(x) - c.mass * c.gravity; };
      double sum = 0.0;
      double start = 0.0;
      for (const double end : {l, l + L, std::numeric_limits<double>::infinity()})
        {
          const double stop = std::min(end, D);
          if (stop > start)
            sum += composite_gauss(integrand, start, stop);
          start = end;
        }
      return sum;
    }

    Case c;
    geometry::ConcaveArcNose nose;
    double gamma, mu, kp, nq, nc;
  };

  // Depths that cover the three stages, the stage boundaries excluded.
  std::vector<double> depths_in_all_stages(const ClosedFormPenetrationModel &model)
  {
    const double l = model.nose().length();
    const double L = model.shell_length();
    return {0.05 * l, 0.4 * l, 0.93 * l, l + 0.01 * L, l + 0.5 * L, l + 0.99 * L, l + 1.2 * L, l + 3 * L};
  }

  double bisect(const std::function<double(double)> &f, double lower, double upper)
  {
    for (int i = 0; i < 200 && upper - lower > 1e-14 * upper; ++i)
      {
        const double middle = 0.5 * (lower + upper);
        (f(middle) > 0) == (f(upper) > 0) ? upper = middle : lower = middle;
      }
    return 0.5 * (lower + upper);
  }
} // namespace

TEST(SoilMechanicsCoefficients, MatchTabulatedValues)
{
  // Bearing-capacity tables give Nq = 18.40, Nc = 30.14 at phi = 30 deg (two
  // decimals: tolerance half a unit in the last place); Kp = 3 exactly.
  EXPECT_NEAR(materials::rankine_passive_coefficient(30 * degree), 3.0, 1e-13);
  EXPECT_NEAR(materials::bearing_capacity_factor_nq(30 * degree), 18.40, 0.005);
  EXPECT_NEAR(materials::bearing_capacity_factor_nc(30 * degree), 30.14, 0.005);
  // phi = 0 deg: Kp = 1, Nq = 1, Nc = 2 + pi (Prandtl), reached continuously.
  EXPECT_NEAR(materials::rankine_passive_coefficient(0.0), 1.0, 1e-15);
  EXPECT_NEAR(materials::bearing_capacity_factor_nq(0.0), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(materials::bearing_capacity_factor_nc(0.0), 2 + M_PI);
  // Oracle: the series Nc = (2 + pi) + (2 + pi)^2 phi / 2 + O(phi^2), which
  // an evaluation with cancellation in Nq - 1 would miss at small phi.
  for (const double phi : {1e-3, 1e-6, 1e-9})
    EXPECT_NEAR(materials::bearing_capacity_factor_nc(phi), (2 + M_PI) + 0.5 * std::pow(2 + M_PI, 2) * phi,
                std::max(100 * phi * phi, 1e-14))
        << "phi = " << phi;
}

TEST(ClosedFormResistance, NoseAndShellEqualQuadratureOfTheirDefinitions)
{
  for (const double psi : {0.75, 2.0, 4.0})
    {
      const Case c = case_with_psi(psi);
      const auto model = c.model();
      const Definitions definitions(c);
      for (const double D : depths_in_all_stages(model))
        {
          EXPECT_NEAR(model.nose_resistance(D) / definitions.nose_resistance(D), 1.0, 1e-10)
              << "psi = " << psi << ", D = " << D;
          const double shell = definitions.shell_resistance(D);
          if (shell == 0.0)
            {
              EXPECT_EQ(model.shell_resistance(D), 0.0);
            }
          else
            {
              EXPECT_NEAR(model.shell_resistance(D) / shell, 1.0, 1e-10) << "psi = " << psi << ", D = " << D;
            }
        }
    }
}

TEST(ClosedFormResistance, NoseFacePressureIsCauchysFormula)
{
  // At beta = 0 the face is horizontal and carries sigma_v; at pi/2 it is
  // vertical and carries sigma_h.
  const auto model = Case().model();
  const Definitions definitions{Case()};
  for (const double h : {0.0, 0.05, 0.3})
    {
      EXPECT_NEAR(model.nose_face_pressure(0.0, h) / definitions.sigma_v(h), 1.0, 1e-14);
      EXPECT_NEAR(model.nose_face_pressure(M_PI / 2, h) / definitions.sigma_h(h), 1.0, 1e-14);
      const double beta = 0.6;
      EXPECT_NEAR(model.nose_face_pressure(beta, h) / (definitions.sigma_v(h) * std::pow(std::cos(beta), 2) +
                                                       definitions.sigma_h(h) * std::pow(std::sin(beta), 2)),
                  1.0, 1e-14);
      EXPECT_NEAR(model.bearing_stress(h) / definitions.sigma_v(h), 1.0, 1e-14);
      EXPECT_NEAR(model.passive_stress(h) / definitions.sigma_h(h), 1.0, 1e-14);
    }
}

TEST(ClosedFormResistance, NoseResistanceIsLinearAndShellQuadraticBeyondTheNose)
{
  // Section 3: for D >= l, F_n is linear in D; F_s is quadratic in stage 2
  // and linear in stage 3. Second differences detect any other shape.
  const auto model = Case().model();
  const double l = model.nose().length();
  const double L = model.shell_length();
  const double h = 0.1 * L;
  const auto second_difference = [h](const auto &f, const double x) {
    return f(x - h) - 2 * f(x) + f(x + h);
  };
  const auto nose = [&](const double D) { return model.nose_resistance(D); };
  const auto shell = [&](const double D) { return model.shell_resistance(D); };
  EXPECT_NEAR(second_difference(nose, l + 0.5 * L) / nose(l + 0.5 * L), 0.0, 1e-12);
  EXPECT_NEAR(second_difference(nose, l + 2 * L) / nose(l + 2 * L), 0.0, 1e-12);
  EXPECT_NEAR(second_difference(shell, l + 2 * L) / shell(l + 2 * L), 0.0, 1e-12);
  // Stage 2: F_s = 2 pi R mu gamma Kp (D - l)^2 / 2 + ..., second difference 2 pi R mu gamma Kp h^2.
  const Definitions d{Case()};
  EXPECT_NEAR(second_difference(shell, l + 0.5 * L) / (2 * M_PI * 0.0175 * d.mu * d.gamma * d.kp * h * h),
              1.0, 1e-9);
}

TEST(ClosedFormResistance, ContinuousAtStageBoundaries)
{
  for (const double psi : {0.75, 2.0, 4.0, 10.0})
    {
      const auto model = case_with_psi(psi).model();
      const double l = model.nose().length();
      const double L = model.shell_length();
      for (const double boundary : {l, l + L})
        {
          // F is Lipschitz with a slope of order F(boundary) / l, so one-sided
          // values 1e-9 l apart differ by ~1e-9 F: a jump would be of order F.
          const double h = 1e-9 * l;
          const double scale = model.resistance(boundary);
          EXPECT_NEAR((model.resistance(boundary + h) - model.resistance(boundary - h)) / scale, 0.0, 1e-7)
              << "psi = " << psi;
        }
    }
}

TEST(ClosedFormEnergy, EqualsQuadratureOfItsDefinition)
{
  for (const double psi : {0.75, 2.0, 4.0})
    {
      const Case c = case_with_psi(psi);
      const auto model = c.model();
      const Definitions definitions(c);
      for (const double D : depths_in_all_stages(model))
        EXPECT_NEAR(model.energy_function(D), definitions.energy(D), 1e-10 * std::abs(definitions.energy(D)))
            << "psi = " << psi << ", D = " << D;
    }
}

TEST(ClosedFormEnergy, ContinuouslyDifferentiableAtStageBoundaries)
{
  for (const double psi : {0.75, 2.0, 4.0, 10.0})
    {
      const auto model = case_with_psi(psi).model();
      const double l = model.nose().length();
      const double L = model.shell_length();
      const double weight = Case().mass * Case().gravity;
      for (const double boundary : {l, l + L})
        {
          const double h = 1e-6 * l;
          const double G = model.energy_function(boundary);
          const double left_slope = (G - model.energy_function(boundary - h)) / h;
          const double right_slope = (model.energy_function(boundary + h) - G) / h;
          const double slope = model.resistance(boundary) - weight;
          // One-sided difference quotients err by F' h / 2 ~ 1e-6 F: a kink in
          // G (a jump in G') would be of order F.
          EXPECT_NEAR(left_slope / slope, 1.0, 1e-5) << "boundary " << boundary;
          EXPECT_NEAR(right_slope / slope, 1.0, 1e-5) << "boundary " << boundary;
          EXPECT_NEAR(model.energy_function(boundary + 1e-12 * l), G, 1e-10 * std::abs(G));
        }
    }
}

TEST(ClosedFormEnergy, StaticSinkageBalancesTheWeight)
{
  Case c;
  const auto model = c.model();
  EXPECT_GT(model.static_sinkage(), 0.0);
  EXPECT_NEAR(model.resistance(model.static_sinkage()) / (c.mass * c.gravity), 1.0, 1e-10);
  // Without the weight there is no sinkage.
  const geometry::ConcaveArcNose nose(c.shell_radius, c.psi);
  const ClosedFormPenetrationModel weightless(
      nose, c.total_length - nose.length(), c.mass, 0.0,
      ClosedFormSoil{c.density * c.gravity, c.cohesion, c.friction_angle, c.interface_friction_angle});
  EXPECT_EQ(weightless.static_sinkage(), 0.0);
  EXPECT_EQ(weightless.initial_depth(0.01), 0.01);
  EXPECT_EQ(model.initial_depth(0.0), model.static_sinkage());
}

TEST(ClosedFormEnergy, InverseAgreesWithBisection)
{
  // Stages 2-3 invert a cubic by Newton; stage 1 by Illinois on quadrature.
  // Oracle: plain bisection on the tests' own quadrature of G, to 1e-12
  // relative (the specification's tolerance for the root).
  Case c;
  const auto model = c.model();
  const Definitions definitions(c);
  for (const double D : depths_in_all_stages(model))
    {
      // Near D_s, G' = F - M g vanishes and the root is ill-conditioned.
      if (D <= 1.2 * model.static_sinkage())
        continue;
      const double energy = definitions.energy(D);
      const double root = bisect([&](const double x) { return definitions.energy(x) - energy; },
                                 model.static_sinkage(), 10 * D);
      EXPECT_NEAR(model.depth_at_energy(energy) / root, 1.0, 1e-12) << "D = " << D;
      EXPECT_NEAR(root / D, 1.0, 1e-12);
    }
}

TEST(ClosedFormImpacts, EnergyBalanceHoldsForEveryImpact)
{
  for (const double psi : {0.75, 2.0, 4.0})
    {
      const Case c = case_with_psi(psi);
      const auto model = c.model();
      const double W = 2.5; // not 1 J, so that a model ignoring W fails
      const auto records = model.impact_sequence(model.initial_depth(0.0), W, 300);
      ASSERT_EQ(records.size(), 301u);
      for (std::size_t n = 1; n < records.size(); ++n)
        EXPECT_NEAR(model.energy_function(records[n].depth) - model.energy_function(records[n - 1].depth), W,
                    1e-10 * W)
            << "psi = " << psi << ", impact " << n;
    }
}

TEST(ClosedFormImpacts, DepthIncreasesWhileTheIncrementFalls)
{
  for (const double psi : {0.75, 2.0, 4.0})
    {
      const Case c = case_with_psi(psi);
      const auto model = c.model();
      const auto records = model.impact_sequence(model.initial_depth(0.0), 1.0, 300);
      bool stages_seen[4] = {false, false, false, false};
      for (std::size_t n = 1; n < records.size(); ++n)
        {
          EXPECT_GT(records[n].depth, records[n - 1].depth) << "psi = " << psi << ", impact " << n;
          EXPECT_NEAR(records[n].increment, records[n].depth - records[n - 1].depth, 1e-15);
          if (n >= 2)
            {
              EXPECT_LT(records[n].increment, records[n - 1].increment)
                  << "psi = " << psi << ", impact " << n;
            }
          stages_seen[static_cast<int>(records[n].stage)] = true;
          EXPECT_EQ(records[n].stage, model.stage(records[n].depth));
        }
      EXPECT_TRUE(stages_seen[1] && stages_seen[2]) << "psi = " << psi;
    }
}

TEST(ClosedFormImpacts, StrongerSoilGivesLessDepthAndMoreEnergyNeverLess)
{
  const auto depth_after_100 = [](const Case &c, const double W = 1.0) {
    const auto model = c.model();
    return model.impact_sequence(model.initial_depth(0.0), W, 100).back().depth;
  };
  const Case reference;
  const double D = depth_after_100(reference);

  Case more_cohesion = reference;
  more_cohesion.cohesion *= 2;
  EXPECT_LT(depth_after_100(more_cohesion), D);

  Case more_friction = reference;
  more_friction.friction_angle = 50 * degree;
  EXPECT_LT(depth_after_100(more_friction), D);

  Case more_interface_friction = reference;
  more_interface_friction.interface_friction_angle = 40 * degree;
  EXPECT_LT(depth_after_100(more_interface_friction), D);

  // W -> 2W never decreases D_N; with the soil resisting it strictly increases it.
  for (unsigned int n : {1u, 10u, 100u})
    {
      const auto model = reference.model();
      const auto single = model.impact_sequence(model.initial_depth(0.0), 1.0, n).back().depth;
      const auto doubled = model.impact_sequence(model.initial_depth(0.0), 2.0, n).back().depth;
      EXPECT_GT(doubled, single) << n << " impacts";
    }
}

TEST(ClosedFormImpacts, ImpactsToReachADepthInvertTheSequence)
{
  const auto model = Case().model();
  const double D0 = model.initial_depth(0.0);
  const auto records = model.impact_sequence(D0, 1.0, 100);
  for (const unsigned int n : {1u, 7u, 50u, 100u})
    EXPECT_NEAR(model.impacts_to_reach(records[n].depth, D0, 1.0), n, 1e-9 * n);
  EXPECT_EQ(model.impacts_to_reach(0.5 * D0, D0, 1.0), 0.0);
}

TEST(ClosedFormImpacts, ReferenceCaseReachesAbout160MillimetresIn100Blows)
{
  // docs/design.md: the reference set was chosen so that the closed-form model
  // gives about 160 mm after 100 blows, like the study's theory curve.
  const auto model = Case().model();
  const double depth = model.impact_sequence(model.initial_depth(0.0), 1.0, 100).back().depth;
  EXPECT_GT(depth, 0.150);
  EXPECT_LT(depth, 0.170);
}

TEST(ClosedFormResistance, SlenderNosesUpToTheLimitMatchQuadrature)
{
  // The worst case for cancellation in the closed-form coefficients: no
  // cohesion and a smooth interface, psi up to the accepted maximum.
  for (const double psi : {6.0, ClosedFormPenetrationModel::maximum_caliber_radius_head})
    {
      Case c = case_with_psi(psi);
      c.cohesion = 0.0;
      c.interface_friction_angle = 0.0;
      const auto model = c.model();
      const Definitions definitions(c);
      for (const double D : depths_in_all_stages(model))
        EXPECT_NEAR(model.nose_resistance(D) / definitions.nose_resistance(D), 1.0, 1e-10)
            << "psi = " << psi << ", D = " << D;
    }
}

TEST(ClosedFormInput, RefusesWhatItCannotEvaluate)
{
  const auto expect_refused = [](const Case &c, const std::string &entry) {
    try
      {
        c.model();
        ADD_FAILURE() << "no error; expected one naming " << entry;
      }
    catch (const std::invalid_argument &error)
      {
        EXPECT_NE(std::string(error.what()).find(entry), std::string::npos) << error.what();
      }
  };
  expect_refused(case_with_psi(10.5), "Penetrator/Caliber radius head");
  Case steep;
  steep.friction_angle = 89.9 * degree;
  expect_refused(steep, "Soil/Friction angle");
  Case strengthless;
  strengthless.gravity = 0.0;
  strengthless.cohesion = 0.0;
  expect_refused(strengthless, "Soil/Cohesion");
}

TEST(ClosedFormImpacts, StaticSinkageBeyondTheNoseStartsInStageTwo)
{
  // A heavy penetrator on a cohesionless soil sinks past the nose under its
  // own weight; the sequence then starts on the stage-2 polynomial.
  Case c;
  c.cohesion = 0.0;
  c.friction_angle = 25 * degree;
  c.mass = 5.0;
  const auto model = c.model();
  ASSERT_GT(model.static_sinkage(), model.nose().length());
  ASSERT_LT(model.static_sinkage(), model.nose().length() + model.shell_length());
  EXPECT_NEAR(model.resistance(model.static_sinkage()) / (c.mass * c.gravity), 1.0, 1e-10);
  const auto records = model.impact_sequence(model.initial_depth(0.0), 1.0, 20);
  EXPECT_EQ(records.front().stage, PenetrationStage::shell_partly_buried);
  for (std::size_t n = 1; n < records.size(); ++n)
    {
      EXPECT_GT(records[n].depth, records[n - 1].depth);
      EXPECT_NEAR(model.energy_function(records[n].depth) - model.energy_function(records[n - 1].depth), 1.0,
                  1e-10);
    }
}

TEST(ClosedFormImpacts, DeepEmbedmentAndWeightlessPenetrator)
{
  const Case c;
  const geometry::ConcaveArcNose nose(c.shell_radius, c.psi);
  const ClosedFormSoil soil{c.density * c.gravity, c.cohesion, c.friction_angle, c.interface_friction_angle};
  const ClosedFormPenetrationModel weightless(nose, c.total_length - nose.length(), c.mass, 0.0, soil);
  // Embedded beyond the nose, without weight: D_0 is the embedment and each
  // blow's work equals the integral of F alone.
  const double embedment = 2.0 * nose.length();
  const auto records = weightless.impact_sequence(weightless.initial_depth(embedment), 1.5, 30);
  EXPECT_EQ(records.front().depth, embedment);
  const Definitions definitions(c);
  for (std::size_t n = 1; n < records.size(); ++n)
    {
      const double work = composite_gauss([&](const double x) { return definitions.resistance(x); },
                                          records[n - 1].depth, records[n].depth);
      EXPECT_NEAR(work, 1.5, 1e-10) << "impact " << n;
    }
  // With the weight included, the same blows go deeper.
  const auto model = c.model();
  EXPECT_GT(model.impact_sequence(embedment, 1.5, 30).back().depth, records.back().depth);
}
