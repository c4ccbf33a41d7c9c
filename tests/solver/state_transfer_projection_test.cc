// The remesh's state transfer (solver/state_transfer.h) on two ranks: its
// accuracy, what the bounded, lumped projection keeps and what it gives up.
// Oracles: a constant field is a convex combination of itself, so it
// arrives exactly (to the fixed-point sums' rounding); a linear field, which
// the consistent L2 projection kept exactly, now arrives to first order (at
// the boundary a node's value is a mean of the points inside), within a
// bound of the gradient times the cell size; a smooth field's largest error
// falls as h (the boundary), the interior's faster; a rigid translation of
// the old mesh changes nothing (the fields live on the current
// configuration); the total mass is the old one to round-off; an
// undisturbed geostatic soil stays near rest after a remesh (within the
// first-order error at the boundary, where the L2 projection was exact).

#include "solver/explicit_dynamics.h"
#include "solver/state_transfer.h"
#include "tests/solver/solver_test_support.h"
#include "tests/solver/state_transfer_test_support.h"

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

  constexpr double radius = support::transfer_radius, height = support::transfer_height;
  using support::warped_rectangle;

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

TEST(StateTransferProjection, ConstantFieldsArriveExactly)
{
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
  warped_rectangle(old_mesh, 8, 8, 0.3);
  warped_rectangle(new_mesh, 11, 7, -0.25);
  const auto constant_state = [](const Point<2> &) { return linear_state(Point<2>(0.03, -0.04)); };
  ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
  old_engine.set_quadrature_point_states(constant_state);
  ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
  const StateTransferReport report = transfer_state(old_engine, old_mesh, new_engine, soil, MPI_COMM_WORLD);

  // Tolerance: each nodal sum rounds its contributions at 2^-53 of the
  // largest (a far cell's, 1e2 times a near-axis one's r dV here), so a
  // nodal value is the constant to ~1e-14 relative; 1e-9 Pa at 5e4 Pa is
  // 2e-14 relative, and the clipping to the old range makes most exact.
  EXPECT_LT(largest_stress_error(new_engine, constant_state), 1e-9);
  double plastic_error = 0.0;
  new_engine.for_each_quadrature_point([&](const Point<2> &x, const MaterialPointState &state) {
    const MaterialPointState expected = constant_state(x);
    plastic_error = std::max(
        {plastic_error, std::abs(state.equivalent_plastic_strain - expected.equivalent_plastic_strain),
         std::abs(state.plastic_volumetric_strain - expected.plastic_volumetric_strain)});
  });
  EXPECT_LT(Utilities::MPI::max(plastic_error, MPI_COMM_WORLD), 1e-15);
  // Both meshes fill the same rectangle exactly, so even the transferred mass is the old one.
  EXPECT_NEAR(report.projected_mass / report.old_mass, 1.0, 1e-12);
  EXPECT_EQ(report.points_pulled_inside, 0U);
  EXPECT_EQ(report.points_returned, 0U); // the elastic soil never yields
}

TEST(StateTransferProjection, LinearFieldsArriveToFirstOrder)
{
  // What the bounded transfer gives up: the consistent L2 projection kept a
  // linear field exactly (to 1e-6 Pa); the lumped one errs by up to about
  // the gradient times the distance from a node to the weighted centre of
  // its points, a fraction of a cell at the boundary.
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
  warped_rectangle(old_mesh, 8, 8, 0.3);
  warped_rectangle(new_mesh, 11, 7, -0.25);
  ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
  old_engine.set_quadrature_point_states(linear_state);
  ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
  transfer_state(old_engine, old_mesh, new_engine, soil, MPI_COMM_WORLD);

  // |grad sigma| of linear_state is 5.9e5 Pa/m (Frobenius), the old cells
  // 12.5 mm: the bound is that gradient times half a cell, 3.7e3 Pa.
  const double gradient = std::sqrt(3e5 * 3e5 + 1e5 * 1e5 + 1e5 * 1e5 + 4e5 * 4e5 + 2e5 * 2e5 + 2e5 * 2e5 +
                                    2.0 * (5e4 * 5e4 + 7e4 * 7e4));
  const double cell_size = radius / 8;
  const double error = largest_stress_error(new_engine, linear_state);
  std::cout << "linear field: largest error " << error << " Pa, bound " << 0.5 * gradient * cell_size << " Pa"
            << std::endl;
  EXPECT_LT(error, 0.5 * gradient * cell_size);
  // And it is not exact (the test would not notice a regression to the L2 projection otherwise).
  EXPECT_GT(error, 1e-3 * gradient * cell_size);
}

