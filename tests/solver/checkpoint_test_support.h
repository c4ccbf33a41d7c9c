#pragma once

// The scenario of the checkpoint tests: every kind of state the engine
// carries from step to step is active. Plastic soil under gravity from a
// geostatic start, dashpots on the far boundaries, a penalty punch whose
// nodal forces depend on the positions and velocities (the shape of the
// contact callback), a drive on a ring of the surface, and a time step that
// changes from step to step with the deformation.

#include "materials/mohr_coulomb_parameters.h"
#include "solver/explicit_dynamics.h"
#include "tests/solver/solver_test_support.h"

#include <cmath>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace penetrator::solver::testing::checkpoint
{
  using dealii::Point;
  using dealii::Tensor;

  /// Half-width (radius in 2D) and depth of the soil block, m; cells per edge.
  constexpr double width = 0.4, depth = 0.4;
  constexpr double punch_radius = 0.1, punch_speed = 0.5, penalty_stiffness = 5e5, penalty_damping = 50.0;

  inline ExplicitDynamicsParameters parameters(const std::vector<dealii::types::boundary_id> &rollers,
                                               const std::vector<dealii::types::boundary_id> &absorbing)
  {
    ExplicitDynamicsParameters parameters;
    parameters.density = density;
    parameters.gravity = 9.81;
    parameters.roller_boundary_ids = rollers;
    parameters.absorbing_boundary_ids = absorbing;
    return parameters;
  }

  /// The reference regolith (c = 8 kPa, phi = 45 deg): the punch makes it yield.
  inline materials::MohrCoulombParameters soil()
  {
    return materials::MohrCoulombParameters();
  }

  /// Tractions, callback and drive: what a resumed engine gets installed again.
  template <int dim>
  void install_loads(ExplicitDynamics<dim> &engine)
  {
    engine.set_nodal_force_callback([](const double t, const std::vector<Point<dim>> &positions,
                                       const std::vector<Tensor<1, dim>> &velocities,
                                       std::vector<Tensor<1, dim>> &forces) {
      const double wall = -punch_speed * t;
      for (unsigned int n = 0; n < positions.size(); ++n)
        {
          double radius_squared = 0.0;
          for (unsigned int d = 0; d + 1 < dim; ++d)
            radius_squared += positions[n][d] * positions[n][d];
          const double penetration = positions[n][dim - 1] - wall;
          if (radius_squared < punch_radius * punch_radius && penetration > 0.0)
            forces[n][dim - 1] =
                -penalty_stiffness * penetration - penalty_damping * (velocities[n][dim - 1] + punch_speed);
        }
    });
    engine.prescribe_velocity(
        [](const Point<dim> &x) { return x[dim - 1] > -1e-9 && x[0] > 0.8 * width - 1e-9; }, dim - 1,
        [](const double t) { return -0.1 * std::sin(2000.0 * t); });
  }

  template <int dim>
  void start(ExplicitDynamics<dim> &engine)
  {
    engine.set_geostatic_stress(1.0 - std::sin(soil().friction_angle));
  }

  template <int dim>
  std::string saved(const ExplicitDynamics<dim> &engine)
  {
    std::ostringstream out;
    engine.save_state(out);
    return out.str();
  }

  /// Everything the engine shows of its state, in a fixed order.
  struct Observation
  {
    std::vector<double> values;
    std::string state;
  };

  /// Observes the engine at the nodes of the lattice with `cells` cells per edge of the block.
  template <int dim>
  Observation observe(const ExplicitDynamics<dim> &engine, const unsigned int cells)
  {
    Observation observation;
    std::vector<double> &values = observation.values;
    values.push_back(engine.time());
    values.push_back(engine.step_number());
    values.push_back(engine.stable_time_step());
    values.push_back(engine.drive_reaction());
    const EnergyBalance e = engine.energy_balance();
    for (const double value :
         {e.kinetic, e.initial_kinetic, e.internal_work, e.elastic_energy_change, e.plastic_dissipation,
          e.viscous_dissipation, e.absorbed, e.damping_work, e.boundary_spring_energy, e.gravity_work,
          e.held_load_work, e.support_work, e.external_work, e.step_change_energy, e.remeshing_energy})
      values.push_back(value);
    const unsigned int n_nodes =
        dim == 2 ? (cells + 1) * (cells + 1) : (cells + 1) * (cells + 1) * (cells + 1);
    for (unsigned int n = 0; n < n_nodes; ++n)
      {
        Point<dim> node;
        unsigned int index = n;
        for (unsigned int d = 0; d < dim; ++d, index /= cells + 1)
          node[d] =
              (d + 1 < dim ? width : depth) * (index % (cells + 1)) / cells - (d + 1 < dim ? 0.0 : depth);
        for (const Tensor<1, dim> &value : {engine.displacement_at(node), engine.velocity_at(node)})
          for (unsigned int d = 0; d < dim; ++d)
            values.push_back(value[d]);
      }
    engine.for_each_quadrature_point([&](const Point<dim> &x, const materials::MaterialPointState &state) {
      for (unsigned int d = 0; d < dim; ++d)
        values.push_back(x[d]);
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          values.push_back(state.stress[i][j]);
      values.push_back(state.equivalent_plastic_strain);
      values.push_back(state.plastic_volumetric_strain);
      values.push_back(state.yielded_in_step);
    });
    observation.state = saved(engine);
    return observation;
  }

  /// The oracle is the uninterrupted run: the same operations on the same numbers, so ==, not near.
  inline void expect_identical(const Observation &uninterrupted, const Observation &resumed)
  {
    ASSERT_EQ(uninterrupted.values.size(), resumed.values.size());
    unsigned int differences = 0;
    for (unsigned int k = 0; k < uninterrupted.values.size(); ++k)
      if (uninterrupted.values[k] != resumed.values[k] && ++differences <= 5)
        ADD_FAILURE() << "observed value " << k << ": " << uninterrupted.values[k] << " uninterrupted, "
                      << resumed.values[k] << " resumed";
    EXPECT_EQ(differences, 0U);
    EXPECT_TRUE(uninterrupted.state == resumed.state) << "the states saved after the last step differ";
  }

  /// That the checkpoint falls where every part of the state matters.
  template <int dim>
  void expect_all_state_active(const ExplicitDynamics<dim> &engine)
  {
    const EnergyBalance e = engine.energy_balance();
    EXPECT_GT(e.plastic_dissipation, 0.0);
    EXPECT_GT(e.absorbed, 0.0);
    EXPECT_NE(e.external_work, 0.0);
    EXPECT_NE(engine.drive_reaction(), 0.0);
  }
} // namespace penetrator::solver::testing::checkpoint
