// The full stress update: objective rotation, elastic trial, spectral
// decomposition and return, on the axisymmetric and the 3D path.

#include "material_test_support.h"
#include "materials/material_point_state.h"
#include "materials/mohr_coulomb.h"
#include "materials/objective_rotation.h"

#include <cmath>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace penetrator::materials;
  using namespace penetrator::materials::test_support;
  using dealii::SymmetricTensor;
  using dealii::Tensor;

  /** A general stress well inside the surface of the reference soil. */
  SymmetricTensor<2, 3> inner_stress()
  {
    SymmetricTensor<2, 3> s;
    s[0][0] = -40.0e3;
    s[1][1] = -60.0e3;
    s[2][2] = -45.0e3;
    s[0][1] = 5.0e3;
    s[0][2] = -3.0e3;
    s[1][2] = 2.0e3;
    return s;
  }

  void expect_near(const SymmetricTensor<2, 3> &a, const SymmetricTensor<2, 3> &b, const double tolerance)
  {
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        EXPECT_NEAR(a[i][j], b[i][j], tolerance) << "component " << i << j;
  }

  /** grad(Delta u) on the midpoint configuration of a rigid step: 2 tan(angle / 2) [axis]x, exactly skew. */
  Tensor<2, 3> rigid_step_gradient(const Tensor<1, 3> &axis, const double angle)
  {
    const double scale = 2.0 * std::tan(0.5 * angle);
    Tensor<2, 3> h;
    h[0][1] = -scale * axis[2];
    h[1][0] = scale * axis[2];
    h[0][2] = scale * axis[1];
    h[2][0] = -scale * axis[1];
    h[1][2] = -scale * axis[0];
    h[2][1] = scale * axis[0];
    return h;
  }

  // Oracle: objectivity. A rigid rotation in 60 steps about an oblique axis
  // leaves the invariants unchanged to round-off (1e-14 relative per step to
  // the invariant's scale) and ends at Q sigma Q^T, since the Hughes–Winget
  // rotation of the midpoint gradient of a rigid step is the step's rotation.
  TEST(MohrCoulombUpdate, RigidRotationKeepsInvariants)
  {
    const MohrCoulomb soil(reference_soil());
    Tensor<1, 3> axis;
    axis[0] = 1.0;
    axis[1] = 2.0;
    axis[2] = -0.5;
    axis /= axis.norm();
    MaterialPointState state;
    state.stress = inner_stress();
    const SymmetricTensor<2, 3> initial = state.stress;
    const unsigned int n_steps = 60;
    const double total_angle = 150.0 * degree;
    for (unsigned int step = 0; step < n_steps; ++step)
      EXPECT_EQ(soil.update(rigid_step_gradient(axis, total_angle / n_steps), state).return_type,
                ReturnType::elastic);
    const double scale = initial.norm();
    const double tolerance = 1e-14 * n_steps;
    EXPECT_NEAR(dealii::first_invariant(state.stress), dealii::first_invariant(initial), tolerance * scale);
    EXPECT_NEAR(dealii::second_invariant(state.stress), dealii::second_invariant(initial),
                tolerance * scale * scale);
    EXPECT_NEAR(dealii::third_invariant(state.stress), dealii::third_invariant(initial),
                tolerance * scale * scale * scale);
    expect_near(state.stress, rotated(initial, rotation(axis, total_angle)), tolerance * scale);
  }

  // Oracle: the same rigid rotation with each step's gradient computed from
  // F_old and F_new by midpoint_increment_gradient(): its symmetric part is
  // round-off (~1e-16), which the stiffness E = 2e7 Pa turns into ~1e-8 Pa per
  // step, hence the tolerance 1e-7 Pa per step.
  TEST(MohrCoulombUpdate, RigidRotationFromDeformationGradients)
  {
    const MohrCoulomb soil(reference_soil());
    Tensor<1, 3> axis;
    axis[0] = -0.2;
    axis[1] = 0.5;
    axis[2] = 1.0;
    axis /= axis.norm();
    MaterialPointState state;
    state.stress = inner_stress();
    const unsigned int n_steps = 60;
    const double total_angle = 150.0 * degree;
    for (unsigned int step = 0; step < n_steps; ++step)
      soil.update(midpoint_increment_gradient(rotation(axis, total_angle * step / n_steps),
                                              rotation(axis, total_angle * (step + 1) / n_steps)),
                  state);
    expect_near(state.stress, rotated(inner_stress(), rotation(axis, total_angle)), 1e-7 * n_steps);
  }

  // Oracle: exact arithmetic. The midpoint gradient of a 90-degree rotation
  // has entries 0 and +-2, the Hughes–Winget rotation is then a signed
  // permutation matrix, and the rotated stress must be the permuted
  // components bit for bit: about axis 2 (the axisymmetric path) and about
  // axis 0 (the 3D path).
  TEST(MohrCoulombUpdate, QuarterTurnPermutesComponentsExactly)
  {
    const MohrCoulomb soil(reference_soil());

    MaterialPointState planar;
    planar.stress = inner_stress();
    planar.stress[0][2] = 0.0;
    planar.stress[1][2] = 0.0;
    const SymmetricTensor<2, 3> before_planar = planar.stress;
    Tensor<2, 3> about_axis_2;
    about_axis_2[1][0] = 2.0;
    about_axis_2[0][1] = -2.0;
    soil.update(about_axis_2, planar);
    EXPECT_EQ(planar.stress[0][0], before_planar[1][1]);
    EXPECT_EQ(planar.stress[1][1], before_planar[0][0]);
    EXPECT_EQ(planar.stress[0][1], -before_planar[0][1]);
    EXPECT_EQ(planar.stress[2][2], before_planar[2][2]);
    EXPECT_EQ(planar.stress[0][2], 0.0);
    EXPECT_EQ(planar.stress[1][2], 0.0);

    MaterialPointState general;
    general.stress = inner_stress();
    const SymmetricTensor<2, 3> before = general.stress;
    Tensor<2, 3> about_axis_0;
    about_axis_0[2][1] = 2.0;
    about_axis_0[1][2] = -2.0;
    soil.update(about_axis_0, general);
    // R = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]: new_ij = R_ik R_jl old_kl.
    EXPECT_EQ(general.stress[0][0], before[0][0]);
    EXPECT_EQ(general.stress[1][1], before[2][2]);
    EXPECT_EQ(general.stress[2][2], before[1][1]);
    EXPECT_EQ(general.stress[0][1], -before[0][2]);
    EXPECT_EQ(general.stress[0][2], before[0][1]);
    EXPECT_EQ(general.stress[1][2], -before[1][2]);
  }

  // Oracle: the 90-degree construction above, reached from F_old = I and
  // F_new = Q: midpoint_increment_gradient() must give the gradient with
  // entries 0 and +-2 (to round-off) and its Hughes–Winget rotation Q.
  TEST(MohrCoulombUpdate, MidpointGradientOfRigidStepGivesItsRotation)
  {
    Tensor<1, 3> axis;
    axis[2] = 1.0;
    const Tensor<2, 3> q = rotation(axis, 90.0 * degree);
    const Tensor<2, 3> h = midpoint_increment_gradient(dealii::unit_symmetric_tensor<3>(), q);
    EXPECT_NEAR(h[1][0], 2.0, 1e-15);
    EXPECT_NEAR(h[0][1], -2.0, 1e-15);
    EXPECT_NEAR(h[0][0], 0.0, 1e-15);
    const Tensor<2, 3> r = hughes_winget_rotation(h);
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        EXPECT_NEAR(r[i][j], q[i][j], 1e-15);
  }

  // Oracle: the definitions h_x = (F_new - F_old) F_x^{-1} for x = start,
  // end and midpoint, evaluated directly for a general (stretching, shearing
  // and rotating) step; the conversions must agree to round-off (1e-14 on
  // gradients of order 0.1).
  TEST(MohrCoulombUpdate, GradientConversionsToMidpoint)
  {
    Tensor<2, 3> f_old;
    Tensor<2, 3> f_new;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        {
          f_old[i][j] = (i == j ? 1.0 : 0.0) + 0.05 * std::sin(1.0 + i + 3.0 * j);
          f_new[i][j] = f_old[i][j] + 0.08 * std::cos(2.0 * i - j);
        }
    const Tensor<2, 3> increment = f_new - f_old;
    const Tensor<2, 3> on_start = increment * dealii::invert(f_old);
    const Tensor<2, 3> on_end = increment * dealii::invert(f_new);
    const Tensor<2, 3> on_midpoint = midpoint_increment_gradient(f_old, f_new);
    EXPECT_LT((midpoint_gradient_from_start(on_start) - on_midpoint).norm(), 1e-14);
    EXPECT_LT((midpoint_gradient_from_end(on_end) - on_midpoint).norm(), 1e-14);
    EXPECT_GT((on_end - on_midpoint).norm(), 1e-3) << "the test needs configurations that differ";
  }

  /** Loads the state with vertical compression and lateral expansion until it yields; gives the increment. */
  Tensor<2, 3> load_to_failure(const MohrCoulomb &soil, const bool three_dimensional,
                               MaterialPointState &state)
  {
    state.stress = -20.0e3 * dealii::unit_symmetric_tensor<3>();
    Tensor<2, 3> h;
    h[1][1] = -1.0e-4;
    h[0][0] = 0.2e-4;
    h[2][2] = 0.3e-4;
    h[0][1] = 0.1e-4;
    if (three_dimensional)
      h[0][2] = 0.2e-4;
    for (unsigned int step = 0; step < 1000 && !state.yielded_in_step; ++step)
      soil.update(h, state);
    EXPECT_TRUE(state.yielded_in_step);
    return h;
  }

  // Oracle: Hooke's law. From a plastic state, a reversed increment is
  // elastic: the stress changes by exactly the elastic increment and the
  // plastic history stays as it was.
  TEST(MohrCoulombUpdate, UnloadingFromPlasticStateIsElastic)
  {
    const MohrCoulomb soil(reference_soil());
    for (const bool three_dimensional : {false, true})
      {
        SCOPED_TRACE(three_dimensional ? "3D" : "axisymmetric");
        MaterialPointState state;
        const Tensor<2, 3> loading = load_to_failure(soil, three_dimensional, state);
        const MaterialPointState plastic = state;
        const Tensor<2, 3> unloading = -0.5 * loading;
        const StressUpdateResult result = soil.update(unloading, state);
        EXPECT_EQ(result.return_type, ReturnType::elastic);
        EXPECT_FALSE(state.yielded_in_step);
        EXPECT_EQ(result.plastic_dissipation, 0.0);
        EXPECT_EQ(state.equivalent_plastic_strain, plastic.equivalent_plastic_strain);
        EXPECT_EQ(state.plastic_volumetric_strain, plastic.plastic_volumetric_strain);
        // Round-off of adding increments of 1e3 Pa to stresses of 1e5 Pa.
        const SymmetricTensor<2, 3> rotated_back = rotated(plastic.stress, hughes_winget_rotation(unloading));
        expect_near(state.stress, rotated_back + soil.elastic_stress(dealii::symmetrize(unloading)), 1e-9);
        EXPECT_LT(soil.yield_function(state.stress), 0.0);
      }
  }

  // Oracle: isotropy, as an independent implementation of the spectral step.
  // The same plastic history seen in a frame rotated about an oblique axis
  // mixes the hoop axis into the others and so runs on the 3D eigensolver;
  // rotated back it must equal the axisymmetric path's result. Tolerance:
  // the 3D eigenvectors carry errors of ~1e-12 relative on stresses of
  // 1e5 Pa, accumulated over the steps.
  TEST(MohrCoulombUpdate, AxisymmetricPathEqualsGeneralPath)
  {
    const MohrCoulomb soil(reference_soil());
    Tensor<1, 3> axis;
    axis[0] = 0.3;
    axis[1] = -0.4;
    axis[2] = 0.8;
    axis /= axis.norm();
    const Tensor<2, 3> q = rotation(axis, 0.7);

    MaterialPointState planar;
    planar.stress[0][0] = -15.0e3;
    planar.stress[1][1] = -30.0e3;
    planar.stress[2][2] = -15.0e3;
    MaterialPointState general = planar;
    general.stress = rotated(planar.stress, q);

    std::vector<ReturnType> types;
    for (unsigned int step = 0; step < 300; ++step)
      {
        Tensor<2, 3> h;
        h[1][1] = -1.0e-4;
        h[0][0] = 0.6e-4 * std::cos(0.05 * step);
        h[2][2] = 0.5e-4;
        h[0][1] = 0.4e-4 * std::sin(0.03 * step);
        h[1][0] = -0.2e-4;
        const StressUpdateResult planar_result = soil.update(h, planar);
        const StressUpdateResult general_result =
            soil.update(Tensor<2, 3>(q * h * dealii::transpose(q)), general);
        EXPECT_EQ(planar_result.return_type, general_result.return_type) << "step " << step;
        EXPECT_NEAR(planar_result.plastic_dissipation, general_result.plastic_dissipation,
                    1e-9 * std::abs(planar_result.plastic_dissipation) + 1e-12);
        types.push_back(planar_result.return_type);
      }
    expect_near(rotated(general.stress, dealii::transpose(q)), planar.stress, 1e-6);
    EXPECT_NEAR(general.equivalent_plastic_strain, planar.equivalent_plastic_strain,
                1e-9 * planar.equivalent_plastic_strain);
    EXPECT_NEAR(general.plastic_volumetric_strain, planar.plastic_volumetric_strain,
                1e-9 * std::abs(planar.plastic_volumetric_strain));
    EXPECT_GT(planar.equivalent_plastic_strain, 0.0) << "the history must be plastic to test the return";
    EXPECT_LE(soil.yield_function(planar.stress), 1e-6);
  }

  // Oracle: the yield criterion and the flow rule at the tensor level. After
  // every update of a plastic history the stress is admissible, the
  // dissipation is sigma : d_eps_p >= 0 and a dilatant soil (psi > 0) gains
  // plastic volume.
  TEST(MohrCoulombUpdate, PlasticUpdatesStayAdmissibleAndDissipate)
  {
    const MohrCoulomb soil(reference_soil());
    for (const bool three_dimensional : {false, true})
      {
        MaterialPointState state;
        load_to_failure(soil, three_dimensional, state);
        for (unsigned int step = 0; step < 100; ++step)
          {
            Tensor<2, 3> h;
            h[1][1] = -1.0e-4;
            h[0][0] = 0.3e-4 * std::sin(0.1 * step);
            h[0][1] = 0.5e-4;
            if (three_dimensional)
              h[1][2] = 0.3e-4 * std::cos(0.2 * step);
            const StressUpdateResult result = soil.update(h, state);
            EXPECT_LE(soil.yield_function(state.stress), 1e-6);
            EXPECT_GE(result.plastic_dissipation, 0.0);
          }
        EXPECT_GT(state.plastic_volumetric_strain, 0.0);
      }
  }

  // Oracle: symmetry. Stresses with exactly or nearly (1e-12 relative) equal
  // principal values on the 3D path, rotated so that no axis is principal,
  // must return to an admissible stress close to the return of the unrotated
  // (axisymmetric path) stress: a broken eigenvector basis would not.
  TEST(MohrCoulombUpdate, EqualPrincipalValuesOnBothPaths)
  {
    const MohrCoulomb soil(reference_soil());
    Tensor<1, 3> axis;
    axis[0] = 1.0;
    axis[1] = 1.0;
    axis[2] = 1.0;
    axis /= axis.norm();
    const Tensor<2, 3> q = rotation(axis, 0.4);
    const double diagonals[][3] = {{-10.0e3, -10.0e3, -120.0e3}, {-10.0e3, -120.0e3, -120.0e3},
                                   {30.0e3, 30.0e3, 30.0e3},     {-10.0e3, -10.0e3 * (1 + 1e-12), -120.0e3},
                                   {20.0e3, -5.0e3, -5.0e3},     {-90.0e3, -90.0e3, 1.0e3}};
    for (const auto &d : diagonals)
      {
        MaterialPointState planar;
        for (unsigned int i = 0; i < 3; ++i)
          planar.stress[i][i] = d[i];
        MaterialPointState general;
        general.stress = rotated(planar.stress, q);
        soil.return_to_yield_surface(planar);
        const StressUpdateResult result = soil.return_to_yield_surface(general);
        EXPECT_NE(result.return_type, ReturnType::elastic);
        EXPECT_LE(soil.yield_function(general.stress), 1e-6);
        expect_near(rotated(general.stress, dealii::transpose(q)), planar.stress, 1e-6);
      }
  }
} // namespace
