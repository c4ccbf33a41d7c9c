#include "solver/plastic_zone.h"

#include "base/atomic_file.h"
#include "solver/explicit_dynamics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace penetrator::solver
{
  template <int dim>
  PlasticZone measure_plastic_zone(const ExplicitDynamics<dim> &engine, const double strain_threshold,
                                   const double tip_height, const MPI_Comm communicator)
  {
    // A zero threshold would count the elastic cells too, in ParaView as here.
    if (!(strain_threshold > 0.0))
      throw std::invalid_argument("plastic zone strain threshold = " + std::to_string(strain_threshold) +
                                  " is outside the allowed range (0, inf)");
    double lowest = std::numeric_limits<double>::max();
    double widest = 0.0, volume = 0.0;
    unsigned long n_cells = 0;
    engine.for_each_cell([&](const dealii::ArrayView<const dealii::Point<dim>> vertices,
                             const dealii::ArrayView<const materials::MaterialPointState> states,
                             const dealii::ArrayView<const double> volumes) {
      double strain = 0.0;
      for (const materials::MaterialPointState &state : states)
        strain += state.equivalent_plastic_strain;
      if (strain / states.size() < strain_threshold)
        return;
      ++n_cells;
      for (const double v : volumes)
        volume += v;
      for (const dealii::Point<dim> &vertex : vertices)
        {
          lowest = std::min(lowest, vertex[dim - 1]);
          double axis_distance_squared = 0.0;
          for (unsigned int d = 0; d + 1 < dim; ++d)
            axis_distance_squared += vertex[d] * vertex[d];
          widest = std::max(widest, std::sqrt(axis_distance_squared));
        }
    });

    double minima[2] = {lowest, -widest}, global_minima[2];
    MPI_Allreduce(minima, global_minima, 2, MPI_DOUBLE, MPI_MIN, communicator);
    double total_volume = 0.0;
    MPI_Allreduce(&volume, &total_volume, 1, MPI_DOUBLE, MPI_SUM, communicator);
    PlasticZone zone;
    MPI_Allreduce(&n_cells, &zone.n_cells, 1, MPI_UNSIGNED_LONG, MPI_SUM, communicator);
    if (zone.n_cells == 0)
      return zone;
    zone.depth_below_tip_m = tip_height - global_minima[0];
    zone.radius_m = -global_minima[1];
    zone.volume_m3 = total_volume;
    return zone;
  }

  PlasticZoneTable::PlasticZoneTable(std::string path, const MPI_Comm communicator)
      : path(std::move(path))
      , communicator(communicator)
  {
  }

  void PlasticZoneTable::add(const double blow, const PlasticZone &zone)
  {
    rows.emplace_back(blow, zone);
    int rank = 0;
    MPI_Comm_rank(communicator, &rank);
    if (rank != 0)
      return;
    base::write_file_atomically(path, [&](std::ostream &out) {
      out << "blow,plastic_zone_depth_below_tip_m,plastic_zone_radius_m,plastic_zone_volume_m3\n";
      out << std::setprecision(12);
      for (const auto &[time_value, row] : rows)
        out << time_value << ',' << row.depth_below_tip_m << ',' << row.radius_m << ',' << row.volume_m3
            << '\n';
    });
  }

  template PlasticZone measure_plastic_zone<2>(const ExplicitDynamics<2> &, double, double, MPI_Comm);
  template PlasticZone measure_plastic_zone<3>(const ExplicitDynamics<3> &, double, double, MPI_Comm);
} // namespace penetrator::solver
