#include "solver/explicit_dynamics_parameters.h"

#include "base/parameter_range_check.h"

#include <algorithm>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>
#include <stdexcept>
#include <string>

namespace penetrator::solver
{
  namespace
  {
    std::vector<dealii::types::boundary_id> parse_id_list(const std::string &text)
    {
      std::vector<dealii::types::boundary_id> ids;
      for (const int id : dealii::Utilities::string_to_int(dealii::Utilities::split_string_list(text)))
        ids.push_back(static_cast<dealii::types::boundary_id>(id));
      return ids;
    }

    std::string id_list_text(const std::vector<dealii::types::boundary_id> &ids)
    {
      std::string text;
      for (const dealii::types::boundary_id id : ids)
        text += (text.empty() ? "" : ", ") + std::to_string(id);
      return text;
    }
  } // namespace

  void ExplicitDynamicsParameters::declare_parameters(dealii::ParameterHandler &prm,
                                                      const ExplicitDynamicsParameters &defaults)
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::List;
    prm.enter_subsection("Time stepping");
    prm.declare_entry("CFL safety factor", base::default_value_text(defaults.cfl_safety_factor),
                      Double(0.0, 1.0),
                      "Time step as a fraction of the central-difference stability limit, estimated at "
                      "every quadrature point of the current mesh from the P-wave speed and the size of the "
                      "strain-displacement operator (the in-plane gradients and, in axisymmetry, the hoop "
                      "term N/r); dimensionless, in (0, 1].");
    prm.declare_entry("Linear bulk viscosity", base::default_value_text(defaults.linear_bulk_viscosity),
                      Double(0.0),
                      "Coefficient of the bulk viscosity pressure linear in the volumetric strain rate; "
                      "dimensionless, >= 0 (0 switches it off).");
    prm.declare_entry("Quadratic bulk viscosity", base::default_value_text(defaults.quadratic_bulk_viscosity),
                      Double(0.0),
                      "Coefficient of the bulk viscosity pressure quadratic in the volumetric strain rate; "
                      "dimensionless, >= 0 (0 switches it off).");
    prm.declare_entry("Mean dilatation", defaults.mean_dilatation ? "true" : "false", Bool(),
                      "Whether every cell takes its volume-weighted mean volumetric strain increment and "
                      "mean pressure at all its quadrature points (B-bar). Without it the Q1 elements lock "
                      "in nearly isochoric plastic flow: the limit load of a circular punch on a Tresca "
                      "soil comes out 47 % too high with cells of a/8 (3 % with mean dilatation). With it "
                      "the forces see only the cells' mean pressures, so a geostatic start is held in "
                      "discrete equilibrium by a constant nodal load whose work the energy audit books "
                      "(ExplicitDynamics::set_geostatic_stress).");
    prm.leave_subsection();

    prm.enter_subsection("Boundary conditions");
    prm.declare_entry("Fixed boundary ids", id_list_text(defaults.fixed_boundary_ids), List(Integer(0, 255)),
                      "Comma-separated mesh boundary ids on which all displacement components are zero.");
    prm.declare_entry("Roller boundary ids", id_list_text(defaults.roller_boundary_ids),
                      List(Integer(0, 255)),
                      "Comma-separated mesh boundary ids on which the displacement normal to the face is "
                      "zero; the faces must be normal to a coordinate axis.");
    prm.declare_entry("Absorbing boundary ids", id_list_text(defaults.absorbing_boundary_ids),
                      List(Integer(0, 255)),
                      "Comma-separated mesh boundary ids carrying viscous Lysmer-Kuhlemeyer dashpots "
                      "(normal rho c_p, tangential rho c_s) so that waves leave the domain.");
    prm.declare_entry("Far-field stiffness factor",
                      base::default_value_text(defaults.far_field_stiffness_factor), Double(0.0),
                      "Springs in parallel with the dashpots of the absorbing boundaries (a viscous-spring "
                      "boundary), so that they carry static load: a dashpot alone lets the soil block creep "
                      "down under the penetrator's weight and each blow's impulse. Per area the springs "
                      "have the stiffness of the far soil answering a load at the surface on the axis, "
                      "normal 2 alpha G / R and tangential alpha G / R (G the shear modulus, R the distance "
                      "from the top of the axis); this entry is alpha, dimensionless, >= 0 (0: dashpots "
                      "alone).");
    prm.leave_subsection();
  }

  void ExplicitDynamicsParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    declare_parameters(prm, ExplicitDynamicsParameters());
  }

  void ExplicitDynamicsParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    cfl_safety_factor = prm.get_double("CFL safety factor");
    linear_bulk_viscosity = prm.get_double("Linear bulk viscosity");
    quadratic_bulk_viscosity = prm.get_double("Quadratic bulk viscosity");
    mean_dilatation = prm.get_bool("Mean dilatation");
    prm.leave_subsection();

    prm.enter_subsection("Boundary conditions");
    fixed_boundary_ids = parse_id_list(prm.get("Fixed boundary ids"));
    roller_boundary_ids = parse_id_list(prm.get("Roller boundary ids"));
    absorbing_boundary_ids = parse_id_list(prm.get("Absorbing boundary ids"));
    far_field_stiffness_factor = prm.get_double("Far-field stiffness factor");
    prm.leave_subsection();
    validate();
  }

  void ExplicitDynamicsParameters::validate() const
  {
    base::require_in_range(cfl_safety_factor > 0.0 && cfl_safety_factor <= 1.0,
                           "Time stepping/CFL safety factor", cfl_safety_factor, "", "(0, 1]");
    base::require_in_range(linear_bulk_viscosity >= 0.0, "Time stepping/Linear bulk viscosity",
                           linear_bulk_viscosity, "", "[0, inf)");
    base::require_in_range(quadratic_bulk_viscosity >= 0.0, "Time stepping/Quadratic bulk viscosity",
                           quadratic_bulk_viscosity, "", "[0, inf)");
    base::require_in_range(far_field_stiffness_factor >= 0.0,
                           "Boundary conditions/Far-field stiffness factor", far_field_stiffness_factor, "",
                           "[0, inf)");
    base::require_in_range(density > 0.0, "Soil/Density", density, "kg/m^3", "(0, inf) kg/m^3");
    base::require_in_range(gravity >= 0.0, "Environment/Gravity", gravity, "m/s^2", "[0, inf) m/s^2");

    for (const auto *list : {&fixed_boundary_ids, &roller_boundary_ids})
      for (const auto id : *list)
        if (std::count(absorbing_boundary_ids.begin(), absorbing_boundary_ids.end(), id) > 0)
          throw std::invalid_argument("Boundary conditions/Absorbing boundary ids: boundary id " +
                                      std::to_string(id) +
                                      " is also listed as fixed or roller; each id takes one condition");
  }
} // namespace penetrator::solver
