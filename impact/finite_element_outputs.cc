#include "impact/finite_element_outputs.h"

#include "base/atomic_file.h"
#include "closed_form/closed_form_failure_mechanism.h"
#include "geometry/concave_arc_nose.h"
#include "plots/plastic_zone_plot.h"

#include <algorithm>
#include <filesystem>

namespace penetrator::impact
{
  void write_depth_vs_impact_csv(const std::string &path, const std::vector<BlowRecord> &records)
  {
    base::write_file_atomically(path, [&](std::ostream &out) {
      out.precision(12);
      out << "blow,depth_m,increment_m,peak_force_N,plastic_work_J,friction_work_J,absorbed_J,"
             "energy_residual_J,impact_energy_J,elastic_energy_change_J,kinetic_energy_change_J,"
             "gravity_work_J,viscous_work_J,simulated_time_s,steps,min_scaled_jacobian,max_aspect_ratio,"
             "rod_work_J,"
             "peak_rod_force_N,bottom_displacement_m,bottom_drift_m,damping_work_J,first_stop_depth_m,"
             "stops,penetration_steps,penetration_time_s,settling_steps,settling_time_s,flight_time_s,"
             "contact_correction_J,peak_lateral_force_N,lateral_offset_m,rest_method,rest_iterations,"
             "rest_residual,rest_energy_J,rest_wall_time_s,rest_depth_change_m\n";
      for (const BlowRecord &r : records)
        out << r.blow << ',' << r.depth << ',' << r.increment << ',' << r.peak_force << ',' << r.plastic_work
            << ',' << r.friction_work << ',' << r.absorbed << ',' << r.energy_residual << ','
            << r.impact_energy << ',' << r.elastic_energy_change << ',' << r.kinetic_energy_change << ','
            << r.gravity_work << ',' << r.viscous_work << ',' << r.simulated_time << ',' << r.steps << ','
            << r.min_scaled_jacobian << ',' << r.max_aspect_ratio << ',' << r.rod_work << ','
            << r.peak_rod_force << ',' << r.bottom_displacement << ',' << r.bottom_drift << ','
            << r.damping_work << ',' << r.phases.first_stop_depth << ',' << r.phases.stops << ','
            << r.phases.penetration_steps << ',' << r.phases.penetration_time << ','
            << r.phases.settling_steps << ',' << r.phases.settling_time << ',' << r.phases.flight_time << ','
            << r.contact_correction_work << ',' << r.peak_lateral_force << ',' << r.lateral_offset << ','
            << to_string(r.phases.rest_method) << ',' << r.phases.rest_iterations << ','
            << r.phases.rest_residual << ',' << r.phases.rest_energy << ',' << r.phases.rest_wall_time << ','
            << r.phases.rest_depth_change << '\n';
    });
  }

  std::vector<closed_form::ImpactRecord>
  closed_form_from_finite_element_start(const closed_form::ClosedFormPenetrationModel &model,
                                        const BlowRecord &settling, const double impact_energy,
                                        const unsigned int number_of_impacts)
  {
    return model.impact_sequence(settling.depth, impact_energy, number_of_impacts);
  }

  void write_comparison_csv(const std::string &path, const std::vector<BlowRecord> &finite_element,
                            const std::vector<closed_form::ImpactRecord> &closed_form,
                            const std::vector<closed_form::ImpactRecord> &closed_form_from_fe_start,
                            const std::vector<closed_form::ImpactRecord> &closed_form_with_quake)
  {
    base::write_file_atomically(path, [&](std::ostream &out) {
      out.precision(12);
      out << "blow,fe_depth_m,closed_form_depth_m,ratio,closed_form_from_fe_start_depth_m,fe_increment_m,"
             "closed_form_increment_from_fe_start_m,increment_ratio,closed_form_with_quake_depth_m\n";
      for (const BlowRecord &fe : finite_element)
        {
          if (fe.blow == 0 || fe.blow >= closed_form.size() || fe.blow >= closed_form_from_fe_start.size() ||
              fe.blow >= closed_form_with_quake.size())
            continue;
          const double reference = closed_form[fe.blow].depth;
          const closed_form::ImpactRecord &shifted = closed_form_from_fe_start[fe.blow];
          out << fe.blow << ',' << fe.depth << ',' << reference << ',' << fe.depth / reference << ','
              << shifted.depth << ',' << fe.increment << ',' << shifted.increment << ','
              << fe.increment / shifted.increment << ',' << closed_form_with_quake[fe.blow].depth << '\n';
        }
    });
  }

