#pragma once

#include "solver/explicit_dynamics.h"

#include <mpi.h>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace penetrator::solver
{
  /** What one state transfer did, for the remeshing table and the tests. */
  struct StateTransferReport
  {
    double old_mass = 0.0;       ///< soil mass on the old mesh, kg
    double projected_mass = 0.0; ///< mass of the projected density on the new mesh before its correction, kg
    double new_mass = 0.0;       ///< soil mass on the new mesh, kg (old_mass up to round-off)
    double old_stored_energy = 0.0;             ///< elastic energy stored on the old mesh, J
    double new_stored_energy = 0.0;             ///< elastic energy stored on the new mesh, J
    unsigned int largest_solver_iterations = 0; ///< of the projections' conjugate-gradient solves
    /// New points outside the old mesh (a remeshed boundary cuts corners), evaluated at a point pulled
    /// inside.
    unsigned long long points_pulled_inside = 0;
  };

  /**
   * Carries the soil's state from `old_engine`, on `old_triangulation`, to
   * `new_engine`, built on a new mesh of the old one's current configuration,
   * and starts the new engine from it (ExplicitDynamics::
   * start_from_carried_state).
   *
   * Method: each quadrature-point quantity (the six stress components, the
   * equivalent plastic strain, the plastic volumetric strain and the
   * density) is L2-projected onto the continuous Q1 field of the old mesh in
   * its current configuration, M f = sum_q N(x_q) value_q dV_q with the
   * engine's own Gauss points and volumes (so a field Q1 can represent, a
   * linear stress in particular, comes back exactly), the consistent mass
   * matrix M solved by conjugate gradients with Trilinos' algebraic
   * multigrid; the projected fields are then evaluated at the new mesh's
   * Gauss points across ranks (deal.II's RemotePointEvaluation on the old
   * mesh moved by its displacement). The nodal velocities are Q1 fields
   * already and are interpolated at the new vertices. The equivalent plastic
   * strain is kept non-negative. The densities are scaled by one factor so
   * that the total mass is the old one (the projection and the new boundary
   * change it slightly; StateTransferReport::projected_mass says by how much).
   *
   * A new point outside the old mesh (where the new boundary cuts a concave
   * corner of the old one) is evaluated at a point moved halfway to its
   * cell's centre, up to four times; a point still outside throws
   * std::runtime_error on every rank. Collective over `communicator`.
   */
  template <int dim>
  StateTransferReport transfer_state(const ExplicitDynamics<dim> &old_engine,
                                     const dealii::Triangulation<dim, dim> &old_triangulation,
                                     ExplicitDynamics<dim> &new_engine, MPI_Comm communicator);
} // namespace penetrator::solver
