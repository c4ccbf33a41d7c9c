#pragma once

#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"

namespace penetrator::geometry
{
  /** What snap_contact_boundary_to_penetrator() did. */
  struct ContactBoundarySnap
  {
    /// Vertices of the new boundary moved onto the penetrator's surface.
    unsigned int vertices_moved = 0;
    /// The largest distance one was moved, m.
    double largest_move = 0.0;
  };

  /**
   * Puts the new mesh's boundary on the penetrator surface where the old
   * soil touched it, so that the contact on the new mesh starts unloaded and
   * closes smoothly. Two defects of a remeshed boundary are removed:
   * - off the surface: a remesh meshes the old outline with fewer vertices
   *   (thin_outline() keeps about every other vertex of a straight-ish
   *   run), so between two kept vertices in contact the new boundary runs
   *   along their chord, whose middle stands off the concave nose by the
   *   sagitta (2 h)^2 / (8 rho) (measured 0.11 to 0.16 mm for h = 4 mm).
   *   The next blow's nose strikes those vertices instead of sliding past
   *   them, and they rattle against it;
   * - inside it: a vertex at an old node's penalty penetration p (a few
   *   micrometres) carries the spring 1/2 k p^2 of its new, larger lumped
   *   mass from the first step on, energy no work paid for.
   *
   * - deep inside it: where the outline turns around the penetrator's
   *   convex shoulder, or the heave leans on the shell, a chord of the
   *   thinned outline cuts into the penetrator: its new vertices lie inside
   *   by 0.2 to 0.4 mm (the reference run, blows 47 to 57), more than the
   *   contact lets a new boundary start inside, so the remesh was refused.
   *
   * Every vertex of a boundary face of @p new_mesh that can touch the
   * penetrator (top surface, guide rod) moves to its closest point on the
   * penetrator's surface (the contact's own RigidSurface, tip at
   * @p tip_height, m) if it lies inside the penetrator by at most
   * @p largest_inward_move (m), or if it lies outside by at most
   * @p largest_move (m) and the nearest such vertex of @p old_outline (the
   * old mesh in its current configuration) lay on or inside the penetrator.
   * Vertices of the free surface (their nearest old vertex out of contact)
   * and vertices farther away stay where they are. Deterministic: every
   * rank given the same mesh and outline gets the same result.
   * Throws std::invalid_argument for a negative @p largest_move or
   * @p largest_inward_move.
   */
  ContactBoundarySnap snap_contact_boundary_to_penetrator(SoilMesh<2> &new_mesh,
                                                          const SoilOutline &old_outline,
                                                          const RigidSurface<2> &surface, double tip_height,
                                                          double largest_move, double largest_inward_move);
} // namespace penetrator::geometry
