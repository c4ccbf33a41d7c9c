#pragma once

#include "geometry/soil_domain.h"

namespace penetrator::geometry::test_support
{
  /** Soil mesh sizes coarse enough for tests that only need some valid mesh. */
  inline SoilMeshParameters coarse_soil_mesh_sizes()
  {
    SoilMeshParameters sizes;
    sizes.size_near_axis = 0.01;
    sizes.size_far_away = 0.05;
    return sizes;
  }
} // namespace penetrator::geometry::test_support
