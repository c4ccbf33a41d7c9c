// The remesh's state transfer (solver/state_transfer.h) on two ranks.
// Oracles: a linear field is in the Q1 space, so its L2 projection and
// evaluation return it exactly (to the conjugate-gradient tolerance); a
// smooth field's error falls as h^2 (Q1 projection); a rigid translation of
// the old mesh is followed exactly (the fields live on the current
// configuration); the total mass is the old one to round-off; an
// undisturbed geostatic soil stays at rest after a remesh.

#include "solver/explicit_dynamics.h"
#include "solver/state_transfer.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <gtest/gtest.h>
#include <vector>

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  namespace support = penetrator::solver::testing;
  using penetrator::materials::MaterialPointState;

  constexpr double radius = 0.1, height = 0.1;

  /**
   * [0, radius] x [-height, top] in nr x nz cells, the interior warped by a
   * smooth field of the given amplitude (in cell sizes) so that old and new
   * meshes do not share lines; the boundary stays straight.
   */
  void warped_rectangle(parallel::distributed::Triangulation<2> &mesh, const unsigned int nr,
                        const unsigned int nz, const double amplitude, const double top = 0.0)
  {
    GridGenerator::subdivided_hyper_rectangle(mesh, {nr, nz}, Point<2>(0.0, -height), Point<2>(radius, top),
                                              true);
    const double depth = height + top;
    GridTools::transform(
        [&](const Point<2> &p) {
          const double s = std::sin(M_PI * p[0] / radius), t = std::sin(M_PI * (top - p[1]) / depth);
          return Point<2>(p[0] + amplitude * radius / nr * s * t * std::cos(3.0 * p[1] / depth),
                          p[1] + amplitude * depth / nz * s * t * std::sin(4.0 * p[0] / radius));
        },
        mesh);
  }

  /// A stress, plastic strains and nothing else linear in (r, z), of the magnitudes of the reference case.
  MaterialPointState linear_state(const Point<2> &x)
  {
    MaterialPointState state;
    state.stress[0][0] = -2e4 + 3e5 * x[0] - 1e5 * x[1];
    state.stress[1][1] = -5e4 + 1e5 * x[0] + 4e5 * x[1];
    state.stress[2][2] = -3e4 - 2e5 * x[0] + 2e5 * x[1];
    state.stress[0][1] = 1e4 + 5e4 * x[0] - 7e4 * x[1];
    state.equivalent_plastic_strain = 0.02 + 0.3 * x[0] - 0.1 * x[1];
    state.plastic_volumetric_strain = -0.01 + 0.2 * x[0] + 0.05 * x[1];
    return state;
  }

  MaterialPointState smooth_state(const Point<2> &x)
  {
    MaterialPointState state;
    state.stress[1][1] = -5e4 * (1.0 + std::sin(2.0 * M_PI * x[0] / radius) * std::cos(M_PI * x[1] / height));
    return state;
  }

  double stress_difference(const MaterialPointState &a, const MaterialPointState &b)
  {
    return (a.stress - b.stress).norm();
  }

  /// Largest |sigma - expected(x)| over the new engine's points, all ranks.
  template <typename Expected>
  double largest_stress_error(const ExplicitDynamics<2> &engine, const Expected &expected)
  {
    double error = 0.0;
    engine.for_each_quadrature_point([&](const Point<2> &x, const MaterialPointState &state) {
      error = std::max(error, stress_difference(state, expected(x)));
    });
    return Utilities::MPI::max(error, MPI_COMM_WORLD);
  }
} // namespace

TEST(StateTransferProjection, LinearFieldsArriveExactly)
{
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
  warped_rectangle(old_mesh, 8, 8, 0.3);
  warped_rectangle(new_mesh, 11, 7, -0.25);
  ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
  old_engine.set_quadrature_point_states(linear_state);
  ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
  const StateTransferReport report = transfer_state(old_engine, old_mesh, new_engine, MPI_COMM_WORLD);

  // Tolerance: the CG solve stops at 1e-13 of the right-hand side, the
  // stresses are ~1e5 Pa, so 1e-6 Pa is far above round-off and 1e-11 of the field.
  EXPECT_LT(largest_stress_error(new_engine, linear_state), 1e-6);
  double plastic_error = 0.0;
  new_engine.for_each_quadrature_point([&](const Point<2> &x, const MaterialPointState &state) {
    const MaterialPointState expected = linear_state(x);
    plastic_error = std::max(
        {plastic_error, std::abs(state.equivalent_plastic_strain - expected.equivalent_plastic_strain),
         std::abs(state.plastic_volumetric_strain - expected.plastic_volumetric_strain)});
  });
  EXPECT_LT(Utilities::MPI::max(plastic_error, MPI_COMM_WORLD), 1e-12);
  // Both meshes fill the same rectangle exactly, so even the projected mass is the old one.
  EXPECT_NEAR(report.projected_mass / report.old_mass, 1.0, 1e-12);
  EXPECT_GT(report.largest_solver_iterations, 0U);
  EXPECT_EQ(report.points_pulled_inside, 0U);
}

TEST(StateTransferProjection, SmoothFieldConvergesAtSecondOrder)
{
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  std::vector<double> errors;
  for (const unsigned int n : {8U, 16U, 32U})
    {
      parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
      warped_rectangle(old_mesh, n, n, 0.3);
      warped_rectangle(new_mesh, n + 3, n + 1, -0.25);
      ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
      old_engine.set_quadrature_point_states(smooth_state);
      ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
      transfer_state(old_engine, old_mesh, new_engine, MPI_COMM_WORLD);
      errors.push_back(largest_stress_error(new_engine, smooth_state));
    }
  // Q1 projection and interpolation: error ~ h^2. Orders 1.7 to 2.3 leave
  // room for the pre-asymptotic coarsest mesh; a first-order transfer (cell
  // means, nearest point) would show ~1.
  for (unsigned int i = 1; i < errors.size(); ++i)
    {
      const double order = std::log2(errors[i - 1] / errors[i]);
      EXPECT_GT(order, 1.7) << "from " << errors[i - 1] << " to " << errors[i] << " Pa";
      EXPECT_LT(order, 2.3) << "from " << errors[i - 1] << " to " << errors[i] << " Pa";
    }
}

