#include "solver/explicit_dynamics_implementation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <limits>
#include <stdexcept>

// The engine set up on a mesh: the cells, their quadrature tables and
// masses, the nodes and the initial state (geostatic stress, velocities).
namespace penetrator::solver
{
  template <int dim>
  ExplicitDynamics<dim>::Implementation::Implementation(const Triangulation<dim, dim> &triangulation,
                                                        const ExplicitDynamicsParameters &parameters,
                                                        const materials::MohrCoulombParameters &soil)
      : triangulation(triangulation)
      , communicator(triangulation.get_communicator())
      , parameters(parameters)
      , material(soil)
      , p_wave_modulus(material.p_wave_modulus())
      , bulk_modulus(material.bulk_modulus())
      , shear_modulus(material.shear_modulus())
      , fe(FE_Q<dim>(1), dim)
      , dof_handler(triangulation)
  {
    parameters.validate();
    AssertThrow(!triangulation.has_hanging_nodes(),
                ExcMessage("The explicit engine needs a conforming mesh (no hanging nodes)"));
    dof_handler.distribute_dofs(fe);
    IndexSet active_dofs;
    DoFTools::extract_locally_active_dofs(dof_handler, active_dofs);
    partitioner = std::make_shared<Utilities::MPI::Partitioner>(dof_handler.locally_owned_dofs(), active_dofs,
                                                                communicator);
    n_owned_dofs = partitioner->locally_owned_size();
    for (DistributedVector *vector :
         {&reference_position, &displacement, &velocity, &internal_force, &external_force})
      vector->reinit(partitioner);
    for (std::vector<double> *vector : {&mass, &acceleration, &gravity_force, &support_force,
                                        &previous_internal_force, &previous_external_force, &held_load,
                                        &spring_force, &previous_spring_force, &previous_damping_force})
      vector->assign(n_owned_dofs, 0.0);
    constrained.assign(n_owned_dofs, 0);

    check_mesh();
    setup_cells();
    setup_nodes();
    setup_boundaries();
    assemble_internal_forces(0.0, false);
    assemble_external_forces();
    compute_accelerations_and_energies(0.0, false);
  }

