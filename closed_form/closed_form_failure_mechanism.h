#pragma once

#include "geometry/concave_arc_nose.h"

#include <array>
#include <vector>

namespace penetrator::closed_form
{
  /** A point (r, z) of the r-z half-plane, m: z up, the original soil surface at z = 0. */
  using SectionPoint = std::array<double, 2>;

  /**
   * The failure mechanism the closed-form model assumes (docs/closed_form_model.md: the
   * compacted region I, the log-spiral transition region II and the Rankine
   * passive region III), drawn on the r-z section at one tip depth.
   *
   * The closed form's bearing stress sigma_v = q Nq + c Nc with
   * Nq = exp(pi tan phi) Kp is Prandtl's: a rigid wedge, a radial shear fan of
   * a quarter turn bounded by a log spiral, and a passive Rankine wedge whose
   * top carries the surcharge q. The construction here places that mechanism
   * on the nose, so that it can be drawn over the finite-element plastic zone:
   *
   * - Base: the highest buried cross-section of the nose, at height
   *   min(D, l) above the tip (the shoulder once the nose is buried, the
   *   soil surface before); its radius b is the base's half-width, its outer
   *   edge E = (b, z_b) the centre of the fan. The soil above the base acts
   *   only as the surcharge, as in the closed form.
   * - Region I (compacted): Prandtl's wedge under the base, bounded by the
   *   line from E to the axis at the angle pi/4 + phi/2 below the horizontal
   *   (apex A on the axis, b tan(pi/4 + phi/2) below the base), less the
   *   nose: the soil between the nose's face and that line. A slender nose
   *   (l > R tan(pi/4 + phi/2)) reaches below A; the line then meets the
   *   face at a point X above the tip and region I ends there (the tip
   *   pokes into region II, which the closed form does not see).
   * - Region II (log-spiral transition): the fan centred at E from the ray
   *   EA, turned a quarter turn away from the axis, its outer boundary the
   *   log spiral rho(theta) = |EA| exp(theta tan phi), theta in [0, pi/2].
   *   The spiral meets every ray from E at the angle pi/2 - phi, as a
   *   Mohr-Coulomb slip line does, and ends at P, below E and outward, on
   *   the ray at pi/4 - phi/2 below the horizontal.
   * - Region III (Rankine passive): the isosceles triangle E, P, Q with
   *   both EP and PQ at pi/4 - phi/2 to the horizontal (the passive slip
   *   planes) and Q on the base level, 2 |EP| cos(pi/4 - phi/2) beyond E.
   *
   * Nothing is clipped to the soil container: at phi = 45 deg the fan's
   * radius grows by exp(pi/2) = 4.8 and region III reaches some 23 R beyond
   * the shoulder, which is itself a finding when set beside the
   * finite-element zone.
   */
  struct ClosedFormFailureMechanism
  {
    double tip_depth = 0.0;           ///< D, m
    double friction_angle = 0.0;      ///< phi, rad
    double base_height = 0.0;         ///< z_b, m (at most 0)
    double base_half_width = 0.0;     ///< b, m
    double wedge_angle = 0.0;         ///< pi/4 + phi/2, rad below the horizontal (region I)
    double passive_angle = 0.0;       ///< pi/4 - phi/2, rad to the horizontal (region III)
    SectionPoint fan_centre{};        ///< E = (b, z_b)
    SectionPoint wedge_apex{};        ///< A, on the axis
    SectionPoint spiral_end{};        ///< P
    SectionPoint passive_end{};       ///< Q, on the base level
    double spiral_start_radius = 0.0; ///< |EA|, m
    double spiral_end_radius = 0.0;   ///< |EP| = |EA| exp(pi/2 tan phi), m
    /// Whether the tip lies below the wedge's apex (region I ends on the face at X).
    bool tip_below_wedge_apex = false;

    /// Closed outlines (first point not repeated), counter-clockwise in (r, z).
    std::vector<SectionPoint> compacted_region;
    std::vector<SectionPoint> transition_region;
    std::vector<SectionPoint> passive_region;

    /** A point of the spiral, theta in [0, pi/2] turned from the ray EA. */
    SectionPoint spiral_point(double theta) const;

    /**
     * Tip height minus the lowest point of the drawn outlines, m: how far the
     * mechanism reaches below the tip, negative when it lies wholly above
     * it (as the solver's plastic-zone depth), 0 for a mechanism of zero size.
     */
    double depth_below_tip() const;

    /** The largest distance of the drawn outlines from the axis, m (Q's, region III's far corner). */
    double radius() const;

    /** Volume of revolution of the three regions, m^3 (Pappus: 2 pi times the first moment of their areas).
     */
    double volume() const;
  };

  /** Area of a closed, counter-clockwise outline, m^2 (the shoelace formula). */
  double section_area(const std::vector<SectionPoint> &outline);

  /** Volume swept by a closed, counter-clockwise outline at r >= 0 turned about the axis, m^3. */
  double volume_of_revolution(const std::vector<SectionPoint> &outline);

  /**
   * The mechanism at tip depth @p tip_depth (m, >= 0) for the nose and the
   * friction angle @p friction_angle (rad, in (0, pi/2)), the curved
   * boundaries drawn with @p segments_per_curve straight pieces. A tip at
   * the surface gives a mechanism of zero size (b = 0). Throws
   * std::invalid_argument, naming the entry, for a depth or angle out of range.
   */
  ClosedFormFailureMechanism construct_failure_mechanism(const geometry::ConcaveArcNose &nose,
                                                         double friction_angle, double tip_depth,
                                                         unsigned int segments_per_curve = 64);
} // namespace penetrator::closed_form
