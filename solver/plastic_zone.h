#pragma once

#include <mpi.h>
#include <string>
#include <utility>
#include <vector>

namespace penetrator::solver
{
  template <int dim>
  class ExplicitDynamics;

  /**
   * Size of the plastic zone: the union of the cells whose equivalent plastic
   * strain, averaged over the cell's Gauss points, is at least a threshold,
   * taken in the current configuration.
   *
   * - depth_below_tip_m: the tip height minus the lowest axial coordinate (z)
   *   of the zone's vertices; negative when the whole zone lies above the tip.
   * - radius_m: the largest distance of the zone's vertices from the axis.
   * - volume_m3: the sum of the zone's cell volumes, in the axisymmetric case
   *   the volume of revolution (integral of 2 pi r over the cells' area).
   * An empty zone has all three zero.
   *
   * Why cells and this definition: ExplicitDynamics::write_output writes the
   * same cell mean as equivalent_plastic_strain, at each cell's own copies of
   * its vertices: the field is constant in each cell. ParaView's Clip on that
   * scalar (or its Threshold with all points required) therefore keeps exactly
   * these cells, whole; its output's bounds are these vertices' extremes, and
   * IntegrateVariables of
   * 2 pi r over the kept straight-sided quadrilaterals is exact, as is the
   * 2 x 2 Gauss rule here (r det J is quadratic per reference direction).
   * scripts/paraview/plastic_zone.py reproduces the numbers up to the float
   * precision of the files; only a cell whose mean lies within float
   * rounding of the threshold can fall on different sides. (In 3D, VTK splits
   * a hexahedron into tetrahedra, which differs from the trilinear volume when
   * the faces are warped.) Thresholding values interpolated to shared mesh
   * nodes instead would select a zone that depends on the neighbours' values
   * and differs by up to a cell layer.
   */
  struct PlasticZone
  {
    double depth_below_tip_m = 0.0;
    double radius_m = 0.0;
    double volume_m3 = 0.0;
    /// Number of cells in the zone, over all ranks.
    unsigned long n_cells = 0;
  };

  /**
   * Measures the plastic zone for @p strain_threshold (> 0, dimensionless)
   * with the tip at height @p tip_height (m). Collective over @p communicator,
   * the communicator of the engine's triangulation.
   */
  template <int dim>
  PlasticZone measure_plastic_zone(const ExplicitDynamics<dim> &engine, double strain_threshold,
                                   double tip_height, MPI_Comm communicator);

  /**
   * The table plastic_zone_solver.csv, one row per call of add(): columns
   * blow,plastic_zone_depth_below_tip_m,plastic_zone_radius_m,plastic_zone_volume_m3,
   * the same as scripts/paraview/plastic_zone.py writes in plastic_zone.csv,
   * with blow the frame's time value. Rank 0 of the communicator rewrites the
   * whole file atomically at every add(); the other ranks only keep the rows.
   */
  class PlasticZoneTable
  {
  public:
    PlasticZoneTable(std::string path, MPI_Comm communicator);
    void add(double blow, const PlasticZone &zone);

    /// The rows so far: (blow, zone), for a checkpoint.
    const std::vector<std::pair<double, PlasticZone>> &written_rows() const { return rows; }
    /// Continues the table of a checkpointed run: the next add() writes these rows first.
    void continue_table(std::vector<std::pair<double, PlasticZone>> previous_rows)
    {
      rows = std::move(previous_rows);
    }

  private:
    std::string path;
    MPI_Comm communicator;
    std::vector<std::pair<double, PlasticZone>> rows;
  };
} // namespace penetrator::solver