  namespace
  {
    std::string failure_mechanism_frame_name(const unsigned int blow)
    {
      return "closed_form_failure_mechanism_blow_" + std::to_string(blow) + ".vtp";
    }

    // VTK's XML PolyData, ASCII: small (three outlines) and readable.
    void write_failure_mechanism_frame(std::ostream &out,
                                       const closed_form::ClosedFormFailureMechanism &mechanism)
    {
      const std::vector<closed_form::SectionPoint> *regions[] = {
          &mechanism.compacted_region, &mechanism.transition_region, &mechanism.passive_region};
      std::size_t n_points = 0, n_polygons = 0;
      for (const auto *outline : regions)
        if (!outline->empty())
          {
            n_points += outline->size();
            ++n_polygons;
          }
      out.precision(12);
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
          << "<Piece NumberOfPoints=\"" << n_points << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
          << "NumberOfStrips=\"0\" NumberOfPolys=\"" << n_polygons << "\">\n"
          << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto *outline : regions)
        for (const closed_form::SectionPoint &point : *outline)
          out << point[0] << ' ' << point[1] << " 0\n";
      out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
             "format=\"ascii\">\n";
      for (std::size_t i = 0; i < n_points; ++i)
        out << i << (i + 1 < n_points ? ' ' : '\n');
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      std::size_t offset = 0;
      for (const auto *outline : regions)
        if (!outline->empty())
          out << (offset += outline->size()) << '\n';
      out << "</DataArray>\n</Polys>\n<CellData Scalars=\"region\">\n"
          << "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
      for (std::size_t region = 0; region < 3; ++region)
        if (!regions[region]->empty())
          out << region + 1 << '\n';
      out << "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    }
  } // namespace

  void write_failure_mechanism_series(const std::string &directory, const geometry::ConcaveArcNose &nose,
                                      const double friction_angle, const std::vector<BlowRecord> &records)
  {
    const std::filesystem::path folder(directory);
    std::vector<closed_form::ClosedFormFailureMechanism> mechanisms;
    for (const BlowRecord &record : records)
      {
        // A tip a rounding error above the surface is at the surface.
        mechanisms.push_back(
            closed_form::construct_failure_mechanism(nose, friction_angle, std::max(record.depth, 0.0)));
        base::write_file_atomically(
            (folder / failure_mechanism_frame_name(record.blow)).string(),
            [&](std::ostream &out) { write_failure_mechanism_frame(out, mechanisms.back()); });
      }
    base::write_file_atomically(
        (folder / "closed_form_failure_mechanism.pvd").string(), [&](std::ostream &out) {
          out << "<?xml version=\"1.0\"?>\n"
              << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
          for (const BlowRecord &record : records)
            out << "<DataSet timestep=\"" << record.blow << "\" group=\"\" part=\"0\" file=\""
                << failure_mechanism_frame_name(record.blow) << "\"/>\n";
          out << "</Collection>\n</VTKFile>\n";
        });
    base::write_file_atomically(
        (folder / "closed_form_failure_mechanism.csv").string(), [&](std::ostream &out) {
          out.precision(12);
          out << "blow,tip_depth_m,mechanism_depth_below_tip_m,mechanism_radius_m,mechanism_volume_m3\n";
          for (std::size_t i = 0; i < records.size(); ++i)
            out << records[i].blow << ',' << mechanisms[i].tip_depth << ',' << mechanisms[i].depth_below_tip()
                << ',' << mechanisms[i].radius() << ',' << mechanisms[i].volume() << '\n';
        });
  }

  void write_failure_mechanism_series(const RunParameters &parameters, const std::vector<BlowRecord> &records)
  {
    const geometry::ConcaveArcNose nose(parameters.penetrator.shell_radius,
                                        parameters.penetrator.caliber_radius_head);
    write_failure_mechanism_series(parameters.output.directory, nose,
                                   parameters.soil.mohr_coulomb.friction_angle, records);
  }

  std::string write_plastic_zone_outputs(const RunParameters &parameters,
                                         const std::vector<BlowRecord> &records)
  {
    write_failure_mechanism_series(parameters, records);
    return plots::plot_plastic_zone(parameters.output.directory, parameters.output.plot_format);
  }
} // namespace penetrator::impact
