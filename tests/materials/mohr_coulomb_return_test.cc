// The return mapping in principal stresses: every return type reached by a
// constructed trial stress, checked against the construction, against an
// independent closest-point projection (associated flow) and against the
// flow rule (non-associated flow).

#include "closest_point_projection.h"
#include "material_test_support.h"
#include "materials/mohr_coulomb_parameters.h"
#include "materials/mohr_coulomb_return.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <vector>

namespace
{
  using namespace penetrator::materials;
  using namespace penetrator::materials::test_support;

  Vector3 plus(const Vector3 &a, const Vector3 &b)
  {
    return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}};
  }
  Vector3 minus(const Vector3 &a, const Vector3 &b)
  {
    return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
  }
  Vector3 times(const double s, const Vector3 &a)
  {
    return {{s * a[0], s * a[1], s * a[2]}};
  }
  double dot(const Vector3 &a, const Vector3 &b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  double norm(const Vector3 &a)
  {
    return std::sqrt(dot(a, a));
  }

  /**
   * The non-negative coefficients x with sum_k x_k generators_k = target by
   * least squares; the residual is returned. Used to check that a plastic
   * strain increment lies in the cone of the active potential gradients.
   */
  double least_squares_residual(const std::vector<Vector3> &generators, const Vector3 &target,
                                std::vector<double> &coefficients)
  {
    const unsigned int n = generators.size();
    // Normal equations, solved by Gaussian elimination (n <= 3 here).
    std::vector<std::vector<double>> matrix(n, std::vector<double>(n + 1));
    for (unsigned int i = 0; i < n; ++i)
      {
        for (unsigned int j = 0; j < n; ++j)
          matrix[i][j] = dot(generators[i], generators[j]);
        matrix[i][n] = dot(generators[i], target);
      }
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int r = i + 1; r < n; ++r)
        {
          const double factor = matrix[r][i] / matrix[i][i];
          for (unsigned int c = i; c <= n; ++c)
            matrix[r][c] -= factor * matrix[i][c];
        }
    coefficients.assign(n, 0.0);
    for (int i = n - 1; i >= 0; --i)
      {
        double value = matrix[i][n];
        for (unsigned int c = i + 1; c < n; ++c)
          value -= matrix[i][c] * coefficients[c];
        coefficients[i] = value / matrix[i][i];
      }
    Vector3 fitted = {{0.0, 0.0, 0.0}};
    for (unsigned int k = 0; k < n; ++k)
      fitted = plus(fitted, times(coefficients[k], generators[k]));
    return norm(minus(fitted, target));
  }

  class ReturnMappingTest : public ::testing::Test
  {
  protected:
    void set_up(const MohrCoulombParameters &parameters)
    {
      p = parameters;
      model = std::make_unique<MohrCoulombReturn>(p);
      n_phi = flow_number(p.friction_angle);
      n_psi = flow_number(p.dilatancy_angle);
      cohesion_term = 2.0 * p.cohesion * std::sqrt(n_phi);
    }

    /** The stress correction that a plastic strain increment along g causes. */
    Vector3 corrector(const Vector3 &g) const { return model->stress_from_strain(g); }

    /** Returns trial in place and checks that it ends up admissible; gives the type. */
    ReturnType returned(Vector3 &stress) const
    {
      EXPECT_GE(stress[0], stress[1]) << "test construction: the trial must be sorted";
      EXPECT_GE(stress[1], stress[2]) << "test construction: the trial must be sorted";
      const ReturnType type = model->return_map(stress);
      // Admissible to round-off of stresses of 1e5 Pa.
      EXPECT_LE(model->yield_function(stress), 1e-7);
      EXPECT_LE(stress[0], model->tension_cutoff() + 1e-8);
      EXPECT_GE(stress[0], stress[1] - 1e-8);
      EXPECT_GE(stress[1], stress[2] - 1e-8);
      return type;
    }

    void expect_equal(const Vector3 &actual, const Vector3 &expected, const double tolerance) const
    {
      for (unsigned int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
    }

    /** The plastic strain increment lies in the cone of the given potential gradients. */
    void expect_flow_along(const Vector3 &trial, const Vector3 &result,
                           const std::vector<Vector3> &gradients) const
    {
      const Vector3 plastic_strain = model->strain_from_stress(minus(trial, result));
      std::vector<double> coefficients;
      const double residual = least_squares_residual(gradients, plastic_strain, coefficients);
      // Round-off of strains computed from stress differences of ~1e4 Pa with E = 2e7 Pa.
      EXPECT_LE(residual, 1e-9 * norm(plastic_strain) + 1e-16);
      for (const double c : coefficients)
        EXPECT_GE(c, -1e-9 * norm(plastic_strain));
    }

    /**
     * Checks that the trial stress built from a point of a feature and the
     * plastic flow of that feature returns to the point, with the given type,
     * and, for associated flow, that Dykstra's projection agrees; gives the
     * trial.
     */
    Vector3 expect_return_to(const Vector3 &point, const PlasticFlow &flow, const ReturnType expected) const
    {
      const Vector3 trial = trial_from_flow(*model, point, flow);
      Vector3 stress = trial;
      EXPECT_EQ(returned(stress), expected) << to_string(expected);
      // Tolerance: round-off of stresses of 1e5 Pa.
      expect_equal(stress, point, 1e-8);
      // With associated flow the return is also the closest point in the
      // energy norm; tolerance: see AssociatedEqualsClosestPointProjection.
      if (p.dilatancy_angle == p.friction_angle)
        expect_equal(closest_point(trial), point, 1e-4);
      return trial;
    }

    /**
     * Returns n trial stresses with principal values drawn uniformly from
     * [lowest, highest] (sorted), passes each with its result and type to
     * check, and gives the set of types that occurred.
     */
    std::set<ReturnType>
    for_random_trials(const unsigned int seed, const double lowest, const double highest,
                      const unsigned int n,
                      const std::function<void(const Vector3 &, const Vector3 &, ReturnType)> &check) const
    {
      std::mt19937 generator(seed);
      std::uniform_real_distribution<double> component(lowest, highest);
      std::set<ReturnType> seen;
      for (unsigned int sample = 0; sample < n; ++sample)
        {
          Vector3 trial = {{component(generator), component(generator), component(generator)}};
          std::sort(trial.begin(), trial.end(), std::greater<double>());
          Vector3 stress = trial;
          const ReturnType type = returned(stress);
          seen.insert(type);
          SCOPED_TRACE(to_string(type));
          check(trial, stress, type);
        }
      return seen;
    }

    /** Fails for each of the types that is not in seen. */
    static void expect_all_occurred(const std::set<ReturnType> &seen, const std::vector<ReturnType> &types)
    {
      for (const ReturnType type : types)
        EXPECT_TRUE(seen.count(type)) << to_string(type) << " never occurred";
    }

    /**
     * The flow rule of the return that gave stress from trial: its plastic
     * strain lies in the cone of the gradients of the potentials active at
     * the returned point (g_a and the neighbouring shear potentials, and the
     * associated unit normals e_i of the cut-off planes).
     */
    void expect_flow_rule(const Vector3 &trial, const Vector3 &stress, const ReturnType type) const
    {
      SCOPED_TRACE(to_string(type));
      const Vector3 g_a = potential_gradient(n_psi, 0, 2);
      const Vector3 g_b = potential_gradient(n_psi, 1, 2);
      const Vector3 g_c = potential_gradient(n_psi, 0, 1);
      switch (type)
        {
        case ReturnType::elastic:
          expect_equal(stress, trial, 0.0);
          break;
        case ReturnType::main_plane:
          expect_flow_along(trial, stress, {g_a});
          break;
        case ReturnType::compression_edge:
          EXPECT_NEAR(stress[0], stress[1], 1e-8);
          expect_flow_along(trial, stress, {g_a, g_b});
          break;
        case ReturnType::extension_edge:
          EXPECT_NEAR(stress[1], stress[2], 1e-8);
          expect_flow_along(trial, stress, {g_a, g_c});
          break;
        case ReturnType::apex:
          expect_equal(stress, {{model->apex_stress(), model->apex_stress(), model->apex_stress()}}, 1e-9);
          break;
        case ReturnType::tension_plane:
          expect_flow_along(trial, stress, {unit_vector(0)});
          break;
        case ReturnType::tension_edge:
          expect_flow_along(trial, stress, {unit_vector(0), unit_vector(1)});
          break;
        case ReturnType::tension_corner:
          expect_flow_along(trial, stress, {unit_vector(0), unit_vector(1), unit_vector(2)});
          break;
        case ReturnType::shear_tension_edge:
          expect_flow_along(trial, stress, {g_a, unit_vector(0)});
          break;
        case ReturnType::shear_tension_extension_corner:
          expect_flow_along(trial, stress, {g_a, g_c, unit_vector(0)});
          break;
        case ReturnType::shear_tension_compression_corner:
          {
            // Four generators in three dimensions: some three of them must do.
            const std::vector<Vector3> all = {g_a, g_b, unit_vector(0), unit_vector(1)};
            const Vector3 plastic_strain = model->strain_from_stress(minus(trial, stress));
            bool found = false;
            for (unsigned int skip = 0; skip < 4 && !found; ++skip)
              {
                std::vector<Vector3> three;
                for (unsigned int k = 0; k < 4; ++k)
                  if (k != skip)
                    three.push_back(all[k]);
                std::vector<double> coefficients;
                const double residual = least_squares_residual(three, plastic_strain, coefficients);
                found = residual <= 1e-9 * norm(plastic_strain) &&
                        *std::min_element(coefficients.begin(), coefficients.end()) >=
                            -1e-9 * norm(plastic_strain);
              }
            EXPECT_TRUE(found);
            break;
          }
        }
    }

    /**
     * The consistency condition of the return that gave stress: a plastic
     * stress lies ON every plane of the feature its type names (the main plane
     * f_a = N_phi s_1 - s_3 - 2 c sqrt(N_phi) and, on the edges, f_b
     * (s_2 major) or f_c (s_2 minor), at the apex all six orderings, and the
     * cut-off planes s_i - T), not merely inside. An elastic trial is left
     * unchanged, which expect_flow_rule() checks exactly.
     *
     * Tolerance: each returned principal stress is a few operations on values
     * of at most the scale S = |s_1| + |s_2| + |s_3| + 2 c sqrt(N_phi) of the
     * trial, so it carries an error of a few ulp of S; a plane value
     * multiplies one of them by N_phi (< 6 for phi <= 45 degrees), which gives
     * some 1e-15 S (at most 9e-16 S measured over these samples). 1e-13 S
     * leaves a margin of a hundred and is still some 1e7 times below the
     * error of a return stopped 1e-6 (relative) short of the surface.
     */
    void expect_on_active_planes(const Vector3 &trial, const Vector3 &stress, const ReturnType type) const
    {
      SCOPED_TRACE(to_string(type));
      std::vector<std::pair<unsigned int, unsigned int>> shear_planes;
      std::vector<unsigned int> cutoff_planes;
      switch (type)
        {
        case ReturnType::elastic:
          return;
        case ReturnType::main_plane:
          shear_planes = {{0, 2}};
          break;
        case ReturnType::compression_edge:
          shear_planes = {{0, 2}, {1, 2}};
          break;
        case ReturnType::extension_edge:
          shear_planes = {{0, 2}, {0, 1}};
          break;
        case ReturnType::apex:
          shear_planes = {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
          break;
        case ReturnType::tension_plane:
          cutoff_planes = {0};
          break;
        case ReturnType::tension_edge:
          cutoff_planes = {0, 1};
          break;
        case ReturnType::tension_corner:
          cutoff_planes = {0, 1, 2};
          break;
        case ReturnType::shear_tension_edge:
          shear_planes = {{0, 2}};
          cutoff_planes = {0};
          break;
        case ReturnType::shear_tension_compression_corner:
          shear_planes = {{0, 2}, {1, 2}};
          cutoff_planes = {0, 1};
          break;
        case ReturnType::shear_tension_extension_corner:
          shear_planes = {{0, 2}, {0, 1}};
          cutoff_planes = {0};
          break;
        }
      const double scale = std::abs(trial[0]) + std::abs(trial[1]) + std::abs(trial[2]) + cohesion_term;
      const double tolerance = 1e-13 * scale;
      for (const auto &[major, minor] : shear_planes)
        // The yield plane of this ordering has the gradient of the potential with N_phi for N_psi.
        EXPECT_NEAR(dot(potential_gradient(n_phi, major, minor), stress) - cohesion_term, 0.0, tolerance)
            << "shear plane (" << major << ", " << minor << ")";
      for (const unsigned int i : cutoff_planes)
        EXPECT_NEAR(stress[i] - model->tension_cutoff(), 0.0, tolerance) << "cut-off plane " << i;
    }

    /** The reference soil (non-associated) and the same with associated flow. */
    static std::vector<MohrCoulombParameters> both_flow_rules()
    {
      return {reference_soil(), soil_with_angles(45.0, 45.0)};
    }

    Vector3 closest_point(const Vector3 &trial) const
    {
      const oracles::ClosestPointProblem problem = {model->lame_lambda(), model->shear_modulus(), n_phi,
                                                    cohesion_term, model->tension_cutoff()};
      return oracles::closest_admissible_point(problem, trial, 1e-10);
    }

    MohrCoulombParameters p;
    std::unique_ptr<MohrCoulombReturn> model;
    double n_phi = 0.0;
    double n_psi = 0.0;
    double cohesion_term = 0.0;
  };

  // Oracles: the construction, and Dykstra's projection for associated flow
  // (as in every constructed case below). A point on the main plane, away
  // from the edges, plus a positive multiple of the main-plane corrector D g_a
  // must return to that point; the plastic strain is then parallel to
  // g_a = (N_psi, 0, -1).
  TEST_F(ReturnMappingTest, MainPlane)
  {
    for (const MohrCoulombParameters &parameters : both_flow_rules())
      {
        set_up(parameters);
        const Vector3 on_surface = {{(-100.0e3 + cohesion_term) / n_phi, -50.0e3, -100.0e3}};
        ASSERT_NEAR(model->yield_function(on_surface), 0.0, 1e-9);
        const Vector3 g_a = potential_gradient(n_psi, 0, 2);
        const Vector3 trial = expect_return_to(on_surface, {{1.0e-3, g_a}}, ReturnType::main_plane);
        expect_flow_along(trial, on_surface, {g_a});
      }
  }

  // Oracle: construction on the two edges, triaxial compression
  // (sigma_1 = sigma_2) and extension (sigma_2 = sigma_3): a point of the
  // edge plus positive multiples of the correctors of the two planes meeting
  // there must return to that point, with the plastic strain in their cone.
  TEST_F(ReturnMappingTest, Edges)
  {
    for (const MohrCoulombParameters &parameters : both_flow_rules())
      {
        set_up(parameters);
        const double t = 20.0e3;
        const double apex = model->apex_stress();
        const Vector3 g_a = potential_gradient(n_psi, 0, 2);
        const struct
        {
          ReturnType type;
          Vector3 on_edge;
          Vector3 second_gradient;
        } edges[2] = {{ReturnType::compression_edge,
                       {{apex - t, apex - t, apex - n_phi * t}},
                       potential_gradient(n_psi, 1, 2)},
                      {ReturnType::extension_edge,
                       {{apex - t, apex - n_phi * t, apex - n_phi * t}},
                       potential_gradient(n_psi, 0, 1)}};
        for (const auto &edge : edges)
          {
            ASSERT_NEAR(model->yield_function(edge.on_edge), 0.0, 1e-9);
            const Vector3 trial =
                expect_return_to(edge.on_edge, {{2.0e-3, g_a}, {1.0e-3, edge.second_gradient}}, edge.type);
            expect_flow_along(trial, edge.on_edge, {g_a, edge.second_gradient});
          }
      }
  }

  // Oracle: construction at the apex: the apex plus a positive combination of
  // the correctors of all six planes, weighted towards a sorted trial.
  TEST_F(ReturnMappingTest, Apex)
  {
    for (const MohrCoulombParameters &parameters : both_flow_rules())
      {
        set_up(parameters);
        const Vector3 apex = {{model->apex_stress(), model->apex_stress(), model->apex_stress()}};
        PlasticFlow flow;
        const double weights[3][3] = {{0.0, 3.0e-3, 4.0e-3}, {2.0e-3, 0.0, 3.0e-3}, {1.0e-3, 2.0e-3, 0.0}};
        Vector3 plastic_strain = {{0.0, 0.0, 0.0}};
        for (unsigned int major = 0; major < 3; ++major)
          for (unsigned int minor = 0; minor < 3; ++minor)
            if (major != minor)
              {
                flow.emplace_back(weights[major][minor], potential_gradient(n_psi, major, minor));
                plastic_strain = plus(plastic_strain, times(weights[major][minor], flow.back().second));
              }
        const Vector3 trial = expect_return_to(apex, flow, ReturnType::apex);
        // The plastic strain is the constructed combination of the six potential gradients.
        const Vector3 computed = model->strain_from_stress(minus(trial, apex));
        for (unsigned int i = 0; i < 3; ++i)
          EXPECT_NEAR(computed[i], plastic_strain[i], 1e-12);
      }
  }

  // Oracle: with associated flow the return is the closest admissible point in
  // the energy norm, found here by Dykstra's projections onto the six planes
  // of the unsorted cone (tests/materials/closest_point_projection.cc). Trial
  // stresses are drawn so that all four return types occur, each checked.
  TEST_F(ReturnMappingTest, AssociatedEqualsClosestPointProjection)
  {
    set_up(soil_with_angles(30.0, 30.0));
    const std::set<ReturnType> seen = for_random_trials(
        42, -150.0e3, 50.0e3, 400, [this](const Vector3 &trial, const Vector3 &stress, ReturnType) {
          // Dykstra stops when a sweep moves less than 1e-10 Pa; its linear
          // convergence leaves an error well below 1e-4 Pa on stresses of 1e5 Pa.
          expect_equal(stress, closest_point(trial), 1e-4);
        });
    expect_all_occurred(seen, {ReturnType::elastic, ReturnType::main_plane, ReturnType::compression_edge,
                               ReturnType::extension_edge, ReturnType::apex});
  }

  // Oracles: the flow rule and the consistency condition. For random trial
  // stresses with non-associated flow the plastic strain increment of every
  // return must lie in the cone of the potential gradients of the planes
  // active at the returned point, and the returned stress on each of those
  // planes (tolerance: see expect_on_active_planes); an elastic trial must
  // come back unchanged.
  TEST_F(ReturnMappingTest, NonAssociatedFlowFollowsPotentialGradients)
  {
    set_up(soil_with_angles(40.0, 10.0));
    const std::set<ReturnType> seen = for_random_trials(
        7, -150.0e3, 50.0e3, 400, [this](const Vector3 &trial, const Vector3 &stress, ReturnType type) {
          EXPECT_LE(static_cast<unsigned int>(type), 4u)
              << "a cut-off return without a cut-off below the apex";
          expect_flow_rule(trial, stress, type);
          expect_on_active_planes(trial, stress, type);
        });
    expect_all_occurred(seen, {ReturnType::elastic, ReturnType::main_plane, ReturnType::compression_edge,
                               ReturnType::extension_edge, ReturnType::apex});
  }

  // Oracle: with the cut-off below the apex (associated, so the closest
  // point is the answer) every cut-off feature is reached by a constructed
  // trial (the feature's point plus positive correctors of its planes) and
  // agrees with both the construction and Dykstra's projection.
  TEST_F(ReturnMappingTest, TensionCutOffFeatures)
  {
    MohrCoulombParameters parameters = soil_with_angles(30.0, 30.0);
    parameters.tension_cutoff = 0.3 * apex_stress(parameters);
    set_up(parameters);
    const double cutoff = model->tension_cutoff();
    const double minor_at_cutoff = n_phi * cutoff - cohesion_term;
    const Vector3 g_a = potential_gradient(n_psi, 0, 2);
    const Vector3 g_b = potential_gradient(n_psi, 1, 2);
    const Vector3 g_c = potential_gradient(n_psi, 0, 1);

    struct Case
    {
      ReturnType type;
      Vector3 target;
      PlasticFlow flow;
    };
    const std::vector<Case> cases = {
        {ReturnType::tension_plane, {{cutoff, -5.0e3, -10.0e3}}, {{1.0e-3, unit_vector(0)}}},
        {ReturnType::tension_edge,
         {{cutoff, cutoff, -5.0e3}},
         {{2.0e-3, unit_vector(0)}, {1.0e-3, unit_vector(1)}}},
        {ReturnType::tension_corner,
         {{cutoff, cutoff, cutoff}},
         {{3.0e-3, unit_vector(0)}, {2.0e-3, unit_vector(1)}, {1.0e-3, unit_vector(2)}}},
        {ReturnType::shear_tension_edge,
         {{cutoff, 0.5 * (cutoff + minor_at_cutoff), minor_at_cutoff}},
         {{1.0e-3, unit_vector(0)}, {1.0e-3, g_a}}},
        {ReturnType::shear_tension_compression_corner,
         {{cutoff, cutoff, minor_at_cutoff}},
         {{2.0e-3, unit_vector(0)}, {1.0e-3, unit_vector(1)}, {2.0e-3, g_a}, {1.0e-3, g_b}}},
        {ReturnType::shear_tension_extension_corner,
         {{cutoff, minor_at_cutoff, minor_at_cutoff}},
         {{1.0e-3, unit_vector(0)}, {2.0e-3, g_a}, {1.0e-3, g_c}}}};
    for (const Case &c : cases)
      {
        SCOPED_TRACE(to_string(c.type));
        expect_return_to(c.target, c.flow, c.type);
      }
  }

  // Oracle: Dykstra's projection, for random trials with the cut-off below
  // the apex (associated flow): every return, tension or shear, is the
  // closest admissible point.
  TEST_F(ReturnMappingTest, TensionCutOffEqualsClosestPointProjection)
  {
    MohrCoulombParameters parameters = soil_with_angles(30.0, 30.0);
    parameters.tension_cutoff = 0.3 * apex_stress(parameters);
    set_up(parameters);
    const std::set<ReturnType> seen = for_random_trials(
        3, -60.0e3, 60.0e3, 400, [this](const Vector3 &trial, const Vector3 &stress, ReturnType) {
          // Tolerance: see AssociatedEqualsClosestPointProjection.
          expect_equal(stress, closest_point(trial), 1e-4);
        });
    expect_all_occurred(seen,
                        {ReturnType::main_plane, ReturnType::tension_plane, ReturnType::shear_tension_edge});
  }

  // Oracle: symmetry. Trial stresses with two or three exactly equal
  // principal values, and the same perturbed by 1e-13 relative, must return
  // to admissible points that differ by no more than the perturbation's
  // effect (continuity of the closest-point map), and equal values stay equal.
  TEST_F(ReturnMappingTest, EqualPrincipalValues)
  {
    set_up(soil_with_angles(45.0, 15.0));
    const std::vector<Vector3> trials = {{{-10.0e3, -10.0e3, -120.0e3}}, {{-10.0e3, -120.0e3, -120.0e3}},
                                         {{30.0e3, 30.0e3, 30.0e3}},     {{-30.0e3, -30.0e3, -30.0e3}},
                                         {{20.0e3, 20.0e3, -5.0e3}},     {{20.0e3, -5.0e3, -5.0e3}}};
    for (const Vector3 &exact : trials)
      {
        Vector3 stress = exact;
        const ReturnType type = returned(stress);
        if (exact[0] == exact[1])
          {
            EXPECT_DOUBLE_EQ(stress[0], stress[1]) << to_string(type);
          }
        if (exact[1] == exact[2])
          {
            EXPECT_DOUBLE_EQ(stress[1], stress[2]) << to_string(type);
          }
        Vector3 perturbed = {{exact[0] * (1.0 + 1e-13), exact[1], exact[2] * (1.0 - 1e-13)}};
        std::sort(perturbed.begin(), perturbed.end(), std::greater<double>());
        returned(perturbed);
        // A perturbation of 1e-8 Pa moves the return by the same order.
        expect_equal(perturbed, stress, 1e-6);
      }
  }
  // Oracle: the exact yield function and cut-off. The inscribed-cone filter
  // may only accept stresses the exact surface accepts, and it must accept
  // some (else it is useless) but not all of the admissible ones (else it
  // would be the surface itself).
  TEST_F(ReturnMappingTest, InscribedConeFilterIsSufficient)
  {
    MohrCoulombParameters parameters = soil_with_angles(45.0, 15.0);
    parameters.tension_cutoff = 0.5 * apex_stress(parameters);
    set_up(parameters);
    std::mt19937 generator(11);
    std::uniform_real_distribution<double> component(-100.0e3, 20.0e3);
    unsigned int n_accepted = 0;
    unsigned int n_admissible = 0;
    for (unsigned int sample = 0; sample < 2000; ++sample)
      {
        Vector3 s = {{component(generator), component(generator), component(generator)}};
        std::sort(s.begin(), s.end(), std::greater<double>());
        const double mean = (s[0] + s[1] + s[2]) / 3.0;
        const double j2 = 0.5 * ((s[0] - mean) * (s[0] - mean) + (s[1] - mean) * (s[1] - mean) +
                                 (s[2] - mean) * (s[2] - mean));
        const bool admissible = model->yield_function(s) <= 0.0 && s[0] <= model->tension_cutoff();
        const bool accepted = model->is_inside_inscribed_cone(mean, j2, 0.0);
        if (accepted)
          {
            EXPECT_TRUE(admissible) << s[0] << ' ' << s[1] << ' ' << s[2];
          }
        n_accepted += accepted;
        n_admissible += admissible;
      }
    EXPECT_GT(n_accepted, 0u);
    EXPECT_LT(n_accepted, n_admissible);
  }

  // Oracles: the flow rule (expect_flow_rule) and the consistency condition
  // (expect_on_active_planes: on the shear and cut-off planes of the feature)
  // with non-associated shear and the cut-off below the apex, for random
  // trial stresses that reach every cut-off feature.
  TEST_F(ReturnMappingTest, NonAssociatedFlowWithTensionCutOff)
  {
    MohrCoulombParameters parameters = soil_with_angles(40.0, 10.0);
    parameters.tension_cutoff = 0.4 * apex_stress(parameters);
    set_up(parameters);
    const std::set<ReturnType> seen = for_random_trials(
        5, -60.0e3, 60.0e3, 2000, [this](const Vector3 &trial, const Vector3 &stress, ReturnType type) {
          EXPECT_NE(type, ReturnType::apex) << "the apex lies beyond the cut-off";
          expect_flow_rule(trial, stress, type);
          expect_on_active_planes(trial, stress, type);
        });
    expect_all_occurred(seen, {ReturnType::main_plane, ReturnType::tension_plane, ReturnType::tension_edge,
                               ReturnType::tension_corner, ReturnType::shear_tension_edge,
                               ReturnType::shear_tension_compression_corner,
                               ReturnType::shear_tension_extension_corner});
  }

} // namespace
