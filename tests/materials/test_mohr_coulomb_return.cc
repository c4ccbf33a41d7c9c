// The return mapping in principal stresses: every return type reached by a
// constructed trial stress, checked against the construction, against an
// independent closest-point projection (associated flow) and against the
// flow rule (non-associated flow).

#include "closest_point_projection.h"
#include "materials/mohr_coulomb_parameters.h"
#include "materials/mohr_coulomb_return.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <vector>

namespace
{
  using namespace penetrator::materials;
  using Vector3 = std::array<double, 3>;

  constexpr double degree = M_PI / 180.0;

  MohrCoulombParameters soil(const double friction_angle_deg, const double dilatancy_angle_deg)
  {
    MohrCoulombParameters p;
    p.youngs_modulus = 20.0e6;
    p.poissons_ratio = 0.3;
    p.cohesion = 8.0e3;
    p.friction_angle = friction_angle_deg * degree;
    p.dilatancy_angle = dilatancy_angle_deg * degree;
    return p;
  }

  double flow_number(const double angle)
  {
    return (1.0 + std::sin(angle)) / (1.0 - std::sin(angle));
  }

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

  /** Gradient of the plastic potential N_psi s_major - s_minor of one ordering. */
  Vector3 potential_gradient(const double n_psi, const unsigned int major, const unsigned int minor)
  {
    Vector3 g = {{0.0, 0.0, 0.0}};
    g[major] = n_psi;
    g[minor] = -1.0;
    return g;
  }

