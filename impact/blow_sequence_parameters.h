#pragma once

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
   * A blow ends when the kinetic energy of soil and penetrator together has
   * stayed below rest_kinetic_energy_fraction * W for rest_hold_time, and the
   * penetrator's mean acceleration over that time (its velocity change over
   * the time) is below rest_acceleration_fraction * g:
   * the hold time keeps a momentary turning point of the rebound, with its
   * energy stored elastically, from passing for rest, and the acceleration
   * test keeps a penetrator that has only begun to sink under its weight
   * from passing for one at rest.
   */
  struct BlowSequenceParameters
  {
    bool run_finite_element_model = true;
    double rest_kinetic_energy_fraction = 1e-3;
    double rest_acceleration_fraction = 0.05;
    double rest_hold_time = 2e-3;       ///< s, > 0
    double maximum_blow_duration = 0.1; ///< s
    /// ParaView frames per blow: 1 writes the state at rest only, n > 1 also n - 1 frames during the blow.
    unsigned int frames_per_blow = 1;
    double sub_blow_frame_interval = 1e-3; ///< s between the frames written during a blow

    static void declare_parameters(dealii::ParameterHandler &prm);
    /** Reads the subsection and checks every entry (std::invalid_argument naming it). */
    void parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace penetrator::impact
