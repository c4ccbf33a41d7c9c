#pragma once

// The engine's state and its private steps, shared by the files that
// implement ExplicitDynamics by concern (the time step, output, checkpoints,
// the start from a remeshed state). Not part of the solver's interface:
// include it only from those files.

#include "materials/mohr_coulomb.h"
#include "solver/explicit_dynamics.h"
#include "solver/order_independent_sum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/base/data_out_base.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace dealii
{
  template <typename number>
  class AffineConstraints;
  namespace TrilinosWrappers
  {
    class SparseMatrix;
  }
} // namespace dealii

namespace penetrator::solver
{
  namespace explicit_dynamics_detail
  {
    using namespace dealii;

    /**
     * Q1 shape functions on the unit cell at the 2^dim Gauss points, vertices
     * in deal.II's lexicographic order (bit d of the vertex index is the
     * reference coordinate d), so that the step loop needs no FEValues.
     */
    template <int dim>
    struct Q1GaussTables
    {
      static constexpr unsigned int n_vertices = 1U << dim;
      static constexpr unsigned int n_points = 1U << dim;

      double value[n_points][n_vertices];
      double gradient[n_points][n_vertices][dim];
      double weight = 1.0 / n_points;

      Q1GaussTables()
      {
        const double gauss[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
        for (unsigned int q = 0; q < n_points; ++q)
          for (unsigned int v = 0; v < n_vertices; ++v)
            {
              double factor[dim], slope[dim];
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const double xi = gauss[(q >> d) & 1U];
                  const bool upper = (v >> d) & 1U;
                  factor[d] = upper ? xi : 1.0 - xi;
                  slope[d] = upper ? 1.0 : -1.0;
                }
              value[q][v] = 1.0;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  value[q][v] *= factor[d];
                  gradient[q][v][d] = slope[d];
                  for (unsigned int e = 0; e < dim; ++e)
                    if (e != d)
                      gradient[q][v][d] *= factor[e];
                }
            }
      }
    };

    template <int dim>
    double invert(const double (&a)[dim][dim], double (&inverse)[dim][dim]);

    template <>
    inline double invert<2>(const double (&a)[2][2], double (&inverse)[2][2])
    {
      const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
      const double s = 1.0 / det;
      inverse[0][0] = a[1][1] * s;
      inverse[0][1] = -a[0][1] * s;
      inverse[1][0] = -a[1][0] * s;
      inverse[1][1] = a[0][0] * s;
      return det;
    }

