#pragma once

#include <deal.II/base/tensor.h>
#include <iosfwd>
#include <string>
#include <vector>

namespace penetrator::solver
{
  /**
   * How ExplicitDynamics::solve_static_rest() looks for the static
   * equilibrium of the current configuration (docs/finite_element_model.md,
   * "The static rest").
   */
  struct StaticRestControls
  {
    /**
     * Converged when every free nodal force and the body's unbalanced axial
     * force are at most tolerance times reference_force (dimensionless,
     * (0, 1)).
     */
    double tolerance = 1e-6;
    /// N: the scale of the nodal forces, e.g. the larger of the blow's peak contact force and the weight.
    double reference_force = 1.0;
    /// Newton iterations (residual evaluations after the first), >= 1.
    unsigned int maximum_iterations = 50;
    /// The elastic tangent is assembled anew when an iteration reduces the residual by less than this, (0, 1).
    double tangent_refresh_ratio = 0.9;
    /// The linear solves' tolerance relative to their right-hand side, (0, 1).
    double linear_tolerance = 1e-8;
  };

  /** What a static rest did; converged or not, with the reason. */
  struct StaticRestReport
  {
    bool converged = false;
    /// Why it did not converge (empty when it did): one sentence for the run log.
    std::string failure;
    unsigned int iterations = 0;
    unsigned int tangent_assemblies = 0;
    unsigned int linear_iterations = 0;
    /// Largest free nodal force at the end over controls.reference_force (dimensionless).
    double final_residual = 0.0;
    /// How far the body moved in the solve (positive up), m.
    double body_displacement = 0.0;
    double wall_time = 0.0; ///< s
  };

  /**
   * What a static rest needs of the contact between the soil and a rigid body
   * whose axial position is an unknown of the solve (PenetratorContact): its
   * share of the tangent, the body's force balance, and how the body takes a
   * quasi-static increment in the engine's next pseudo step. The body's
   * unbalanced axial force is the contact force on it minus its weight.
   */
  template <int dim>
  class StaticRestCoupling
  {
  public:
    virtual ~StaticRestCoupling() = default;
    /**
     * Per owned soil node (the NodalForceCallback's order) at the last
     * evaluation: the derivative of the contact force on the node with
     * respect to the node's position, negated (N/m, symmetric positive
     * semidefinite), and whether the obstacle the node touches is the body
     * (its force then moves with the body's axial position).
     */
    virtual void tangent_blocks(std::vector<dealii::Tensor<2, dim>> &blocks,
                                std::vector<char> &touches_body) const = 0;
    /// Whether the body's axial position is an unknown (false: a body that is driven or moves sideways).
    virtual bool body_is_free_along_axis() const = 0;
    /// The body's contact force minus its weight along the axis at the last evaluation, N, on every rank.
    virtual double body_unbalanced_force() const = 0;
    /// Before the engine's pseudo step: the body moves by @p body_increment (m, along the axis) in it.
    virtual void prepare_static_increment(double body_increment) = 0;
    /**
     * After the engine's pseudo step: the body at rest, its kinetic energy
     * and the work of its unbalanced force over the increment booked as the
     * energy the rest takes out (ContactEnergies::body_damping_work).
     */
    virtual void finish_static_increment() = 0;
    /// The state a trial starts from, kept and restored (the contact's checkpoint). Collective.
    virtual void save_state(std::ostream &out) const = 0;
    virtual void load_state(std::istream &in) = 0;
  };
} // namespace penetrator::solver
