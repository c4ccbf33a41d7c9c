#pragma once

#include "impact/remeshing_parameters.h"
#include "impact/resistance_curve_parameters.h"

namespace dealii
{
  class ParameterHandler;
}

namespace penetrator::impact
{
  /**
   * How the finite-element run strikes and when a blow is over, subsection
   * "Blow sequence".
   *
   * A blow ends when, for rest_hold_time without a break, the penetrator has
   * moved slower than rest_velocity, resting on the soil (touching it, when
   * it has weight), and the soil's kinetic energy has stayed
   * below rest_kinetic_energy_fraction * W: the hold time keeps a momentary
   * turning point of a rebound, or a penetrator that has only begun to sink
   * under its weight, from passing for one at rest.
   */
  struct BlowSequenceParameters
  {
    /**
     * How a blow comes to rest once its penetration is over (see BlowPhases):
     * in full dynamics, or damped: Cundall's local damping on the soil and a
     * critically damped penetrator, which take the remaining elastic motion
     * out quickly. A real mole's next blow comes seconds later, on a soil at
     * rest; how fast the model gets there is a numerical choice.
     */
    enum class Settling
    {
      damped,
      full_dynamics
    };

    bool run_finite_element_model = true;
    Settling settling = Settling::damped;
    double settling_damping_factor = 0.8; ///< Cundall's factor on the soil, in [0, 1)
    /**
     * In a damped settling, soil looser than Soil/Density moves with that
     * density's inertia. Off by default: with it, 1 and 2 ranks part after a
     * remesh (measured on the coarse case, not yet understood).
     */
    bool settling_mass_scaling = false;
    double settling_damping_ratio = 0.5;  ///< the penetrator's damper over critical, (0, inf)
    /**
     * How a damped blow reaches its rest once the penetration is over: by
     * the damped settling (stepping), or by a static solve of the
     * equilibrium of the current configuration
     * (solver::ExplicitDynamics::solve_static_rest), which falls back to the
     * damped settling from the same state when it does not converge.
     */
    enum class Rest
    {
      damped_settling,
      static_solve,
      /// The damped settling to its rest test, then the static solve from there (a check of that rest).
      damped_settling_then_static_solve
    };
    Rest rest = Rest::damped_settling;
    /// The static solve's tolerance on the forces, relative to the blow's peak force and the weight, (0, 1).
    double rest_tolerance = 1e-3;
    /**
     * With Rest = static solve: the static solve starts once the damped
     * settling has brought the soil's and the penetrator's kinetic energy
     * below this fraction of W; 1 starts it at the end of the penetration,
     * [0, 1].
     */
    double rest_solve_start = 0.03;
    /// The static solve's Newton iterations before it gives up, >= 1.
    unsigned int rest_maximum_iterations = 200;
    /// Whether the penetration goes on through the re-landings that still yield the soil (false: first stop).
    bool penetration_through_relandings = false;
    /// Plastic work of a descent, over W, below which a re-landing counts as elastic, (0, 1).
    double elastic_relanding_fraction = 0.01;
    double rest_kinetic_energy_fraction = 1e-3;
    double rest_velocity = 0.01;        ///< m/s
    double rest_hold_time = 2e-3;       ///< s, > 0
    double maximum_blow_duration = 5.0; ///< s, rebound flights included
    /// ParaView frames per blow: 1 writes the state at rest only, n > 1 also n - 1 frames during the blow.
    unsigned int frames_per_blow = 1;
    double sub_blow_frame_interval = 1e-3; ///< s between the frames written during a blow

    /// What the finite-element run does: strike the penetrator, or push it for the resistance curve.
    enum class RunMode
    {
      blows,
      resistance_curve
    };
    RunMode run_mode = RunMode::blows;
    /// Subsection "Resistance curve", declared and read with this one; used with RunMode::resistance_curve.
    ResistanceCurveParameters resistance_curve;
    /// Subsection "Remeshing", declared and read with this one.
    RemeshingParameters remeshing;

    static void declare_parameters(dealii::ParameterHandler &prm);
    /** Reads the subsection and checks every entry (std::invalid_argument naming it). */
    void parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace penetrator::impact
