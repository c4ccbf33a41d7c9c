#include "solver/explicit_dynamics_implementation.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <limits>
#include <stdexcept>

// What acts on the soil from its boundaries: the rollers and fixed supports,
// the absorbing dashpots and far-field springs, tractions, prescribed
// velocities, and what they measure.
namespace penetrator::solver
{
  template <int dim>
  void ExplicitDynamics<dim>::Implementation::setup_boundaries()
  {
    const MappingQ<dim> mapping(1);
    const QGauss<dim - 1> face_quadrature(2);
    FEFaceValues<dim> face_values(mapping, fe, face_quadrature,
                                  update_values | update_JxW_values | update_normal_vectors |
                                      update_quadrature_points);
    std::vector<types::global_dof_index> dofs(dofs_per_cell);
    DistributedVector constraint_count(partitioner);
    const double rho = parameters.density;
    const double normal_impedance = std::sqrt(rho * p_wave_modulus);
    std::vector<OrderIndependentSum> damping(
        dim, OrderIndependentSum(partitioner, force_scale / std::sqrt(p_wave_modulus / rho)));
    const double tangential_impedance = std::sqrt(rho * shear_modulus);

    // Far-field springs (viscous-spring boundary, Deeks & Randolph 1994):
    // the soil beyond the boundary answers a load near the surface on the
    // axis with stiffnesses per area of order G / R, R the distance from that
    // load: normal 2 alpha G / R, tangential alpha G / R.
    const double stiffness_factor = parameters.far_field_stiffness_factor;
    double top = -std::numeric_limits<double>::max(), extent = 0.0;
    for (const auto &vertex : triangulation.get_vertices())
      {
        top = std::max(top, vertex[dim - 1]);
        extent = std::max(extent, vertex.norm());
      }
    top = Utilities::MPI::max(top, communicator);
    extent = Utilities::MPI::max(extent, communicator);
    Point<dim> load_point;
    load_point[dim - 1] = top;
    std::vector<OrderIndependentSum> stiffness(dim, OrderIndependentSum(partitioner, force_scale / extent));

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const types::boundary_id id = cell->face(f)->boundary_id();
              const bool fixed = contains(parameters.fixed_boundary_ids, id);
              const bool roller = contains(parameters.roller_boundary_ids, id);
              const bool absorbing = contains(parameters.absorbing_boundary_ids, id);
              if (!fixed && !roller && !absorbing)
                continue;
              face_values.reinit(cell, f);
              cell->get_dof_indices(dofs);
              const unsigned int roller_axis =
                  roller ? normal_axis<dim>(face_values.normal_vector(0), id) : dim;
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  const unsigned int component = fe.system_to_component_index(i).first;
                  if (!fe.has_support_on_face(i, f))
                    continue;
                  const unsigned int local = partitioner->global_to_local(dofs[i]);
                  if (fixed || component == roller_axis)
                    constraint_count.local_element(local) += 1.0;
                  if (absorbing)
                    for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                      {
                        const Tensor<1, dim> n = face_values.normal_vector(q);
                        const double area =
                            face_values.JxW(q) * face_values.shape_value(i, q) *
                            (axisymmetric ? 2.0 * numbers::PI * face_values.quadrature_point(q)[0] : 1.0);
                        const double tangential_stiffness =
                            stiffness_factor * shear_modulus /
                            face_values.quadrature_point(q).distance(load_point);
                        for (unsigned int j = 0; j < dim; ++j)
                          {
                            const double normal_part = n[component] * n[j];
                            const double tangential_part = (component == j ? 1.0 : 0.0) - normal_part;
                            damping[j].add(local, area * (normal_impedance * normal_part +
                                                          tangential_impedance * tangential_part));
                            if (stiffness_factor > 0.0)
                              stiffness[j].add(local, area * tangential_stiffness *
                                                          (2.0 * normal_part + tangential_part));
                          }
                      }
                }
            }
    constraint_count.compress(VectorOperation::add);
    for (auto &sum : damping)
      {
        sum.compress();
        sum.throw_if_lost("a dashpot coefficient", communicator);
      }
    for (auto &sum : stiffness)
      {
        sum.compress();
        sum.throw_if_lost("a far-field spring stiffness", communicator);
      }

    const double axis_tolerance = 1e-10 * extent;
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      constrained[i] = constraint_count.local_element(i) > 0.0;
    for (const auto &dofs : node_dofs)
      {
        if (axisymmetric && std::abs(reference_position.local_element(dofs[0])) <= axis_tolerance)
          constrained[dofs[0]] = 1;
        Tensor<2, dim> block, spring_block;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            {
              block[i][j] = damping[j].value(dofs[i]);
              spring_block[i][j] = stiffness[j].value(dofs[i]);
            }
        // Constrained components carry no spring: their displacement stays zero anyway.
        for (unsigned int i = 0; i < dim; ++i)
          if (constrained[dofs[i]])
            for (unsigned int j = 0; j < dim; ++j)
              spring_block[i][j] = spring_block[j][i] = 0.0;
        if (block.norm() > 0.0)
          {
            absorbing_nodes.push_back(&dofs - node_dofs.data());
            absorbing_damping.push_back(block);
            absorbing_stiffness.push_back(spring_block);
          }
      }
  }

  template <int dim>
  std::vector<typename ExplicitDynamics<dim>::Implementation::FacePoint>
  ExplicitDynamics<dim>::Implementation::collect_face_points(
      const std::vector<types::boundary_id> &boundary_ids) const
  {
    const MappingQ<dim> mapping(1);
    const QGauss<dim - 1> face_quadrature(2);
    FEFaceValues<dim> face_values(mapping, fe, face_quadrature,
                                  update_values | update_JxW_values | update_normal_vectors |
                                      update_quadrature_points);
    std::vector<FacePoint> points;
    unsigned int c = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() && contains(boundary_ids, cell->face(f)->boundary_id()))
              {
                face_values.reinit(cell, f);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  {
                    FacePoint point;
                    point.position = face_values.quadrature_point(q);
                    point.normal = face_values.normal_vector(q);
                    point.area =
                        face_values.JxW(q) * (axisymmetric ? 2.0 * numbers::PI * point.position[0] : 1.0);
                    std::copy(cell_dofs.begin() + c * dofs_per_cell,
                              cell_dofs.begin() + (c + 1) * dofs_per_cell, point.dofs.begin());
                    for (unsigned int v = 0; v < n_vertices; ++v)
                      point.shape_value[v] = face_values.shape_value(fe.component_to_system_index(0, v), q);
                    points.push_back(point);
                  }
              }
          ++c;
        }
    return points;
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::assemble_external_forces()
  {
    external_force = 0.0;
    for (const auto &[points, traction] : tractions)
      for (const FacePoint &point : points)
        {
          const Tensor<1, dim> t = traction(current_time, point.position);
          for (unsigned int v = 0; v < n_vertices; ++v)
            for (unsigned int d = 0; d < dim; ++d)
              external_force.local_element(point.dofs[v * dim + d]) +=
                  point.shape_value[v] * t[d] * point.area;
        }
    // Tractions are registered on every rank alike, so all ranks skip or join the exchange.
    if (!tractions.empty())
      external_force.compress(VectorOperation::add);

    compute_spring_forces();
    if (nodal_force_callback)
      {
        const unsigned int n_nodes = node_dofs.size();
        callback_positions.resize(n_nodes);
        callback_velocities.resize(n_nodes);
        callback_forces.assign(n_nodes, Tensor<1, dim>());
        for (unsigned int n = 0; n < n_nodes; ++n)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const unsigned int k = node_dofs[n][d];
              callback_positions[n][d] = reference_position.local_element(k) + displacement.local_element(k);
              callback_velocities[n][d] = velocity.local_element(k);
            }
        nodal_force_callback(current_time, callback_positions, callback_velocities, callback_forces);
        for (unsigned int n = 0; n < n_nodes; ++n)
          for (unsigned int d = 0; d < dim; ++d)
            external_force.local_element(node_dofs[n][d]) += callback_forces[n][d];
      }
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::update_absorbing_velocities(const double velocity_step)
  {
    // The dashpot force acts with the mean of the old and new half-step
    // velocities, (M + dt/2 C) v_new = (M - dt/2 C) v_old + dt f: unconditionally
    // stable, whereas a dashpot lagging by half a step made the corner nodes
    // (two dashpot faces) unstable at the usual Courant numbers.
    absorbing_velocity.resize(absorbing_nodes.size());
    for (unsigned int a = 0; a < absorbing_nodes.size(); ++a)
      {
        const auto &dofs = node_dofs[absorbing_nodes[a]];
        const Tensor<2, dim> &damping = absorbing_damping[a];
        Tensor<1, dim> old_velocity, right_hand_side;
        Tensor<2, dim> matrix;
        for (unsigned int i = 0; i < dim; ++i)
          old_velocity[i] = velocity.local_element(dofs[i]);
        for (unsigned int i = 0; i < dim; ++i)
          {
            const double m = mass[dofs[i]];
            right_hand_side[i] = m * old_velocity[i] + velocity_step * m * acceleration[dofs[i]];
            matrix[i][i] = m;
            for (unsigned int j = 0; j < dim; ++j)
              {
                right_hand_side[i] -= 0.5 * velocity_step * damping[i][j] * old_velocity[j];
                matrix[i][j] += 0.5 * velocity_step * damping[i][j];
              }
          }
        for (unsigned int i = 0; i < dim; ++i)
          if (constrained[dofs[i]])
            {
              for (unsigned int j = 0; j < dim; ++j)
                matrix[i][j] = matrix[j][i] = 0.0;
              matrix[i][i] = 1.0;
              right_hand_side[i] = 0.0;
            }
        absorbing_velocity[a] = invert(matrix) * right_hand_side;
        const Tensor<1, dim> mean_velocity = 0.5 * (old_velocity + absorbing_velocity[a]);
        pending_absorbed_energy += velocity_step * mean_velocity * (damping * mean_velocity);
      }
  }

  template <int dim>
  void ExplicitDynamics<dim>::add_boundary_traction(const types::boundary_id boundary_id,
                                                    const TractionFunction &traction)
  {
    Implementation &m = *impl;
    m.tractions.emplace_back(m.collect_face_points({boundary_id}), traction);
    m.assemble_external_forces();
    m.compute_accelerations_and_energies(0.0, false);
  }

  template <int dim>
  void ExplicitDynamics<dim>::prescribe_velocity(const std::function<bool(const Point<dim> &)> &select,
                                                 const unsigned int component,
                                                 const std::function<double(double)> &velocity)
  {
    Implementation &m = *impl;
    AssertThrow(component < dim, ExcIndexRange(component, 0, dim));
    auto &drive = m.drives[component];
    for (const unsigned int i : drive.dofs)
      m.constrained[i] = 0;
    drive.dofs.clear();
    drive.velocity = velocity;
    for (const auto &dofs : m.node_dofs)
      {
        Point<dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = m.reference_position.local_element(dofs[d]);
        if (select(p) && !m.constrained[dofs[component]])
          drive.dofs.push_back(dofs[component]);
      }
    // Driven dofs take no acceleration from the forces; advance() sets their velocity.
    for (const unsigned int i : drive.dofs)
      m.constrained[i] = 1;
  }

  template <int dim>
  double ExplicitDynamics<dim>::drive_reaction(const unsigned int component) const
  {
    AssertThrow(component < dim, ExcIndexRange(component, 0, dim));
    return impl->drives[component].reaction;
  }

  template <int dim>
  double ExplicitDynamics<dim>::held_load_ratio() const
  {
    const Implementation &m = *impl;
    double largest_load = 0.0, largest_weight = 0.0;
    for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
      {
        largest_load = std::max(largest_load, std::abs(m.held_load[i]));
        largest_weight = std::max(largest_weight, std::abs(m.gravity_force[i]));
      }
    largest_load = Utilities::MPI::max(largest_load, m.communicator);
    largest_weight = Utilities::MPI::max(largest_weight, m.communicator);
    return largest_weight > 0.0 ? largest_load / largest_weight : 0.0;
  }

  template <int dim>
  double ExplicitDynamics<dim>::mean_boundary_displacement(const types::boundary_id boundary_id,
                                                           const unsigned int component) const
  {
    const Implementation &m = *impl;
    AssertThrow(component < dim, ExcIndexRange(component, 0, dim));
    double sums[2] = {0.0, 0.0};
    for (const auto &point : m.collect_face_points({boundary_id}))
      for (unsigned int v = 0; v < Implementation::n_vertices; ++v)
        {
          const double weight = point.shape_value[v] * point.area;
          sums[0] += weight * m.displacement.local_element(point.dofs[v * dim + component]);
          sums[1] += weight;
        }
    double totals[2];
    MPI_Allreduce(sums, totals, 2, MPI_DOUBLE, MPI_SUM, m.communicator);
    if (!(totals[1] > 0.0))
      throw std::invalid_argument("mean_boundary_displacement: boundary id " + std::to_string(boundary_id) +
                                  " has no faces in the mesh");
    return totals[0] / totals[1];
  }

  template void ExplicitDynamics<2>::Implementation::setup_boundaries();
  template std::vector<ExplicitDynamics<2>::Implementation::FacePoint>
  ExplicitDynamics<2>::Implementation::collect_face_points(const std::vector<types::boundary_id> &) const;
  template void ExplicitDynamics<2>::Implementation::assemble_external_forces();
  template void ExplicitDynamics<2>::Implementation::update_absorbing_velocities(double);
  template void ExplicitDynamics<2>::add_boundary_traction(types::boundary_id, const TractionFunction &);
  template void ExplicitDynamics<2>::prescribe_velocity(const std::function<bool(const Point<2> &)> &,
                                                        unsigned int, const std::function<double(double)> &);
  template double ExplicitDynamics<2>::drive_reaction(unsigned int) const;
  template double ExplicitDynamics<2>::held_load_ratio() const;
  template double ExplicitDynamics<2>::mean_boundary_displacement(types::boundary_id, unsigned int) const;
  template void ExplicitDynamics<3>::Implementation::setup_boundaries();
  template std::vector<ExplicitDynamics<3>::Implementation::FacePoint>
  ExplicitDynamics<3>::Implementation::collect_face_points(const std::vector<types::boundary_id> &) const;
  template void ExplicitDynamics<3>::Implementation::assemble_external_forces();
  template void ExplicitDynamics<3>::Implementation::update_absorbing_velocities(double);
  template void ExplicitDynamics<3>::add_boundary_traction(types::boundary_id, const TractionFunction &);
  template void ExplicitDynamics<3>::prescribe_velocity(const std::function<bool(const Point<3> &)> &,
                                                        unsigned int, const std::function<double(double)> &);
  template double ExplicitDynamics<3>::drive_reaction(unsigned int) const;
  template double ExplicitDynamics<3>::held_load_ratio() const;
  template double ExplicitDynamics<3>::mean_boundary_displacement(types::boundary_id, unsigned int) const;
} // namespace penetrator::solver
