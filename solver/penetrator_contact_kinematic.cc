// The kinematic method of PenetratorContact (ContactParameters::Method::kinematic):
// the contact forces that put the soil nodes the predictor drives into the
// obstacle back on its surface at the next step, solved together with the
// penetrator's reaction.
//
// Why: a penalty spring on a node gives it a contact mode of a few steps, and
// each crossing of the surface mis-books part of the node's kinetic energy
// (stored 1/2 k g^2 against trapezoidal work); on remeshed or badly graded
// boundaries the nodes bounce on the springs and the audit drifts. The
// kinematic force has no stiffness: a node that reaches the surface stops on
// it (a perfectly plastic impact, whose energy loss is booked exactly), a
// node pressed on it by the soil stays on it, a node pulled away leaves it.
//
// The step (the engine's central differences, with h the next step, the
// engine's stable step, and hv = (dt + h) / 2 its velocity step): a node of
// mass m with free force F (everything but the contact, ExplicitDynamics::
// free_nodal_forces()) and the contact force lambda n (n the obstacle's
// outward normal at the node's current position) moves to
//   x'' = x + h (v + hv (F + lambda P n) / m),  P the node's free directions,
// the body (mass M, free directions P_b, free acceleration a_0: weight and
// the settling damper) to x_b'' = x_b + h (v_b + hv (a_0 - sum_j lambda_j
// P_b n_j / M)). With the gap linearised about the current one, g'' = 0 for
// the nodes in contact reads
//   (W + U U^T / M) lambda = r,  W = diag(|P n_i|^2 / m_i),  U_i = P_b n_i,
//   r_i = -g''_free,i / (h hv),
// g''_free the predicted gap without contact forces; U is dim columns wide
// at most (the body translates), so Woodbury (Sherman-Morrison for the
// axial penetrator) solves it in closed form:
//   s = (M I + U^T W^-1 U)^-1 U^T W^-1 r,  lambda_i = (r_i - U_i . s) / w_i,
// and s is the body's acceleration from the normal forces (sum_j lambda_j
// U_j = M s). The two sums are made in fixed point, so that s and with it
// every lambda_i are bit for bit the same on any number of ranks. Nodes with
// lambda_i <= 0 would be pulled onto the surface: they are released and the
// solve repeated (they only ever leave, so it ends).
//
// Friction: the tangential force that stops the node's tangential motion
// relative to the obstacle at the next half step, m / hv times that motion,
// capped at tan(delta) lambda (slip); the body's reaction to it is applied
// but not solved for (M is hundreds of times a node's mass). The rod is
// frictionless, as in the penalty method.
#include "solver/penetrator_contact_implementation.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/tensor.h>
#include <limits>
#include <mpi.h>

