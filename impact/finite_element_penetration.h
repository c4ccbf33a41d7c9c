#pragma once

#include "impact/blow_sequence_parameters.h"
#include "impact/run_parameters.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mpi.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace penetrator::impact
{
  /**
   * Where a blow's steps go. The penetration runs from the strike to the
   * first stop (velocity reversal from down to up) or, with Blow sequence/
   * Penetration phase = plastic re-landings, through the rebounds and
   * re-landings that still yield the soil; the settling from there to rest,
   * in full dynamics or damped (Blow sequence/Settling).
   * Rebound flights of a penetrator clear of a quiet soil are not stepped
   * (flight_time; included in the phases' times).
   */
  /** How a blow came to rest (the rest_method column of depth_vs_impact.csv, to_string()). */
  enum class RestMethod : std::uint8_t
  {
    full_dynamics,   ///< Blow sequence/Settling = full dynamics
    damped_settling, ///< Blow sequence/Rest = damped settling
    static_solve,    ///< Blow sequence/Rest = static solve, converged
    /// Rest = static solve did not converge: the damped settling from the same state
    damped_settling_after_static_solve,
    /// Rest = damped settling then static solve, its static solve converged
    damped_settling_then_static_solve
  };

  /// "full dynamics", "damped settling", "static solve", "damped settling after static solve",
  /// "damped settling then static solve".
  const char *to_string(RestMethod method);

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
    RestMethod rest_method = RestMethod::damped_settling;
    /// The static solve's Newton iterations (those of a failed solve too), 0 without one.
    unsigned int rest_iterations = 0;
    /// Its largest free nodal force at the end over the blow's larger of peak force and weight.
    double rest_residual = 0.0;
    /// The energy the converged static solve took out (kinetic energy and unbalanced work), J.
    double rest_energy = 0.0;
    double rest_wall_time = 0.0; ///< s, of the static solve (converged or not)
    /// How much deeper the converged static solve put the penetrator (m; negative: it rose).
    double rest_depth_change = 0.0;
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
    /// Energy the kinematic contact's corrections took out (perfectly plastic node impacts), J; 0 for the
    /// penalty.
    double contact_correction_work = 0.0;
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
     * impact_energy - (plastic + viscous + friction + contact correction + absorbed + elastic
     * change + kinetic change - gravity work), every term booked where it
     * arises: what the audit cannot account for (time discretisation, and
     * any error in the forces or the stress update).
     */
    double energy_residual = 0.0;
    /// Work of the (frictionless) guide rod on the soil, J; part of the contact's terms.
    double rod_work = 0.0;
    /// Largest sum of the rod's radial ring forces on the soil during the blow, N.
    double peak_rod_force = 0.0;
    /// Mean vertical displacement of the soil's bottom boundary at rest, m (base::positive up).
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
    /**
     * The sideways (x) contact force on the penetrator of the largest
     * magnitude during the blow, with its sign, N; the penetrator moves
     * sideways in the 3D half cylinder only (0 in the other geometries).
     */
    double peak_lateral_force = 0.0;
    double lateral_offset = 0.0; ///< the penetrator's axis from the soil's (x) at rest, m
    /// Why the static solve failed, one sentence for the run log (empty otherwise; not in the checkpoint).
    std::string rest_failure;
  };

  /**
   * One row of the finite-element resistance curve (fe_resistance.csv): the
   * axial contact force on the pushed penetrator at a tip depth, split by
   * the part of the surface the soil touches, and the energies since the
   * push began; SI units, of the whole body of revolution.
   */
  struct ResistanceSample
  {
    double depth = 0.0;          ///< tip depth below the original surface, m
    double nose_force = 0.0;     ///< N, base::positive when the soil resists the penetration
    double shell_force = 0.0;    ///< N (the top face counts for the shell)
    double total_force = 0.0;    ///< N, the force summed by the contact (= nose + shell)
    double kinetic_energy = 0.0; ///< soil and penetrator now, J
    double plastic_work = 0.0;   ///< plastic dissipation in the soil since the push began, J
    double drive_work = 0.0;     ///< work of the drive on the penetrator since the push began, J
    unsigned int steps = 0;      ///< since the push began
    double time = 0.0;           ///< simulated time since the push began, s
  };

  /** How a remesh ended: the outcome column of remeshing.csv (to_string() in remeshing_table.h). */
  enum class RemeshOutcome : std::uint8_t
  {
    accepted,        ///< the run goes on with the new mesh
    worse_mesh,      ///< a smaller scaled Jacobian than the current mesh's (Remeshing/Reject a worse mesh)
    meshing_failed,  ///< the outline, gmsh or the new triangulation failed
    transfer_failed, ///< the new engine or the state transfer failed (e.g. a point outside the old mesh)
    reequilibration_failed ///< the contact on the new mesh or its damped re-equilibration failed
  };

  /**
   * What one remesh did (a row of remeshing.csv), SI units: the meshes, what
   * the state transfer changed, and the damped re-equilibration after it.
   */
  struct RemeshRecord
  {
    unsigned int blow = 0; ///< the remesh follows this blow, or is made within it (within_blow)
    /**
     * Anything but accepted: the run kept the current mesh and state,
     * untouched; the "after" cells and quality are the refused mesh's (0
     * when meshing failed), the energies, masses and forces describe the
     * kept state, and the transfer's and re-equilibration's columns are 0.
     */
    RemeshOutcome outcome = RemeshOutcome::accepted;
    /**
     * Made within blow `blow` (Remeshing/Remesh within a blow), in motion:
     * no re-equilibration (its columns are 0), the "after" force is the
     * contact's at the first step on the new mesh, and remeshing_energy
     * includes the contact springs' energy the new contact starts without.
     */
    bool within_blow = false;
    /// Why the remesh was refused, one sentence for the run log (empty when accepted; not in remeshing.csv).
    std::string refusal_reason;
    bool accepted() const { return outcome == RemeshOutcome::accepted; }
    unsigned long long cells_before = 0, cells_after = 0;
    double min_scaled_jacobian_before = 0.0, min_scaled_jacobian_after = 0.0;
    double max_aspect_ratio_before = 0.0, max_aspect_ratio_after = 0.0;
    double axial_force_before = 0.0;   ///< contact force on the penetrator at rest on the old mesh, N
    double axial_force_after = 0.0;    ///< the same at rest after the re-equilibration, N
    double stored_energy_before = 0.0; ///< elastic energy of the soil on the old mesh, J
    double stored_energy_after = 0.0;  ///< the same right after the transfer, J
    double mass_before = 0.0;          ///< soil mass, kg
    double projected_mass = 0.0; ///< of the transferred density on the new mesh before its correction, kg
    double mass_after = 0.0;     ///< soil mass on the new mesh, kg
    /// Kinetic plus stored energy the transfer added, J; the returned energy (released) is part of it.
    double remeshing_energy = 0.0;
    /// Elastic energy released by returning transferred stresses onto the yield surface, J
    /// (StateTransferReport).
    double returned_energy = 0.0;
    unsigned long long points_returned = 0; ///< new points whose stress was returned (StateTransferReport)
    unsigned long long points_pulled_inside = 0; ///< new points outside the old mesh (StateTransferReport)
    /// New boundary vertices put back on the penetrator where the old soil touched it
    /// (geometry::ContactBoundarySnap).
    unsigned int contact_vertices_moved = 0;
    double largest_contact_move = 0.0; ///< the largest of those moves, m
    /// The damped re-equilibration on the new mesh, from the transfer to rest.
    BlowRecord reequilibration;
    double wall_time = 0.0; ///< s, meshing, transfer and re-equilibration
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
   * A blow stopped because its mesh can no longer follow it: a cell's
   * smallest scaled Jacobian reached Remeshing/Quality floor within a blow
   * (0 without remeshing: a non-convex cell), or an element turned inside
   * out in a step; the message names the blow and the worst cell's scaled
   * Jacobian and position. The model's state is that of the moment, not at
   * rest: the run goes back to its last checkpoint. Thrown on every rank
   * alike.
   */
  class UnsoundMeshError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * The finite-element model of the run: the soil mesh of "Soil domain"
   * and "Mesh" (axisymmetric, or a quarter cylinder with Soil domain/
   * Geometry = 3D) in geostatic equilibrium, the explicit engine, and the
   * rigid penetrator in contact with it, struck blow after blow. Forces and
   * energies are those of the whole body in either geometry. All members are
   * collective over the communicator.
   */
  class FiniteElementPenetration
  {
  public:
    FiniteElementPenetration(const RunParameters &parameters, MPI_Comm communicator);
    /**
     * The model as the checkpoint directory @p checkpoint holds it
     * (save_checkpoint()): the soil mesh of the moment, the soil's and the
     * contact's state, the ParaView and plastic-zone series, so that it goes
     * on bit for bit like the model that saved it. @p parameters must be
     * those of that run, and the ranks as many. Throws std::invalid_argument
     * on every rank alike, naming what does not match, for a missing,
     * damaged or foreign checkpoint.
     */
    FiniteElementPenetration(const RunParameters &parameters, MPI_Comm communicator,
                             const std::filesystem::path &checkpoint);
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
     * rest in time, and UnsoundMeshError when the mesh cannot follow the
     * blow. @p frame_writer is called during the blow at the sub-blow frame
     * times (time since the blow in s).
     */
    BlowRecord strike(unsigned int blow, const std::function<void(double time_in_blow)> &frame_writer);

    /**
     * Remeshes the soil at rest after blow @p blow (Remeshing): the outline
     * of its current configuration meshed anew by gmsh with the sizes of
     * Mesh, the fine zone reaching Remeshing/Fine zone below the tip beneath
     * the tip; the state carried over by solver::transfer_state; the
     * penetrator put on the new mesh as it was; then a damped
     * re-equilibration to rest. The run's time, energies and ParaView series
     * go on.
     *
     * A remesh never ends a run: the new mesh, engine and contact are built
     * aside and take the place of the current ones only when all went well.
     * The run goes on with the current mesh, engine, contact and state,
     * untouched, when the new mesh is worse (with Remeshing/Reject a worse
     * mesh: a smaller smallest scaled Jacobian; not with @p take_a_worse_mesh,
     * for a current mesh that cannot follow the next blow), or when meshing, the
     * transfer or the re-equilibration fails on any rank (every rank
     * agrees, base::first_failed_rank); RemeshRecord::outcome says which,
     * RemeshRecord::refusal_reason why. Axisymmetric models only
     * (parse_run_parameters() refuses Remeshing in 3D): std::logic_error in 3D.
     *
     * Fault injection, for tests only (tests/impact/
     * remeshing_failure_run_test.cc): the environment variable
     * PENETRATOR_FAIL_REMESH=meshing or =transfer makes every remesh fail at
     * that stage, =meshing:B or =transfer:B only the remesh after blow B;
     * "meshing" fails as if gmsh threw on rank 0, "transfer" as if the
     * transfer threw on the last rank only, after it started the new engine.
     * Another value throws std::invalid_argument naming the variable.
     */
    RemeshRecord remesh(unsigned int blow, bool take_a_worse_mesh = false);

    /**
     * The remeshes made within the blows struck since the last call
     * (Remeshing/Remesh within a blow), in order, and forgets them.
     */
    std::vector<RemeshRecord> take_remeshes_within_blows();

    /**
     * Writes the model's state into @p checkpoint, a directory being written
     * (base::CheckpointWriter::begin()): every rank its
     * soil_rank_RRRR.bin (engine and contact), rank 0 soil_model.bin (the
     * mesh, the far field's offset, the output series). Collective; the
     * files are closed on return.
     */
    void save_checkpoint(const std::filesystem::path &checkpoint) const;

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
    /** The same when the current mesh was made (the run's start or its last remesh), s. */
    double fresh_mesh_stable_time_step() const;
    /** Cells of the soil mesh. */
    unsigned long long n_cells() const;
    /**
     * The smallest cell density of the soil now, kg/m^3
     * (solver::ExplicitDynamics::lowest_density()), which a bounded
     * dilatancy keeps near Soil/Minimum density or above. Collective;
     * implemented in impact/finite_element_soil_density.cc.
     */
    double lowest_soil_density() const;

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
    ResistanceCurve push_at_constant_speed(double push_speed, double maximum_depth, double recording_interval,
                                           const std::function<void(const ResistanceSample &)> &on_record);

  private:
    struct Implementation;
    std::unique_ptr<Implementation> impl;
  };
} // namespace penetrator::impact
