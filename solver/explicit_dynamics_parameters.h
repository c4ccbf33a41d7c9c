#pragma once

#include <deal.II/base/types.h>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace penetrator::solver
{
  /**
   * Settings of the explicit dynamic engine. The engine declares and parses
   * its own subsections `Time stepping` and `Boundary conditions`; density and
   * gravity belong to the soil and the run (the caller fills them from its own
   * subsections).
   */
  struct ExplicitDynamicsParameters
  {
    /// Soil density in the reference configuration, kg/m^3.
    double density = 1800.0;
    /// Gravitational acceleration acting in -z (the last coordinate), m/s^2.
    double gravity = 0.0;

    /// Fraction of the stability limit of central differences used as time step.
    double cfl_safety_factor = 0.8;
    /// Linear bulk viscosity coefficient (dimensionless), damps ringing behind shocks.
    double linear_bulk_viscosity = 0.06;
    /// Quadratic bulk viscosity coefficient (dimensionless), spreads shocks over a few elements.
    double quadratic_bulk_viscosity = 1.5;
    /**
     * Mean dilatation (B-bar): each cell's volumetric strain increment and
     * pressure are its volume-weighted means, so that nearly isochoric flow
     * (plastic flow with small dilatancy) does not lock the Q1 elements.
     * The forces then see only the cells' mean pressures, so a geostatic
     * stress (pressure linear within a cell) is not in exact discrete
     * equilibrium with gravity: set_geostatic_stress() holds the difference
     * as a constant nodal load. Off by default in the engine; the penetrator
     * run switches it on.
     */
    bool mean_dilatation = false;

    /// Boundary ids on which every displacement component is zero.
    std::vector<dealii::types::boundary_id> fixed_boundary_ids;
    /// Boundary ids on which the displacement normal to the (axis-aligned) face is zero.
    std::vector<dealii::types::boundary_id> roller_boundary_ids;
    /// Boundary ids with viscous Lysmer-Kuhlemeyer dashpots (waves leave the domain).
    std::vector<dealii::types::boundary_id> absorbing_boundary_ids;
    /**
     * alpha of the far-field springs in parallel with the dashpots: per area
     * normal 2 alpha G / R, tangential alpha G / R, R the distance from the
     * top of the axis; 0 for dashpots alone.
     */
    double far_field_stiffness_factor = 0.0;

    /**
     * Declares both subsections; the defaults are the values of @p defaults,
     * so that a program with a fixed set of boundaries (the penetrator run)
     * documents its own choice as the default.
     */
    static void declare_parameters(dealii::ParameterHandler &prm, const ExplicitDynamicsParameters &defaults);
    /// Declares both subsections with the defaults of a default-constructed object.
    static void declare_parameters(dealii::ParameterHandler &prm);
    void parse_parameters(dealii::ParameterHandler &prm);

    /// Throws std::invalid_argument naming the parameter-file entry of the first bad value.
    void validate() const;
  };
} // namespace penetrator::solver
