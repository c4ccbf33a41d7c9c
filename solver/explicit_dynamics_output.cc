#include "base/atomic_file.h"
#include "base/binary_record.h"
#include "base/parameter_range_check.h"
#include "materials/mohr_coulomb.h"
#include "materials/objective_rotation.h"
#include "solver/explicit_dynamics_implementation.h"
#include "solver/order_independent_sum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

// ExplicitDynamics::write_output: the ParaView and XDMF series of the soil.
namespace penetrator::solver
{
  namespace
  {
    /// A cell field of the output: its name with the unit, the unit alone, and its value at a Gauss point.
    struct CellField
    {
      std::string name;
      std::string unit;
      std::function<double(const materials::MaterialPointState &)> value;
    };

    /// The cell means write_output shows, named by the axes: (r, z, theta) in 2D, (x, y, z) in 3D.
    template <int dim>
    std::vector<CellField> gauss_point_fields()
    {
      const std::vector<std::string> axis_names =
          dim == 2 ? std::vector<std::string>{"r", "z", "theta"} : std::vector<std::string>{"x", "y", "z"};
      std::vector<std::pair<unsigned int, unsigned int>> stress_components = {{0, 0}, {1, 1}, {2, 2}, {0, 1}};
      if (dim == 3)
        stress_components.insert(stress_components.end(), {{0, 2}, {1, 2}});
      std::vector<CellField> fields;
      for (const auto &[i, j] : stress_components)
        fields.push_back(
            {"stress_" + axis_names[i] + axis_names[j] + "_Pa", "Pa",
             [i = i, j = j](const materials::MaterialPointState &state) { return state.stress[i][j]; }});
      fields.push_back({"mean_stress_Pa", "Pa", [](const materials::MaterialPointState &state) {
                          return trace(state.stress) / 3.0;
                        }});
      fields.push_back({"von_mises_stress_Pa", "Pa", [](const materials::MaterialPointState &state) {
                          const SymmetricTensor<2, 3> s = deviator(state.stress);
                          return std::sqrt(1.5 * (s * s));
                        }});
      fields.push_back({"equivalent_plastic_strain", "", [](const materials::MaterialPointState &state) {
                          return state.equivalent_plastic_strain;
                        }});
      fields.push_back({"plastic_volumetric_strain", "", [](const materials::MaterialPointState &state) {
                          return state.plastic_volumetric_strain;
                        }});
      fields.push_back({"yielding", "", [](const materials::MaterialPointState &state) {
                          return state.yielded_in_step ? 1.0 : 0.0;
                        }});
      return fields;
    }
  } // namespace

