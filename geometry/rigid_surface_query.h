#pragma once

#include "geometry/penetrator_surface_mesh.h"

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <utility>

namespace penetrator::geometry
{
  /** The answer of a rigid-surface query for one soil point. */
  template <int dim>
  struct SurfaceProjection
  {
    /** > 0 outside the penetrator (in the soil), < 0 inside it, in m. */
    double signed_distance;
    /**
     * Unit normal of the surface at the closest point, pointing out of the
     * penetrator: the gradient of the signed distance.
     */
    dealii::Tensor<1, dim> outward_normal;
    /** Closest point of the meshed surface, in the soil frame. */
    dealii::Point<dim> closest_point;
    PenetratorPart part;
  };

  /**
   * What the soil-penetrator contact asks of the penetrator's surface: the
   * projection of a soil point, the body's extent, and, for a body of
   * revolution, its meridian. Coordinates are those of RigidSurface (body
   * frame: tip at the origin, the axis the last coordinate; a query gives
   * the tip's axial position in the soil frame).
   *
   * Implementations: RigidSurface<dim> (a meshed meridian in 2D, a
   * triangulated surface in 3D) and RevolvedSurface (3D from the meridian,
   * no triangles). Queries are const and thread-safe.
   */
  template <int dim>
  class RigidSurfaceQuery
  {
  public:
    virtual ~RigidSurfaceQuery() = default;

    /** @param tip_height Axial coordinate of the tip in the soil frame, in m. */
    virtual SurfaceProjection<dim> project(const dealii::Point<dim> &point, double tip_height) const = 0;

    /**
     * The smallest axis-aligned box holding the surface, body frame, {lower,
     * upper} corners, m. In 2D it spans the meridian's half-plane r >= 0
     * only, as the meridian mesh does.
     */
    virtual std::pair<dealii::Point<dim>, dealii::Point<dim>> bounding_box() const = 0;

    /**
     * The meshed meridian (r, z) whose surface of revolution this is, or
     * nullptr if the surface is not known to be one (a triangulated 3D
     * surface). The ballistic flight of the penetrator
     * (PenetratorContact::fly_freely) needs it.
     */
    virtual const PenetratorBoundaryMesh<2> *meridian() const = 0;
  };
} // namespace penetrator::geometry