TEST(StateTransferProjection, SmoothFieldConvergesAtFirstOrder)
{
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  std::vector<double> errors, interior_errors;
  for (const unsigned int n : {8U, 16U, 32U})
    {
      parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
      warped_rectangle(old_mesh, n, n, 0.3);
      warped_rectangle(new_mesh, n + 3, n + 1, -0.25);
      ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
      old_engine.set_quadrature_point_states(smooth_state);
      ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
      transfer_state(old_engine, old_mesh, new_engine, soil, MPI_COMM_WORLD);
      errors.push_back(largest_stress_error(new_engine, smooth_state));
      // Away from the boundary, farther than two old cells.
      const double margin = 2.0 * radius / n;
      double interior = 0.0;
      new_engine.for_each_quadrature_point([&](const Point<2> &x, const MaterialPointState &state) {
        if (x[0] > margin && x[0] < radius - margin && x[1] < -margin && x[1] > -height + margin)
          interior = std::max(interior, stress_difference(state, smooth_state(x)));
      });
      interior_errors.push_back(Utilities::MPI::max(interior, MPI_COMM_WORLD));
    }
  // The largest error, at the boundary, falls as h (orders 0.87 and 0.98
  // measured): 0.8 to 1.3; a transfer that stopped converging would show ~0,
  // the L2 projection showed 2. The interior's falls faster, as h^1.5 on this
  // warped mesh (1.52 and 1.46 measured): above 1.
  for (unsigned int i = 1; i < errors.size(); ++i)
    {
      const double order = std::log2(errors[i - 1] / errors[i]);
      const double interior_order = std::log2(interior_errors[i - 1] / interior_errors[i]);
      std::cout << "h/" << (8U << i) << ": largest error " << errors[i] << " Pa (order " << order
                << "), interior " << interior_errors[i] << " Pa (order " << interior_order << ")"
                << std::endl;
      EXPECT_GT(order, 0.8) << "from " << errors[i - 1] << " to " << errors[i] << " Pa";
      EXPECT_LT(order, 1.3) << "from " << errors[i - 1] << " to " << errors[i] << " Pa";
      EXPECT_GT(interior_order, 1.0) << "from " << interior_errors[i - 1] << " to " << interior_errors[i]
                                     << " Pa";
    }
}

