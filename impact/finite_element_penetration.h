#pragma once

#include "impact/blow_sequence_parameters.h"
#include "impact/run_parameters.h"

#include <functional>
#include <memory>
#include <mpi.h>

namespace penetrator::impact
{
  /**
   * Where a blow's steps go. The penetration runs from the strike through
   * the rebounds and re-landings that still yield the soil, to the first
   * stop (velocity reversal from down to up) whose descent did less plastic
   * work than Blow sequence/Elastic re-landing fraction of W; the settling
   * from there to rest, in full dynamics or damped (Blow sequence/Settling).
   * Rebound flights of a penetrator clear of a quiet soil are not stepped
   * (flight_time; included in the phases' times).
   */
  struct BlowPhases
  {
    /// The penetrator's stops (velocity reversals from down to up) in the penetration.
    unsigned int stops = 0;
    unsigned int penetration_steps = 0;
    double penetration_time = 0.0; ///< s
    double first_stop_depth = 0.0; ///< tip depth at the first stop, m
    unsigned int settling_steps = 0;
    double settling_time = 0.0; ///< s, stepped
    double flight_time = 0.0;   ///< s, ballistic, not stepped
  };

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
    double elastic_energy_change = 0.0; ///< soil stresses, far-field springs and contact springs
    double kinetic_energy_change = 0.0; ///< soil and penetrator, after the strike to rest
    /// Work of gravity on soil and penetrator and of the supports that carry the soil's weight.
    double gravity_work = 0.0;
    /// Work of the bulk viscosity, booked at the quadrature points.
    double viscous_work = 0.0;
    /// Work of the settling damping on soil and penetrator.
    double damping_work = 0.0;
    /**
     * impact_energy - (plastic + viscous + friction + absorbed + elastic
     * change + kinetic change - gravity work), every term booked where it
     * arises: what the audit cannot account for (time discretisation, and
     * any error in the forces or the stress update).
     */
    double energy_residual = 0.0;
    /// Work of the (frictionless) guide rod on the soil, J; part of the contact's terms.
    double rod_work = 0.0;
    /// Largest sum of the rod's radial ring forces on the soil during the blow, N.
    double peak_rod_force = 0.0;
    /// Mean vertical displacement of the soil's bottom boundary at rest, m (positive up).
    double bottom_displacement = 0.0;
    /// Its change over the blow, m.
    double bottom_drift = 0.0;
    double simulated_time = 0.0; ///< s, stepped and ballistic
    unsigned int steps = 0;
    BlowPhases phases;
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