  // Refuses, on every rank alike, a mesh the boundary conditions or the
  // axisymmetric formulation cannot apply to: a misspelt boundary id would
  // otherwise leave a boundary silently free, and a vertex at r < 0 would
  // give negative 2 pi r volumes and masses.
  template <int dim>
  void ExplicitDynamics<dim>::Implementation::check_mesh() const
  {
    const std::vector<types::boundary_id> mesh_ids = triangulation.get_boundary_ids();
    const auto check_ids = [&](const std::vector<types::boundary_id> &ids, const std::string &entry) {
      for (const types::boundary_id id : ids)
        if (std::find(mesh_ids.begin(), mesh_ids.end(), id) == mesh_ids.end())
          {
            std::string present;
            for (const types::boundary_id mesh_id : mesh_ids)
              present += (present.empty() ? "" : ", ") + std::to_string(mesh_id);
            throw std::invalid_argument("Boundary conditions/" + entry + ": boundary id " +
                                        std::to_string(id) +
                                        " does not occur in the mesh (its boundary ids are " + present + ")");
          }
    };
    check_ids(parameters.fixed_boundary_ids, "Fixed boundary ids");
    check_ids(parameters.roller_boundary_ids, "Roller boundary ids");
    check_ids(parameters.absorbing_boundary_ids, "Absorbing boundary ids");

    if (axisymmetric)
      {
        double smallest_radius = std::numeric_limits<double>::infinity(), extent = 0.0;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              {
                smallest_radius = std::min(smallest_radius, cell->vertex(v)[0]);
                extent = std::max(extent, cell->vertex(v).norm());
              }
        smallest_radius = Utilities::MPI::min(smallest_radius, communicator);
        extent = Utilities::MPI::max(extent, communicator);
        if (smallest_radius < -1e-10 * extent)
          throw std::invalid_argument(
              "the axisymmetric (r, z) mesh has a vertex at r = " + std::to_string(smallest_radius) +
              " m; the half-plane needs r >= 0 with the axis at r = 0");
      }
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::setup_cells()
  {
    std::vector<types::global_dof_index> dofs(dofs_per_cell);
    bool invalid_cell_found = false;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          cell_active_index.push_back(cell->active_cell_index());
          double x[n_vertices][dim];
          for (unsigned int v = 0; v < n_vertices; ++v)
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int local =
                    partitioner->global_to_local(dofs[fe.component_to_system_index(d, v)]);
                cell_dofs.push_back(local);
                x[v][d] = cell->vertex(v)[d];
                reference_position.local_element(local) = x[v][d];
              }
          for (unsigned int q = 0; q < n_points; ++q)
            {
              double jacobian[dim][dim] = {}, inverse[dim][dim];
              Point<dim> position;
              for (unsigned int v = 0; v < n_vertices; ++v)
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    position[i] += tables.value[q][v] * x[v][i];
                    for (unsigned int j = 0; j < dim; ++j)
                      jacobian[i][j] += x[v][i] * tables.gradient[q][v][j];
                  }
              const double det = invert<dim>(jacobian, inverse);
              if (!(det > 0.0))
                invalid_cell_found = true;
              const double volume =
                  det * tables.weight * (axisymmetric ? 2.0 * numbers::PI * position[0] : 1.0);
              reference_volume.push_back(volume);
              point_position.push_back(position);
            }
        }
    // Thrown on every rank alike, so that no rank is left waiting in a
    // collective call.
    if (Utilities::MPI::max(invalid_cell_found ? 1 : 0, communicator) > 0)
      throw std::invalid_argument("the mesh has a cell with non-positive Jacobian determinant (inverted or "
                                  "degenerate; check the vertex order)");
    states.resize(reference_volume.size());
    viscous_pressure.assign(reference_volume.size(), 0.0);
    current_volume = reference_volume;

    const double largest_volume = Utilities::MPI::max(
        reference_volume.empty() ? 0.0 : *std::max_element(reference_volume.begin(), reference_volume.end()),
        communicator);
    force_scale = p_wave_modulus * std::pow(largest_volume, 2.0 / 3.0);
    internal_force_sum = std::make_unique<OrderIndependentSum>(partitioner, force_scale);
    reference_density.assign(reference_volume.size(), parameters.density);
    inertia_scale.assign(cell_active_index.size(), 1.0);
    reference_position.update_ghost_values();
    compute_lumped_mass();
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::compute_lumped_mass()
  {
    // Row-sum lumping of the consistent mass: positive on the axis too,
    // where nodal (Lobatto) quadrature would give zero in the axisymmetric case.
    // With set_inertial_density_floor() each cell's mass is scaled by its inertia_scale.
    double largest_point_mass = 0.0;
    for (unsigned int p = 0; p < reference_volume.size(); ++p)
      largest_point_mass =
          std::max(largest_point_mass, inertia_scale[p / n_points] * reference_density[p] * reference_volume[p]);
    OrderIndependentSum lumped_mass(partitioner, Utilities::MPI::max(largest_point_mass, communicator));
    for (unsigned int c = 0; c < cell_active_index.size(); ++c)
      for (unsigned int q = 0; q < n_points; ++q)
        for (unsigned int v = 0; v < n_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            lumped_mass.add(cell_dofs[(c * n_vertices + v) * dim + d],
                            inertia_scale[c] * reference_density[c * n_points + q] * tables.value[q][v] *
                                reference_volume[c * n_points + q]);
    lumped_mass.compress();
    lumped_mass.throw_if_lost("a lumped mass", communicator);
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      mass[i] = lumped_mass.value(i);
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::compute_gravity_force()
  {
    if (inertia_is_scaled())
      throw std::logic_error("compute_gravity_force: the masses carry an inertial density floor");
    // Gravity on the row-sum lumped mass is the consistent body force, so a
    // geostatic stress integrated with the same Gauss rule balances it exactly.
    for (const auto &dofs : node_dofs)
      gravity_force[dofs[dim - 1]] = -mass[dofs[dim - 1]] * parameters.gravity;
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::setup_nodes()
  {
    std::vector<char> seen(n_owned_dofs, 0);
    for (unsigned int c = 0; c < cell_active_index.size(); ++c)
      for (unsigned int v = 0; v < n_vertices; ++v)
        {
          const unsigned int first = cell_dofs[(c * n_vertices + v) * dim];
          if (first >= n_owned_dofs || seen[first])
            continue;
          seen[first] = 1;
          std::array<unsigned int, dim> dofs;
          for (unsigned int d = 0; d < dim; ++d)
            dofs[d] = cell_dofs[(c * n_vertices + v) * dim + d];
          node_dofs.push_back(dofs);
        }
    compute_gravity_force();
  }

  template <int dim>
  ExplicitDynamics<dim>::ExplicitDynamics(const Triangulation<dim, dim> &triangulation,
                                          const ExplicitDynamicsParameters &parameters,
                                          const materials::MohrCoulombParameters &soil)
      : impl(std::make_unique<Implementation>(triangulation, parameters, soil))
  {
  }

  template <int dim>
  void ExplicitDynamics<dim>::set_geostatic_stress(const double k0)
  {
    Implementation &m = *impl;
    if (m.steps > 0)
      throw std::logic_error("set_geostatic_stress() must come before the first step");
    if (!(k0 > 0.0 && k0 <= 1.0))
      throw std::invalid_argument("K0 = " + std::to_string(k0) + " is outside the allowed range (0, 1]");
    double top = -std::numeric_limits<double>::max();
    for (const auto &vertex : m.triangulation.get_vertices())
      top = std::max(top, vertex[dim - 1]);
    top = Utilities::MPI::max(top, m.communicator);

    const double unit_weight = m.parameters.density * m.parameters.gravity;
    auto geostatic = [&](const Point<dim> &p) {
      SymmetricTensor<2, 3> stress;
      const double vertical = -unit_weight * (top - p[dim - 1]);
      for (unsigned int d = 0; d < 3; ++d)
        stress[d][d] = k0 * vertical;
      stress[dim - 1][dim - 1] = vertical;
      return stress;
    };
    set_quadrature_point_states([&](const Point<dim> &x) {
      materials::MaterialPointState state;
      state.stress = geostatic(x);
      return state;
    });

    // The far soil beyond a dashpot boundary keeps carrying the initial stress.
    OrderIndependentSum support(m.partitioner, m.force_scale);
    for (const auto &point : m.collect_face_points(m.parameters.absorbing_boundary_ids))
      {
        const SymmetricTensor<2, 3> stress = geostatic(point.position);
        for (unsigned int v = 0; v < Implementation::n_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            support.add(point.dofs[v * dim + d],
                        point.shape_value[v] * stress[d][d] * point.normal[d] * point.area);
      }
    support.compress();
    support.throw_if_lost("a support force", m.communicator);
    for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
      m.support_force[i] = support.value(i);
    // With mean dilatation the forces see each cell's mean pressure, and the
    // geostatic stress, linear in a cell, is out of balance by a nodal load of
    // the order of the weight of the boundary rows of cells. Held constant, it
    // keeps the start at rest; its work is booked (EnergyBalance::held_load_work).
    if (m.parameters.mean_dilatation)
      for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
        m.held_load[i] = m.constrained[i]
                             ? 0.0
                             : m.internal_force.local_element(i) - m.gravity_force[i] - m.support_force[i];
    m.compute_accelerations_and_energies(0.0, false);
  }

  template <int dim>
  void ExplicitDynamics<dim>::set_quadrature_point_states(
      const std::function<materials::MaterialPointState(const Point<dim> &)> &state_at)
  {
    Implementation &m = *impl;
    if (m.steps > 0)
      throw std::logic_error("set_quadrature_point_states() must come before the first step");
    for (unsigned int p = 0; p < m.states.size(); ++p)
      m.states[p] = state_at(m.point_position[p]);
    m.assemble_internal_forces(0.0, false);
    m.compute_accelerations_and_energies(0.0, false);
  }

  template <int dim>
  void ExplicitDynamics<dim>::set_velocity(const VectorFunction &velocity)
  {
    Implementation &m = *impl;
    if (m.steps > 0)
      throw std::logic_error("set_velocity() must come before the first step");
    for (const auto &dofs : m.node_dofs)
      {
        Point<dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = m.reference_position.local_element(dofs[d]);
        const Tensor<1, dim> value = velocity(p);
        for (unsigned int d = 0; d < dim; ++d)
          m.velocity.local_element(dofs[d]) = m.constrained[dofs[d]] ? 0.0 : value[d];
      }
    m.velocity.update_ghost_values();
    m.compute_accelerations_and_energies(0.0, false);
    m.energy.initial_kinetic = m.energy.kinetic;
  }

  template ExplicitDynamics<2>::ExplicitDynamics(const Triangulation<2, 2> &,
                                                 const ExplicitDynamicsParameters &,
                                                 const materials::MohrCoulombParameters &);
  template void ExplicitDynamics<2>::set_geostatic_stress(double);
  template void ExplicitDynamics<2>::set_quadrature_point_states(
      const std::function<materials::MaterialPointState(const Point<2> &)> &);
  template void ExplicitDynamics<2>::set_velocity(const VectorFunction &);
  template void ExplicitDynamics<2>::Implementation::compute_lumped_mass();
  template void ExplicitDynamics<2>::Implementation::compute_gravity_force();
  template ExplicitDynamics<3>::ExplicitDynamics(const Triangulation<3, 3> &,
                                                 const ExplicitDynamicsParameters &,
                                                 const materials::MohrCoulombParameters &);
  template void ExplicitDynamics<3>::set_geostatic_stress(double);
  template void ExplicitDynamics<3>::set_quadrature_point_states(
      const std::function<materials::MaterialPointState(const Point<3> &)> &);
  template void ExplicitDynamics<3>::set_velocity(const VectorFunction &);
  template void ExplicitDynamics<3>::Implementation::compute_lumped_mass();
  template void ExplicitDynamics<3>::Implementation::compute_gravity_force();
} // namespace penetrator::solver
