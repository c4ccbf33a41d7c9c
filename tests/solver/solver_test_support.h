#pragma once

#include "materials/mohr_coulomb_parameters.h"
#include "solver/explicit_dynamics_parameters.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/point.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <vector>

namespace penetrator::solver::testing
{
  constexpr double youngs_modulus = 20.0e6;
  constexpr double poissons_ratio = 0.3;
  constexpr double density = 1800.0;

  /// Mohr-Coulomb soil that never yields in the tests' stress range (cohesion 1 TPa): linear elastic.
  inline materials::MohrCoulombParameters elastic_soil()
  {
    materials::MohrCoulombParameters soil;
    soil.youngs_modulus = youngs_modulus;
    soil.poissons_ratio = poissons_ratio;
    soil.cohesion = 1.0e12;
    soil.friction_angle = 30.0 * M_PI / 180.0;
    soil.dilatancy_angle = 0.0;
    return soil;
  }

  /// Root-mean-square difference of two histories over the root-mean-square of the first.
  inline double relative_difference(const std::vector<double> &a, const std::vector<double> &b)
  {
    double difference = 0.0, scale = 0.0;
    for (unsigned int k = 0; k < std::min(a.size(), b.size()); ++k)
      {
        difference += (a[k] - b[k]) * (a[k] - b[k]);
        scale += a[k] * a[k];
      }
    return std::sqrt(difference / scale);
  }

  inline double p_wave_modulus()
  {
    return youngs_modulus * (1.0 - poissons_ratio) / ((1.0 + poissons_ratio) * (1.0 - 2.0 * poissons_ratio));
  }

  inline double p_wave_speed()
  {
    return std::sqrt(p_wave_modulus() / density);
  }

  /// No gravity, no bulk viscosity: the engine's undamped elastodynamics.
  inline ExplicitDynamicsParameters undamped_parameters()
  {
    ExplicitDynamicsParameters parameters;
    parameters.density = density;
    parameters.gravity = 0.0;
    parameters.linear_bulk_viscosity = 0.0;
    parameters.quadratic_bulk_viscosity = 0.0;
    return parameters;
  }

  /// Boundary ids of GridGenerator::subdivided_hyper_rectangle with colorize = true.
  namespace boundary
  {
    constexpr unsigned int axis = 0, outer = 1, bottom = 2, top = 3;
  }

  /**
   * Radial cell sizes of the flat-punch half-space from 0 to @p size (m):
   * @p cells_under_punch uniform cells under the punch of radius @p radius,
   * then growing geometrically by 20 %.
   */
  inline std::vector<double> punch_cell_sizes(const double radius, const double size,
                                              const unsigned int cells_under_punch)
  {
    const double fine = radius / cells_under_punch;
    std::vector<double> sizes(cells_under_punch, fine);
    double end = radius;
    for (double cell = 1.2 * fine; end + 1.5 * cell < size; cell *= 1.2)
      {
        sizes.push_back(cell);
        end += cell;
      }
    sizes.push_back(size - end);
    return sizes;
  }

  /**
   * The axisymmetric half-space of the punch tests: the square [0, size] x
   * [-size, 0] with the given radial cell sizes, mirrored downwards (fine at
   * the surface), the bottom fixed and the far side on rollers.
   */
  inline void make_punch_half_space(dealii::Triangulation<2> &mesh, const std::vector<double> &radial,
                                    const double size, ExplicitDynamicsParameters &parameters)
  {
    const std::vector<double> vertical(radial.rbegin(), radial.rend());
    dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {radial, vertical}, dealii::Point<2>(0.0, -size),
                                                      dealii::Point<2>(size, 0.0), true);
    parameters.fixed_boundary_ids = {boundary::bottom};
    parameters.roller_boundary_ids = {boundary::outer};
  }
} // namespace penetrator::solver::testing
