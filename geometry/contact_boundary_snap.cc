#include "geometry/contact_boundary_snap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace penetrator::geometry
{
  ContactBoundarySnap snap_contact_boundary_to_penetrator(SoilMesh<2> &new_mesh,
                                                          const SoilOutline &old_outline,
                                                          const RigidSurface<2> &surface,
                                                          const double tip_height, const double largest_move,
                                                          const double largest_inward_move)
  {
    for (const double move : {largest_move, largest_inward_move})
      if (!(move >= 0.0))
        throw std::invalid_argument("snap_contact_boundary_to_penetrator: a largest move = " + std::to_string(move) +
                                    " m is outside the allowed range [0, inf) m");
    // The nose pushes aside the soil of the top surface and, below it, the
    // soil that lay against the guide rod: both boundaries can touch it.
    const auto can_touch = [](const unsigned int boundary_id) {
      return boundary_id == soil_boundary_id::top_surface ||
             boundary_id == soil_boundary_id::axis_or_guide_rod;
    };
    // The old outline's vertices on those boundaries and whether each touched the penetrator.
    std::vector<dealii::Point<2>> old_vertices;
    std::vector<char> old_in_contact;
    const std::size_t n_old = old_outline.vertices.size();
    for (std::size_t i = 0; i < n_old; ++i)
      {
        if (!can_touch(old_outline.segment_boundary_ids[i]) &&
            !can_touch(old_outline.segment_boundary_ids[(i + n_old - 1) % n_old]))
          continue;
        old_vertices.push_back(old_outline.vertices[i]);
        old_in_contact.push_back(surface.project(old_outline.vertices[i], tip_height).signed_distance <= 0.0);
      }

    std::set<unsigned int> candidates;
    for (std::size_t f = 0; f < new_mesh.boundary_faces.size(); ++f)
      if (can_touch(new_mesh.boundary_face_ids[f]))
        candidates.insert(new_mesh.boundary_faces[f].begin(), new_mesh.boundary_faces[f].end());

    ContactBoundarySnap report;
    for (const unsigned int v : candidates)
      {
        dealii::Point<2> &vertex = new_mesh.vertices[v];
        const SurfaceProjection<2> projection = surface.project(vertex, tip_height);
        const double distance_to_surface = std::abs(projection.signed_distance);
        const bool inside = projection.signed_distance < 0.0 && distance_to_surface <= largest_inward_move;
        if (!inside && !(distance_to_surface > 0.0 && distance_to_surface <= largest_move))
          continue;
        std::size_t nearest = 0;
        double nearest_distance = std::numeric_limits<double>::max();
        for (std::size_t i = 0; i < old_vertices.size(); ++i)
          if (const double distance = old_vertices[i].distance(vertex); distance < nearest_distance)
            {
              nearest_distance = distance;
              nearest = i;
            }
        if (!inside && (old_vertices.empty() || !old_in_contact[nearest]))
          continue;
        vertex = projection.closest_point;
        ++report.vertices_moved;
        report.largest_move = std::max(report.largest_move, distance_to_surface);
      }
    return report;
  }
} // namespace penetrator::geometry
