#include "materials/mohr_coulomb.h"
#include "materials/objective_rotation.h"
#include "solver/explicit_dynamics_implementation.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <limits>
#include <stdexcept>
#include <string>

// The internal forces of one explicit step (docs/finite_element_model.md,
// "One explicit step", item 2), cell by cell: the kinematics of the cell's
// points, mean dilatation, the material update, the bulk viscosity, the
// stable step and the forces. The kernels keep the floating-point operations
// of the single loop they were cut from in the same order, so that the
// results are bit for bit those of that loop.
namespace penetrator::solver
{
  template <int dim>
  void ExplicitDynamics<dim>::Implementation::assemble_internal_forces(const double time_step,
                                                                       const bool update_material)
  {
    internal_force_sum->zero();
    AssemblyOutcome outcome = AssemblyOutcome::stable;
    double smallest_step = std::numeric_limits<double>::max();
    MaterialWork work;

    const unsigned int n_cells = cell_active_index.size();
    cell_critical_step.assign(n_cells, std::numeric_limits<double>::max());
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        CellStep step;
        gather_cell(c, time_step, step);
        // The kinematics of every point come first: mean dilatation needs the
        // cell's volume change before any point's material update. An
        // inverted cell must reach every rank, so it travels with the
        // reduction below instead of being thrown here on one rank.
        if (!compute_cell_kinematics(c, step))
          {
            outcome = AssemblyOutcome::element_inverted;
            continue;
          }
        compute_mean_volumetric_increment(step);
        if (material.has_bounded_dilatancy())
          compute_cell_density(c, update_material, step);
        if (update_material)
          for (unsigned int q = 0; q < n_points; ++q)
            update_material_point(c, q, step, work);
        step.mean_pressure = cell_mean_pressure(c, step);
        assemble_cell_forces(c, time_step, update_material, step, work);
        scatter_cell_forces(c, step);
        smallest_step = std::min(smallest_step, cell_critical_step[c]);
      }
    internal_force_sum->compress();
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      internal_force.local_element(i) = internal_force_sum->value(i);

