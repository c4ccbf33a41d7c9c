#pragma once

#include "impact/closed_form_model.h"
#include "impact/run_parameters.h"

#include <ostream>

namespace dealii
{
  class ParameterHandler;
}

namespace penetrator::impact
{
  /** The closed-form model for a run's penetrator, soil and gravity. */
  ClosedFormPenetrationModel make_closed_form_model(const RunParameters &parameters);

  /**
   * The closed-form part of a run: writes closed_form.csv, resistance.csv,
   * the plot and, when a sweep is configured, sweep.csv into the output
   * directory (which must exist), and reports the results with units on log.
   *
   * prm is the handler the parameters were read from; the sweep sets the
   * swept entry in it value by value and restores it afterwards. All sweep
   * values are checked before anything is written.
   */
  void run_closed_form_study(dealii::ParameterHandler &prm, const RunParameters &parameters, std::ostream &log);
} // namespace penetrator::impact