namespace penetrator::solver
{
  template <int dim>
  void PenetratorContact<dim>::Implementation::kinematic_forces(
      const double time_step, const Tensor<1, dim> &body_displacement, const std::vector<Point<dim>> &positions,
      const std::vector<Tensor<1, dim>> &velocities, std::vector<Tensor<1, dim>> &forces,
      std::array<std::int64_t, dim + 3> &local_sums, double &deepest_start)
  {
    const unsigned int n_nodes = masses.size();
    engine.free_nodal_forces(free_forces, free_node_directions);

    // The next step is the engine's stable step of the configuration the
    // callback sees (advance() without a step takes it); a caller that
    // imposes another step leaves a small gap or overlap, corrected at the
    // step after.
    const double next_step = engine.stable_time_step();
    const double this_step = time_step > 0.0 ? time_step : state.previous_time_step;
    const double velocity_step = 0.5 * (this_step + next_step);
    const double reach = next_step * velocity_step;

    // A driven body does not react: infinitely heavy for the solve.
    const bool body_reacts = !velocity_prescribed;
    Tensor<1, dim> body_free_acceleration;
    if (body_reacts)
      {
        body_free_acceleration[dim - 1] = -body.gravity;
        // The settling damper acts only while in contact; predicting with it
        // is right whenever the correction matters.
        body_free_acceleration -= body_damping * state.velocity / body.mass;
        body_free_acceleration = free_part(body_free_acceleration);
      }
    const Tensor<1, dim> body_predicted_velocity = state.velocity + velocity_step * body_free_acceleration;

    // Per node: the obstacle, its normal, the right-hand side r_i, w_i and U_i.
    std::vector<Obstacle> obstacle(n_nodes, Obstacle::none);
    std::vector<Tensor<1, dim>> normal(n_nodes), coupling(n_nodes), predicted_velocity(n_nodes);
    std::vector<double> gap(n_nodes), rhs(n_nodes, 0.0), weight(n_nodes, 0.0), lambda(n_nodes, 0.0);
    std::vector<char> active(n_nodes, 0);
    unsigned int n_local_active = 0;
    for (unsigned int i = 0; i < n_nodes; ++i)
      {
        obstacle[i] = closest_obstacle(positions[i], gap[i], normal[i], local_sums[dim + 1], deepest_start);
        if (obstacle[i] == Obstacle::none)
          continue;
        Tensor<1, dim> free_normal;
        for (unsigned int d = 0; d < dim; ++d)
          if (free_node_directions[i][d])
            free_normal[d] = normal[i][d];
        predicted_velocity[i] = velocities[i] + (velocity_step / masses[i]) * free_forces[i];
        const Tensor<1, dim> relative =
            predicted_velocity[i] -
            (obstacle[i] == Obstacle::penetrator ? body_predicted_velocity : Tensor<1, dim>());
        const double free_gap = gap[i] + next_step * (normal[i] * relative);
        weight[i] = free_normal.norm_square() / masses[i];
        if (!(free_gap < 0.0) || !(weight[i] > 0.0))
          continue;
        rhs[i] = -free_gap / reach;
        if (obstacle[i] == Obstacle::penetrator && body_reacts)
          coupling[i] = free_part(normal[i]);
        active[i] = 1;
        ++n_local_active;
      }

    // Fixed-point quanta of the two sums: 2^-40 of the body's mass (kg) for
    // U^T W^-1 U, the body's force quantum (N) for U^T W^-1 r; both far below
    // what the solve resolves, far above int64 overflow for any soil node.
    const double mass_quantum = std::ldexp(1.0, std::ilogb(body.mass) - 40);
    constexpr unsigned int n_matrix = dim * dim, n_sums = dim * dim + dim + 2;
    Tensor<1, dim> body_response; // s
    unsigned int n_dropped = 0;
    for (unsigned int iteration = 0;; ++iteration)
      {
        std::array<std::int64_t, n_sums> local = {}, global;
        for (unsigned int i = 0; i < n_nodes; ++i)
          if (active[i] && coupling[i] != Tensor<1, dim>())
            for (unsigned int a = 0; a < dim; ++a)
              {
                for (unsigned int b = 0; b < dim; ++b)
                  local[a * dim + b] +=
                      std::llrint(coupling[i][a] * coupling[i][b] / weight[i] / mass_quantum);
                local[n_matrix + a] += std::llrint(coupling[i][a] * rhs[i] / weight[i] / force_quantum);
              }
        local[n_sums - 2] = n_local_active;
        local[n_sums - 1] = n_dropped;
        MPI_Allreduce(local.data(), global.data(), n_sums, MPI_INT64_T, MPI_SUM, communicator);
        // Nothing in contact, or no node released by the last solve: the
        // last solve stands (the sums are the same as its own).
        if (global[n_sums - 2] == 0 || (iteration > 0 && global[n_sums - 1] == 0))
          break;
        // A node can only leave, so this ends within n_nodes passes; the cap
        // guards against a cycle through round-off, alike on every rank.
        if (iteration == 100)
          break;

        Tensor<2, dim> matrix;
        Tensor<1, dim> right_hand_side;
        for (unsigned int a = 0; a < dim; ++a)
          {
            for (unsigned int b = 0; b < dim; ++b)
              matrix[a][b] = static_cast<double>(global[a * dim + b]) * mass_quantum;
            matrix[a][a] += body.mass;
            right_hand_side[a] = static_cast<double>(global[n_matrix + a]) * force_quantum;
          }
        body_response = invert(matrix) * right_hand_side;

        n_dropped = 0;
        for (unsigned int i = 0; i < n_nodes; ++i)
          if (active[i])
            {
              lambda[i] = (rhs[i] - coupling[i] * body_response) / weight[i];
              if (!(lambda[i] > 0.0))
                {
                  lambda[i] = 0.0;
                  active[i] = 0;
                  --n_local_active;
                  ++n_dropped;
                }
            }
      }

    const Tensor<1, dim> body_velocity_after = body_predicted_velocity - velocity_step * body_response;
    for (unsigned int i = 0; i < n_nodes; ++i)
      {
        Tensor<1, dim> normal_force, tangential, rod_force;
        if (active[i] && lambda[i] > 0.0)
          {
            normal_force = lambda[i] * normal[i];
            for (unsigned int d = 0; d < dim; ++d)
              if (!free_node_directions[i][d])
                normal_force[d] = 0.0;
            if (obstacle[i] == Obstacle::penetrator && friction_coefficient > 0.0)
              {
                const Tensor<1, dim> velocity_after =
                    predicted_velocity[i] + (velocity_step / masses[i]) * normal_force;
                Tensor<1, dim> slip_velocity = velocity_after - body_velocity_after;
                slip_velocity -= (slip_velocity * normal[i]) * normal[i];
                tangential = -(masses[i] / velocity_step) * slip_velocity;
                for (unsigned int d = 0; d < dim; ++d)
                  if (!free_node_directions[i][d])
                    tangential[d] = 0.0;
                tangential -= (tangential * normal[i]) * normal[i];
                const double cap = friction_coefficient * lambda[i];
                const double size = tangential.norm();
                if (size > cap)
                  tangential *= cap / size;
              }
            if (obstacle[i] == Obstacle::guide_rod)
              rod_force = normal_force;
            penetration[i] = std::max(-gap[i], 0.0);
            local_sums[dim] += 1;
          }
        else
          penetration[i] = 0.0;
        const Tensor<1, dim> force = normal_force + tangential;

        // The midpoint rule of the engine, split by what the forces act on:
        // the rod's on the node's motion, the penetrator's on the motion
        // relative to the body (the body's share is its work_on_body).
        const Tensor<1, dim> node_displacement = time_step * velocities[i];
        const Tensor<1, dim> relative_displacement = node_displacement - body_displacement;
        const Tensor<1, dim> previous_penetrator = previous_force[i] - previous_rod_force[i];
        const Tensor<1, dim> previous_tangential = tangential_force[i];
        const Tensor<1, dim> previous_normal = previous_penetrator - previous_tangential;
        const Tensor<1, dim> penetrator_normal = normal_force - rod_force;
        local_correction -= 0.5 * ((previous_rod_force[i] + rod_force) * node_displacement) +
                            0.5 * ((previous_normal + penetrator_normal) * relative_displacement);
        local_friction -= 0.5 * ((previous_tangential + tangential) * relative_displacement);
        local_work_on_soil += 0.5 * ((previous_force[i] + force) * node_displacement);
        local_rod_work += 0.5 * ((previous_rod_force[i] + rod_force) * node_displacement);

        if (obstacle[i] == Obstacle::penetrator)
          for (unsigned int d = 0; d < dim; ++d)
            local_sums[d] -= std::llrint(force[d] / force_quantum);
        else if (rod_force != Tensor<1, dim>())
          local_sums[dim + 2] += std::llrint(lambda[i] / force_quantum);

        forces[i] = force;
        previous_force[i] = force;
        previous_rod_force[i] = rod_force;
        tangential_force[i] = tangential;
      }
  }

  template void PenetratorContact<2>::Implementation::kinematic_forces(
      double, const Tensor<1, 2> &, const std::vector<Point<2>> &, const std::vector<Tensor<1, 2>> &,
      std::vector<Tensor<1, 2>> &, std::array<std::int64_t, 5> &, double &);
  template void PenetratorContact<3>::Implementation::kinematic_forces(
      double, const Tensor<1, 3> &, const std::vector<Point<3>> &, const std::vector<Tensor<1, 3>> &,
      std::vector<Tensor<1, 3>> &, std::array<std::int64_t, 6> &, double &);
} // namespace penetrator::solver