    if (outcome == AssemblyOutcome::stable && internal_force_sum->lost_a_contribution())
      outcome = AssemblyOutcome::force_out_of_range;
    const AssemblyResult result = agree_on_assembly_result({outcome, smallest_step});
    switch (result.outcome)
      {
      case AssemblyOutcome::element_inverted:
        throw InvertedElementError(
            "an element turned inside out (non-positive Jacobian) at t = " + std::to_string(current_time) +
            " s: the deformation is too large for this mesh, or the time step too large");
      case AssemblyOutcome::force_out_of_range:
        throw std::runtime_error("a nodal force beyond the range of the assembly at t = " +
                                 std::to_string(current_time) + " s: the solution has blown up");
      case AssemblyOutcome::stable:
        break;
      }
    stable_step = parameters.cfl_safety_factor * result.smallest_step;
    local_elastic_energy += work.elastic;
    local_plastic_work += work.plastic;
    local_viscous_work += work.viscous;
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::gather_cell(const unsigned int cell, const double time_step,
                                                          CellStep &step) const
  {
    const unsigned int *dofs = &cell_dofs[cell * dofs_per_cell];
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int d = 0; d < dim; ++d)
        {
          const unsigned int k = dofs[v * dim + d];
          step.vertex_position[v][d] = reference_position.local_element(k) + displacement.local_element(k);
          step.vertex_increment[v][d] = time_step * velocity.local_element(k);
        }
  }

  template <int dim>
  bool ExplicitDynamics<dim>::Implementation::compute_cell_kinematics(const unsigned int cell, CellStep &step)
  {
    // Every point, also after an inverted one: each point's position and
    // volume are the current ones whatever the outcome.
    bool inverted = false;
    for (unsigned int q = 0; q < n_points; ++q)
      if (!compute_point_kinematics(cell, q, step))
        inverted = true;
    return !inverted;
  }

  template <int dim>
  bool ExplicitDynamics<dim>::Implementation::compute_point_kinematics(const unsigned int cell,
                                                                       const unsigned int q, CellStep &step)
  {
    const unsigned int point = cell * n_points + q;
    double jacobian[dim][dim] = {}, inverse[dim][dim];
    Point<dim> position;
    double increment_at_point[dim] = {};
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int i = 0; i < dim; ++i)
        {
          position[i] += tables.value[q][v] * step.vertex_position[v][i];
          increment_at_point[i] += tables.value[q][v] * step.vertex_increment[v][i];
          for (unsigned int j = 0; j < dim; ++j)
            jacobian[i][j] += step.vertex_position[v][i] * tables.gradient[q][v][j];
        }
    const double det = invert<dim>(jacobian, inverse);
    point_position[point] = position;

    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int i = 0; i < dim; ++i)
        {
          step.gradient[q][v][i] = 0.0;
          for (unsigned int j = 0; j < dim; ++j)
            step.gradient[q][v][i] += tables.gradient[q][v][j] * inverse[j][i];
        }

    step.radius[q] = axisymmetric ? position[0] : 1.0;
    step.volume[q] = det * tables.weight * (axisymmetric ? 2.0 * numbers::PI * step.radius[q] : 1.0);
    step.start_volume[q] = current_volume[point];
    current_volume[point] = step.volume[q];
    if (!(det > 0.0))
      return false;

    step.length[q] = stable_step_length(inverse, step, q);

    // grad(du) on the new configuration
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          step.increment_gradient[q][i][j] += step.vertex_increment[v][i] * step.gradient[q][v][j];
    step.hoop_increment[q] = axisymmetric ? increment_at_point[0] / step.radius[q] : 0.0;
    step.volumetric_increment[q] = step.hoop_increment[q];
    for (unsigned int i = 0; i < dim; ++i)
      step.volumetric_increment[q] += step.increment_gradient[q][i][i];
    return true;
  }

  template <int dim>
  double ExplicitDynamics<dim>::Implementation::stable_step_length(const double (&inverse_jacobian)[dim][dim],
                                                                   const CellStep &step,
                                                                   const unsigned int q) const
  {
    // The stable step of Q1 with lumped mass is estimated from the squared
    // size of the strain-displacement operator at the point: |J^{-1}|_F^2
    // (the in-plane gradients) plus, in axisymmetry, the hoop row (N_v / r)^2
    // of every vertex whose u_r is free. Without the hoop row the estimate
    // exceeds the true limit by up to 1.45x in elongated cells at a free
    // inner face near the axis; vertices on the axis (r ~ 0, u_r = 0) carry
    // no hoop strain.
    double operator_norm_squared = 0.0;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        operator_norm_squared += inverse_jacobian[i][j] * inverse_jacobian[i][j];
    if (axisymmetric)
      for (unsigned int v = 0; v < n_vertices; ++v)
        if (step.vertex_position[v][0] > 1e-6 * step.radius[q])
          operator_norm_squared += std::pow(tables.value[q][v] / step.radius[q], 2);
    return 1.0 / std::sqrt(operator_norm_squared);
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::compute_mean_volumetric_increment(CellStep &step) const
  {
    // Mean dilatation (B-bar): every point takes the cell's volume-weighted
    // mean volumetric increment, and the forces the cell's mean pressure, so
    // that isochoric (Tresca-like) plastic flow does not lock Q1 with full
    // integration. The two are each other's transpose, so the work of the
    // forces is still the stress power the material sees.
    step.cell_volume = 0.0;
    step.mean_volumetric_increment = 0.0;
    for (unsigned int q = 0; q < n_points; ++q)
      {
        step.cell_volume += step.volume[q];
        step.mean_volumetric_increment += step.volumetric_increment[q] * step.volume[q];
      }
    step.mean_volumetric_increment /= step.cell_volume;
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::compute_cell_density(const unsigned int cell,
                                                                   const bool update_material,
                                                                   CellStep &step) const
  {
    // One loosening per cell, as mean dilatation gives the cell one
    // volumetric mode: its points dilate and stop dilating together. It is
    // the cell's mean plastic volumetric strain at the step's start, not the
    // log of its density: under the pressure of a blow the elastic
    // compaction (some 0.06 at 1 MPa) hid the dilation from the density, and
    // the reference case's soil, bounded at 1500 kg/m^3, fell to 1380 kg/m^3
    // once unloaded. The cell's true mass over its volume sets its wave
    // speed, so that its points share one stable step.
    double mass = 0.0, plastic_volume_change = 0.0;
    for (unsigned int q = 0; q < n_points; ++q)
      {
        const unsigned int point = cell * n_points + q;
        mass += reference_density[point] * reference_volume[point];
        plastic_volume_change += states[point].plastic_volumetric_strain * step.volume[q];
      }
    step.density = mass / step.cell_volume;
    if (update_material)
      step.flow.emplace(material.mobilised_return(plastic_volume_change / step.cell_volume));
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::update_material_point(const unsigned int cell,
                                                                    const unsigned int q, CellStep &step,
                                                                    MaterialWork &work)
  {
    materials::MaterialPointState &state = states[cell * n_points + q];
    // The material wants grad(du) on the midpoint configuration x - du/2;
    // the forces use the end configuration.
    Tensor<2, 3> end_increment;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        end_increment[i][j] = step.increment_gradient[q][i][j];
    if (axisymmetric)
      end_increment[2][2] = step.hoop_increment[q];
    if (parameters.mean_dilatation)
      for (unsigned int i = 0; i < 3; ++i)
        end_increment[i][i] += (step.mean_volumetric_increment - step.volumetric_increment[q]) / 3.0;
    const Tensor<2, 3> midpoint_increment = materials::midpoint_gradient_from_end(end_increment);
    step.midpoint_volumetric_increment[q] = trace(midpoint_increment);
    // The material terms are booked on the step's midpoint volume with the
    // midpoint stress, as the audit needs (EnergyBalance).
    const double midpoint_volume = 0.5 * (step.start_volume[q] + step.volume[q]);
    const double start_energy = elastic_energy_density(state.stress);
    const materials::StressUpdateResult result = step.flow
                                                     ? material.update(midpoint_increment, state, *step.flow)
                                                     : material.update(midpoint_increment, state);
    work.plastic += result.plastic_dissipation * midpoint_volume;
    work.elastic += (elastic_energy_density(state.stress) - start_energy) * midpoint_volume;
  }

  template <int dim>
  double ExplicitDynamics<dim>::Implementation::cell_mean_pressure(const unsigned int cell,
                                                                   const CellStep &step) const
  {
    double mean_pressure = 0.0;
    for (unsigned int q = 0; q < n_points; ++q)
      mean_pressure += trace(states[cell * n_points + q].stress) / 3.0 * step.volume[q];
    return mean_pressure / step.cell_volume;
  }

  template <int dim>
  typename ExplicitDynamics<dim>::Implementation::BulkViscosity
  ExplicitDynamics<dim>::Implementation::bulk_viscosity(const unsigned int cell, const unsigned int q,
                                                        const CellStep &step, const double volumetric,
                                                        const double time_step) const
  {
    const unsigned int point = cell * n_points + q;
    const double density = material.has_bounded_dilatancy() ? inertia_scale[cell] * step.density
                                                            : inertia_scale[cell] * reference_density[point] *
                                                                  reference_volume[point] / step.volume[q];
    BulkViscosity viscosity;
    viscosity.wave_speed = std::sqrt(p_wave_modulus / density);
    // Only in compression: the viscosity damps the ringing of shocks, not
    // the unloading behind them.
    if (time_step > 0.0 && volumetric < 0.0 && !quasi_static)
      {
        const double rate = volumetric / time_step;
        const double length = step.length[q];
        const double c_linear = parameters.linear_bulk_viscosity;
        const double c_quadratic = parameters.quadratic_bulk_viscosity;
        viscosity.pressure =
            density * length * (c_quadratic * length * rate * rate - c_linear * viscosity.wave_speed * rate);
        viscosity.speed = c_linear * viscosity.wave_speed - c_quadratic * length * rate;
      }
    return viscosity;
  }

  template <int dim>
  double ExplicitDynamics<dim>::Implementation::point_critical_step(const double length,
                                                                    const BulkViscosity &viscosity)
  {
    return length / (viscosity.speed + std::sqrt(viscosity.speed * viscosity.speed +
                                                 viscosity.wave_speed * viscosity.wave_speed));
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::assemble_cell_forces(const unsigned int cell,
                                                                   const double time_step,
                                                                   const bool update_material, CellStep &step,
                                                                   MaterialWork &work)
  {
    const bool mean_dilatation = parameters.mean_dilatation;
    for (unsigned int q = 0; q < n_points; ++q)
      {
        const unsigned int point = cell * n_points + q;
        const SymmetricTensor<2, 3> &stress = states[point].stress;
        const double mean = trace(stress) / 3.0;
        const double volumetric =
            mean_dilatation ? step.mean_volumetric_increment : step.volumetric_increment[q];
        const BulkViscosity viscosity = bulk_viscosity(cell, q, step, volumetric, time_step);
        if (update_material)
          {
            // The forces of the old and the new step carry q^n and q^{n+1}: their trapezoidal work.
            work.viscous += 0.5 * (viscous_pressure[point] + viscosity.pressure) *
                            (-step.midpoint_volumetric_increment[q]) * 0.5 *
                            (step.start_volume[q] + step.volume[q]);
            viscous_pressure[point] = viscosity.pressure;
          }
        cell_critical_step[cell] =
            std::min(cell_critical_step[cell], point_critical_step(step.length[q], viscosity));

        // Isotropic part the forces add to the point's stress: the bulk
        // viscosity, and with mean dilatation the cell's mean pressure in
        // place of the point's own.
        const double isotropic = (mean_dilatation ? step.mean_pressure - mean : 0.0) - viscosity.pressure;
        add_point_forces(q, stress, isotropic, step);
      }
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::add_point_forces(const unsigned int q,
                                                               const SymmetricTensor<2, 3> &stress,
                                                               const double isotropic, CellStep &step) const
  {
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int i = 0; i < dim; ++i)
        {
          double traction = isotropic * step.gradient[q][v][i];
          for (unsigned int j = 0; j < dim; ++j)
            traction += stress[i][j] * step.gradient[q][v][j];
          step.force[v][i] += traction * step.volume[q];
        }
    if (axisymmetric)
      for (unsigned int v = 0; v < n_vertices; ++v)
        step.force[v][0] += (stress[2][2] + isotropic) * tables.value[q][v] / step.radius[q] * step.volume[q];
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::scatter_cell_forces(const unsigned int cell,
                                                                  const CellStep &step)
  {
    const unsigned int *dofs = &cell_dofs[cell * dofs_per_cell];
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int d = 0; d < dim; ++d)
        internal_force_sum->add(dofs[v * dim + d], step.force[v][d]);
  }

  template <int dim>
  typename ExplicitDynamics<dim>::Implementation::AssemblyResult
  ExplicitDynamics<dim>::Implementation::agree_on_assembly_result(const AssemblyResult &local) const
  {
    // One minimum over the pair (-outcome, step): the worst outcome on any
    // rank, so that every rank throws the same exception, and the smallest
    // step. The outcome's small integer is exact as a double.
    const double mine[2] = {-static_cast<double>(static_cast<int>(local.outcome)), local.smallest_step};
    double smallest[2];
    Utilities::MPI::min(mine, communicator, smallest);
    return {static_cast<AssemblyOutcome>(static_cast<int>(-smallest[0])), smallest[1]};
  }

  // The static rest's tangent (explicit_dynamics_static_rest.cc) gathers cells too.
  template void ExplicitDynamics<2>::Implementation::gather_cell(unsigned int, double,
                                                                 ExplicitDynamics<2>::Implementation::CellStep &) const;
  template void ExplicitDynamics<3>::Implementation::gather_cell(unsigned int, double,
                                                                 ExplicitDynamics<3>::Implementation::CellStep &) const;
  template void ExplicitDynamics<2>::Implementation::assemble_internal_forces(double, bool);
  template void ExplicitDynamics<3>::Implementation::assemble_internal_forces(double, bool);
} // namespace penetrator::solver
