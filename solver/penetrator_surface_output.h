#pragma once

#include "geometry/penetrator_surface_mesh.h"

#include <mpi.h>
#include <string>
#include <utility>
#include <vector>

namespace penetrator::solver
{
  /**
   * The penetrator's surface as a ParaView series of its own, beside the
   * soil's: frame k is basename_NNNN.vtu, the boundary mesh moved from its own
   * frame (tip at the origin) to the tip height of that moment, and
   * basename.pvd lists every frame so far with the caller's time values (the
   * blow numbers, as for the soil's series).
   *
   * dim = 2: the r-z meridian as line cells in the x-y plane, (r, z, 0), which
   * ParaView's rotational extrusion (about the axis) turns into the surface;
   * dim = 3: the triangles. Cell data `part`: 0 nose, 1 shell, 2 top
   * (geometry::PenetratorPart). Field data: tip_height_m, and TimeValue (the
   * time value, for readers of the .vtu files alone).
   *
   * Only rank 0 of the communicator writes, each file atomically
   * (base::write_file_atomically), the .pvd rewritten whole every frame; write() may
   * be called on every rank alike.
   */
  template <int dim>
  class PenetratorSurfaceOutput
  {
  public:
    PenetratorSurfaceOutput(geometry::PenetratorBoundaryMesh<dim> surface, MPI_Comm communicator);

    /// Writes frame @p frame into the existing @p directory, with the tip at @p tip_height (m) on the axis.
    void write(const std::string &directory, const std::string &basename, unsigned int frame,
               double time_value, double tip_height);

    /// The frames listed in the .pvd so far: (time value, file name), for a checkpoint.
    const std::vector<std::pair<double, std::string>> &written_frames() const { return pvd_records; }
    /// Continues the series of a checkpointed run: the next write() lists these frames first.
    void continue_series(std::vector<std::pair<double, std::string>> frames)
    {
      pvd_records = std::move(frames);
    }

  private:
    geometry::PenetratorBoundaryMesh<dim> surface;
    MPI_Comm communicator;
    std::vector<std::pair<double, std::string>> pvd_records;
  };
} // namespace penetrator::solver
