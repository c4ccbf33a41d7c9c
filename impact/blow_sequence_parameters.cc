#include "impact/blow_sequence_parameters.h"

#include "base/parameter_declaration.h"

#include <deal.II/base/parameter_handler.h>

namespace penetrator::impact
{
  namespace
  {
    const base::CheckedEntry settling_damping_factor_entry{
        "Settling damping factor", "", {0.0, true, 1.0, false}};
    const base::CheckedEntry settling_damping_ratio_entry{"Settling damping ratio", "", base::positive()};
    const base::CheckedEntry elastic_relanding_fraction_entry{
        "Elastic re-landing fraction", "", {0.0, false, 1.0, false}};
    const base::CheckedEntry rest_tolerance_entry{"Rest solve tolerance", "", {0.0, false, 1.0, false}};
    const base::CheckedEntry rest_solve_start_entry{"Rest solve start", "", {0.0, true, 1.0, true}};
    const base::CheckedEntry rest_velocity_entry{"Rest velocity", "m/s", base::positive()};
    const base::CheckedEntry rest_kinetic_energy_fraction_entry{
        "Rest kinetic energy fraction", "", {0.0, false, 1.0, false}};
    const base::CheckedEntry rest_hold_time_entry{"Rest hold time", "s", base::positive()};
    const base::CheckedEntry maximum_blow_duration_entry{"Maximum blow duration", "s", base::positive()};
    const base::CheckedEntry sub_blow_frame_interval_entry{"Sub-blow frame interval", "s", base::positive()};
    const char *rest_text(const BlowSequenceParameters::Rest rest)
    {
      switch (rest)
        {
        case BlowSequenceParameters::Rest::static_solve:
          return "static solve";
        case BlowSequenceParameters::Rest::damped_settling_then_static_solve:
          return "damped settling then static solve";
        case BlowSequenceParameters::Rest::damped_settling:
          break;
        }
      return "damped settling";
    }
  } // namespace

