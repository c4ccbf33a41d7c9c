#pragma once

#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface.h"
#include "geometry/rigid_surface_query.h"

#include <deal.II/base/point.h>
#include <utility>

namespace penetrator::geometry
{
  /**
   * The 3D penetrator as the surface of revolution of its meshed meridian
   * about the z axis, queried without triangles.
   *
   * For a point (x, y, z) at the distance r = sqrt(x^2 + y^2) from the axis
   * and the azimuth e_r = (x, y, 0) / r, the nearest point of a surface of
   * revolution lies in the half-plane of the point itself (for a meridian
   * point (r', z') at azimuth angle t from the point's, the squared distance
   * r^2 + r'^2 - 2 r r' cos t + (z - z')^2 is least at t = 0). So the signed
   * distance is the meridian's (RigidSurface<2>) at (r, z); its normal
   * (n_r, n_z) and closest point (c_r, c_z) rotate into the azimuth:
   * n_r e_r + n_z e_z and c_r e_r + c_z e_z. This is exact for the surface
   * the polygonal meridian sweeps (a stack of cones and frustums), one 2D
   * query per point: the per-node cost of the axisymmetric contact.
   *
   * On the axis (r = 0, exactly) the azimuth is undefined and +x is taken.
   * The signed distance is still exact. If the closest meridian point is on
   * the axis too (the tip, the centre of the top), n_r = 0 there (the 2D
   * vertex normal on the axis has no radial part) and the answer is unique;
   * otherwise the closest points form a ring of radius c_r, every point of
   * which is an equally valid answer, and the one at azimuth +x is returned.
   * The soil never reaches the axis in 3D (the quarter cylinder needs a
   * guide rod r0 > 0).
   */
  class RevolvedSurface : public RigidSurfaceQuery<3>
  {
  public:
    /** @param meridian As mesh_penetrator_meridian() makes it: (r, z), r >= 0, ends on the axis. */
    explicit RevolvedSurface(PenetratorBoundaryMesh<2> meridian);

    SurfaceProjection<3> project(const dealii::Point<3> &point, double tip_height) const override;
    /** [-r_max, r_max]^2 x [z_min, z_max] of the meridian. */
    std::pair<dealii::Point<3>, dealii::Point<3>> bounding_box() const override;
    const PenetratorBoundaryMesh<2> *meridian() const override;

  private:
    RigidSurface<2> meridian_surface_;
    std::pair<dealii::Point<3>, dealii::Point<3>> extent_;
  };
} // namespace penetrator::geometry
