#pragma once

#include <array>

namespace penetrator::geometry
{
  /**
   * The concave arc-shaped nose of docs/closed_form_model.md section 1: a circular arc of
   * radius S = 2 psi R, tangent to the axis at the tip, meeting the
   * cylindrical shell of radius R at the shoulder.
   *
   * Coordinates are (r, z) with the tip at the origin and z measured up the
   * axis. A point of the camber is addressed by the angle beta between the
   * radius of curvature to that point and the vertical: beta = pi/2 is the tip
   * and beta = beta0 the shoulder.
   *
   * This is the one description of the nose in the project: the closed-form
   * model and the gmsh models of the penetrator are built from it.
   */
  class ConcaveArcNose
  {
  public:
    /**
     * @param shell_radius R in m, > 0.
     * @param caliber_radius_head psi (dimensionless), >= 1/2.
     * Throws std::invalid_argument naming the offending value otherwise.
     */
    ConcaveArcNose(double shell_radius, double caliber_radius_head);

    double shell_radius() const { return shell_radius_; }
    double caliber_radius_head() const { return caliber_radius_head_; }

    /** S = 2 psi R, the radius of curvature of the camber, in m. */
    double camber_radius() const { return camber_radius_; }

    /** l = R sqrt(4 psi - 1), the axial length of the nose, in m. */
    double length() const { return length_; }

    /** beta0 = asin((2 psi - 1) / (2 psi)), the camber angle at the shoulder, in rad. */
    double shoulder_angle() const { return shoulder_angle_; }

    /** r(beta) = S (1 - sin beta), in m. */
    double radius(double beta) const;

    /** z(beta) = S cos beta, height above the tip, in m. */
    double height(double beta) const;

    /** Outward unit normal (sin beta, -cos beta) in (r, z). */
    std::array<double, 2> outward_normal(double beta) const;

    /** Angle beta of the camber point at height z in [0, l]: acos(z / S). */
    double angle_at_height(double z) const;

    /** Radius of the nose at height z in [0, l] above the tip, in m. */
    double radius_at_height(double z) const;

    /** Volume enclosed by the nose between tip and shoulder, in m^3 (closed form). */
    double volume() const;

    /** Lateral (camber) surface area of the nose, in m^2 (closed form). */
    double lateral_area() const;

  private:
    double shell_radius_;
    double caliber_radius_head_;
    double camber_radius_;
    double length_;
    double shoulder_angle_;
  };
} // namespace penetrator::geometry