TEST(StateTransferProjection, TranslatedOldMeshIsFollowed)
{
  // Every node of the old mesh driven down at 1 m/s and held radially: a
  // rigid translation that leaves the stresses as they were, now at points
  // 1 mm lower. The new mesh, translated alike, must get what the same
  // transfer gives without any motion.
  const ExplicitDynamicsParameters parameters = support::undamped_parameters();
  const auto soil = support::elastic_soil();
  const auto transferred_stresses = [&](const double shift, const bool move_old_mesh) {
    parallel::distributed::Triangulation<2> old_mesh(MPI_COMM_WORLD), new_mesh(MPI_COMM_WORLD);
    warped_rectangle(old_mesh, 8, 8, 0.3);
    ExplicitDynamics<2> old_engine(old_mesh, parameters, soil);
    old_engine.set_quadrature_point_states(linear_state);
    if (move_old_mesh)
      {
        old_engine.prescribe_velocity([](const Point<2> &) { return true; }, 0, [](double) { return 0.0; });
        old_engine.prescribe_velocity([](const Point<2> &) { return true; }, 1, [](double) { return -1.0; });
        while (old_engine.time() < 1e-3)
          old_engine.advance(std::min(old_engine.stable_time_step(), 1e-3 - old_engine.time() + 1e-15));
        EXPECT_NEAR(old_engine.time(), shift, 1e-14);
      }
    warped_rectangle(new_mesh, 11, 7, -0.25);
    GridTools::shift(Tensor<1, 2>({0.0, -shift}), new_mesh);
    ExplicitDynamics<2> new_engine(new_mesh, parameters, soil);
    transfer_state(old_engine, old_mesh, new_engine, soil, MPI_COMM_WORLD);
    std::vector<SymmetricTensor<2, 3>> stresses;
    new_engine.for_each_quadrature_point(
        [&](const Point<2> &, const MaterialPointState &state) { stresses.push_back(state.stress); });
    return stresses;
  };
  const auto largest_difference = [](const std::vector<SymmetricTensor<2, 3>> &a,
                                     const std::vector<SymmetricTensor<2, 3>> &b) {
    double difference = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
      difference = std::max(difference, (a[i] - b[i]).norm());
    return Utilities::MPI::max(difference, MPI_COMM_WORLD);
  };
  const double shift = 1e-3;
  const auto at_rest = transferred_stresses(0.0, false);
  const auto translated = transferred_stresses(shift, true);
  ASSERT_EQ(at_rest.size(), translated.size());
  // Both transfers see the same configuration up to the translation's
  // round-off in the coordinates (1e-16 of 0.1 m), the fields differ by that
  // times their gradient: 1e-6 Pa is 1e6 times that.
  EXPECT_LT(largest_difference(translated, at_rest), 1e-6);
  // The test can tell: a transfer that ignored the displacement (the old
  // mesh at rest, the new one 1 mm lower) misses by the gradient times 1 mm,
  // ~4e2 Pa.
  EXPECT_GT(largest_difference(transferred_stresses(shift, false), at_rest), 1e2);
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
  const StateTransferReport report = transfer_state(old_engine, old_mesh, new_engine, soil, MPI_COMM_WORLD);

  EXPECT_GT(report.points_pulled_inside, 0U);
  // 0.5 mm on a 100 mm column: ~0.5 % more volume, which the correction removes.
  EXPECT_GT(report.projected_mass / report.old_mass - 1.0, 2e-3);
  EXPECT_NEAR(report.new_mass / report.old_mass, 1.0, 1e-14);
  EXPECT_NEAR(new_engine.total_mass() / old_engine.total_mass(), 1.0, 1e-14);
}

TEST(StateTransferProjection, UndisturbedGeostaticSoilStaysNearRest)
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
  const StateTransferReport report = transfer_state(old_engine, old_mesh, new_engine, soil, MPI_COMM_WORLD);
  // The geostatic stress is linear, which the consistent L2 projection kept
  // exactly (stored energy to 6e-10). The lumped transfer errs at the
  // boundary rows of nodes, whose values are means of the points below
  // (above) them: about rho g h / 4 of compression at the free surface,
  // less at the bottom. With h = H / 8 the stored energy drops by 1.4 %
  // (measured); 3 % allows for the warping, and the energy the transfer
  // removes is booked as remeshing energy, exactly.
  EXPECT_NEAR(report.new_stored_energy / report.old_stored_energy, 1.0, 3e-2);
  EXPECT_LT(report.new_stored_energy, report.old_stored_energy);
  EXPECT_NEAR(new_engine.energy_balance().remeshing_energy,
              report.new_stored_energy - report.old_stored_energy, 1e-12 * report.old_stored_energy);

  // What moves it: that boundary-row error, a load of order rho g h / 4 on
  // the outer rows (the L2 projection left only mean dilatation's
  // out-of-balance load of a linear stress, 3.2e-9 m after 2000 steps). Scale
  // of the settlement under the soil's own weight: rho g H^2 / E =
  // 8.8e-6 m; the error moves it by the order of h / (4 H) = 3 % of that
  // (measured 2.0e-7 m, 2.2 %): within 5 %. A transfer that lost the
  // geostatic stress (zero stress) would settle by the full scale.
  const double settlement_scale = support::density * 9.81 * height * height / support::youngs_modulus;
  double largest_displacement = 0.0;
  for (unsigned int step = 0; step < 2000; ++step)
    new_engine.advance();
  for (const Point<2> &probe : {Point<2>(0.0, 0.0), Point<2>(0.05, 0.0), Point<2>(0.1, 0.0),
                                Point<2>(0.0, -0.05), Point<2>(0.05, -0.05)})
    largest_displacement = std::max(largest_displacement, new_engine.displacement_at(probe).norm());
  std::cout << "largest displacement " << largest_displacement << " m, "
            << largest_displacement / settlement_scale << " of the settlement scale" << std::endl;
  EXPECT_LT(largest_displacement, 5e-2 * settlement_scale);
  EXPECT_LT(std::abs(new_engine.energy_balance().residual()), 1e-6 * report.old_stored_energy);
}