  Vector3 unit(const unsigned int i)
  {
    Vector3 e = {{0.0, 0.0, 0.0}};
    e[i] = 1.0;
    return e;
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

  // Oracle: the construction. A point on the main plane, away from the edges,
  // plus a positive multiple of the main-plane corrector D g_a must return to
  // that point; the plastic strain is then parallel to g_a = (N_psi, 0, -1).
  TEST_F(ReturnMappingTest, MainPlane)
  {
    set_up(soil(45.0, 15.0));
    const Vector3 on_surface = {{(-100.0e3 + cohesion_term) / n_phi, -50.0e3, -100.0e3}};
    ASSERT_NEAR(model->yield_function(on_surface), 0.0, 1e-9);
    const Vector3 g = potential_gradient(n_psi, 0, 2);
    const Vector3 trial = plus(on_surface, times(1.0e-3, corrector(g)));
    Vector3 stress = trial;
    EXPECT_EQ(returned(stress), ReturnType::main_plane);
    // Tolerance: round-off of stresses of 1e5 Pa.
    expect_equal(stress, on_surface, 1e-8);
    expect_flow_along(trial, stress, {g});
  }

  // Oracle: construction on the triaxial-compression edge sigma_1 = sigma_2:
  // a point of the edge plus positive multiples of the correctors of the two
  // planes meeting there; the plastic strain lies in their cone.
  TEST_F(ReturnMappingTest, CompressionEdge)
  {
    set_up(soil(45.0, 15.0));
    const double apex = model->apex_stress();
    const double t = 20.0e3;
    const Vector3 on_edge = {{apex - t, apex - t, apex - n_phi * t}};
    ASSERT_NEAR(model->yield_function(on_edge), 0.0, 1e-9);
    const Vector3 g_a = potential_gradient(n_psi, 0, 2);
    const Vector3 g_b = potential_gradient(n_psi, 1, 2);
    const Vector3 trial = plus(on_edge, plus(times(2.0e-3, corrector(g_a)), times(1.0e-3, corrector(g_b))));
    Vector3 stress = trial;
    EXPECT_EQ(returned(stress), ReturnType::compression_edge);
    expect_equal(stress, on_edge, 1e-8);
    expect_flow_along(trial, stress, {g_a, g_b});
  }

  // Oracle: construction on the triaxial-extension edge sigma_2 = sigma_3.
  TEST_F(ReturnMappingTest, ExtensionEdge)
  {
    set_up(soil(45.0, 15.0));
    const double apex = model->apex_stress();
    const double t = 20.0e3;
    const Vector3 on_edge = {{apex - t, apex - n_phi * t, apex - n_phi * t}};
    ASSERT_NEAR(model->yield_function(on_edge), 0.0, 1e-9);
    const Vector3 g_a = potential_gradient(n_psi, 0, 2);
    const Vector3 g_c = potential_gradient(n_psi, 0, 1);
    const Vector3 trial = plus(on_edge, plus(times(2.0e-3, corrector(g_a)), times(1.0e-3, corrector(g_c))));
    Vector3 stress = trial;
    EXPECT_EQ(returned(stress), ReturnType::extension_edge);
    expect_equal(stress, on_edge, 1e-8);
    expect_flow_along(trial, stress, {g_a, g_c});
  }

  // Oracle: construction at the apex: the apex plus a positive combination of
  // the correctors of all six planes, weighted towards a sorted trial.
  TEST_F(ReturnMappingTest, Apex)
  {
    set_up(soil(45.0, 15.0));
    const Vector3 apex = {{model->apex_stress(), model->apex_stress(), model->apex_stress()}};
    Vector3 trial = apex;
    Vector3 plastic_strain = {{0.0, 0.0, 0.0}};
    const double weights[3][3] = {{0.0, 3.0e-3, 4.0e-3}, {2.0e-3, 0.0, 3.0e-3}, {1.0e-3, 2.0e-3, 0.0}};
    for (unsigned int major = 0; major < 3; ++major)
      for (unsigned int minor = 0; minor < 3; ++minor)
        if (major != minor)
          {
            const Vector3 g = potential_gradient(n_psi, major, minor);
            plastic_strain = plus(plastic_strain, times(weights[major][minor], g));
          }
    trial = plus(trial, corrector(plastic_strain));
    Vector3 stress = trial;
    EXPECT_EQ(returned(stress), ReturnType::apex);
    expect_equal(stress, apex, 1e-8);
    // The plastic strain is the constructed combination of the six potential gradients.
    const Vector3 computed = model->strain_from_stress(minus(trial, stress));
    for (unsigned int i = 0; i < 3; ++i)
      EXPECT_NEAR(computed[i], plastic_strain[i], 1e-12);
  }

  // Oracle: with associated flow the return is the closest admissible point in
  // the energy norm, found here by Dykstra's projections onto the six planes
  // of the unsorted cone (tests/materials/closest_point_projection.cc). Trial
  // stresses are drawn so that all four return types occur, each checked.
  TEST_F(ReturnMappingTest, AssociatedEqualsClosestPointProjection)
  {
    set_up(soil(30.0, 30.0));
    std::mt19937 generator(42);
    std::uniform_real_distribution<double> component(-150.0e3, 50.0e3);
    std::array<unsigned int, 5> count = {{0, 0, 0, 0, 0}};
    for (unsigned int sample = 0; sample < 400; ++sample)
      {
        Vector3 trial = {{component(generator), component(generator), component(generator)}};
        std::sort(trial.begin(), trial.end(), std::greater<double>());
        Vector3 stress = trial;
        const ReturnType type = returned(stress);
        ASSERT_LE(static_cast<unsigned int>(type), 4u);
        ++count[static_cast<unsigned int>(type)];
        // Dykstra stops when a sweep moves less than 1e-10 Pa; its linear
        // convergence leaves an error well below 1e-4 Pa on stresses of 1e5 Pa.
        expect_equal(stress, closest_point(trial), 1e-4);
      }
    for (unsigned int type = 0; type < 5; ++type)
      EXPECT_GT(count[type], 0u) << to_string(static_cast<ReturnType>(type)) << " never occurred";
  }

  // Oracle: the flow rule. For random trial stresses with non-associated flow
  // the plastic strain increment of every return must lie in the cone of the
  // potential gradients of the planes active at the returned point.
  TEST_F(ReturnMappingTest, NonAssociatedFlowFollowsPotentialGradients)
  {
    set_up(soil(40.0, 10.0));
    std::mt19937 generator(7);
    std::uniform_real_distribution<double> component(-150.0e3, 50.0e3);
    std::array<unsigned int, 5> count = {{0, 0, 0, 0, 0}};
    for (unsigned int sample = 0; sample < 400; ++sample)
      {
        Vector3 trial = {{component(generator), component(generator), component(generator)}};
        std::sort(trial.begin(), trial.end(), std::greater<double>());
        Vector3 stress = trial;
        const ReturnType type = returned(stress);
        ++count[std::min(static_cast<unsigned int>(type), 4u)];
        const Vector3 g_a = potential_gradient(n_psi, 0, 2);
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
            expect_flow_along(trial, stress, {g_a, potential_gradient(n_psi, 1, 2)});
            break;
          case ReturnType::extension_edge:
            EXPECT_NEAR(stress[1], stress[2], 1e-8);
            expect_flow_along(trial, stress, {g_a, potential_gradient(n_psi, 0, 1)});
            break;
          case ReturnType::apex:
            expect_equal(stress, {{model->apex_stress(), model->apex_stress(), model->apex_stress()}}, 1e-9);
            break;
          default:
            ADD_FAILURE() << "tension return without a tension cut-off below the apex: " << to_string(type);
          }
      }
    for (unsigned int type = 0; type < 5; ++type)
      EXPECT_GT(count[type], 0u) << to_string(static_cast<ReturnType>(type)) << " never occurred";
  }

