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
   * The radial gap between the penetrator's shell and the soil beside it at
   * one axial station: how far the cavity's wall stands off the shell.
   * The closed form presses the soil onto the shell with a passive pressure
   * (docs/closed_form_model.md); a gap says the FE soil does not touch it.
   */
  struct ShellGapStation
  {
    /// Below the soil's original surface, m (> 0 in the soil).
    double depth_below_surface_m = 0.0;
    /// Above the shoulder, where the nose meets the shell, m.
    double height_above_shoulder_m = 0.0;
    /// Innermost soil radius at the station minus the shell radius, m; < 0 where the soil presses into it.
    double gap_m = 0.0;
  };

  /**
   * The gap along the buried shell: stations every @p spacing (m) from the
   * shoulder, at axial position @p shoulder_height (m, the soil's original
   * surface at 0), up to the original surface; none if the shoulder is not
   * below it. At each, the innermost soil radius of the engine's current
   * configuration (geometry::lower_innermost_radius over every cell) minus
   * @p shell_radius. A station no cell crosses is left out. Collective
   * over @p communicator; the same stations on every rank.
   */
  template <int dim>
  std::vector<ShellGapStation> measure_shell_gap(const ExplicitDynamics<dim> &engine, double shoulder_height,
                                                 double shell_radius, double spacing, MPI_Comm communicator);

  /**
   * The table shell_gap.csv: columns
   * blow,depth_below_surface_m,height_above_shoulder_m,gap_m,shell_axial_force_N,
   * one row per station of every add(), with blow the frame's time value and
   * shell_axial_force_N the axial contact force on the shell part of the
   * penetrator at that frame (whole body, N, positive up). Rank 0 rewrites the
   * whole file atomically at every add(); the other ranks only keep the rows.
   */
  class ShellGapTable
  {
  public:
    struct Frame
    {
      double time_value = 0.0;
      double shell_axial_force_N = 0.0;
      std::vector<ShellGapStation> stations;
    };

    ShellGapTable(std::string path, MPI_Comm communicator);
    void add(Frame frame);

    /// The frames so far, for a checkpoint.
    const std::vector<Frame> &written_frames() const { return frames; }
    /// Continues the table of a checkpointed run: the next add() writes these frames first.
    void continue_table(std::vector<Frame> previous_frames) { frames = std::move(previous_frames); }

  private:
    std::string path;
    MPI_Comm communicator;
    std::vector<Frame> frames;
  };
} // namespace penetrator::solver
