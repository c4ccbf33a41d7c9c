// Throughput of RigidSurface queries, R-tree search against visiting every
// element (the reference it must agree with exactly), on the reference penetrator (R = 17.5 mm, psi = 2, 325
// mm long).
//   build/benchmark_rigid_surface [surface mesh size in m, default 0.001]

#include "geometry/rigid_surface.h"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

namespace
{
  using namespace penetrator::geometry;

  // Random points whose distance from the axis is drawn from [r_min, r_max]
  // (in units of R), from below the tip to above the shoulder.
  template <int dim>
  std::vector<dealii::Point<dim>> random_points(const PenetratorShape &shape, const double r_min,
                                                const double r_max, const unsigned int n)
  {
    std::mt19937 generator(7);
    const double R = shape.nose.shell_radius();
    std::uniform_real_distribution<double> radial(r_min * R, r_max * R);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
    std::uniform_real_distribution<double> along(-R, shape.nose.length() + 2.0 * R);
    std::vector<dealii::Point<dim>> points(n);
    for (auto &p : points)
      {
        const double r = radial(generator);
        const double phi = angle(generator);
        if constexpr (dim == 2)
          p = dealii::Point<dim>(r, along(generator));
        else
          p = dealii::Point<dim>(r * std::cos(phi), r * std::sin(phi), along(generator));
      }
    return points;
  }

  template <typename Query>
  double seconds_for(const Query &query)
  {
    const auto start = std::chrono::steady_clock::now();
    query();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  template <int dim>
  void benchmark(const RigidSurface<dim> &surface, const std::string &where,
                 const std::vector<dealii::Point<dim>> &points, const unsigned int n_exhaustive)
  {
    const auto n_indexed = static_cast<unsigned int>(points.size());
    double checksum = 0.0;
    const double indexed = seconds_for([&] {
      for (const auto &p : points)
        checksum += surface.project(p, 0.0).signed_distance;
    });
    double largest_disagreement = 0.0;
    const double exhaustive = seconds_for([&] {
      for (unsigned int i = 0; i < n_exhaustive; ++i)
        {
          const double d = surface.project_by_exhaustive_search(points[i], 0.0).signed_distance;
          largest_disagreement =
              std::max(largest_disagreement, std::abs(d - surface.project(points[i], 0.0).signed_distance));
        }
    });
    std::cout << dim << "D, " << where << ": " << surface.mesh().elements.size() << " elements; R-tree "
              << n_indexed / indexed << " queries/s (" << n_indexed << " queries in " << indexed
              << " s); exhaustive " << n_exhaustive / exhaustive << " queries/s; largest disagreement on "
              << n_exhaustive << " points " << largest_disagreement << " m (checksum " << checksum << ")\n";
  }
} // namespace

int main(int argc, char **argv)
{
  const double mesh_size = argc > 1 ? std::atof(argv[1]) : 0.001;
  const PenetratorShape shape(0.0175, 2.0, 0.325);
  std::cout << "surface mesh size " << mesh_size << " m\n";
  // The soil nodes a contact search meets lie just outside the shell and the
  // nose (r up to 1.3 R); points near the axis are the hard case in 3D, being
  // almost equidistant from whole rings of triangles.
  const RigidSurface<2> meridian(mesh_penetrator_meridian(shape, mesh_size));
  benchmark(meridian, "r in [R, 1.3 R]", random_points<2>(shape, 1.0, 1.3, 200000), 2000);
  benchmark(meridian, "r in [0, 2 R]", random_points<2>(shape, 0.0, 2.0, 200000), 2000);
  const RigidSurface<3> surface(mesh_penetrator_surface(shape, mesh_size));
  benchmark(surface, "r in [R, 1.3 R]", random_points<3>(shape, 1.0, 1.3, 100000), 200);
  benchmark(surface, "r in [0, 2 R]", random_points<3>(shape, 0.0, 2.0, 20000), 200);
  return 0;
}