  // Oracle: with the cut-off below the apex (associated, so the closest
  // point is the answer) every cut-off feature is reached by a constructed
  // trial (the feature's point plus positive correctors of its planes) and
  // agrees with both the construction and Dykstra's projection.
  TEST_F(ReturnMappingTest, TensionCutOffFeatures)
  {
    MohrCoulombParameters parameters = soil(30.0, 30.0);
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
      std::vector<std::pair<double, Vector3>> flow;
    };
    const std::vector<Case> cases = {
        {ReturnType::tension_plane, {{cutoff, -5.0e3, -10.0e3}}, {{1.0e-3, unit(0)}}},
        {ReturnType::tension_edge, {{cutoff, cutoff, -5.0e3}}, {{2.0e-3, unit(0)}, {1.0e-3, unit(1)}}},
        {ReturnType::tension_corner,
         {{cutoff, cutoff, cutoff}},
         {{3.0e-3, unit(0)}, {2.0e-3, unit(1)}, {1.0e-3, unit(2)}}},
        {ReturnType::shear_tension_edge,
         {{cutoff, 0.5 * (cutoff + minor_at_cutoff), minor_at_cutoff}},
         {{1.0e-3, unit(0)}, {1.0e-3, g_a}}},
        {ReturnType::shear_tension_compression_corner,
         {{cutoff, cutoff, minor_at_cutoff}},
         {{2.0e-3, unit(0)}, {1.0e-3, unit(1)}, {2.0e-3, g_a}, {1.0e-3, g_b}}},
        {ReturnType::shear_tension_extension_corner,
         {{cutoff, minor_at_cutoff, minor_at_cutoff}},
         {{1.0e-3, unit(0)}, {2.0e-3, g_a}, {1.0e-3, g_c}}}};
    for (const Case &c : cases)
      {
        SCOPED_TRACE(to_string(c.type));
        Vector3 trial = c.target;
        for (const auto &[multiplier, gradient] : c.flow)
          trial = plus(trial, times(multiplier, corrector(gradient)));
        Vector3 stress = trial;
        EXPECT_EQ(returned(stress), c.type);
        expect_equal(stress, c.target, 1e-8);
        // Tolerance: see AssociatedEqualsClosestPointProjection.
        expect_equal(stress, closest_point(trial), 1e-4);
      }
  }

  // Oracle: Dykstra's projection, for random trials with the cut-off below
  // the apex (associated flow): every return, tension or shear, is the
  // closest admissible point.
  TEST_F(ReturnMappingTest, TensionCutOffEqualsClosestPointProjection)
  {
    MohrCoulombParameters parameters = soil(30.0, 30.0);
    parameters.tension_cutoff = 0.3 * apex_stress(parameters);
    set_up(parameters);
    std::mt19937 generator(3);
    std::uniform_real_distribution<double> component(-60.0e3, 60.0e3);
    for (unsigned int sample = 0; sample < 400; ++sample)
      {
        Vector3 trial = {{component(generator), component(generator), component(generator)}};
        std::sort(trial.begin(), trial.end(), std::greater<double>());
        Vector3 stress = trial;
        const ReturnType type = returned(stress);
        SCOPED_TRACE(to_string(type));
        expect_equal(stress, closest_point(trial), 1e-4);
      }
  }

  // Oracle: symmetry. Trial stresses with two or three exactly equal
  // principal values, and the same perturbed by 1e-13 relative, must return
  // to admissible points that differ by no more than the perturbation's
  // effect (continuity of the closest-point map), and equal values stay equal.
  TEST_F(ReturnMappingTest, EqualPrincipalValues)
  {
    set_up(soil(45.0, 15.0));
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
    MohrCoulombParameters parameters = soil(45.0, 15.0);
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

  // Oracle: the flow rule with non-associated shear and the cut-off below the
  // apex. Each return's plastic strain increment must lie in the cone of the
  // gradients of the potentials active at the returned point: g_a and the
  // neighbouring shear potentials, and the unit normals e_i of the cut-off
  // planes (associated).
  TEST_F(ReturnMappingTest, NonAssociatedFlowWithTensionCutOff)
  {
    MohrCoulombParameters parameters = soil(40.0, 10.0);
    parameters.tension_cutoff = 0.4 * apex_stress(parameters);
    set_up(parameters);
    const Vector3 g_a = potential_gradient(n_psi, 0, 2);
    const Vector3 g_b = potential_gradient(n_psi, 1, 2);
    const Vector3 g_c = potential_gradient(n_psi, 0, 1);
    std::mt19937 generator(5);
    std::uniform_real_distribution<double> component(-60.0e3, 60.0e3);
    std::set<ReturnType> seen;
    for (unsigned int sample = 0; sample < 2000; ++sample)
      {
        Vector3 trial = {{component(generator), component(generator), component(generator)}};
        std::sort(trial.begin(), trial.end(), std::greater<double>());
        Vector3 stress = trial;
        const ReturnType type = returned(stress);
        seen.insert(type);
        SCOPED_TRACE(to_string(type));
        switch (type)
          {
          case ReturnType::elastic:
            expect_equal(stress, trial, 0.0);
            break;
          case ReturnType::main_plane:
            expect_flow_along(trial, stress, {g_a});
            break;
          case ReturnType::compression_edge:
            expect_flow_along(trial, stress, {g_a, g_b});
            break;
          case ReturnType::extension_edge:
            expect_flow_along(trial, stress, {g_a, g_c});
            break;
          case ReturnType::tension_plane:
            expect_flow_along(trial, stress, {unit(0)});
            break;
          case ReturnType::tension_edge:
            expect_flow_along(trial, stress, {unit(0), unit(1)});
            break;
          case ReturnType::tension_corner:
            expect_flow_along(trial, stress, {unit(0), unit(1), unit(2)});
            break;
          case ReturnType::shear_tension_edge:
            expect_flow_along(trial, stress, {g_a, unit(0)});
            break;
          case ReturnType::shear_tension_extension_corner:
            expect_flow_along(trial, stress, {g_a, g_c, unit(0)});
            break;
          case ReturnType::shear_tension_compression_corner:
            {
              // Four generators in three dimensions: some three of them must do.
              const std::vector<Vector3> all = {g_a, g_b, unit(0), unit(1)};
              bool found = false;
              for (unsigned int skip = 0; skip < 4 && !found; ++skip)
                {
                  std::vector<Vector3> three;
                  for (unsigned int k = 0; k < 4; ++k)
                    if (k != skip)
                      three.push_back(all[k]);
                  std::vector<double> coefficients;
                  const Vector3 plastic_strain = model->strain_from_stress(minus(trial, stress));
                  const double residual = least_squares_residual(three, plastic_strain, coefficients);
                  found = residual <= 1e-9 * norm(plastic_strain) &&
                          *std::min_element(coefficients.begin(), coefficients.end()) >=
                              -1e-9 * norm(plastic_strain);
                }
              EXPECT_TRUE(found);
              break;
            }
          case ReturnType::apex:
            ADD_FAILURE() << "the apex lies beyond the cut-off";
          }
      }
    // Each cut-off feature must have been exercised by the sample.
    for (const ReturnType type :
         {ReturnType::tension_plane, ReturnType::tension_edge, ReturnType::tension_corner,
          ReturnType::shear_tension_edge, ReturnType::shear_tension_compression_corner,
          ReturnType::shear_tension_extension_corner, ReturnType::main_plane})
      EXPECT_TRUE(seen.count(type)) << to_string(type) << " never occurred";
  }
} // namespace
