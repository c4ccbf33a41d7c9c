#pragma once

#include "impact/blow_sequence_parameters.h"
#include "impact/run_parameters.h"

#include <functional>
#include <memory>
#include <mpi.h>
#include <string>
#include <vector>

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
    double min_scaled_jacobian = 0.0; ///< of the soil mesh at rest
  };

  /**
   * One row of the finite-element resistance curve (fe_resistance.csv): the
   * axial contact force on the pushed penetrator at a tip depth, split by
   * the part of the surface the soil touches, and the energies since the
   * push began; SI units, of the whole body of revolution.
   */
  struct ResistanceSample
  {
    double depth = 0.0;       ///< tip depth below the original surface, m
    double nose_force = 0.0;  ///< N, positive when the soil resists the penetration
    double shell_force = 0.0; ///< N (the top face counts for the shell)
    double total_force = 0.0; ///< N, the force summed by the contact (= nose + shell)
    double kinetic_energy = 0.0; ///< soil and penetrator now, J
    double plastic_work = 0.0;   ///< plastic dissipation in the soil since the push began, J
    double drive_work = 0.0;     ///< work of the drive on the penetrator since the push began, J
    unsigned int steps = 0;      ///< since the push began
    double time = 0.0;           ///< simulated time since the push began, s
  };

  /** What FiniteElementPenetration::push_at_constant_speed() did. */
  struct ResistanceCurve
  {
    std::vector<ResistanceSample> samples;
    /// Why the push stopped: the maximum depth, or the engine's error (an inverted element).
    std::string stop_reason;
    bool reached_maximum_depth = false;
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
    /** Cells of the soil mesh. */
    unsigned long long n_cells() const;

    /**
     * The quasi-static resistance curve: from its present position the
     * penetrator is pushed down at @p push_speed (m/s) whatever the force
     * (PenetratorContact::prescribe_axial_velocity()), and a record is made
     * at the start and at the first step at or past each further @p
     * recording_interval (m) of depth, handed to @p on_record as it is made.
     * The push stops at the tip depth @p maximum_depth (m) or when an
     * element would turn inside out (the engine's std::runtime_error, whose
     * message becomes the stop reason); the records made are returned either
     * way. Afterwards the penetrator stays driven: strike() and settle() are
     * not for this object any more. Collective.
     */
    ResistanceCurve push_at_constant_speed(double push_speed, double maximum_depth,
                                           double recording_interval,
                                           const std::function<void(const ResistanceSample &)> &on_record);

  private:
    struct Implementation;
    std::unique_ptr<Implementation> impl;
  };
} // namespace penetrator::impact
