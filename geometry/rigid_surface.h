#pragma once

#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface_query.h"

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <memory>

namespace penetrator::geometry
{
  /**
   * Signed distance, outward normal and closest point of the meshed
   * penetrator boundary, for points of the soil.
   *
   * The mesh is in the penetrator's own frame (tip at the origin); a query
   * gives the tip's axial position in the soil frame, so the penetrator moves
   * along the axis without remeshing. Points are (r, z) with r >= 0 for
   * dim = 2 (a point with r < 0 is answered by symmetry) and (x, y, z) for
   * dim = 3; the axis is the last coordinate in both.
   *
   * Closest elements are found with an R-tree of element bounding boxes,
   * visited in order of distance until no box can hold a closer point, so a
   * query costs O(log n) for n elements. The sign comes from angle-weighted
   * pseudo-normals of the closest feature (face, edge or vertex), which is
   * exact for a closed, consistently oriented surface.
   *
   * Queries are const and touch no shared state: threads may query one
   * object concurrently.
   */
  template <int dim>
  class RigidSurface : public RigidSurfaceQuery<dim>
  {
  public:
    explicit RigidSurface(PenetratorBoundaryMesh<dim> mesh);
    ~RigidSurface();
    RigidSurface(RigidSurface &&) noexcept;
    RigidSurface &operator=(RigidSurface &&) noexcept;

    /** @param tip_height Axial coordinate of the tip in the soil frame, in m. */
    SurfaceProjection<dim> project(const dealii::Point<dim> &point, double tip_height) const override;

    /**
     * The same answer by visiting every element: the independent
     * implementation the R-tree search is tested and benchmarked against.
     */
    SurfaceProjection<dim> project_by_exhaustive_search(const dealii::Point<dim> &point,
                                                        double tip_height) const;

    const PenetratorBoundaryMesh<dim> &mesh() const;

    std::pair<dealii::Point<dim>, dealii::Point<dim>> bounding_box() const override;
    /** dim = 2: the mesh itself; dim = 3: nullptr (a triangulation need not be a surface of revolution). */
    const PenetratorBoundaryMesh<2> *meridian() const override;

  private:
    struct Implementation;
    std::unique_ptr<Implementation> implementation_;
  };
} // namespace penetrator::geometry
