#include "materials/objective_rotation.h"
#include "solver/explicit_dynamics_implementation.h"

#include <chrono>
#include <cmath>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <sstream>
#include <stdexcept>

// The static rest (docs/finite_element_model.md, "The static rest"): the
// quasi-static pseudo step that evaluates the residual, the elastic tangent on
// Trilinos, and the modified Newton iterations with a line search.
namespace penetrator::solver
{
  template <int dim>
  void ExplicitDynamics<dim>::Implementation::take_static_increment(const std::vector<double> &increment,
                                                                    const double pseudo_step)
  {
    const double kinetic_before = energy.kinetic;
    std::vector<double> unbalanced_before(n_owned_dofs);
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      {
        unbalanced_before[i] = unbalanced_force(i);
        const double v = constrained[i] ? 0.0 : increment[i] / pseudo_step;
        velocity.local_element(i) = v;
        displacement.local_element(i) += pseudo_step * v;
      }
    velocity.update_ghost_values_start(0);
    displacement.update_ghost_values_start(1);
    velocity.update_ghost_values_finish();
    displacement.update_ghost_values_finish();
    current_time += pseudo_step;
    ++steps;

    // The step's forces and terms as in advance(), the bulk viscosity off:
    // a pseudo step has no rate.
    quasi_static = true;
    try
      {
        assemble_internal_forces(pseudo_step, true);
      }
    catch (...)
      {
        quasi_static = false;
        throw;
      }
    quasi_static = false;
    assemble_external_forces();
    compute_accelerations_and_energies(pseudo_step, true);
    previous_time_step = pseudo_step;

    // What the increment's unbalanced forces did would be kinetic energy in a
    // dynamic step; at rest it is taken out, with the kinetic energy there was.
    double unbalanced_work = 0.0;
    for (unsigned int i = 0; i < n_owned_dofs; ++i)
      {
        const double du = pseudo_step * velocity.local_element(i);
        unbalanced_work += 0.5 * (unbalanced_before[i] + unbalanced_force(i)) * du;
        velocity.local_element(i) = 0.0;
        acceleration[i] = 0.0;
      }
    velocity.update_ghost_values();
    energy.damping_work += kinetic_before + Utilities::MPI::sum(unbalanced_work, communicator);
    energy.kinetic = 0.0;
  }

  namespace
  {
    using TrilinosVector = TrilinosWrappers::MPI::Vector;

    /// The residual of one trial: the free nodal forces and the body's unbalanced force.
    struct Evaluation
    {
      bool valid = false;      ///< false: an element turned inside out
      double largest = 0.0;    ///< largest free nodal force, N
      double body = 0.0;       ///< the body's unbalanced axial force, N
      double norm = 0.0;       ///< Euclidean norm of all of them, N
      std::vector<double> forces; ///< per owned dof, N
    };

    double seconds_since(const std::chrono::steady_clock::time_point start)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } // namespace

  /**
   * The tangent of the static rest: the elastic stiffness of the current
   * configuration, the far-field springs and the contact's blocks on
   * Trilinos, factored once by ML's algebraic multigrid; the body's axial
   * position eliminated by its Schur complement, a rank-one correction
   * (Sherman-Morrison) with the solve of the coupling column kept.
   */
  template <int dim>
  struct StaticRestTangent
  {
    TrilinosWrappers::SparseMatrix matrix;
    TrilinosWrappers::PreconditionAMG multigrid;
    IndexSet owned;
    /// The coupling column (N/m) and its solve; the body's own stiffness (N/m).
    TrilinosVector coupling, coupling_solve;
    double body_stiffness = 0.0;
    double schur_denominator = 0.0;
    bool with_body = false;
    double linear_tolerance = 1e-8;
    unsigned int linear_iterations = 0;
    /// The consistent tangent of a non-associated flow is not symmetric: GMRES; the elastic one: CG.
    bool symmetric = true;

