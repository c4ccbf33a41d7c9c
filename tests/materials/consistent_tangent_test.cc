// The consistent elastoplastic tangent against central finite differences of
// the stress update, for every return type, on both the axisymmetric and
// the 3D path.

#include "material_test_support.h"
#include "materials/material_point_state.h"
#include "materials/mohr_coulomb.h"
#include "materials/mohr_coulomb_parameters.h"
#include "materials/mohr_coulomb_return.h"

#include <array>
#include <cmath>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace penetrator::materials;
  using dealii::SymmetricTensor;
  using dealii::Tensor;
  using namespace penetrator::materials::test_support;

  /** A trial stress for the given principal point plus plastic strains (multiplier, direction). */
  struct TrialCase
  {
    ReturnType expected;
    Vector3 point;
    PlasticFlow flow;
  };

  /**
   * Checks, for the trial stress Q diag(principal) Q^T, that the update
   * takes the expected return and that its tangent equals central
   * differences of the updated stress in each strain component.
   */
  void check_tangent(const MohrCoulomb &soil, const Vector3 &principal, const Tensor<2, 3> &q,
                     const ReturnType expected)
  {
    SymmetricTensor<2, 3> diagonal;
    for (unsigned int i = 0; i < 3; ++i)
      diagonal[i][i] = principal[i];
    MaterialPointState start;
    start.stress = dealii::symmetrize(Tensor<2, 3>(q * Tensor<2, 3>(diagonal) * dealii::transpose(q)));

    MaterialPointState state = start;
    SymmetricTensor<4, 3> tangent;
    const StressUpdateResult result = soil.update(Tensor<2, 3>(), state, tangent);
    EXPECT_EQ(result.return_type, expected) << to_string(result.return_type);

    // Strain steps of 1e-6 move the trial stress by ~20 Pa, less than its
    // distance to the next return region (>= 1e3 Pa here), so the map is
    // smooth over the stencil and central differences are second-order
    // accurate. The 3D eigensolver's errors of ~1e-10 relative (1e-5 Pa)
    // become ~10 Pa after division by the step, below the tolerance 1e-6 E
    // = 20 Pa; smaller steps drown in that noise.
    const double step = 1.0e-6;
    const double tolerance = 1e-6 * soil.parameters().youngs_modulus;
    double largest_plastic_change = 0.0;
    for (unsigned int m = 0; m < 3; ++m)
      for (unsigned int n = m; n < 3; ++n)
        {
          Tensor<2, 3> h;
          h[m][n] += 0.5 * step;
          h[n][m] += 0.5 * step;
          MaterialPointState plus = start;
          MaterialPointState minus = start;
          soil.update(h, plus);
          soil.update(-h, minus);
          const SymmetricTensor<2, 3> difference = (plus.stress - minus.stress) / (2.0 * step);
          const SymmetricTensor<2, 3> predicted = tangent * dealii::symmetrize(h) / step;
          const SymmetricTensor<2, 3> elastic = soil.elastic_stress(dealii::symmetrize(h)) / step;
          for (unsigned int k = 0; k < 3; ++k)
            for (unsigned int l = k; l < 3; ++l)
              {
                EXPECT_NEAR(predicted[k][l], difference[k][l], tolerance)
                    << "d sigma_" << k << l << " / d eps_" << m << n;
                largest_plastic_change =
                    std::max(largest_plastic_change, std::abs(difference[k][l] - elastic[k][l]));
              }
        }
    // A plastic return must differ from the elastic stiffness, or the test would not test it.
    if (expected != ReturnType::elastic)
      {
        EXPECT_GT(largest_plastic_change, 1e-2 * soil.parameters().youngs_modulus);
      }
  }

  // Oracle: central finite differences of MohrCoulomb::update(). Trial
  // stresses are built as in the return-mapping tests (a point of the
  // feature plus positive plastic correctors), then turned by an oblique
  // rotation (3D path) or one about the hoop axis (axisymmetric path).
  TEST(ConsistentTangent, EqualsFiniteDifferencesForEveryReturn)
  {
    for (const bool with_cutoff : {false, true})
      {
        MohrCoulombParameters p = soil_with_angles(40.0, 10.0);
        if (with_cutoff)
          p.tension_cutoff = 0.3 * apex_stress(p);
        const MohrCoulomb soil(p);
        const MohrCoulombReturn &principal_return = soil.principal_return();
        const double n_phi = flow_number(p.friction_angle);
        const double n_psi = flow_number(p.dilatancy_angle);
        const double cohesion_term = 2.0 * p.cohesion * std::sqrt(n_phi);
        const double apex = principal_return.apex_stress();
        const double cutoff = principal_return.tension_cutoff();
        const double minor_at_cutoff = n_phi * cutoff - cohesion_term;
        const Vector3 g_a = potential_gradient(n_psi, 0, 2);
        const Vector3 g_b = potential_gradient(n_psi, 1, 2);
        const Vector3 g_c = potential_gradient(n_psi, 0, 1);

        std::vector<TrialCase> cases = {{ReturnType::elastic, {{-20.0e3, -30.0e3, -45.0e3}}, {}},
                                        {ReturnType::main_plane,
                                         {{(-100.0e3 + cohesion_term) / n_phi, -50.0e3, -100.0e3}},
                                         {{1.0e-3, g_a}}},
                                        {ReturnType::compression_edge,
                                         {{apex - 20.0e3, apex - 20.0e3, apex - n_phi * 20.0e3}},
                                         {{2.0e-3, g_a}, {1.0e-3, g_b}}},
                                        {ReturnType::extension_edge,
                                         {{apex - 20.0e3, apex - n_phi * 20.0e3, apex - n_phi * 20.0e3}},
                                         {{2.0e-3, g_a}, {1.0e-3, g_c}}}};
        if (with_cutoff)
          {
            cases.push_back(
                {ReturnType::tension_plane, {{cutoff, -5.0e3, -10.0e3}}, {{1.0e-3, unit_vector(0)}}});
            cases.push_back({ReturnType::tension_edge,
                             {{cutoff, cutoff, -5.0e3}},
                             {{2.0e-3, unit_vector(0)}, {1.0e-3, unit_vector(1)}}});
            cases.push_back({ReturnType::shear_tension_edge,
                             {{cutoff, 0.5 * (cutoff + minor_at_cutoff), minor_at_cutoff}},
                             {{1.0e-3, unit_vector(0)}, {1.0e-3, g_a}}});
            cases.push_back({ReturnType::shear_tension_extension_corner,
                             {{cutoff, minor_at_cutoff, minor_at_cutoff}},
                             {{1.0e-3, unit_vector(0)}, {2.0e-3, g_a}, {1.0e-3, g_c}}});
          }
        else
          cases.push_back(
              {ReturnType::apex,
               {{apex, apex, apex}},
               {{3.0e-3, g_a}, {2.0e-3, g_b}, {1.0e-3, g_c}, {1.0e-3, potential_gradient(n_psi, 2, 0)}}});

        Tensor<1, 3> oblique;
        oblique[0] = 0.3;
        oblique[1] = -0.5;
        oblique[2] = 0.8;
        Tensor<1, 3> hoop_axis;
        hoop_axis[2] = 1.0;
        for (const TrialCase &c : cases)
          {
            const Vector3 trial = trial_from_flow(principal_return, c.point, c.flow);
            SCOPED_TRACE(std::string(to_string(c.expected)) + (with_cutoff ? " with cut-off" : ""));
            {
              SCOPED_TRACE("3D path");
              check_tangent(soil, trial, rotation(oblique, 0.6), c.expected);
            }
            {
              SCOPED_TRACE("axisymmetric path");
              check_tangent(soil, trial, rotation(hoop_axis, 0.6), c.expected);
            }
          }
      }
  }
} // namespace
