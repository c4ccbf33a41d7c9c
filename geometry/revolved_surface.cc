#include "geometry/revolved_surface.h"

#include <cmath>
#include <utility>

namespace penetrator::geometry
{
  RevolvedSurface::RevolvedSurface(PenetratorBoundaryMesh<2> meridian)
      : meridian_surface_(std::move(meridian))
  {
    const auto [lower, upper] = meridian_surface_.bounding_box();
    const double r_max = upper[0];
    extent_ = {dealii::Point<3>(-r_max, -r_max, lower[1]), dealii::Point<3>(r_max, r_max, upper[1])};
  }

  SurfaceProjection<3> RevolvedSurface::project(const dealii::Point<3> &point, const double tip_height) const
  {
    const double r = std::hypot(point[0], point[1]);
    const SurfaceProjection<2> in_meridian =
        meridian_surface_.project(dealii::Point<2>(r, point[2]), tip_height);
    // The point's own azimuth; on the axis any azimuth is as good, +x is taken.
    const double cos_azimuth = r > 0.0 ? point[0] / r : 1.0;
    const double sin_azimuth = r > 0.0 ? point[1] / r : 0.0;

    SurfaceProjection<3> projection;
    projection.signed_distance = in_meridian.signed_distance;
    projection.outward_normal[0] = in_meridian.outward_normal[0] * cos_azimuth;
    projection.outward_normal[1] = in_meridian.outward_normal[0] * sin_azimuth;
    projection.outward_normal[2] = in_meridian.outward_normal[1];
    projection.closest_point[0] = in_meridian.closest_point[0] * cos_azimuth;
    projection.closest_point[1] = in_meridian.closest_point[0] * sin_azimuth;
    projection.closest_point[2] = in_meridian.closest_point[1];
    projection.part = in_meridian.part;
    return projection;
  }

  std::pair<dealii::Point<3>, dealii::Point<3>> RevolvedSurface::bounding_box() const
  {
    return extent_;
  }

  const PenetratorBoundaryMesh<2> *RevolvedSurface::meridian() const
  {
    return &meridian_surface_.mesh();
  }
} // namespace penetrator::geometry