    void solve(const TrilinosVector &rhs, TrilinosVector &solution)
    {
      solution = 0.0;
      const double norm = rhs.l2_norm();
      if (norm == 0.0)
        return;
      SolverControl control(std::max<unsigned int>(200, matrix.m() / 10), linear_tolerance * norm);
      if (symmetric)
        {
          SolverCG<TrilinosVector> cg(control);
          cg.solve(matrix, solution, rhs, multigrid);
        }
      else
        {
          SolverGMRES<TrilinosVector> gmres(control, SolverGMRES<TrilinosVector>::AdditionalData(100));
          gmres.solve(matrix, solution, rhs, multigrid);
        }
      linear_iterations += control.last_step();
    }
  };

  template <int dim>
  StaticRestReport ExplicitDynamics<dim>::solve_static_rest(StaticRestCoupling<dim> *coupling,
                                                            const StaticRestControls &controls)
  {
    Implementation &m = *impl;
    const auto start = std::chrono::steady_clock::now();
    if (m.local_damping != 0.0 || m.inertia_is_scaled())
      throw std::logic_error("solve_static_rest: the local damping and the inertial density floor must be off");
    for (const auto &drive : m.drives)
      if (!drive.dofs.empty())
        throw std::logic_error("solve_static_rest: a driven engine has no static rest of its own");

    StaticRestReport report;
    if (coupling != nullptr && !coupling->body_is_free_along_axis())
      {
        report.failure = "the penetrator moves sideways or is driven: its rest is not solved for";
        return report;
      }
    const bool with_body = coupling != nullptr;
    std::string engine_start, coupling_start;
    {
      std::ostringstream out;
      save_state(out);
      engine_start = out.str();
      if (coupling)
        {
          std::ostringstream contact_out;
          coupling->save_state(contact_out);
          coupling_start = contact_out.str();
        }
    }
    const auto restore_start = [&] {
      std::istringstream in(engine_start);
      load_state(in);
      if (coupling)
        {
          std::istringstream contact_in(coupling_start);
          coupling->load_state(contact_in);
        }
    };
    const double pseudo_step = m.stable_step;

    const double nodal_tolerance = controls.tolerance * controls.reference_force;
    // The body's balance to the same force as a node's: the contact force on
    // it is the sum of hundreds of nodal forces, each balanced to the
    // nodal tolerance; over the body's stiffness on the soil (some 1e6 N/m
    // in the reference case) it is a depth far below a blow's set.
    const double body_tolerance = nodal_tolerance;
    const auto evaluate = [&](const std::vector<double> &increment, const double body_increment) {
      Evaluation e;
      restore_start();
      if (coupling)
        coupling->prepare_static_increment(body_increment);
      try
        {
          m.take_static_increment(increment, pseudo_step);
        }
      catch (const InvertedElementError &)
        {
          return e;
        }
      if (coupling)
        coupling->finish_static_increment();
      e.valid = true;
      e.forces.resize(m.n_owned_dofs);
      double largest = 0.0, squares = 0.0;
      for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
        {
          e.forces[i] = m.unbalanced_force(i);
          largest = std::max(largest, std::abs(e.forces[i]));
          squares += e.forces[i] * e.forces[i];
        }
      e.largest = Utilities::MPI::max(largest, m.communicator);
      e.body = with_body ? coupling->body_unbalanced_force() : 0.0;
      e.norm = std::sqrt(Utilities::MPI::sum(squares, m.communicator) + e.body * e.body);
      if (!std::isfinite(e.norm))
        e.valid = false;
      return e;
    };
    const auto converged = [&](const Evaluation &e) {
      return e.largest <= nodal_tolerance && std::abs(e.body) <= body_tolerance;
    };

    // The dofs of this rank's cells, with the held ones as homogeneous constraints.
    const Utilities::MPI::Partitioner &partitioner = *m.partitioner;
    const unsigned int n_active = partitioner.locally_owned_size() + partitioner.n_ghost_indices();
    IndexSet active = partitioner.locally_owned_range();
    active.add_indices(partitioner.ghost_indices());
    AffineConstraints<double> constraints;
    {
      typename Implementation::DistributedVector held(m.partitioner);
      for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
        held.local_element(i) = m.constrained[i] ? 1.0 : 0.0;
      held.update_ghost_values();
      constraints.reinit(active);
      for (unsigned int k = 0; k < n_active; ++k)
        if (held.local_element(k) != 0.0)
          constraints.add_line(partitioner.local_to_global(k));
      constraints.close();
    }
    DynamicSparsityPattern pattern(active);
    DoFTools::make_sparsity_pattern(m.dof_handler, pattern, constraints, false);
    SparsityTools::distribute_sparsity_pattern(pattern, partitioner.locally_owned_range(), m.communicator,
                                               active);

    std::unique_ptr<StaticRestTangent<dim>> tangent;
    // The consistent tangent, assembled anew every iteration (Newton), until
    // its line search or linear solve fails; then the elastic one (modified
    // Newton with Anderson's acceleration).
    bool consistent = true;
    const std::vector<materials::MaterialPointState> start_states = m.states;
    std::vector<double> total(m.n_owned_dofs, 0.0), step;
    const auto assemble_tangent = [&] {
      tangent = std::make_unique<StaticRestTangent<dim>>();
      StaticRestTangent<dim> &t = *tangent;
      t.linear_tolerance = controls.linear_tolerance;
      t.owned = partitioner.locally_owned_range();
      t.matrix.reinit(t.owned, t.owned, pattern, m.communicator);
      t.symmetric = !consistent;
      if (consistent)
        {
          typename Implementation::DistributedVector increment(m.partitioner);
          for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
            increment.local_element(i) = total[i];
          increment.update_ghost_values();
          m.assemble_tangent(t.matrix, constraints, &increment, &start_states);
        }
      else
        m.assemble_tangent(t.matrix, constraints);

      // The far-field springs and the contact, node by node.
      FullMatrix<double> block(dim, dim);
      std::vector<types::global_dof_index> node_global(dim);
      const auto add_node_block = [&](const std::array<unsigned int, dim> &dofs, const Tensor<2, dim> &k) {
        for (unsigned int i = 0; i < dim; ++i)
          {
            node_global[i] = partitioner.local_to_global(dofs[i]);
            for (unsigned int j = 0; j < dim; ++j)
              block(i, j) = k[i][j];
          }
        constraints.distribute_local_to_global(block, node_global, t.matrix);
      };
      for (unsigned int a = 0; a < m.absorbing_nodes.size(); ++a)
        add_node_block(m.node_dofs[m.absorbing_nodes[a]], m.absorbing_stiffness[a]);
      t.coupling.reinit(t.owned, m.communicator);
      if (coupling)
        {
          std::vector<Tensor<2, dim>> blocks;
          std::vector<char> touches_body;
          coupling->tangent_blocks(blocks, touches_body);
          double body_stiffness = 0.0;
          for (unsigned int n = 0; n < m.node_dofs.size(); ++n)
            {
              if (blocks[n] == Tensor<2, dim>())
                continue;
              add_node_block(m.node_dofs[n], blocks[n]);
              if (with_body && touches_body[n])
                {
                  for (unsigned int i = 0; i < dim; ++i)
                    if (!m.constrained[m.node_dofs[n][i]])
                      t.coupling[partitioner.local_to_global(m.node_dofs[n][i])] = blocks[n][i][dim - 1];
                  body_stiffness += blocks[n][dim - 1][dim - 1];
                }
            }
          t.body_stiffness = Utilities::MPI::sum(body_stiffness, m.communicator);
        }
      t.matrix.compress(VectorOperation::add);
      t.coupling.compress(VectorOperation::insert);

      TrilinosWrappers::PreconditionAMG::AdditionalData amg;
      amg.elliptic = true;
      amg.higher_order_elements = false;
      amg.smoother_sweeps = 2;
      amg.aggregation_threshold = 0.02;
      DoFTools::extract_constant_modes(m.dof_handler, ComponentMask(dim, true), amg.constant_modes);
      t.multigrid.initialize(t.matrix, amg);

      t.with_body = with_body && t.body_stiffness > 0.0;
      if (t.with_body)
        {
          t.coupling_solve.reinit(t.owned, m.communicator);
          t.solve(t.coupling, t.coupling_solve);
          t.schur_denominator = t.body_stiffness - (t.coupling * t.coupling_solve);
        }
      ++report.tangent_assemblies;
    };

    // The direction: [A, -c; -c^T, s] [du; dz] = [R; R_b], the body eliminated.
    const auto direction = [&](const Evaluation &e, std::vector<double> &du, double &dz) {
      StaticRestTangent<dim> &t = *tangent;
      TrilinosVector rhs(t.owned, m.communicator), solution(t.owned, m.communicator);
      for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
        rhs[partitioner.local_to_global(i)] = e.forces[i];
      rhs.compress(VectorOperation::insert);
      if (t.with_body)
        rhs.add(e.body / t.body_stiffness, t.coupling);
      t.solve(rhs, solution);
      if (t.with_body)
        {
          // (A - c c^T / s)^{-1} b = A^{-1} b + A^{-1} c (c^T A^{-1} b) / (s - c^T A^{-1} c)
          const double projection = t.coupling * solution;
          solution.add(projection / t.schur_denominator, t.coupling_solve);
          dz = (e.body + (t.coupling * solution)) / t.body_stiffness;
        }
      else
        dz = 0.0;
      du.resize(m.n_owned_dofs);
      for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
        du[i] = m.constrained[i] ? 0.0 : solution[partitioner.local_to_global(i)];
    };

    const auto fail = [&](const std::string &reason) {
      restore_start();
      report.converged = false;
      report.failure = reason;
      report.linear_iterations = tangent ? tangent->linear_iterations : report.linear_iterations;
      report.wall_time = seconds_since(start);
      return report;
    };

    double body_total = 0.0, body_step = 0.0;
    Evaluation current = evaluate(total, 0.0);
    if (!current.valid)
      return fail("the state at the start of the rest is not finite");
    const double initial_norm = current.norm;
    unsigned int linear_iterations = 0;
    bool fresh_tangent = false;
    constexpr unsigned int maximum_relaxed_steps = 5, maximum_returns_to_newton = 3;
    unsigned int relaxed_steps = 0, returns_to_newton = 0;
    // Anderson's history: the latest changes of the iterate (the soil's
    // increment with the body's position last) and of the direction.
    constexpr unsigned int anderson_depth = 8;
    std::vector<double> previous_x, previous_f;
    std::vector<std::vector<double>> x_changes, f_changes;
    // A new tangent at the next iteration, and no history of the old one's directions.
    const auto forget_tangent = [&] {
      linear_iterations += tangent->linear_iterations;
      tangent.reset();
      previous_x.clear();
      x_changes.clear();
      f_changes.clear();
    };
    // Back to the last accepted iterate (the engine holds the last trial), with a tangent made there.
    const auto restart_at_accepted_iterate = [&] {
      current = evaluate(total, body_total);
      forget_tangent();
    };
    const bool root = Utilities::MPI::this_mpi_process(m.communicator) == 0;
    // Over all ranks, the body's entry (the last, the same everywhere) counted once.
    const auto dot = [&](const std::vector<double> &a, const std::vector<double> &b) {
      double sum = 0.0;
      for (unsigned int i = 0; i + 1 < a.size(); ++i)
        sum += a[i] * b[i];
      if (root)
        sum += a.back() * b.back();
      return Utilities::MPI::sum(sum, m.communicator);
    };
    while (!converged(current))
      {
        if (report.iterations >= controls.maximum_iterations)
          {
            std::ostringstream reason;
            reason << "no static equilibrium within " << controls.maximum_iterations
                   << " Newton iterations (largest nodal force " << current.largest << " N, body "
                   << current.body << " N, tolerance " << controls.tolerance * controls.reference_force
                   << " N)";
            return fail(reason.str());
          }
        if (!tangent)
          {
            assemble_tangent();
            fresh_tangent = true;
            if (with_body && !tangent->with_body)
              return fail("the penetrator touches no soil: it has no static rest");
          }
        try
          {
            direction(current, step, body_step);
          }
        catch (const SolverControl::NoConvergence &)
          {
            if (!consistent)
              return fail("the linear solve of the elastic tangent did not converge");
            consistent = false;
            tangent.reset();
            continue;
          }
        ++report.iterations;

        // Anderson's acceleration of the fixed-point map x -> x + P R(x) of
        // the modified Newton iterations (P the tangent's inverse): the
        // step that best cancels the latest directions' changes, which the
        // elastic tangent alone takes hundreds of iterations to find where
        // the soil flows plastically.
        std::vector<double> x = total, f = step;
        x.push_back(body_total);
        f.push_back(body_step);
        if (!previous_x.empty())
          {
            std::vector<double> dx(x.size()), df(x.size());
            for (unsigned int i = 0; i < x.size(); ++i)
              {
                dx[i] = x[i] - previous_x[i];
                df[i] = f[i] - previous_f[i];
              }
            x_changes.push_back(std::move(dx));
            f_changes.push_back(std::move(df));
            if (x_changes.size() > anderson_depth)
              {
                x_changes.erase(x_changes.begin());
                f_changes.erase(f_changes.begin());
              }
          }
        previous_x = x;
        previous_f = f;
        std::vector<double> accelerated = f;
        if (!f_changes.empty())
          {
            const unsigned int depth = f_changes.size();
            FullMatrix<double> gram(depth, depth);
            Vector<double> projections(depth), weights(depth);
            for (unsigned int a = 0; a < depth; ++a)
              {
                projections(a) = dot(f_changes[a], f);
                for (unsigned int b = 0; b <= a; ++b)
                  gram(a, b) = gram(b, a) = dot(f_changes[a], f_changes[b]);
              }
            double trace_of_gram = 0.0;
            for (unsigned int a = 0; a < depth; ++a)
              trace_of_gram += gram(a, a);
            for (unsigned int a = 0; a < depth; ++a)
              gram(a, a) += 1e-12 * trace_of_gram;
            gram.gauss_jordan();
            gram.vmult(weights, projections);
            for (unsigned int a = 0; a < depth; ++a)
              for (unsigned int i = 0; i < accelerated.size(); ++i)
                accelerated[i] -= weights(a) * (x_changes[a][i] + f_changes[a][i]);
          }

        // The accelerated step, then backtracking along the plain direction;
        // the direction of a stale tangent that finds no decrease is tried
        // again with a fresh one.
        Evaluation trial;
        bool accepted = false;
        double fraction = 1.0;
        const auto try_step = [&](const std::vector<double> &full_step, const double scale) {
          std::vector<double> candidate = total;
          for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
            candidate[i] += scale * full_step[i];
          const double body_candidate = body_total + scale * full_step.back();
          trial = evaluate(candidate, body_candidate);
          if (trial.valid && trial.norm < (1.0 - 1e-4 * scale) * current.norm)
            {
              total = std::move(candidate);
              body_total = body_candidate;
              return true;
            }
          return false;
        };
        if (!f_changes.empty())
          accepted = try_step(accelerated, 1.0);
        if (!accepted)
          {
            x_changes.clear();
            f_changes.clear();
            for (unsigned int halving = 0; halving < 12 && !accepted; ++halving, fraction *= 0.5)
              accepted = try_step(f, fraction);
          }
        if (!accepted && consistent && relaxed_steps < maximum_relaxed_steps)
          {
            // A watchdog step: the full Newton step even though the norm rises
            // (a node that enters or leaves the contact within it), a few
            // times a solve; the iteration limit bounds any cycling.
            fraction = 1.0;
            std::vector<double> candidate = total;
            for (unsigned int i = 0; i < m.n_owned_dofs; ++i)
              candidate[i] += step[i];
            trial = evaluate(candidate, body_total + body_step);
            if (trial.valid && trial.norm < 10.0 * current.norm)
              {
                total = std::move(candidate);
                body_total += body_step;
                accepted = true;
                ++relaxed_steps;
              }
          }
        if (!accepted && consistent)
          {
            // The contact's active set changes within the Newton step, which
            // the tangent of the current one does not see: on with the
            // elastic tangent and Anderson's acceleration from the accepted iterate.
            consistent = false;
            restart_at_accepted_iterate();
            continue;
          }
        if (!accepted)
          {
            if (fresh_tangent && returns_to_newton < maximum_returns_to_newton)
              {
                // The elastic tangent stalls too: Newton again from here, where
                // the active set may have settled.
                ++returns_to_newton;
                consistent = true;
                relaxed_steps = 0;
                restart_at_accepted_iterate();
                continue;
              }
            if (fresh_tangent)
              return fail("the line search found no decrease of the residual along the Newton direction "
                          "with a fresh tangent (largest nodal force " +
                          std::to_string(current.largest) + " N)");
            restart_at_accepted_iterate();
            continue;
          }
        if (!(trial.norm < 1e3 * initial_norm))
          return fail("the residual diverges");
        const double ratio = trial.norm / current.norm;
        current = std::move(trial);
        fresh_tangent = false;
        if ((consistent || ratio > controls.tangent_refresh_ratio) && !converged(current))
          forget_tangent();
      }
    report.converged = true;
    report.final_residual = current.largest / controls.reference_force;
    report.body_displacement = body_total;
    report.linear_iterations = linear_iterations + (tangent ? tangent->linear_iterations : 0);
    report.wall_time = seconds_since(start);
    return report;
  }

