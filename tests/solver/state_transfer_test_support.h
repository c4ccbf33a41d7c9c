#pragma once

// Meshes and old states shared by the state transfer tests
// (state_transfer_*_test.cc).

#include "solver/explicit_dynamics.h"

#include <cmath>
#include <deal.II/base/point.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <functional>
#include <vector>

namespace penetrator::solver::testing
{
  /// The column the transfer tests remesh, m: r in [0, radius], z in [-height, 0].
  constexpr double transfer_radius = 0.1, transfer_height = 0.1;

  /**
   * [0, radius] x [-height, top] in nr x nz cells, the interior warped by a
   * smooth field of the given amplitude (in cell sizes) so that old and new
   * meshes do not share lines; the boundary stays straight.
   */
  inline void warped_rectangle(dealii::Triangulation<2> &mesh, const unsigned int nr, const unsigned int nz,
                               const double amplitude, const double top = 0.0)
  {
    const double radius = transfer_radius, height = transfer_height;
    dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {nr, nz}, dealii::Point<2>(0.0, -height),
                                                      dealii::Point<2>(radius, top), true);
    const double depth = height + top;
    dealii::GridTools::transform(
        [&](const dealii::Point<2> &p) {
          const double s = std::sin(M_PI * p[0] / radius), t = std::sin(M_PI * (top - p[1]) / depth);
          return dealii::Point<2>(p[0] + amplitude * radius / nr * s * t * std::cos(3.0 * p[1] / depth),
                                  p[1] + amplitude * depth / nz * s * t * std::sin(4.0 * p[0] / radius));
        },
        mesh);
  }

  /**
   * Starts @p engine (not stepped yet) from @p source, an engine on the same
   * mesh, with the states and densities given as functions of the point's
   * position and the vertex velocities of @p velocity_at: the way to give an
   * old engine densities that vary from point to point, as a remeshed soil
   * has them.
   */
  inline void start_with_point_densities(
      ExplicitDynamics<2> &engine, const ExplicitDynamics<2> &source,
      const std::function<materials::MaterialPointState(const dealii::Point<2> &)> &state_at,
      const std::function<double(const dealii::Point<2> &)> &density_at,
      const std::function<dealii::Tensor<1, 2>(const dealii::Point<2> &)> &velocity_at)
  {
    ExplicitDynamics<2>::CarriedState carried;
    engine.for_each_cell_state([&](const ExplicitDynamics<2>::CellState &cell) {
      for (const dealii::Point<2> &x : cell.point_positions)
        {
          carried.states.push_back(state_at(x));
          carried.densities.push_back(density_at(x));
        }
      for (const dealii::Point<2> &vertex : cell.vertices)
        carried.vertex_velocities.push_back(velocity_at(vertex));
    });
    engine.start_from_carried_state(source, carried);
  }
} // namespace penetrator::solver::testing
