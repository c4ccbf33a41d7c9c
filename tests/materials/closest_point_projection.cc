#include "closest_point_projection.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace penetrator::materials::oracles
{
  std::array<double, 3> closest_admissible_point(const ClosestPointProblem &problem,
                                                 const std::array<double, 3> &trial, const double tolerance)
  {
    struct HalfSpace
    {
      std::array<double, 3> normal;
      double bound;
    };
    std::vector<HalfSpace> half_spaces;
    for (unsigned int major = 0; major < 3; ++major)
      for (unsigned int minor = 0; minor < 3; ++minor)
        if (major != minor)
          {
            std::array<double, 3> normal = {{0.0, 0.0, 0.0}};
            normal[major] = problem.n_phi;
            normal[minor] = -1.0;
            half_spaces.push_back({normal, problem.cohesion_term});
          }
    for (unsigned int i = 0; i < 3; ++i)
      {
        std::array<double, 3> normal = {{0.0, 0.0, 0.0}};
        normal[i] = 1.0;
        half_spaces.push_back({normal, problem.tension_cutoff});
      }

    // In the inner product <x, y> = x^T C y the projection onto a . s <= k
    // moves along D a, D the stiffness.
    const auto stiffness_times = [&](const std::array<double, 3> &a) {
      const double volumetric = problem.lame_lambda * (a[0] + a[1] + a[2]);
      return std::array<double, 3>{{volumetric + 2.0 * problem.shear_modulus * a[0],
                                    volumetric + 2.0 * problem.shear_modulus * a[1],
                                    volumetric + 2.0 * problem.shear_modulus * a[2]}};
    };

    std::array<double, 3> point = trial;
    std::vector<std::array<double, 3>> increments(half_spaces.size(), {{0.0, 0.0, 0.0}});
    for (unsigned int sweep = 0; sweep < 2000000; ++sweep)
      {
        const std::array<double, 3> start = point;
        for (unsigned int h = 0; h < half_spaces.size(); ++h)
          {
            std::array<double, 3> shifted;
            for (unsigned int k = 0; k < 3; ++k)
              shifted[k] = point[k] + increments[h][k];
            const std::array<double, 3> &a = half_spaces[h].normal;
            const std::array<double, 3> direction = stiffness_times(a);
            const double excess =
                a[0] * shifted[0] + a[1] * shifted[1] + a[2] * shifted[2] - half_spaces[h].bound;
            const double step =
                excess > 0.0 ? excess / (a[0] * direction[0] + a[1] * direction[1] + a[2] * direction[2])
                             : 0.0;
            for (unsigned int k = 0; k < 3; ++k)
              {
                point[k] = shifted[k] - step * direction[k];
                increments[h][k] = shifted[k] - point[k];
              }
          }
        const double moved =
            std::abs(point[0] - start[0]) + std::abs(point[1] - start[1]) + std::abs(point[2] - start[2]);
        if (sweep > 0 && moved < tolerance)
          return point;
      }
    throw std::runtime_error("Dykstra's projection did not converge");
  }
} // namespace penetrator::materials::oracles