  template <int dim>
  void ExplicitDynamics<dim>::write_output(const std::string &directory, const std::string &basename,
                                           const unsigned int frame, const double time_value)
  {
    Implementation &m = *impl;
    // Drawn where the soil is now: the patches' vertices come from this mapping.
    const MappingQEulerian<dim, typename Implementation::DistributedVector> current_configuration(
        1, m.dof_handler, m.displacement);
    DataOut<dim> data_out;
    data_out.attach_dof_handler(m.dof_handler);
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector_field(
        dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(m.displacement, std::vector<std::string>(dim, "displacement_m"),
                             DataOut<dim>::type_dof_data, vector_field);
    data_out.add_data_vector(m.velocity, std::vector<std::string>(dim, "velocity_m_per_s"),
                             DataOut<dim>::type_dof_data, vector_field);
    std::map<std::string, std::string> units = {{"displacement_m", "m"}, {"velocity_m_per_s", "m/s"}};

    const std::vector<CellField> fields = gauss_point_fields<dim>();
    const unsigned int n_cells = m.triangulation.n_active_cells();
    std::vector<Vector<float>> cell_values(fields.size() + 1, Vector<float>(n_cells));
    constexpr unsigned int n_points = Implementation::n_points;
    for (unsigned int c = 0; c < m.cell_active_index.size(); ++c)
      {
        const unsigned int index = m.cell_active_index[c];
        for (unsigned int k = 0; k < fields.size(); ++k)
          {
            double sum = 0.0;
            for (unsigned int q = 0; q < n_points; ++q)
              sum += fields[k].value(m.states[c * n_points + q]);
            cell_values[k][index] = sum / n_points;
          }
        // Mass is conserved, so the density follows from the volume change of the cell.
        double current = 0.0, cell_mass = 0.0;
        for (unsigned int q = 0; q < n_points; ++q)
          {
            cell_mass += m.reference_density[c * n_points + q] * m.reference_volume[c * n_points + q];
            current += m.current_volume[c * n_points + q];
          }
        cell_values.back()[index] = cell_mass / current;
      }
    for (unsigned int k = 0; k < fields.size(); ++k)
      {
        data_out.add_data_vector(cell_values[k], fields[k].name, DataOut<dim>::type_cell_data);
        if (!fields[k].unit.empty())
          units[fields[k].name] = fields[k].unit;
      }
    data_out.add_data_vector(cell_values.back(), "density_kg_per_m3", DataOut<dim>::type_cell_data);
    units["density_kg_per_m3"] = "kg/m**3";
    data_out.build_patches(current_configuration);

    DataOutBase::VtkFlags flags(m.current_time, frame);
    flags.physical_units = units;
    data_out.set_flags(flags);
    const std::string pvtu =
        data_out.write_vtu_with_pvtu_record(directory + "/", basename, frame, m.communicator, 4);
    m.pvd_records.emplace_back(time_value, pvtu);
    const EnergyBalance &e = m.energy;
    if (m.pvd_records.size() == 1)
      m.energy_table
          << "frame,time_s,kinetic_J,internal_work_J,elastic_energy_change_J,plastic_dissipation_J,"
             "viscous_dissipation_J,unattributed_internal_work_J,absorbed_J,damping_work_J,"
             "boundary_spring_energy_J,"
             "gravity_work_J,held_load_work_J,support_work_J,external_work_J,step_change_energy_J,residual_"
             "J\n";
    m.energy_table << frame << ',' << m.current_time << ',' << e.kinetic << ',' << e.internal_work << ','
                   << e.elastic_energy_change << ',' << e.plastic_dissipation << ',' << e.viscous_dissipation
                   << ',' << e.unattributed_internal_work() << ',' << e.absorbed << ',' << e.damping_work
                   << ',' << e.boundary_spring_energy << ',' << e.gravity_work << ',' << e.held_load_work
                   << ',' << e.support_work << ',' << e.external_work << ',' << e.step_change_energy << ','
                   << e.residual() << '\n';
    if (Utilities::MPI::this_mpi_process(m.communicator) == 0)
      {
        base::write_file_atomically(directory + "/" + basename + ".pvd", [&](std::ostream &out) {
          DataOutBase::write_pvd_record(out, m.pvd_records);
        });
        base::write_file_atomically(directory + "/" + basename + "_energy.csv",
                                    [&](std::ostream &out) { out << m.energy_table.str(); });
      }

    // Shared vertices would be merged, and a merged vertex keeps the value of
    // one of its cells: the cell fields would be smeared onto their neighbours.
    DataOutBase::DataOutFilter filter(
        DataOutBase::DataOutFilterFlags(/*filter_duplicate_vertices=*/false, /*xdmf_hdf5_output=*/true));
    data_out.write_filtered_data(filter);
    const std::string h5 = basename + "_" + Utilities::int_to_string(frame, 4) + ".h5";
    data_out.write_hdf5_parallel(filter, directory + "/" + h5, m.communicator);
    m.xdmf_entries.push_back(data_out.create_xdmf_entry(filter, h5, time_value, m.communicator));
    data_out.write_xdmf_file(m.xdmf_entries, directory + "/" + basename + ".xdmf", m.communicator);
  }

  template void ExplicitDynamics<2>::write_output(const std::string &, const std::string &, unsigned int,
                                                  double);
  template void ExplicitDynamics<3>::write_output(const std::string &, const std::string &, unsigned int,
                                                  double);
} // namespace penetrator::solver
