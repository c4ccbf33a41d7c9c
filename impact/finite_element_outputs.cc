#include "impact/finite_element_outputs.h"

#include "solver/atomic_file.h"

#include <algorithm>

namespace penetrator::impact
{
  void write_depth_vs_impact_csv(const std::string &path, const std::vector<BlowRecord> &records)
  {
    solver::write_file_atomically(path, [&](std::ostream &out) {
      out.precision(12);
      out << "blow,depth_m,increment_m,peak_force_N,plastic_work_J,friction_work_J,absorbed_J,"
             "energy_residual_J,impact_energy_J,elastic_energy_change_J,kinetic_energy_change_J,"
             "gravity_work_J,viscous_work_J,simulated_time_s,steps,min_scaled_jacobian,max_aspect_ratio,"
             "rod_work_J,"
             "peak_rod_force_N,bottom_displacement_m,bottom_drift_m,damping_work_J,first_stop_depth_m,"
             "stops,penetration_steps,penetration_time_s,settling_steps,settling_time_s,flight_time_s\n";
      for (const BlowRecord &r : records)
        out << r.blow << ',' << r.depth << ',' << r.increment << ',' << r.peak_force << ',' << r.plastic_work
            << ',' << r.friction_work << ',' << r.absorbed << ',' << r.energy_residual << ','
            << r.impact_energy << ',' << r.elastic_energy_change << ',' << r.kinetic_energy_change << ','
            << r.gravity_work << ',' << r.viscous_work << ',' << r.simulated_time << ',' << r.steps << ','
            << r.min_scaled_jacobian << ',' << r.max_aspect_ratio << ',' << r.rod_work << ',' << r.peak_rod_force << ','
            << r.bottom_displacement << ',' << r.bottom_drift << ',' << r.damping_work << ','
            << r.phases.first_stop_depth << ',' << r.phases.stops << ',' << r.phases.penetration_steps << ','
            << r.phases.penetration_time << ',' << r.phases.settling_steps << ',' << r.phases.settling_time
            << ',' << r.phases.flight_time << '\n';
    });
  }

  std::vector<ImpactRecord> closed_form_from_finite_element_start(const ClosedFormPenetrationModel &model,
                                                                  const BlowRecord &settling,
                                                                  const double impact_energy,
                                                                  const unsigned int number_of_impacts)
  {
    return model.impact_sequence(settling.depth, impact_energy, number_of_impacts);
  }

  void write_comparison_csv(const std::string &path, const std::vector<BlowRecord> &finite_element,
                            const std::vector<ImpactRecord> &closed_form,
                            const std::vector<ImpactRecord> &closed_form_from_fe_start)
  {
    solver::write_file_atomically(path, [&](std::ostream &out) {
      out.precision(12);
      out << "blow,fe_depth_m,closed_form_depth_m,ratio,closed_form_from_fe_start_depth_m,fe_increment_m,"
             "closed_form_increment_from_fe_start_m,increment_ratio\n";
      for (const BlowRecord &fe : finite_element)
        {
          if (fe.blow == 0 || fe.blow >= closed_form.size() || fe.blow >= closed_form_from_fe_start.size())
            continue;
          const double reference = closed_form[fe.blow].depth;
          const ImpactRecord &shifted = closed_form_from_fe_start[fe.blow];
          out << fe.blow << ',' << fe.depth << ',' << reference << ',' << fe.depth / reference << ','
              << shifted.depth << ',' << fe.increment << ',' << shifted.increment << ','
              << fe.increment / shifted.increment << '\n';
        }
    });
  }
} // namespace penetrator::impact