  void BlowSequenceParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Bool;
    const BlowSequenceParameters defaults;
    prm.enter_subsection("Blow sequence");
    prm.declare_entry("Run finite-element model", defaults.run_finite_element_model ? "true" : "false",
                      Bool(),
                      "Whether the run drives the finite-element penetrator blow by blow (false: the "
                      "closed-form model only, which takes a second).");
    prm.declare_entry("Settling", defaults.settling == Settling::damped ? "damped" : "full dynamics",
                      dealii::Patterns::Selection("damped|full dynamics"),
                      "How a blow comes to rest once its penetration is over (see Penetration phase). "
                      "'damped' then switches "
                      "on Cundall's local damping on the soil (every free degree of freedom feels "
                      "-f |F| sign(v), F its unbalanced force, f the settling damping factor) and a viscous "
                      "damper on the penetrator while it touches the soil (the settling damping ratio times "
                      "the critical 2 sqrt(k M), k = 2 E a / (1 - nu^2) the elastic stiffness of a rigid "
                      "punch of the nose's radius a at the buried length); their work is booked in the "
                      "audit (damping_work_J). 'full dynamics' lets the penetrator rebound and re-land "
                      "undamped and waits for the waves to leave through the absorbing boundaries.");
    base::declare_checked(
        prm, settling_damping_factor_entry, defaults.settling_damping_factor,
        "Cundall's local damping factor f on the soil in a damped settling; 0.8 is the usual "
        "choice for static convergence.");
    prm.declare_entry("Settling mass scaling", defaults.settling_mass_scaling ? "true" : "false",
                      dealii::Patterns::Bool(),
                      "In a damped settling, which seeks the static rest state, soil that plastic dilation "
                      "has loosened below Soil/Density moves with the inertia of Soil/Density (mass "
                      "scaling): its small stable step would otherwise set the whole mesh's (in the "
                      "reference run the heave beside the shell reaches 107 kg/m^3 by blow 40, and 90 % "
                      "of a blow's steps are its settling). Gravity and the stresses keep the true "
                      "densities, so the rest state is the same. Damped settling only. Off by default "
                      "for now: with it, runs on 1 and 2 ranks part after a remesh (measured, not yet "
                      "understood); it runs the reference case in 481 s instead of 940 s.");
    base::declare_checked(
        prm, settling_damping_ratio_entry, defaults.settling_damping_ratio,
        "The penetrator's damper in a damped settling over the critical damping of the "
        "penetrator on the soil's elastic stiffness. On the coarse case 0.5 settles fastest "
        "(about 2000 steps a blow, against 4000 at 1 and 5000 at 2, with depths within "
        "0.1 %); below it the penetrator bounces.");
    prm.declare_entry("Rest", rest_text(defaults.rest),
                      dealii::Patterns::Selection("damped settling|static solve|damped settling then static solve"),
                      "How a blow reaches its rest once its penetration is over, with Settling = damped. "
                      "'damped settling' steps the damped dynamics until the soil and the penetrator are "
                      "at rest. 'static solve' finds the static equilibrium of the configuration at the "
                      "end of the penetration at once: Newton iterations on the soil's nodal forces (the "
                      "Mohr-Coulomb return over the whole increment, gravity, far-field springs, the "
                      "penalty contact with its friction stick from the first stop) and the penetrator's "
                      "axial position (its contact force equal to its weight), with the elastic tangent "
                      "solved by conjugate gradients with Trilinos ML's algebraic multigrid "
                      "(docs/finite_element_model.md, The static rest). The energy it takes out (the "
                      "kinetic energy there was and the work of the unbalanced forces) is booked as "
                      "rest_energy_J. A solve that does not converge falls back to the damped settling "
                      "from the same state (rest_method in depth_vs_impact.csv, the reason in the log). "
                      "'damped settling then static solve' settles damped to the rest test and then "
                      "solves for the static equilibrium from there: a measure of how far the damped "
                      "settling's rest is from equilibrium (the solve's move of the penetrator). "
                      "Both static variants need Contact/Method = penalty.");
    base::declare_checked(prm, rest_tolerance_entry, defaults.rest_tolerance,
                          "With Rest = static solve: the rest is found when every free nodal force and the "
                          "penetrator's unbalanced force (contact force minus weight) are below this "
                          "fraction of the larger of the blow's peak contact force and the penetrator's "
                          "weight.");
    base::declare_checked(prm, rest_solve_start_entry, defaults.rest_solve_start,
                          "With Rest = static solve: when the static solve starts, as a fraction of W. The "
                          "damped settling runs until the kinetic energy of the soil and the penetrator is "
                          "below this fraction of W, then the static solve finds the rest from there; 1 "
                          "starts it at the end of the penetration, without damped steps. The soil still "
                          "moves at the first stop (about half of W on the reference case), and in the "
                          "damped settling that motion does plastic work a static solve from the first stop "
                          "leaves out (docs/measurements.md, The static rest).");
    base::declare_bounded_integer(prm, "Rest solve maximum iterations", defaults.rest_maximum_iterations, 1,
                                  "With Rest = static solve: the Newton iterations after which the solve "
                                  "gives up and the blow falls back to the damped settling.");
    prm.declare_entry("Penetration phase",
                      defaults.penetration_through_relandings ? "plastic re-landings" : "first stop",
                      dealii::Patterns::Selection("first stop|plastic re-landings"),
                      "Where a blow's penetration, in full dynamics, ends and its settling begins. 'first "
                      "stop' (the default, the blow of the closed-form model: the hammer and the cone move "
                      "down together from V until their speed is zero): at the penetrator's first stop, its "
                      "velocity turning from down to up. 'plastic re-landings': the rebounds and re-landings "
                      "that still yield the soil belong to the penetration, which ends at the first stop "
                      "whose descent did less plastic work than the elastic re-landing fraction of W; it "
                      "follows the full dynamics of an undamped rebound (on the coarse case to 0.4 % after "
                      "10 blows, in three times the steps of 'first stop', whose depth after 10 blows comes "
                      "out 1.6 % deeper: docs/measurements.md, Damped settling against full dynamics).");
    base::declare_checked(
        prm, elastic_relanding_fraction_entry, defaults.elastic_relanding_fraction,
        "With Penetration phase = plastic re-landings: a descent of the penetrator (from the "
        "strike or a stop to the next stop) that does less plastic work than this fraction "
        "of W counts as an elastic re-landing, and the penetration is over at its stop.");
    base::declare_checked(
        prm, rest_velocity_entry, defaults.rest_velocity,
        "A blow is over when the penetrator has moved slower than this while resting on the "
        "soil (touching it, when it has weight), and the soil's kinetic energy has stayed "
        "below its threshold, for the rest hold time.");
    base::declare_checked(
        prm, rest_kinetic_energy_fraction_entry, defaults.rest_kinetic_energy_fraction,
        "Threshold of the soil's kinetic energy for rest, as a fraction of the impact energy "
        "W.");
    base::declare_checked(
        prm, rest_hold_time_entry, defaults.rest_hold_time,
        "How long the kinetic energy must stay below its threshold before the blow counts as "
        "over; longer than the penetrator's oscillation period on the soil.");
    base::declare_checked(prm, maximum_blow_duration_entry, defaults.maximum_blow_duration,
                          "Simulated time after which a blow that has not come to rest stops the run with an "
                          "error (the blows done are kept).");
    base::declare_bounded_integer(
        prm, "Frames per blow", defaults.frames_per_blow, 1,
        "ParaView frames written per blow: 1 writes the state at rest only; n > 1 also "
        "writes up to n - 1 frames during the blow, one every Sub-blow frame "
        "interval. Their time value is k - 1 + t / Maximum blow duration for blow k, "
        "t the time since the blow.");
    base::declare_checked(prm, sub_blow_frame_interval_entry, defaults.sub_blow_frame_interval,
                          "Simulated time between the frames written during a blow.");
    prm.declare_entry("Run mode", "blows", dealii::Patterns::Selection("blows|resistance curve"),
                      "What the finite-element run does: 'blows' strikes the penetrator Impacts/Number of "
                      "impacts times (depth_vs_impact.csv); 'resistance curve' instead pushes it at "
                      "Resistance curve/Push speed from its initial embedment and writes the force against "
                      "depth, nose and shell apart, to fe_resistance.csv beside the closed form's "
                      "resistance.csv, with the plot fe_resistance.<Output/Plot format>.");
    prm.leave_subsection();
    ResistanceCurveParameters::declare_parameters(prm);
    RemeshingParameters::declare_parameters(prm);
  }

  void BlowSequenceParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    {
      const base::SubsectionScope blow_sequence(prm, "Blow sequence");
      run_finite_element_model = prm.get_bool("Run finite-element model");
      settling = prm.get("Settling") == "damped" ? Settling::damped : Settling::full_dynamics;
      settling_damping_factor = base::get_checked(blow_sequence, settling_damping_factor_entry);
      settling_damping_ratio = base::get_checked(blow_sequence, settling_damping_ratio_entry);
      settling_mass_scaling = prm.get_bool("Settling mass scaling");
      const std::string rest_name = prm.get("Rest");
      rest = rest_name == "static solve"      ? Rest::static_solve
             : rest_name == "damped settling" ? Rest::damped_settling
                                              : Rest::damped_settling_then_static_solve;
      rest_tolerance = base::get_checked(blow_sequence, rest_tolerance_entry);
      rest_solve_start = base::get_checked(blow_sequence, rest_solve_start_entry);
      rest_maximum_iterations = prm.get_integer("Rest solve maximum iterations");
      penetration_through_relandings = prm.get("Penetration phase") == "plastic re-landings";
      elastic_relanding_fraction = base::get_checked(blow_sequence, elastic_relanding_fraction_entry);
      rest_kinetic_energy_fraction = base::get_checked(blow_sequence, rest_kinetic_energy_fraction_entry);
      rest_velocity = base::get_checked(blow_sequence, rest_velocity_entry);
      rest_hold_time = base::get_checked(blow_sequence, rest_hold_time_entry);
      maximum_blow_duration = base::get_checked(blow_sequence, maximum_blow_duration_entry);
      frames_per_blow = prm.get_integer("Frames per blow");
      sub_blow_frame_interval = base::get_checked(blow_sequence, sub_blow_frame_interval_entry);
      run_mode = prm.get("Run mode") == "resistance curve" ? RunMode::resistance_curve : RunMode::blows;
    }
    resistance_curve.parse_parameters(prm);
    remeshing.parse_parameters(prm);
  }
} // namespace penetrator::impact
