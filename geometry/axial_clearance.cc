#include "geometry/axial_clearance.h"

#include <algorithm>
#include <limits>

namespace penetrator::geometry
{
  double downward_axial_clearance(const PenetratorBoundaryMesh<2> &meridian, const dealii::Point<2> &point)
  {
    const double r = std::abs(point[0]);
    double clearance = std::numeric_limits<double>::infinity();
    for (const auto &element : meridian.elements)
      {
        const dealii::Point<2> &a = meridian.vertices[element[0]];
        const dealii::Point<2> &b = meridian.vertices[element[1]];
        const double r_low = std::min(a[0], b[0]), r_high = std::max(a[0], b[0]);
        // Radial segments (the flat top) and vertical ones (the shell) that
        // the point's radius does not cross cannot stop the upward ray.
        if (!(r >= r_low && r < r_high))
          continue;
        const double z = a[1] + (b[1] - a[1]) * (r - a[0]) / (b[0] - a[0]);
        if (z >= point[1])
          clearance = std::min(clearance, z - point[1]);
      }
    return clearance;
  }
} // namespace penetrator::geometry
