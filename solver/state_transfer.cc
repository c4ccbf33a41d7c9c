#include "solver/state_transfer.h"

#include <array>
#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/numerics/vector_tools_evaluate.h>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace penetrator::solver
{
  namespace
  {
    using namespace dealii;
    using Vector = LinearAlgebra::distributed::Vector<double>;

    /// The point quantities projected: six stress components, two plastic strains, the density.
    constexpr unsigned int n_stress_components = 6;
    constexpr unsigned int n_projected = n_stress_components + 3;
    constexpr std::array<std::array<unsigned int, 2>, n_stress_components> stress_index = {
        {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};

    double projected_quantity(const materials::MaterialPointState &state, const double density,
                              const unsigned int k)
    {
      if (k < n_stress_components)
        return state.stress[stress_index[k][0]][stress_index[k][1]];
      if (k == n_stress_components)
        return state.equivalent_plastic_strain;
      if (k == n_stress_components + 1)
        return state.plastic_volumetric_strain;
      return density;
    }

    /**
     * Evaluates the Q1 fields at the points, found on the old mesh in its
     * current configuration; a point outside it is moved halfway to its
     * centre (a point inside its new cell) and looked up again.
     */
    template <int dim>
    std::vector<std::vector<double>>
    evaluate_at_points(std::vector<Point<dim>> points, const std::vector<Point<dim>> &centres,
                       const Triangulation<dim, dim> &triangulation, const Mapping<dim> &mapping,
                       const DoFHandler<dim> &dof_handler, const std::vector<const Vector *> &fields,
                       MPI_Comm communicator, unsigned long long &points_pulled_inside)
    {
      constexpr unsigned int largest_pulls = 4;
      std::unique_ptr<Utilities::MPI::RemotePointEvaluation<dim>> cache;
      std::vector<char> pulled(points.size(), 0);
      for (unsigned int pull = 0;; ++pull)
        {
          cache = std::make_unique<Utilities::MPI::RemotePointEvaluation<dim>>();
          cache->reinit(points, triangulation, mapping);
          unsigned long long missing = 0;
          for (unsigned int i = 0; i < points.size(); ++i)
            if (!cache->point_found(i))
              {
                ++missing;
                pulled[i] = 1;
                points[i] = centres[i] + 0.5 * (points[i] - centres[i]);
              }
          missing = Utilities::MPI::sum(missing, communicator);
          if (missing == 0)
            break;
          if (pull == largest_pulls)
            throw std::runtime_error(
                "state transfer: " + std::to_string(missing) +
                " points of the new mesh lie outside the old one even after moving them "
                "15/16 of the way to their cells' centres: the new mesh's outline departs "
                "from the old mesh by more than the transfer can bridge");
        }
      unsigned long long n_pulled = 0;
      for (const char p : pulled)
        n_pulled += p;
      points_pulled_inside += Utilities::MPI::sum(n_pulled, communicator);

      std::vector<std::vector<double>> values;
      for (const Vector *field : fields)
        values.push_back(VectorTools::point_values<1>(*cache, dof_handler, *field));
      return values;
    }
  } // namespace

  template <int dim>
  StateTransferReport transfer_state(const ExplicitDynamics<dim> &old_engine,
                                     const Triangulation<dim, dim> &old_triangulation,
                                     ExplicitDynamics<dim> &new_engine, MPI_Comm communicator)
  {
    constexpr unsigned int n_vertices = 1U << dim;
    using CellState = typename ExplicitDynamics<dim>::CellState;
    StateTransferReport report;
    report.old_mass = old_engine.total_mass();
    report.old_stored_energy = old_engine.stored_elastic_energy();

    // Scalar Q1 fields on the old mesh, and its displacement as a vector Q1
    // field for the mapping to the current configuration.
    const FE_Q<dim> scalar_element(1);
    const FESystem<dim> vector_element(FE_Q<dim>(1), dim);
    DoFHandler<dim> dof_handler(old_triangulation), vector_dof_handler(old_triangulation);
    dof_handler.distribute_dofs(scalar_element);
    vector_dof_handler.distribute_dofs(vector_element);
    const IndexSet owned = dof_handler.locally_owned_dofs();
    IndexSet relevant, vector_relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    DoFTools::extract_locally_relevant_dofs(vector_dof_handler, vector_relevant);

    DynamicSparsityPattern pattern(relevant);
    DoFTools::make_sparsity_pattern(dof_handler, pattern);
    SparsityTools::distribute_sparsity_pattern(pattern, owned, communicator, relevant);
    TrilinosWrappers::SparseMatrix mass_matrix;
    mass_matrix.reinit(owned, owned, pattern, communicator);

    std::vector<Vector> right_hand_sides(n_projected, Vector(owned, relevant, communicator));
    std::array<Vector, dim> velocity;
    for (auto &component : velocity)
      component.reinit(owned, relevant, communicator);
    Vector displacement(vector_dof_handler.locally_owned_dofs(), vector_relevant, communicator);

    // The engine visits its locally owned cells in the triangulation's order, as these iterators do.
    std::vector<typename DoFHandler<dim>::active_cell_iterator> cells, vector_cells;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        cells.push_back(cell);
    for (const auto &cell : vector_dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        vector_cells.push_back(cell);

    const QGauss<dim> gauss(2);
    std::vector<types::global_dof_index> dofs(n_vertices);
    FullMatrix<double> cell_matrix(n_vertices, n_vertices);
    std::size_t c = 0;
    bool cells_match = true;
    old_engine.for_each_cell_state([&](const CellState &state) {
      if (c >= cells.size())
        {
          cells_match = false;
          return;
        }
      const auto &cell = cells[c];
      const auto &vector_cell = vector_cells[c];
      ++c;
      cell->get_dof_indices(dofs);
      cell_matrix = 0.0;
      for (unsigned int q = 0; q < gauss.size(); ++q)
        {
          const double density = state.masses[q] / state.volumes[q];
          for (unsigned int i = 0; i < n_vertices; ++i)
            {
              const double shape_i = scalar_element.shape_value(i, gauss.point(q)) * state.volumes[q];
              for (unsigned int j = 0; j < n_vertices; ++j)
                cell_matrix(i, j) += shape_i * scalar_element.shape_value(j, gauss.point(q));
              for (unsigned int k = 0; k < n_projected; ++k)
                right_hand_sides[k](dofs[i]) += shape_i * projected_quantity(state.states[q], density, k);
            }
        }
      mass_matrix.add(dofs, cell_matrix);
      for (unsigned int v = 0; v < n_vertices; ++v)
        {
          if (cell->vertex(v).distance(vector_cell->vertex(v)) != 0.0)
            cells_match = false;
          if (owned.is_element(dofs[v]))
            for (unsigned int d = 0; d < dim; ++d)
              velocity[d](dofs[v]) = state.vertex_velocities[v][d];
          for (unsigned int d = 0; d < dim; ++d)
            {
              const types::global_dof_index index = vector_cell->vertex_dof_index(v, d);
              if (displacement.locally_owned_elements().is_element(index))
                displacement(index) = state.vertices[v][d] - cell->vertex(v)[d];
            }
        }
    });
    if (Utilities::MPI::min(cells_match && c == cells.size() ? 1 : 0, communicator) == 0)
      throw std::logic_error("state transfer: the engine's cells are not the triangulation's locally owned "
                             "cells in order");
    mass_matrix.compress(VectorOperation::add);
    for (Vector &right_hand_side : right_hand_sides)
      right_hand_side.compress(VectorOperation::add);
    displacement.update_ghost_values();

    // The consistent mass matrix is symmetric positive definite: CG, with
    // algebraic multigrid for the graded mesh's range of cell sizes.
    TrilinosWrappers::PreconditionAMG multigrid;
    TrilinosWrappers::PreconditionAMG::AdditionalData multigrid_data;
    multigrid_data.elliptic = false; // a mass matrix, not a Laplacian
    multigrid.initialize(mass_matrix, multigrid_data);
    std::vector<Vector> fields(n_projected, Vector(owned, relevant, communicator));
    for (unsigned int k = 0; k < n_projected; ++k)
      {
        const double norm = right_hand_sides[k].l2_norm();
        if (norm > 0.0)
          {
            SolverControl control(1000, 1e-13 * norm);
            SolverCG<Vector> conjugate_gradients(control);
            conjugate_gradients.solve(mass_matrix, fields[k], right_hand_sides[k], multigrid);
            report.largest_solver_iterations =
                std::max(report.largest_solver_iterations, control.last_step());
          }
        fields[k].update_ghost_values();
      }
    for (auto &component : velocity)
      component.update_ghost_values();

    // The new mesh's Gauss points and vertices, each with its cell's centre.
    std::vector<Point<dim>> points, point_centres, vertices, vertex_centres;
    std::vector<double> new_volumes;
    new_engine.for_each_cell_state([&](const CellState &state) {
      Point<dim> centre;
      for (const Point<dim> &vertex : state.vertices)
        centre += vertex / double(n_vertices);
      for (unsigned int q = 0; q < state.point_positions.size(); ++q)
        {
          points.push_back(state.point_positions[q]);
          point_centres.push_back(centre);
          new_volumes.push_back(state.volumes[q]);
        }
      for (const Point<dim> &vertex : state.vertices)
        {
          vertices.push_back(vertex);
          vertex_centres.push_back(centre);
        }
    });

    const MappingQEulerian<dim, Vector> current_configuration(1, vector_dof_handler, displacement);
    const auto evaluate = [&](const std::vector<Point<dim>> &at, const std::vector<Point<dim>> &centres,
                              const auto &field_vectors) {
      std::vector<const Vector *> field_pointers;
      for (const Vector &field : field_vectors)
        field_pointers.push_back(&field);
      return evaluate_at_points(at, centres, old_triangulation, current_configuration, dof_handler,
                                field_pointers, communicator, report.points_pulled_inside);
    };
    const std::vector<std::vector<double>> point_values = evaluate(points, point_centres, fields);
    const std::vector<std::vector<double>> vertex_values = evaluate(vertices, vertex_centres, velocity);

    typename ExplicitDynamics<dim>::CarriedState carried;
    carried.states.resize(points.size());
    carried.densities.resize(points.size());
    double projected_mass = 0.0;
    for (std::size_t p = 0; p < points.size(); ++p)
      {
        materials::MaterialPointState &state = carried.states[p];
        for (unsigned int k = 0; k < n_stress_components; ++k)
          state.stress[stress_index[k][0]][stress_index[k][1]] = point_values[k][p];
        state.equivalent_plastic_strain = std::max(0.0, point_values[n_stress_components][p]);
        state.plastic_volumetric_strain = point_values[n_stress_components + 1][p];
        carried.densities[p] = point_values[n_stress_components + 2][p];
        projected_mass += carried.densities[p] * new_volumes[p];
      }
    report.projected_mass = Utilities::MPI::sum(projected_mass, communicator);
    const double mass_correction = report.old_mass / report.projected_mass;
    for (double &density : carried.densities)
      density *= mass_correction;
    carried.vertex_velocities.resize(vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v)
      for (unsigned int d = 0; d < dim; ++d)
        carried.vertex_velocities[v][d] = vertex_values[d][v];

    new_engine.start_from_carried_state(old_engine, carried);
    report.new_mass = new_engine.total_mass();
    report.new_stored_energy = new_engine.stored_elastic_energy();
    return report;
  }

  template StateTransferReport transfer_state(const ExplicitDynamics<2> &,
                                              const dealii::Triangulation<2, 2> &, ExplicitDynamics<2> &,
                                              MPI_Comm);
  template StateTransferReport transfer_state(const ExplicitDynamics<3> &,
                                              const dealii::Triangulation<3, 3> &, ExplicitDynamics<3> &,
                                              MPI_Comm);
} // namespace penetrator::solver
