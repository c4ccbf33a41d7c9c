#pragma once

#include "geometry/penetrator_surface_mesh.h"

#include <deal.II/base/point.h>

namespace penetrator::geometry
{
  /**
   * How far the penetrator, moving down the axis, can go before its meshed
   * meridian (PenetratorBoundaryMesh<2>, body frame: tip at the origin)
   * reaches the point (r, z) given in the body frame, in m; infinity if it
   * never does (the point lies beside the body, r >= the meridian's largest
   * radius, or above it). It is the upward ray from the point to the first
   * segment that spans its radius and lies above it.
   *
   * The nose radius grows monotonically from the tip, so a body moving up
   * never meets soil it was not already touching: this is all a ballistic
   * flight of the penetrator needs.
   */
  double downward_axial_clearance(const PenetratorBoundaryMesh<2> &meridian, const dealii::Point<2> &point);
} // namespace penetrator::geometry