    template <>
    inline double invert<3>(const double (&a)[3][3], double (&inverse)[3][3])
    {
      const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
      const double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
      const double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
      const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
      const double s = 1.0 / det;
      inverse[0][0] = c00 * s;
      inverse[1][0] = c01 * s;
      inverse[2][0] = c02 * s;
      inverse[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * s;
      inverse[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * s;
      inverse[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * s;
      inverse[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * s;
      inverse[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * s;
      inverse[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * s;
      return det;
    }

    inline bool contains(const std::vector<types::boundary_id> &ids, const types::boundary_id id)
    {
      return std::find(ids.begin(), ids.end(), id) != ids.end();
    }

    /// The coordinate axis a face normal points along; throws for oblique roller faces.
    template <int dim>
    unsigned int normal_axis(const Tensor<1, dim> &normal, const types::boundary_id id)
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (std::abs(std::abs(normal[d]) - 1.0) < 1e-8)
          return d;
      throw std::invalid_argument("Boundary conditions/Roller boundary ids: boundary id " +
                                  std::to_string(id) +
                                  " has a face that is not normal to a coordinate axis; rollers need "
                                  "axis-aligned faces");
    }
  } // namespace explicit_dynamics_detail

  // This header is included only by the files that implement the engine, all
  // written against deal.II's names.
  using namespace dealii;
  using namespace explicit_dynamics_detail;

  template <int dim>
  struct ExplicitDynamics<dim>::Implementation
  {
    static constexpr unsigned int n_vertices = 1U << dim;
    static constexpr unsigned int n_points = 1U << dim;
    static constexpr unsigned int dofs_per_cell = n_vertices * dim;
    static constexpr bool axisymmetric = (dim == 2);
    using DistributedVector = LinearAlgebra::distributed::Vector<double>;

    /// A quadrature point on a boundary face, in the reference configuration.
    struct FacePoint
    {
      Point<dim> position;
      Tensor<1, dim> normal;
      double area;                                  ///< JxW, times 2 pi r in the axisymmetric case
      std::array<unsigned int, dofs_per_cell> dofs; ///< local indices, [vertex][component]
      std::array<double, n_vertices> shape_value;
    };

    /**
     * @name Setting up on a mesh
     * Implemented in solver/explicit_dynamics_setup.cc.
     * @{
     */
    Implementation(const Triangulation<dim, dim> &triangulation, const ExplicitDynamicsParameters &parameters,
                   const materials::MohrCoulombParameters &soil);

    void check_mesh() const;
    void setup_cells();
    void setup_nodes();
    /// Row-sum lumped nodal masses from the points' masses.
    void compute_lumped_mass();
    /// Nodal weights from the lumped masses.
    void compute_gravity_force();
    /** @} */

    /**
     * @name Boundaries and external forces
     * Implemented in solver/explicit_dynamics_boundaries.cc.
     * @{
     */
    void setup_boundaries();
    std::vector<FacePoint> collect_face_points(const std::vector<types::boundary_id> &boundary_ids) const;
    void assemble_external_forces();
    void update_absorbing_velocities(double velocity_step);
    /** @} */

    /**
     * @name The step's forces, accelerations and energies
     * Implemented in solver/explicit_dynamics.cc, the internal forces in
     * solver/explicit_dynamics_internal_forces.cc.
     * @{
     */
    /// The far-field springs' forces from the current displacement, into spring_force.
    void compute_spring_forces();
    /// Internal forces at the current configuration; with a nonzero step also the material update.
    void assemble_internal_forces(double time_step, bool update_material);
    void compute_accelerations_and_energies(double time_step, bool accumulate_work);
    /// 1/2 sigma : C^{-1} : sigma, J/m^3.
    double elastic_energy_density(const SymmetricTensor<2, 3> &stress) const
    {
      const double mean = trace(stress) / 3.0;
      const SymmetricTensor<2, 3> shear_part = deviator(stress);
      return 0.5 * (mean * mean / bulk_modulus + shear_part * shear_part / (2.0 * shear_modulus));
    }
    /** @} */

    /**
     * @name The static rest's pseudo step
     * Implemented in solver/explicit_dynamics_static_rest.cc.
     * @{
     */
    /**
     * One quasi-static pseudo step of length @p pseudo_step (s): the free
     * dofs move by @p increment (per owned dof, m), the material is updated
     * over it, the forces are assembled at the new configuration without
     * bulk viscosity; then the soil is at rest, and its kinetic energy before
     * the step plus the trapezoidal work of the unbalanced nodal forces over
     * the increment are booked as damping work.
     */
    void take_static_increment(const std::vector<double> &increment, double pseudo_step);
    /// Unbalanced force on owned dof i at the last step (N), from the forces it kept; 0 at a held dof.
    double unbalanced_force(const unsigned int i) const
    {
      return constrained[i] ? 0.0
                            : previous_external_force[i] + support_force[i] + previous_spring_force[i] +
                                  gravity_force[i] + held_load[i] - previous_internal_force[i];
    }
    /**
     * Adds the stiffness of this rank's cells on the current configuration
     * (N/m; B-bar with mean dilatation, the hoop strain in axisymmetry) to
     * @p matrix, the held dofs as the homogeneous @p constraints: the
     * elastic one, or with @p increment (per local dof, ghosts updated, m)
     * taken from @p start_states the Mohr-Coulomb return's consistent
     * tangent where the points yield.
     */
    void assemble_tangent(TrilinosWrappers::SparseMatrix &matrix, const AffineConstraints<double> &constraints,
                          const DistributedVector *increment = nullptr,
                          const std::vector<materials::MaterialPointState> *start_states = nullptr);
    /// Set during a pseudo step: the bulk viscosity is off.
    bool quasi_static = false;
    /** @} */

    /**
     * @name The kernels of assemble_internal_forces(), cell by cell
     * Implemented in solver/explicit_dynamics_internal_forces.cc.
     * @{
     */

    /// One cell's quantities during an assembly, on the stack; arrays are [point], [vertex][component].
    struct CellStep
    {
      double vertex_position[n_vertices][dim];  ///< x^{n+1}, m
      double vertex_increment[n_vertices][dim]; ///< du = dt v^{n+1/2}, m
      /// Shape-function gradients on the current configuration, [point][vertex][component], 1/m.
      double gradient[n_points][n_vertices][dim];
      /// grad(du) on the current configuration, [point][i][j]; zero to start the sums.
      double increment_gradient[n_points][dim][dim] = {};
      double volume[n_points];       ///< dV now, m^3
      double start_volume[n_points]; ///< dV at the start of the step, m^3
      double radius[n_points];       ///< r in the axisymmetric case, 1 in 3D, m
      /// The point's length for the stable step, 1 / |B| (m).
      double length[n_points];
      double hoop_increment[n_points];
      double volumetric_increment[n_points];
      /// trace of grad(du) on the step's midpoint configuration (with a material update only).
      double midpoint_volumetric_increment[n_points];
      double cell_volume;               ///< m^3
      double mean_volumetric_increment; ///< volume-weighted over the cell's points
      double mean_pressure;             ///< trace(sigma) / 3, volume-weighted, Pa
      /**
       * With a bounded dilatancy only: the cell's true mass over its current
       * volume (kg/m^3), its points' wave speed, and the return of the
       * cell's mean plastic volumetric strain, its points' flow.
       */
      double density;
      std::optional<materials::MohrCoulombReturn> flow;
      /// The cell's internal forces, [vertex][component], N; zero to start the sums.
      double force[n_vertices][dim] = {};
    };

    /// This rank's material terms of one assembly (J), not yet summed.
    struct MaterialWork
    {
      double elastic = 0.0;
      double plastic = 0.0;
      double viscous = 0.0;
    };

    /// The bulk viscosity at a point and the p-wave speed it acts with.
    struct BulkViscosity
    {
      double wave_speed;     ///< m/s
      double pressure = 0.0; ///< Pa, positive in compression
      double speed = 0.0;    ///< what it adds to the signal speed of the stable step, m/s
    };

    /// What an assembly found; a worse outcome has a larger value, so that the ranks agree on the worst.
    enum class AssemblyOutcome : int
    {
      stable = 0,
      force_out_of_range = 1,
      element_inverted = 2
    };

    struct AssemblyResult
    {
      AssemblyOutcome outcome;
      /// The smallest stable step of the cells (s), without the safety factor.
      double smallest_step;
    };

    /// The cell's vertex positions x^{n+1} and increments dt v^{n+1/2}.
    void gather_cell(unsigned int cell, double time_step, CellStep &step) const;
    /**
     * The kinematics of every point of the cell: its position and volume are
     * stored (point_position, current_volume) also for an inverted point.
     * False if some point's Jacobian is not positive.
     */
    bool compute_cell_kinematics(unsigned int cell, CellStep &step);
    /// Jacobian, its inverse, gradients, volumes, stable-step length and grad(du) of point q.
    bool compute_point_kinematics(unsigned int cell, unsigned int q, CellStep &step);
    /// 1 / |B| of point q, B its strain-displacement operator, from the inverse Jacobian.
    double stable_step_length(const double (&inverse_jacobian)[dim][dim], const CellStep &step,
                              unsigned int q) const;
    /// The cell's volume and its volume-weighted mean volumetric increment (mean dilatation).
    void compute_mean_volumetric_increment(CellStep &step) const;
    /// With a bounded dilatancy: step.density, and with a material update step.flow.
    void compute_cell_density(unsigned int cell, bool update_material, CellStep &step) const;
    /// The objective Mohr-Coulomb update of point q over the step; books its elastic and plastic work.
    void update_material_point(unsigned int cell, unsigned int q, CellStep &step, MaterialWork &work);
    /// The cell's volume-weighted mean pressure (mean dilatation), at the points' current stresses.
    double cell_mean_pressure(unsigned int cell, const CellStep &step) const;
    /// The bulk viscosity of point q under the volumetric increment `volumetric` of a step of `time_step`.
    BulkViscosity bulk_viscosity(unsigned int cell, unsigned int q, const CellStep &step, double volumetric,
                                 double time_step) const;
    /// The stable step of a point of length `length` (s), without the safety factor.
    static double point_critical_step(double length, const BulkViscosity &viscosity);
    /**
     * The cell's forces from its points' stresses and bulk viscosity, its
     * stable step into cell_critical_step; with a material update the
     * viscosity's work is booked and its pressure kept.
     */
    void assemble_cell_forces(unsigned int cell, double time_step, bool update_material, CellStep &step,
                              MaterialWork &work);
    /// Adds point q's share to step.force: the stress plus the isotropic part `isotropic` (Pa).
    void add_point_forces(unsigned int q, const SymmetricTensor<2, 3> &stress, double isotropic,
                          CellStep &step) const;
    void scatter_cell_forces(unsigned int cell, const CellStep &step);
    /// The worst outcome and the smallest step over all ranks, in one reduction. Collective.
    AssemblyResult agree_on_assembly_result(const AssemblyResult &local) const;
    /** @} */

    const Triangulation<dim, dim> &triangulation;
    MPI_Comm communicator;
    ExplicitDynamicsParameters parameters;
    materials::MohrCoulomb material;
    double p_wave_modulus;
    double bulk_modulus;
    double shear_modulus;
    explicit_dynamics_detail::Q1GaussTables<dim> tables;

    FESystem<dim> fe;
    DoFHandler<dim> dof_handler;
    std::shared_ptr<const Utilities::MPI::Partitioner> partitioner;
    unsigned int n_owned_dofs = 0;

    DistributedVector reference_position, displacement, velocity, internal_force, external_force;
    /// Typical nodal force, p-wave modulus times the largest point's area (volume^(2/3)), N.
    double force_scale = 1.0;
    /// The internal forces, assembled independently of the partition (OrderIndependentSum).
    std::unique_ptr<OrderIndependentSum> internal_force_sum;

    std::vector<unsigned int> cell_dofs; ///< [cell][vertex][component] local dof indices
    std::vector<unsigned int> cell_active_index;
    std::vector<double> reference_volume; ///< per quadrature point, dV in the reference configuration
    /**
     * Per quadrature point, the density of the reference configuration
     * (kg/m^3): the point carries the constant mass reference_density
     * reference_volume. Density everywhere on a first mesh; a
     * remesh carries it over.
     */
    std::vector<double> reference_density;
    std::vector<double> current_volume;
    std::vector<materials::MaterialPointState> states;
    std::vector<Point<dim>> point_position; ///< current quadrature point positions (after each step)

    /// Per owned dof.
    std::vector<double> mass, acceleration, gravity_force, support_force, previous_internal_force,
        previous_external_force;
    /// Per owned dof: the constant load that holds the initial state in equilibrium (set_geostatic_stress).
    std::vector<double> held_load;
    /// Per owned dof: the far-field springs' force -K u now and at the previous step.
    std::vector<double> spring_force, previous_spring_force;
    /// Local damping factor and, per owned dof, its force of the last step.
    double local_damping = 0.0;
    /// set_inertial_density_floor()'s factor on each locally owned cell's inertia (1: the true mass).
    std::vector<double> inertia_scale;
    /// Whether some cell's mass carries the inertial density floor (not the true mass).
    bool inertia_is_scaled() const
    {
      return std::any_of(inertia_scale.begin(), inertia_scale.end(), [](const double s) { return s != 1.0; });
    }
    std::vector<double> previous_damping_force;
    std::vector<char> constrained;

    /// This rank's material terms of the last assembly with a material update, not yet summed.
    double local_elastic_energy = 0.0;
    double local_plastic_work = 0.0;
    double local_viscous_work = 0.0;
    /// Per quadrature point: the bulk-viscosity pressure of the last step (Pa, positive in compression).
    std::vector<double> viscous_pressure;
    /// Dashpot work of the last velocity update on this rank, not yet summed.
    double pending_absorbed_energy = 0.0;
    double pending_step_change_energy = 0.0;
    std::vector<Tensor<1, dim>> absorbing_velocity;

    /// Per owned node: its dofs (local indices).
    std::vector<std::array<unsigned int, dim>> node_dofs;
    /// Owned nodes with dashpots and their damping blocks (N s/m).
    std::vector<unsigned int> absorbing_nodes;
    std::vector<Tensor<2, dim>> absorbing_damping;
    /// Their far-field spring blocks (N/m), zero without Boundary conditions/Far-field stiffness factor.
    std::vector<Tensor<2, dim>> absorbing_stiffness;

    /// Nodes driven at a prescribed velocity in one component (a rigid punch).
    struct Drive
    {
      std::vector<unsigned int> dofs;
      std::function<double(double)> velocity;
      double reaction = 0.0; ///< N, summed over all ranks
    };
    std::array<Drive, dim> drives; ///< by component; without dofs a drive is idle

    std::vector<std::pair<std::vector<FacePoint>, TractionFunction>> tractions;
    NodalForceCallback nodal_force_callback;
    std::vector<Point<dim>> callback_positions;
    std::vector<Tensor<1, dim>> callback_velocities, callback_forces;

    double current_time = 0.0;
    unsigned int steps = 0;
    double previous_time_step = 0.0;
    double stable_step = 0.0;
    /// The stable step of each locally owned cell at the last step, without the safety factor (s).
    std::vector<double> cell_critical_step;
    EnergyBalance energy;

    std::vector<std::pair<double, std::string>> pvd_records;
    std::ostringstream energy_table;
    std::vector<XDMFEntry> xdmf_entries;
  };
} // namespace penetrator::solver
