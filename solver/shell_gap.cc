#include "solver/shell_gap.h"

#include "base/atomic_file.h"
#include "geometry/innermost_radius.h"
#include "solver/explicit_dynamics.h"

#include <cmath>
#include <iomanip>
#include <limits>

namespace penetrator::solver
{
  template <int dim>
  std::vector<ShellGapStation> measure_shell_gap(const ExplicitDynamics<dim> &engine,
                                                 const double shoulder_height, const double shell_radius,
                                                 const double spacing, const MPI_Comm communicator)
  {
    geometry::AxialStations stations;
    stations.first = shoulder_height;
    stations.spacing = spacing;
    // The last station is the surface, within round-off of the spacing.
    stations.count = shoulder_height < 0.0
                         ? static_cast<unsigned int>(std::floor(-shoulder_height / spacing + 1e-9)) + 1
                         : 0;
    std::vector<double> innermost(stations.count, std::numeric_limits<double>::infinity());
    if (stations.count > 0)
      engine.for_each_cell([&](const dealii::ArrayView<const dealii::Point<dim>> vertices,
                               const dealii::ArrayView<const materials::MaterialPointState> &,
                               const dealii::ArrayView<const double> &) {
        geometry::lower_innermost_radius<dim>(vertices, stations, innermost);
      });
    // Every rank takes part, with no stations too, so the call stays collective.
    std::vector<double> global(innermost.size());
    MPI_Allreduce(innermost.data(), global.data(), static_cast<int>(innermost.size()), MPI_DOUBLE, MPI_MIN,
                  communicator);
    std::vector<ShellGapStation> gaps;
    for (unsigned int k = 0; k < stations.count; ++k)
      if (std::isfinite(global[k]))
        gaps.push_back(
            {-stations.position(k), stations.position(k) - shoulder_height, global[k] - shell_radius});
    return gaps;
  }

  ShellGapTable::ShellGapTable(std::string path, const MPI_Comm communicator)
      : path(std::move(path))
      , communicator(communicator)
  {
  }

  void ShellGapTable::add(Frame frame)
  {
    frames.push_back(std::move(frame));
    int rank = 0;
    MPI_Comm_rank(communicator, &rank);
    if (rank != 0)
      return;
    base::write_file_atomically(path, [&](std::ostream &out) {
      out << "blow,depth_below_surface_m,height_above_shoulder_m,gap_m,shell_axial_force_N\n";
      out << std::setprecision(12);
      for (const Frame &written : frames)
        for (const ShellGapStation &station : written.stations)
          out << written.time_value << ',' << station.depth_below_surface_m << ','
              << station.height_above_shoulder_m << ',' << station.gap_m << ',' << written.shell_axial_force_N
              << '\n';
    });
  }

  template std::vector<ShellGapStation> measure_shell_gap<2>(const ExplicitDynamics<2> &, double, double,
                                                             double, MPI_Comm);
  template std::vector<ShellGapStation> measure_shell_gap<3>(const ExplicitDynamics<3> &, double, double,
                                                             double, MPI_Comm);
} // namespace penetrator::solver
