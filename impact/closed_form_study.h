#pragma once

#include "impact/closed_form_model.h"
#include "impact/run_parameters.h"

#include <ostream>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace penetrator::impact
{
  /** The closed-form model for a run's penetrator, soil and gravity. */
  ClosedFormPenetrationModel make_closed_form_model(const RunParameters &parameters);

  /**
   * The closed-form part of a run, checked on construction and carried out
   * by write(): closed_form.csv, resistance.csv, the plot and, when a sweep
   * is configured, sweep.csv in the output directory, with the results
   * reported with units on a log stream.
   */
  class ClosedFormStudy
  {
  public:
    /**
     * Checks every sweep value (throwing std::invalid_argument naming the
     * swept entry, the value and the allowed range) so that a bad value is
     * refused before anything is written. prm is the handler the parameters
     * were read from; the swept entry is set in it value by value and then
     * restored.
     */
    ClosedFormStudy(dealii::ParameterHandler &prm, const RunParameters &parameters);

    /** Writes the results into the output directory, which must exist. */
    void write(std::ostream &log) const;

  private:
    RunParameters parameters_;
    std::vector<RunParameters> sweep_;
  };
} // namespace penetrator::impact