TEST(StateTransferProjection, TranslatedOldMeshIsFollowed)
{
  // Every node of the old mesh driven down at 1 m/s and held radially: a
  // rigid translation that leaves the stresses as they were, now at points
  // 1 mm lower.
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
  warped_rectangle(old_mesh, 8, 8, 0.3);
  ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
  old_engine.set_quadrature_point_states(linear_state);
  old_engine.prescribe_velocity([](const Point<2> &) { return true; }, 0, [](double) { return 0.0; });
  old_engine.prescribe_velocity([](const Point<2> &) { return true; }, 1, [](double) { return -1.0; });
  while (old_engine.time() < 1e-3)
    old_engine.advance(std::min(old_engine.stable_time_step(), 1e-3 - old_engine.time() + 1e-15));
  const double shift = old_engine.time() * 1.0;

  warped_rectangle(new_mesh, 11, 7, -0.25);
  GridTools::shift(Tensor<1, 2>({0.0, -shift}), new_mesh);
  ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
  transfer_state(old_engine, old_mesh, new_engine, MPI_COMM_WORLD);
  const auto translated = [&](const Point<2> &y) { return linear_state(y + Tensor<1, 2>({0.0, shift})); };
  EXPECT_LT(largest_stress_error(new_engine, translated), 1e-6);
  // The test can tell: a transfer that ignored the displacement would miss by
  // the gradient times 1 mm, ~4e2 Pa, 1e8 times the tolerance.
  EXPECT_GT(largest_stress_error(new_engine, linear_state), 1e2);
}

TEST(StateTransferProjection, MassIsConservedWhereTheNewOutlineDiffers)
{
  // The new mesh's top bulges 0.5 mm above the old one: the projected
  // density fills a larger volume, part of it outside the old mesh.
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
  warped_rectangle(old_mesh, 8, 8, 0.3);
  warped_rectangle(new_mesh, 11, 7, -0.25, 5e-4);
  ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
  old_engine.set_quadrature_point_states(linear_state);
  ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
  const StateTransferReport report = transfer_state(old_engine, old_mesh, new_engine, MPI_COMM_WORLD);

  EXPECT_GT(report.points_pulled_inside, 0U);
  // 0.5 mm on a 100 mm column: ~0.5 % more volume, which the correction removes.
  EXPECT_GT(report.projected_mass / report.old_mass - 1.0, 2e-3);
  EXPECT_NEAR(report.new_mass / report.old_mass, 1.0, 1e-14);
  EXPECT_NEAR(new_engine.total_mass() / old_engine.total_mass(), 1.0, 1e-14);
}

TEST(StateTransferProjection, UndisturbedGeostaticSoilStaysAtRest)
{
  // The penetration runs' setting: gravity, mean dilatation, dashpots and
  // far-field springs at the bottom and the far side.
  ExplicitDynamicsParameters parameters = support::undamped_parameters();
  parameters.gravity = 9.81;
  parameters.mean_dilatation = true;
  parameters.absorbing_boundary_ids = {support::boundary::bottom, support::boundary::outer};
  parameters.far_field_stiffness_factor = 1.0;
  const auto soil = support::elastic_soil();
  parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
  warped_rectangle(old_mesh, 8, 8, 0.3);
  warped_rectangle(new_mesh, 11, 7, -0.25);
  ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
  old_engine.set_geostatic_stress(0.5);
  ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
  const StateTransferReport report = transfer_state(old_engine, old_mesh, new_engine, MPI_COMM_WORLD);
  // The geostatic stress is linear: transferred exactly. Its stored energy
  // changes only as another mesh's Gauss rule integrates the same quadratic
  // energy density (times r, on warped cells: not exactly): 6e-10 measured.
  EXPECT_NEAR(report.new_stored_energy / report.old_stored_energy, 1.0, 1e-8);
  EXPECT_NEAR(new_engine.energy_balance().remeshing_energy / report.old_stored_energy, 0.0, 1e-8);

  // What can still move it is mean dilatation's out-of-balance nodal load of
  // a linear stress, no longer held after a remesh (ExplicitDynamics::
  // start_from_carried_state): of order 0.05 of a node's weight near the
  // surface. Scale of the settlement under the soil's own weight:
  // rho g H^2 / E = 8.8e-6 m; the remeshed soil must stay within 1 % of it
  // (3.2e-9 m measured after 2000 steps, 4e-4 of the scale).
  const double settlement_scale = support::density * 9.81 * height * height / support::youngs_modulus;
  double largest_displacement = 0.0;
  for (unsigned int step = 0; step < 2000; ++step)
    new_engine.advance();
  for (const Point<2> &probe : {Point<2>(0.0, 0.0), Point<2>(0.05, 0.0), Point<2>(0.1, 0.0),
                                Point<2>(0.0, -0.05), Point<2>(0.05, -0.05)})
    largest_displacement = std::max(largest_displacement, new_engine.displacement_at(probe).norm());
  EXPECT_LT(largest_displacement, 1e-2 * settlement_scale);
  EXPECT_LT(std::abs(new_engine.energy_balance().residual()), 1e-6 * report.old_stored_energy);
}
