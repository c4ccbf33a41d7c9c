#include "solver/explicit_dynamics_implementation.h"

#include "solver/order_independent_sum.h"

#include "geometry/parameter_check.h"

#include "materials/mohr_coulomb.h"
#include "materials/objective_rotation.h"
#include "solver/atomic_file.h"
#include "solver/binary_record.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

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
    for (std::vector<double> *vector :
         {&mass, &acceleration, &gravity_force, &support_force, &previous_internal_force,
          &previous_external_force, &held_load, &spring_force, &previous_spring_force,
          &previous_damping_force})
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
    reference_position.update_ghost_values();
    compute_lumped_mass();
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::compute_lumped_mass()
  {
    // Row-sum lumping of the consistent mass: positive on the axis too,
    // where nodal (Lobatto) quadrature would give zero in the axisymmetric case.
    double largest_point_mass = 0.0;
    for (unsigned int p = 0; p < reference_volume.size(); ++p)
      largest_point_mass = std::max(largest_point_mass, reference_density[p] * reference_volume[p]);
    OrderIndependentSum lumped_mass(partitioner, Utilities::MPI::max(largest_point_mass, communicator));
    for (unsigned int c = 0; c < cell_active_index.size(); ++c)
      for (unsigned int q = 0; q < n_points; ++q)
        for (unsigned int v = 0; v < n_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            lumped_mass.add(cell_dofs[(c * n_vertices + v) * dim + d],
                            reference_density[c * n_points + q] * tables.value[q][v] *
                                reference_volume[c * n_points + q]);
    lumped_mass.compress();
    lumped_mass.throw_if_lost("a lumped mass", communicator);
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      mass[i] = lumped_mass.value(i);
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::compute_gravity_force()
  {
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
    std::vector<OrderIndependentSum> damping(dim, OrderIndependentSum(partitioner, force_scale / std::sqrt(p_wave_modulus / rho)));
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
                            stiffness_factor * shear_modulus / face_values.quadrature_point(q).distance(load_point);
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
  void ExplicitDynamics<dim>::Implementation::assemble_internal_forces(const double time_step,
                                                                       const bool update_material)
  {
    internal_force_sum->zero();
    const double c_linear = parameters.linear_bulk_viscosity;
    const double c_quadratic = parameters.quadratic_bulk_viscosity;
    const bool mean_dilatation = parameters.mean_dilatation;
    bool element_inverted = false;
    double smallest_step = std::numeric_limits<double>::max();
    double elastic = 0.0, plastic = 0.0, viscous = 0.0;

    const unsigned int n_cells = cell_active_index.size();
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        const unsigned int *dofs = &cell_dofs[c * dofs_per_cell];
        double x[n_vertices][dim], du[n_vertices][dim], force[n_vertices][dim] = {};
        for (unsigned int v = 0; v < n_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const unsigned int k = dofs[v * dim + d];
              x[v][d] = reference_position.local_element(k) + displacement.local_element(k);
              du[v][d] = time_step * velocity.local_element(k);
            }

        // The kinematics of every point come first: mean dilatation needs the
        // cell's volume change before any point's material update.
        double gradient[n_points][n_vertices][dim], increment[n_points][dim][dim] = {};
        double volume[n_points], start_volume[n_points], radius[n_points], length[n_points],
            hoop_increment[n_points], volumetric_increment[n_points], midpoint_volumetric_increment[n_points];
        bool cell_inverted = false;
        for (unsigned int q = 0; q < n_points; ++q)
          {
            const unsigned int point = c * n_points + q;
            double jacobian[dim][dim] = {}, inverse[dim][dim];
            Point<dim> position;
            double du_at_point[dim] = {};
            for (unsigned int v = 0; v < n_vertices; ++v)
              for (unsigned int i = 0; i < dim; ++i)
                {
                  position[i] += tables.value[q][v] * x[v][i];
                  du_at_point[i] += tables.value[q][v] * du[v][i];
                  for (unsigned int j = 0; j < dim; ++j)
                    jacobian[i][j] += x[v][i] * tables.gradient[q][v][j];
                }
            const double det = invert<dim>(jacobian, inverse);
            point_position[point] = position;

            double inverse_norm_squared = 0.0;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                inverse_norm_squared += inverse[i][j] * inverse[i][j];
            for (unsigned int v = 0; v < n_vertices; ++v)
              for (unsigned int i = 0; i < dim; ++i)
                {
                  gradient[q][v][i] = 0.0;
                  for (unsigned int j = 0; j < dim; ++j)
                    gradient[q][v][i] += tables.gradient[q][v][j] * inverse[j][i];
                }

            radius[q] = axisymmetric ? position[0] : 1.0;
            volume[q] = det * tables.weight * (axisymmetric ? 2.0 * numbers::PI * radius[q] : 1.0);
            start_volume[q] = current_volume[point];
            current_volume[point] = volume[q];
            // Every rank must learn of it, so it travels with the time-step
            // reduction below instead of being thrown here on one rank.
            if (!(det > 0.0))
              {
                cell_inverted = true;
                continue;
              }

            // The stable step of Q1 with lumped mass is estimated from the
            // squared size of the strain-displacement operator at the point:
            // |J^{-1}|_F^2 (the in-plane gradients) plus, in axisymmetry, the
            // hoop row (N_v / r)^2 of every vertex whose u_r is free. Without
            // the hoop row the estimate exceeds the true limit by up to 1.45x
            // in elongated cells at a free inner face near the axis; vertices
            // on the axis (r ~ 0, u_r = 0) carry no hoop strain.
            double operator_norm_squared = inverse_norm_squared;
            if (axisymmetric)
              for (unsigned int v = 0; v < n_vertices; ++v)
                if (x[v][0] > 1e-6 * radius[q])
                  operator_norm_squared += std::pow(tables.value[q][v] / radius[q], 2);
            length[q] = 1.0 / std::sqrt(operator_norm_squared);

            // grad(du) on the new configuration
            for (unsigned int v = 0; v < n_vertices; ++v)
              for (unsigned int i = 0; i < dim; ++i)
                for (unsigned int j = 0; j < dim; ++j)
                  increment[q][i][j] += du[v][i] * gradient[q][v][j];
            hoop_increment[q] = axisymmetric ? du_at_point[0] / radius[q] : 0.0;
            volumetric_increment[q] = hoop_increment[q];
            for (unsigned int i = 0; i < dim; ++i)
              volumetric_increment[q] += increment[q][i][i];
          }
        if (cell_inverted)
          {
            element_inverted = true;
            continue;
          }

        // Mean dilatation (B-bar): every point takes the cell's volume-weighted
        // mean volumetric increment, and the forces the cell's mean pressure,
        // so that isochoric (Tresca-like) plastic flow does not lock Q1 with
        // full integration. The two are each other's transpose, so the work
        // of the forces is still the stress power the material sees.
        double cell_volume = 0.0, mean_volumetric_increment = 0.0;
        for (unsigned int q = 0; q < n_points; ++q)
          {
            cell_volume += volume[q];
            mean_volumetric_increment += volumetric_increment[q] * volume[q];
          }
        mean_volumetric_increment /= cell_volume;

        double mean_pressure = 0.0;
        for (unsigned int q = 0; q < n_points; ++q)
          {
            materials::MaterialPointState &state = states[c * n_points + q];
            if (update_material)
              {
                // The material wants grad(du) on the midpoint configuration
                // x - du/2; the forces use the end configuration.
                Tensor<2, 3> end_increment;
                for (unsigned int i = 0; i < dim; ++i)
                  for (unsigned int j = 0; j < dim; ++j)
                    end_increment[i][j] = increment[q][i][j];
                if (axisymmetric)
                  end_increment[2][2] = hoop_increment[q];
                if (mean_dilatation)
                  for (unsigned int i = 0; i < 3; ++i)
                    end_increment[i][i] += (mean_volumetric_increment - volumetric_increment[q]) / 3.0;
                const Tensor<2, 3> midpoint_increment = materials::midpoint_gradient_from_end(end_increment);
                midpoint_volumetric_increment[q] = trace(midpoint_increment);
                // The material terms are booked on the step's midpoint volume
                // with the midpoint stress, as the audit needs (EnergyBalance).
                const double midpoint_volume = 0.5 * (start_volume[q] + volume[q]);
                const double start_energy = elastic_energy_density(state.stress);
                plastic += material.update(midpoint_increment, state).plastic_dissipation * midpoint_volume;
                elastic += (elastic_energy_density(state.stress) - start_energy) * midpoint_volume;
              }
            mean_pressure += trace(state.stress) / 3.0 * volume[q];
          }
        mean_pressure /= cell_volume;

        for (unsigned int q = 0; q < n_points; ++q)
          {
            const unsigned int point = c * n_points + q;
            const SymmetricTensor<2, 3> &stress = states[point].stress;
            const double mean = trace(stress) / 3.0;
            const double volumetric = mean_dilatation ? mean_volumetric_increment : volumetric_increment[q];

            const double density = reference_density[point] * reference_volume[point] / volume[q];
            const double wave_speed = std::sqrt(p_wave_modulus / density);
            double point_viscous_pressure = 0.0, viscous_speed = 0.0;
            if (time_step > 0.0 && volumetric < 0.0)
              {
                const double rate = volumetric / time_step;
                point_viscous_pressure = density * length[q] *
                                         (c_quadratic * length[q] * rate * rate - c_linear * wave_speed * rate);
                viscous_speed = c_linear * wave_speed - c_quadratic * length[q] * rate;
              }
            if (update_material)
              {
                // The forces of the old and the new step carry q^n and q^{n+1}: their trapezoidal work.
                viscous += 0.5 * (viscous_pressure[point] + point_viscous_pressure) *
                           (-midpoint_volumetric_increment[q]) * 0.5 * (start_volume[q] + volume[q]);
                viscous_pressure[point] = point_viscous_pressure;
              }
            smallest_step =
                std::min(smallest_step, length[q] / (viscous_speed + std::sqrt(viscous_speed * viscous_speed +
                                                                               wave_speed * wave_speed)));

            // Isotropic part the forces add to the point's stress: the bulk
            // viscosity, and with mean dilatation the cell's mean pressure in
            // place of the point's own.
            const double isotropic = (mean_dilatation ? mean_pressure - mean : 0.0) - point_viscous_pressure;
            for (unsigned int v = 0; v < n_vertices; ++v)
              for (unsigned int i = 0; i < dim; ++i)
                {
                  double traction = isotropic * gradient[q][v][i];
                  for (unsigned int j = 0; j < dim; ++j)
                    traction += stress[i][j] * gradient[q][v][j];
                  force[v][i] += traction * volume[q];
                }
            if (axisymmetric)
              for (unsigned int v = 0; v < n_vertices; ++v)
                force[v][0] += (stress[2][2] + isotropic) * tables.value[q][v] / radius[q] * volume[q];
          }

        for (unsigned int v = 0; v < n_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            internal_force_sum->add(dofs[v * dim + d], force[v][d]);
      }
    internal_force_sum->compress();
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      internal_force.local_element(i) = internal_force_sum->value(i);
    // A negative step marks an inverted element (-2) or a force out of the
    // assembly's range (-1) on some rank, so that every rank stops alike.
    const double global_step = Utilities::MPI::min(
        element_inverted ? -2.0 : (internal_force_sum->lost_a_contribution() ? -1.0 : smallest_step), communicator);
    if (global_step == -1.0)
      throw std::runtime_error("a nodal force beyond the range of the assembly at t = " +
                               std::to_string(current_time) + " s: the solution has blown up");
    if (global_step < 0.0)
      throw std::runtime_error(
          "an element turned inside out (non-positive Jacobian) at t = " + std::to_string(current_time) +
          " s: the deformation is too large for this mesh, or the time step too large");
    stable_step = parameters.cfl_safety_factor * global_step;
    local_elastic_energy += elastic;
    local_plastic_work += plastic;
    local_viscous_work += viscous;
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
  void ExplicitDynamics<dim>::Implementation::compute_accelerations_and_energies(const double time_step,
                                                                                 const bool accumulate_work)
  {
    // The far-field springs act on the displacement since the start (the
    // supports carry the initial stress).
    for (unsigned int a = 0; a < absorbing_nodes.size(); ++a)
      {
        const auto &dofs = node_dofs[absorbing_nodes[a]];
        for (unsigned int i = 0; i < dim; ++i)
          {
            double force = 0.0;
            for (unsigned int j = 0; j < dim; ++j)
              force -= absorbing_stiffness[a][i][j] * displacement.local_element(dofs[j]);
            spring_force[dofs[i]] = force;
          }
      }

    // The drive supplies whatever force moves its nodes as prescribed; it enters
    // as an external force on them.
    std::array<double, dim> reaction = {};
    for (unsigned int component = 0; component < dim; ++component)
      for (const unsigned int i : drives[component].dofs)
        {
          const auto &drive_velocity = drives[component].velocity;
          const double dv =
              drive_velocity(current_time + 0.5 * time_step) - drive_velocity(current_time - 0.5 * time_step);
          const double driven_acceleration = time_step > 0.0 ? dv / time_step : 0.0;
          const double force = mass[i] * driven_acceleration + internal_force.local_element(i) -
                               external_force.local_element(i) - support_force[i] - gravity_force[i] -
                               held_load[i] - spring_force[i];
          external_force.local_element(i) += force;
          reaction[component] += force;
        }

    // One reduction per step for all energy terms and the drive reactions.
    enum Term
    {
      internal,
      external,
      support,
      gravity,
      held,
      spring,
      absorbed,
      damping,
      kinetic,
      elastic,
      plastic,
      viscous,
      step_change,
      n_terms
    };
    std::array<double, n_terms + dim> sums = {};
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      {
        const double v = velocity.local_element(i);
        const double f_int = internal_force.local_element(i);
        const double f_ext = external_force.local_element(i);
        if (accumulate_work)
          {
            const double du = time_step * v;
            sums[internal] += 0.5 * du * (f_int + previous_internal_force[i]);
            sums[external] += 0.5 * du * (f_ext + previous_external_force[i]);
            sums[support] += du * support_force[i];
            sums[spring] -= 0.5 * du * (spring_force[i] + previous_spring_force[i]);
            sums[gravity] += du * gravity_force[i];
            sums[held] += du * held_load[i];
          }
        previous_internal_force[i] = f_int;
        previous_external_force[i] = f_ext;
        previous_spring_force[i] = spring_force[i];
        const double unbalanced =
            f_ext + support_force[i] + spring_force[i] + gravity_force[i] + held_load[i] - f_int;
        const double damping_force =
            (constrained[i] || v == 0.0) ? 0.0 : -local_damping * std::abs(unbalanced) * (v > 0.0 ? 1.0 : -1.0);
        if (accumulate_work)
          sums[damping] -= 0.5 * time_step * v * (damping_force + previous_damping_force[i]);
        previous_damping_force[i] = damping_force;
        acceleration[i] = constrained[i] ? 0.0 : (unbalanced + damping_force) / mass[i];
        // Kinetic energy of central differences at a full step, 1/2 v^{n+1/2} M v^{n+3/2}
        // with the next velocity predicted for an unchanged step: with the
        // trapezoidal internal work it is exactly conserved for a linear
        // elastic body, so the audit residual measures the physics, not the
        // O((omega dt)^2) oscillation of a full-step velocity estimate.
        sums[kinetic] += 0.5 * mass[i] * v * (v + time_step * acceleration[i]);
      }
    // The pending terms are consumed here once, whoever calls.
    sums[absorbed] = pending_absorbed_energy;
    sums[elastic] = local_elastic_energy;
    sums[plastic] = local_plastic_work;
    sums[viscous] = local_viscous_work;
    sums[step_change] = pending_step_change_energy;
    pending_absorbed_energy = pending_step_change_energy = 0.0;
    local_elastic_energy = local_plastic_work = local_viscous_work = 0.0;
    std::copy(reaction.begin(), reaction.end(), sums.begin() + n_terms);
    std::array<double, n_terms + dim> totals;
    MPI_Allreduce(sums.data(), totals.data(), sums.size(), MPI_DOUBLE, MPI_SUM, communicator);
    energy.internal_work += totals[internal];
    energy.external_work += totals[external];
    energy.support_work += totals[support];
    energy.gravity_work += totals[gravity];
    energy.held_load_work += totals[held];
    energy.boundary_spring_energy += totals[spring];
    energy.absorbed += totals[absorbed];
    energy.damping_work += totals[damping];
    energy.kinetic = totals[kinetic];
    energy.elastic_energy_change += totals[elastic];
    energy.plastic_dissipation += totals[plastic];
    energy.viscous_dissipation += totals[viscous];
    energy.step_change_energy += totals[step_change];
    for (unsigned int component = 0; component < dim; ++component)
      drives[component].reaction = totals[n_terms + component];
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
  ExplicitDynamics<dim>::ExplicitDynamics(const Triangulation<dim, dim> &triangulation,
                                          const ExplicitDynamicsParameters &parameters,
                                          const materials::MohrCoulombParameters &soil)
      : impl(std::make_unique<Implementation>(triangulation, parameters, soil))
  {
  }

  template <int dim>
  ExplicitDynamics<dim>::~ExplicitDynamics() = default;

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
            support.add(point.dofs[v * dim + d], point.shape_value[v] * stress[d][d] * point.normal[d] * point.area);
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
        m.held_load[i] = m.constrained[i] ? 0.0
                                          : m.internal_force.local_element(i) - m.gravity_force[i] -
                                                m.support_force[i];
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
  void ExplicitDynamics<dim>::set_nodal_force_callback(const NodalForceCallback &callback)
  {
    impl->nodal_force_callback = callback;
  }

  template <int dim>
  std::vector<double> ExplicitDynamics<dim>::owned_node_masses() const
  {
    // Row-sum lumping gives every component of a node the same mass.
    std::vector<double> masses;
    masses.reserve(impl->node_dofs.size());
    for (const auto &dofs : impl->node_dofs)
      masses.push_back(impl->mass[dofs[0]]);
    return masses;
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
  void ExplicitDynamics<dim>::set_local_damping(const double factor)
  {
    geometry::require_in_range(factor >= 0.0 && factor < 1.0, "Blow sequence/Settling damping factor", factor,
                               "", "[0, 1)");
    impl->local_damping = factor;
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

  template <int dim>
  double ExplicitDynamics<dim>::stable_time_step() const
  {
    return impl->stable_step;
  }

  template <int dim>
  void ExplicitDynamics<dim>::advance()
  {
    advance(impl->stable_step);
  }

  template <int dim>
  void ExplicitDynamics<dim>::advance(const double time_step)
  {
    Implementation &m = *impl;
    if (!(time_step > 0.0 && time_step <= m.stable_step * (1.0 + 1e-12)))
      {
        std::ostringstream message;
        message << "time step = " << time_step << " s is outside the allowed range (0, " << m.stable_step
                << "] s (the stable step of the current mesh)";
        throw std::invalid_argument(message.str());
      }
    const double velocity_step = 0.5 * (m.previous_time_step + time_step);
    // The kinetic estimate 1/2 v^{n+1/2} M (v^{n+1/2} + dt_n a^{n+1})
    // telescopes with the trapezoidal work only at a constant step; what a
    // change of step adds is exact and known, so it is booked (EnergyBalance::
    // step_change_energy). Driven nodes follow their prescribed velocity.
    {
      const double factor = 0.5 * velocity_step * (m.previous_time_step - velocity_step);
      double step_change = 0.0;
      for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
        if (!m.constrained[i])
          step_change += factor * m.mass[i] * m.acceleration[i] * m.acceleration[i];
      for (const auto &drive : m.drives)
        for (const unsigned int i : drive.dofs)
          if (!m.constrained[i])
            step_change -= factor * m.mass[i] * m.acceleration[i] * m.acceleration[i];
      m.pending_step_change_energy += step_change;
    }
    m.update_absorbing_velocities(velocity_step);
    for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
      {
        double &v = m.velocity.local_element(i);
        v = m.constrained[i] ? 0.0 : v + velocity_step * m.acceleration[i];
      }
    for (unsigned int a = 0; a < m.absorbing_nodes.size(); ++a)
      for (unsigned int d = 0; d < dim; ++d)
        m.velocity.local_element(m.node_dofs[m.absorbing_nodes[a]][d]) = m.absorbing_velocity[a][d];
    for (const auto &drive : m.drives)
      for (const unsigned int i : drive.dofs)
        m.velocity.local_element(i) = drive.velocity(m.current_time + 0.5 * time_step);
    for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
      m.displacement.local_element(i) += time_step * m.velocity.local_element(i);
    // Both exchanges in flight at once: one latency instead of two.
    m.velocity.update_ghost_values_start(0);
    m.displacement.update_ghost_values_start(1);
    m.velocity.update_ghost_values_finish();
    m.displacement.update_ghost_values_finish();
    m.current_time += time_step;
    ++m.steps;

    m.assemble_internal_forces(time_step, true);
    m.assemble_external_forces();
    m.compute_accelerations_and_energies(time_step, true);
    m.previous_time_step = time_step;
  }

  template <int dim>
  double ExplicitDynamics<dim>::time() const
  {
    return impl->current_time;
  }

  template <int dim>
  unsigned int ExplicitDynamics<dim>::step_number() const
  {
    return impl->steps;
  }

  template <int dim>
  EnergyBalance ExplicitDynamics<dim>::energy_balance() const
  {
    return impl->energy;
  }

  namespace
  {
    /// The value at the owned node nearest to `point` over all ranks (collective).
    template <int dim>
    Tensor<1, dim> value_at_nearest_node(const std::vector<std::array<unsigned int, dim>> &node_dofs,
                                         const LinearAlgebra::distributed::Vector<double> &reference_position,
                                         const LinearAlgebra::distributed::Vector<double> &field,
                                         const Point<dim> &point, const MPI_Comm communicator)
    {
      double best = std::numeric_limits<double>::max();
      Tensor<1, dim> value;
      for (const auto &dofs : node_dofs)
        {
          Point<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            p[d] = reference_position.local_element(dofs[d]);
          const double distance = p.distance(point);
          if (distance < best)
            {
              best = distance;
              for (unsigned int d = 0; d < dim; ++d)
                value[d] = field.local_element(dofs[d]);
            }
        }
      struct
      {
        double distance;
        int rank;
      } mine{best, static_cast<int>(Utilities::MPI::this_mpi_process(communicator))}, winner{};
      MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, communicator);
      if (mine.rank != winner.rank)
        value = Tensor<1, dim>();
      return Utilities::MPI::sum(value, communicator);
    }
  } // namespace

  template <int dim>
  Tensor<1, dim> ExplicitDynamics<dim>::displacement_at(const Point<dim> &reference_point) const
  {
    return value_at_nearest_node<dim>(impl->node_dofs, impl->reference_position, impl->displacement,
                                      reference_point, impl->communicator);
  }

  template <int dim>
  Tensor<1, dim> ExplicitDynamics<dim>::velocity_at(const Point<dim> &reference_point) const
  {
    return value_at_nearest_node<dim>(impl->node_dofs, impl->reference_position, impl->velocity,
                                      reference_point, impl->communicator);
  }

  template <int dim>
  void ExplicitDynamics<dim>::for_each_quadrature_point(
      const std::function<void(const Point<dim> &, const materials::MaterialPointState &)> &visit) const
  {
    for (unsigned int p = 0; p < impl->states.size(); ++p)
      visit(impl->point_position[p], impl->states[p]);
  }

  template <int dim>
  types::global_dof_index ExplicitDynamics<dim>::n_quadrature_points() const
  {
    return Utilities::MPI::sum<types::global_dof_index>(impl->states.size(), impl->communicator);
  }

  template <int dim>
  void ExplicitDynamics<dim>::for_each_cell(const CellVisitor &visit) const
  {
    const Implementation &m = *impl;
    constexpr unsigned int n_vertices = Implementation::n_vertices, n_points = Implementation::n_points;
    std::array<Point<dim>, n_vertices> vertices;
    for (unsigned int c = 0; c < m.cell_active_index.size(); ++c)
      {
        const unsigned int *dofs = &m.cell_dofs[c * Implementation::dofs_per_cell];
        for (unsigned int v = 0; v < n_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            vertices[v][d] = m.reference_position.local_element(dofs[v * dim + d]) +
                             m.displacement.local_element(dofs[v * dim + d]);
        visit(ArrayView<const Point<dim>>(vertices.data(), n_vertices),
              ArrayView<const materials::MaterialPointState>(m.states.data() + c * n_points, n_points),
              ArrayView<const double>(m.current_volume.data() + c * n_points, n_points));
      }
  }

  template class ExplicitDynamics<2>;
  template class ExplicitDynamics<3>;
} // namespace penetrator::solver