  template <int dim>
  void ExplicitDynamics<dim>::Implementation::assemble_tangent(
      TrilinosWrappers::SparseMatrix &matrix, const AffineConstraints<double> &constraints,
      const DistributedVector *increment, const std::vector<materials::MaterialPointState> *start_states)
  {
    // The strain of each dof's shape function on the current configuration
    // with the step's kinematics (the hoop strain N / r, mean dilatation's
    // cell-mean volumetric part), contracted with the isotropic elastic
    // stiffness, or with @p increment from @p start_states with the
    // Mohr-Coulomb return's consistent tangent at every point that yields
    // (its rotation held), and a share of the elastic stiffness so that a
    // cell whose points all sit at the apex still holds together.
    constexpr double elastic_share = 0.01;
    const double lame = bulk_modulus - 2.0 / 3.0 * shear_modulus;
    const auto elastic = [&](const SymmetricTensor<2, 3> &a, const SymmetricTensor<2, 3> &b) {
      return lame * trace(a) * trace(b) + 2.0 * shear_modulus * (a * b);
    };
    const unsigned int n_cells = cell_active_index.size();
    FullMatrix<double> cell_matrix(dofs_per_cell, dofs_per_cell);
    std::vector<types::global_dof_index> global_dofs(dofs_per_cell);
    std::array<std::array<SymmetricTensor<2, 3>, dofs_per_cell>, n_points> strain;
    std::array<std::array<double, dofs_per_cell>, n_points> shape_value_over_radius{};
    std::array<std::array<std::array<double, dim>, n_vertices>, n_points> gradients;
    std::array<double, n_points> volume, radius;
    SymmetricTensor<4, 3> consistent;
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        CellStep step;
        gather_cell(c, 0.0, step);
        double cell_volume = 0.0;
        std::array<double, dofs_per_cell> mean_volumetric = {};
        for (unsigned int q = 0; q < n_points; ++q)
          {
            double jacobian[dim][dim] = {}, inverse[dim][dim];
            radius[q] = 0.0;
            for (unsigned int v = 0; v < n_vertices; ++v)
              {
                radius[q] += tables.value[q][v] * step.vertex_position[v][0];
                for (unsigned int i = 0; i < dim; ++i)
                  for (unsigned int j = 0; j < dim; ++j)
                    jacobian[i][j] += step.vertex_position[v][i] * tables.gradient[q][v][j];
              }
            const double det = invert<dim>(jacobian, inverse);
            volume[q] = std::abs(det) * tables.weight * (axisymmetric ? 2.0 * numbers::PI * radius[q] : 1.0);
            cell_volume += volume[q];
            for (unsigned int v = 0; v < n_vertices; ++v)
              {
                for (unsigned int j = 0; j < dim; ++j)
                  {
                    gradients[q][v][j] = 0.0;
                    for (unsigned int k = 0; k < dim; ++k)
                      gradients[q][v][j] += tables.gradient[q][v][k] * inverse[k][j];
                  }
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    SymmetricTensor<2, 3> e;
                    for (unsigned int j = 0; j < dim; ++j)
                      e[i][j] += (i == j ? 1.0 : 0.5) * gradients[q][v][j];
                    if (axisymmetric && i == 0)
                      {
                        shape_value_over_radius[q][v * dim] = tables.value[q][v] / radius[q];
                        e[2][2] = shape_value_over_radius[q][v * dim];
                      }
                    strain[q][v * dim + i] = e;
                    mean_volumetric[v * dim + i] += trace(e) * volume[q];
                  }
              }
          }
        if (parameters.mean_dilatation)
          for (unsigned int q = 0; q < n_points; ++q)
            for (unsigned int a = 0; a < dofs_per_cell; ++a)
              {
                const double shift = (mean_volumetric[a] / cell_volume - trace(strain[q][a])) / 3.0;
                for (unsigned int i = 0; i < 3; ++i)
                  strain[q][a][i][i] += shift;
              }

