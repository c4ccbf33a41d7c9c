#pragma once

#include "impact/blow_sequence_parameters.h"
#include "impact/run_parameters.h"

#include <functional>
#include <memory>
#include <mpi.h>

namespace penetrator::impact
{
  /**
   * What one blow did, in SI units; energies of the whole body of revolution,
   * summed over the blow (from the strike to rest).
   */
  struct BlowRecord
  {
    /// 0 is the settling under the penetrator's weight before the first blow.
    unsigned int blow = 0;
    double depth = 0.0;         ///< tip depth at rest, m
    double increment = 0.0;     ///< depth change over the blow, m
    double peak_force = 0.0;    ///< largest axial contact force on the penetrator, N
    double impact_energy = 0.0; ///< kinetic energy the blow gave the penetrator, J
    double plastic_work = 0.0;
    double friction_work = 0.0;
    double absorbed = 0.0;              ///< by the absorbing far boundaries
    double elastic_energy_change = 0.0; ///< soil stresses plus contact springs
    double kinetic_energy_change = 0.0; ///< soil and penetrator, after the strike to rest
    /// Work of gravity on soil and penetrator and of the supports that carry the soil's weight.
    double gravity_work = 0.0;
    /// Internal work neither stored nor plastic (bulk viscosity, mostly); part of the residual.
    double viscous_work = 0.0;
    /**
     * impact_energy - (plastic + friction + absorbed + elastic change +
     * kinetic change - gravity work): what the audit cannot account for.
     */
    double energy_residual = 0.0;
    double simulated_time = 0.0; ///< s
    unsigned int steps = 0;
    /// Of the soil mesh in its current (deformed) configuration at rest
    /// (solver::compute_current_mesh_quality).
    double min_scaled_jacobian = 0.0;
    double max_aspect_ratio = 0.0; ///< of the same mesh, longest over shortest cell edge
  };

  /**
   * The finite-element model of the run: the axisymmetric soil mesh of
   * "Soil domain" and "Mesh" in geostatic equilibrium, the explicit engine,
   * and the rigid penetrator in contact with it, struck blow after blow.
   * All members are collective over the communicator.
   */
  class FiniteElementPenetration
  {
  public:
    FiniteElementPenetration(const RunParameters &parameters, MPI_Comm communicator);
    ~FiniteElementPenetration();
    FiniteElementPenetration(const FiniteElementPenetration &) = delete;
    FiniteElementPenetration &operator=(const FiniteElementPenetration &) = delete;

    /**
     * Blow 0: the penetrator, released at rest at its initial embedment,
     * sinks under its own weight (with Impacts/Include weight) until at rest.
     */
    BlowRecord settle();
    /**
     * Blow k: the penetrator at rest receives V = sqrt(2 W / M) downwards and
     * the run goes on until everything is at rest. Throws std::runtime_error
     * naming Blow sequence/Maximum blow duration when it does not come to
     * rest in time. @p frame_writer is called during the blow at the
     * sub-blow frame times (time since the blow in s).
     */
    BlowRecord strike(unsigned int blow, const std::function<void(double time_in_blow)> &frame_writer);

    double tip_depth() const;
    /**
     * Writes frame @p frame with time value @p time_value into
     * Output/Output directory: the soil
     * (solution.pvd), the penetrator surface at its position (penetrator.pvd),
     * and the solver's plastic-zone measure as a row of plastic_zone_solver.csv.
     */
    void write_frame(unsigned int frame, double time_value);
    /** Stable time step of the soil's current mesh, s (the engine's, safety factor included). */
    double stable_time_step() const;
    /** Cells of the soil mesh. */
    unsigned long long n_cells() const;

  private:
    struct Implementation;
    std::unique_ptr<Implementation> impl;
  };
} // namespace penetrator::impact