        const unsigned int *dofs = &cell_dofs[c * dofs_per_cell];
        cell_matrix = 0.0;
        for (unsigned int q = 0; q < n_points; ++q)
          {
            bool yields = false;
            if (increment != nullptr)
              {
                // The increment's gradient at the point as the step forms
                // it (update_material_point), its mean dilatation included.
                Tensor<2, 3> end_increment;
                double volumetric = 0.0, mean = 0.0;
                for (unsigned int a = 0; a < dofs_per_cell; ++a)
                  {
                    const double du = increment->local_element(dofs[a]);
                    const unsigned int v = a / dim, i = a % dim;
                    for (unsigned int j = 0; j < dim; ++j)
                      end_increment[i][j] += du * gradients[q][v][j];
                    if (axisymmetric && i == 0)
                      end_increment[2][2] += du * shape_value_over_radius[q][a];
                  }
                volumetric = trace(end_increment);
                for (unsigned int p = 0; p < n_points; ++p)
                  {
                    double volumetric_p = 0.0;
                    for (unsigned int a = 0; a < dofs_per_cell; ++a)
                      {
                        const double du = increment->local_element(dofs[a]);
                        const unsigned int v = a / dim, i = a % dim;
                        volumetric_p += du * (gradients[p][v][i] + (axisymmetric && i == 0
                                                                         ? shape_value_over_radius[p][a]
                                                                         : 0.0));
                      }
                    mean += volumetric_p * volume[p];
                  }
                mean /= cell_volume;
                if (parameters.mean_dilatation)
                  for (unsigned int i = 0; i < 3; ++i)
                    end_increment[i][i] += (mean - volumetric) / 3.0;
                materials::MaterialPointState state = (*start_states)[c * n_points + q];
                const materials::StressUpdateResult result =
                    material.update(materials::midpoint_gradient_from_end(end_increment), state, consistent);
                yields = result.return_type != materials::ReturnType::elastic;
              }
            for (unsigned int b = 0; b < dofs_per_cell; ++b)
              {
                const SymmetricTensor<2, 3> response = yields ? SymmetricTensor<2, 3>(consistent * strain[q][b])
                                                              : SymmetricTensor<2, 3>();
                for (unsigned int a = 0; a < dofs_per_cell; ++a)
                  cell_matrix(a, b) += (yields ? strain[q][a] * response + elastic_share *
                                                                               elastic(strain[q][a], strain[q][b])
                                               : elastic(strain[q][a], strain[q][b])) *
                                       volume[q];
              }
          }
        for (unsigned int a = 0; a < dofs_per_cell; ++a)
          global_dofs[a] = partitioner->local_to_global(dofs[a]);
        constraints.distribute_local_to_global(cell_matrix, global_dofs, matrix);
      }
  }

  template StaticRestReport ExplicitDynamics<2>::solve_static_rest(StaticRestCoupling<2> *,
                                                                   const StaticRestControls &);
  template StaticRestReport ExplicitDynamics<3>::solve_static_rest(StaticRestCoupling<3> *,
                                                                   const StaticRestControls &);
} // namespace penetrator::solver
