#include "impact/run_parameters.h"

#include "base/parameter_declaration.h"
#include "base/parameter_range_check.h"
#include "geometry/concave_arc_nose.h"
#include "geometry/penetrator_surface_mesh.h"
#include "geometry/soil_mesh.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/parameter_handler.h>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace penetrator::impact
{
  namespace
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::List;
    using dealii::Patterns::Selection;

    constexpr double degree = M_PI / 180.0;

    // The entries checked against a fixed range, each declared and read
    // through the one object (base/parameter_declaration.h).
    const base::CheckedEntry mass{"Mass", "kg", base::positive()};
    const base::CheckedEntry density{"Density", "kg/m^3", base::positive()};
    const base::CheckedEntry interface_friction_angle{
        "Interface friction angle", "deg", {0.0, true, 90.0, false}};
    const base::CheckedEntry gravity{"Gravity", "m/s^2", base::non_negative()};
    const base::CheckedEntry impact_energy{"Impact energy", "J", base::positive()};
    const base::CheckedEntry initial_embedment{"Initial embedment", "m", base::non_negative()};
    const base::CheckedEntry target_depth{"Target depth", "m", base::positive()};
    const base::CheckedEntry resistance_curve_depth{"Resistance curve depth", "m", base::positive()};
    const base::CheckedEntry plastic_strain_threshold{"Plastic strain threshold", "", base::positive()};

    void declare_penetrator(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Penetrator");
      // The shape's entries are checked by geometry::PenetratorShape, whose bounds depend on each other.
      prm.declare_entry("Shell radius", "0.0175", Double(),
                        "Radius R of the cylindrical shell, which is also the nose's base radius. "
                        "Unit: m. Range: (0, inf).");
      prm.declare_entry("Caliber radius head", "2", Double(),
                        "Caliber-radius-head psi of the concave arc nose: the camber radius is S = 2 psi R "
                        "and the nose length l = R sqrt(4 psi - 1). Unit: dimensionless. Range: [0.5, inf); "
                        "the closed-form model accepts [0.5, 10].");
      prm.declare_entry("Total length", "0.325", Double(),
                        "Length of the penetrator from tip to rear, nose included; the shell length is "
                        "L = total length - l. Unit: m. Range: (l, inf).");
      base::declare_checked(prm, mass, 0.42, "Moving mass M that receives the energy of each blow.");
      prm.leave_subsection();
    }

    void declare_soil(dealii::ParameterHandler &prm)
    {
      namespace entries = materials::soil_entries;
      const materials::MohrCoulombParameters soil;
      const double density_default = 1800.0;
      prm.enter_subsection("Soil");
      base::declare_checked(prm, density, density_default, "Bulk density rho of the regolith.");
      base::declare_checked(prm, entries::cohesion, soil.cohesion, "Mohr-Coulomb cohesion c.");
      base::declare_checked(prm, entries::friction_angle, soil.friction_angle / degree,
                            "Mohr-Coulomb internal friction angle phi.");
      base::declare_checked(
          prm, interface_friction_angle, 30.0,
          "Soil-penetrator interface friction angle delta; the friction coefficient is tan(delta).");
      base::declare_checked(prm, entries::youngs_modulus, soil.youngs_modulus,
                            "Young's modulus E of the elastic soil skeleton (finite-element model).");
      base::declare_checked(
          prm, entries::poissons_ratio, soil.poissons_ratio,
          "Poisson's ratio nu (finite-element model); above 0.45 the run log warns of the "
          "small stable time step that the P-wave modulus E (1 - nu) / ((1 + nu) (1 - 2 nu)) "
          "implies.");
      // The next four ranges depend on other entries; materials::validate and parse_soil check them.
      prm.declare_entry(
          "Dilatancy angle", base::default_value_text(soil.dilatancy_angle / degree), Double(),
          "Dilatancy angle of the non-associated plastic flow (finite-element model). Unit: deg. "
          "Range: [0, friction angle].");
      // The material's dilation limit ln(rho / rho_min) is infinite by default: no minimum density.
      const double minimum_density_default =
          std::isinf(soil.dilation_limit) ? 0.0 : density_default * std::exp(-soil.dilation_limit);
      prm.declare_entry(
          "Minimum density", base::default_value_text(minimum_density_default), Double(),
          "Density rho_min of the regolith in its loosest, critical state (finite-element model), "
          "which bounds the dilatancy: a cell of mean plastic volumetric strain eps_v flows with "
          "sin(psi_m) = sin(psi) (1 - eps_v / ln(Density / rho_min)), falling smoothly to 0, so "
          "that its loosening saturates at rho_min. 0 for none: a constant dilatancy angle then "
          "loosens soil sheared by the nose without end. Unit: kg/m^3. Range: [0, Density).");
      prm.declare_entry(
          "Critical state friction angle",
          base::default_value_text(soil.critical_state_friction_angle / degree), Double(),
          "Friction angle phi_cs of the regolith at its critical state (finite-element model, with "
          "Minimum density > 0): the mobilised friction angle follows Bolton's stress-dilatancy "
          "relation phi_m = phi_cs + k psi_m, k = (Friction angle - phi_cs) / Dilatancy angle, from "
          "the peak Friction angle of the intact soil to phi_cs at rho_min. 0 for a friction angle "
          "that does not change. Unit: deg. Range: 0 or (0, friction angle].");
      prm.declare_entry(
          "Tension cut-off",
          soil.tension_cutoff == materials::MohrCoulombParameters::tension_cutoff_at_apex
              ? std::string("apex")
              : base::default_value_text(soil.tension_cutoff),
          Anything(),
          "Tensile strength at which the tension cut-off acts (finite-element model): 'apex' for "
          "the apex of the Mohr-Coulomb cone, c cot(phi), or a number. Unit: Pa. "
          "Range: [0, c cot(phi)].");
      prm.leave_subsection();
    }

    void declare_environment(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Environment");
      base::declare_checked(prm, gravity, 9.81,
                            "Gravitational acceleration g: 9.81 in the laboratory, 1.62 on the Moon. It sets "
                            "the unit weight rho g of the soil and the penetrator's weight.");
      prm.leave_subsection();
    }

    void declare_impacts(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Impacts");
      base::declare_checked(prm, impact_energy, 1.0,
                            "Kinetic energy W given to the penetrator by each hammer blow.");
      base::declare_bounded_integer(prm, "Number of impacts", 100, 0, "Number of blows N_max.");
      base::declare_checked(
          prm, initial_embedment, 0.0,
          "Tip depth before the first blow; the closed-form model starts from the larger of this and the "
          "static sinkage under the penetrator's weight, the finite-element model releases the "
          "penetrator here and lets it settle. With the finite-element model it is at most "
          "sqrt(2 S r0 - r0^2), the height of the nose the guide rod of radius r0 hides (S = 2 psi R): "
          "deeper, the soil would start inside the penetrator.");
      prm.declare_entry("Include weight", "true", Bool(),
                        "Whether the penetrator's weight M g drives it down in addition to the blows.");
      base::declare_checked(prm, target_depth, 1.0,
                            "Depth for the design question 'how many impacts to reach it'.");
      prm.leave_subsection();
    }

    void declare_closed_form(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Closed-form model");
      base::declare_checked(prm, resistance_curve_depth, 0.4,
                            "Deepest tip depth of the static resistance curve written to resistance.csv.");
      base::declare_bounded_integer(prm, "Resistance curve points", 401, 2,
                                    "Number of equally spaced depths, from 0, in resistance.csv.");
      prm.leave_subsection();
    }

    void declare_output(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      prm.declare_entry("Output directory", "output", Anything(),
                        "Directory the run writes into, created if missing; the command-line option "
                        "--output-directory overrides it.");
      prm.declare_entry("Plot format", "png", Selection("png|svg|none"),
                        "Format of the depth-versus-impact plot made with gnuplot, or none for no plot.");
      base::declare_checked(prm, plastic_strain_threshold, 0.01,
                            "Equivalent plastic strain above which a cell counts as part of the plastic zone "
                            "in plastic_zone_solver.csv (and for scripts/paraview/plastic_zone.py).");
      prm.leave_subsection();
    }

    void declare_sweep(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Parameter sweep");
      prm.declare_entry("Parameter", "", Anything(),
                        "A real-valued entry to vary, as 'Subsection/Entry', e.g. 'Penetrator/Caliber radius "
                        "head'; empty for no sweep. The sweep writes sweep.csv with the depth after the last "
                        "impact and the impacts to the target depth for each value.");
      prm.declare_entry("Values", "", List(Double()),
                        "Comma-separated values of the swept parameter, in that parameter's unit.");
      prm.leave_subsection();
    }

    PenetratorParameters parse_penetrator(const base::SubsectionScope &penetrator)
    {
      const dealii::ParameterHandler &prm = penetrator.prm();
      // The shape checks R, psi and that the total length exceeds the nose.
      const geometry::PenetratorShape shape(prm.get_double("Shell radius"),
                                            prm.get_double("Caliber radius head"),
                                            prm.get_double("Total length"));
      PenetratorParameters p;
      p.shell_radius = shape.nose.shell_radius();
      p.caliber_radius_head = shape.nose.caliber_radius_head();
      p.total_length = shape.nose.length() + shape.shell_length;
      p.mass = base::get_checked(penetrator, mass);
      return p;
    }

    SoilParameters parse_soil(const base::SubsectionScope &soil)
    {
      const dealii::ParameterHandler &prm = soil.prm();
      SoilParameters p;
      p.density = base::get_checked(soil, density);
      p.interface_friction_angle = base::get_checked(soil, interface_friction_angle, degree);

      // The Mohr-Coulomb constants are checked by the material model itself.
      auto &mc = p.mohr_coulomb;
      mc.youngs_modulus = prm.get_double(materials::soil_entries::youngs_modulus.name);
      mc.poissons_ratio = prm.get_double(materials::soil_entries::poissons_ratio.name);
      mc.cohesion = prm.get_double(materials::soil_entries::cohesion.name);
      mc.friction_angle = prm.get_double(materials::soil_entries::friction_angle.name) * degree;
      mc.dilatancy_angle = prm.get_double("Dilatancy angle") * degree;
      // The plastic volumetric strain is the sum of the increments' traces, a
      // logarithmic measure: the density falls to rho_min at ln(rho / rho_min).
      const double minimum_density =
          base::get_checked(soil, {"Minimum density", "kg/m^3", {0.0, true, p.density, false}});
      mc.dilation_limit = minimum_density > 0.0 ? std::log(p.density / minimum_density)
                                                : std::numeric_limits<double>::infinity();
      mc.critical_state_friction_angle = prm.get_double("Critical state friction angle") * degree;
      const std::string cutoff = prm.get("Tension cut-off");
      if (cutoff == "apex")
        mc.tension_cutoff = materials::MohrCoulombParameters::tension_cutoff_at_apex;
      else
        {
          std::istringstream stream(cutoff);
          if (!(stream >> mc.tension_cutoff) || !(stream >> std::ws).eof())
            throw std::invalid_argument("Soil/Tension cut-off = '" + cutoff +
                                        "' is neither 'apex' nor a number in Pa");
        }
      materials::validate(mc);
      return p;
    }

    ImpactParameters parse_impacts(const base::SubsectionScope &impacts)
    {
      const dealii::ParameterHandler &prm = impacts.prm();
      ImpactParameters p;
      p.impact_energy = base::get_checked(impacts, impact_energy);
      p.number_of_impacts = prm.get_integer("Number of impacts");
      p.initial_embedment = base::get_checked(impacts, initial_embedment);
      p.include_weight = prm.get_bool("Include weight");
      p.target_depth = base::get_checked(impacts, target_depth);
      return p;
    }

    SweepParameters parse_sweep(const dealii::ParameterHandler &prm)
    {
      SweepParameters p;
      p.entry = prm.get("Parameter");
      p.values = dealii::Utilities::split_string_list(prm.get("Values"));
      if (!p.entry.empty() && p.values.empty())
        throw std::invalid_argument("Parameter sweep/Values is empty but Parameter sweep/Parameter = '" +
                                    p.entry + "': give at least one value");
      return p;
    }

    // What the finite-element model can start from, checked before the
    // meshes are built (the contact would otherwise find soil inside the
    // penetrator only at its first step).
    void check_finite_element_start(const RunParameters &p)
    {
      const double shell_radius = p.penetrator.shell_radius;
      const double r0 = p.soil_domain.guide_rod_radius;
      // Without the rod the soil's axis nodes, held at r = 0, meet the nose
      // at its singular tip and cannot part: the elements ahead of the tip
      // are crushed instead of the soil flowing round the nose. (Seen: the
      // coarse case without rod runs, but its penetrator ends 5 blows 43 mm
      // above the surface, the current mesh's worst scaled Jacobian at 0.03.)
      base::require_in_range(r0 > 0.0, "Soil domain/Guide-rod radius", r0, "m",
                             base::range_text('(', 0.0, shell_radius, ')',
                                              "m for the finite-element model (the rod lets the soil "
                                              "part at the nose's tip; without it the tip is singular)"));
      const double hidden = nose_height_hidden_by_guide_rod(p);
      const double embedment = p.impacts.initial_embedment;
      std::ostringstream reason;
      reason << "m for the finite-element model: the guide rod of radius " << r0
             << " m hides only the lowest sqrt(2 S r0 - r0^2) = " << hidden
             << " m of the nose, deeper the soil would start inside the penetrator";
      base::require_in_range(embedment >= 0.0 && embedment <= hidden, "Impacts/Initial embedment", embedment,
                             "m", base::range_text('[', 0.0, hidden, ']', reason.str()));
    }
  } // namespace

  double nose_height_hidden_by_guide_rod(const RunParameters &parameters)
  {
    const geometry::ConcaveArcNose nose(parameters.penetrator.shell_radius,
                                        parameters.penetrator.caliber_radius_head);
    const double r0 = parameters.soil_domain.guide_rod_radius;
    if (r0 >= nose.shell_radius())
      return nose.length();
    // r(beta) = S (1 - sin beta) = r0 at the rod's surface.
    return nose.height(std::asin(1.0 - r0 / nose.camber_radius()));
  }

  void declare_run_parameters(dealii::ParameterHandler &prm)
  {
    declare_penetrator(prm);
    declare_soil(prm);
    declare_environment(prm);
    declare_impacts(prm);
    declare_closed_form(prm);
    declare_output(prm);
    declare_sweep(prm);

    geometry::SoilDomain::declare_parameters(prm);
    geometry::SoilMeshParameters::declare_parameters(prm);
    solver::ExplicitDynamicsParameters engine_defaults;
    // Waves of each blow leave through the bottom and the far side.
    engine_defaults.absorbing_boundary_ids = {geometry::soil_boundary_id::bottom,
                                              geometry::soil_boundary_id::outer_side};
    // Their springs carry the static load, so the block does not creep under the weight.
    engine_defaults.far_field_stiffness_factor = 1.0;
    // Plastic flow at phi = 45 deg is nearly a volume constraint: Q1 without mean dilatation locks.
    engine_defaults.mean_dilatation = true;
    solver::ExplicitDynamicsParameters::declare_parameters(prm, engine_defaults);
    solver::ContactParameters::declare_parameters(prm);
    BlowSequenceParameters::declare_parameters(prm);
  }

  RunParameters parse_run_parameters(dealii::ParameterHandler &prm)
  {
    RunParameters p;
    p.penetrator = parse_penetrator(base::SubsectionScope(prm, "Penetrator"));
    p.soil = parse_soil(base::SubsectionScope(prm, "Soil"));
    p.gravity = base::get_checked(base::SubsectionScope(prm, "Environment"), gravity);
    p.impacts = parse_impacts(base::SubsectionScope(prm, "Impacts"));
    {
      const base::SubsectionScope closed_form(prm, "Closed-form model");
      p.closed_form.resistance_curve_depth = base::get_checked(closed_form, resistance_curve_depth);
      p.closed_form.resistance_curve_points = prm.get_integer("Resistance curve points");
    }
    {
      const base::SubsectionScope output(prm, "Output");
      p.output.directory = prm.get("Output directory");
      if (p.output.directory.empty())
        throw std::invalid_argument("Output/Output directory is empty: give a directory to write into");
      p.output.plot_format = prm.get("Plot format");
      p.output.plastic_strain_threshold = base::get_checked(output, plastic_strain_threshold);
    }
    {
      const base::SubsectionScope sweep(prm, "Parameter sweep");
      p.sweep = parse_sweep(prm);
    }

    p.soil_domain.parse_parameters(prm);
    p.soil_domain.check(p.penetrator.shell_radius);
    p.mesh.parse_parameters(prm);
    p.mesh.check(p.soil_domain.outer_radius - p.soil_domain.guide_rod_radius, p.soil_domain.depth);
    p.engine.density = p.soil.density;
    p.engine.gravity = p.gravity;
    p.engine.parse_parameters(prm);
    p.contact.parse_parameters(prm);
    p.contact.check_stability(p.engine.cfl_safety_factor);
    p.blow_sequence.parse_parameters(prm);
    if (p.blow_sequence.rest != BlowSequenceParameters::Rest::damped_settling)
      {
        if (p.contact.method != solver::ContactParameters::Method::penalty)
          throw std::invalid_argument("Blow sequence/Rest = " + std::string(p.blow_sequence.rest == BlowSequenceParameters::Rest::static_solve ? "static solve" : "damped settling then static solve") + " needs Contact/Method = penalty (the "
                                      "kinematic contact has no stiffness for the solve's tangent)");
        if (p.blow_sequence.settling != BlowSequenceParameters::Settling::damped)
          throw std::invalid_argument("Blow sequence/Rest = static solve and damped settling then static "
                                      "solve take the place of the damped settling or finish it: they need "
                                      "Blow sequence/Settling = damped");
      }
    if (p.blow_sequence.run_finite_element_model)
      check_finite_element_start(p);
    if (p.soil_domain.geometry != geometry::SoilDomain::Geometry::axisymmetric)
      {
        // The remesh meshes the deformed meridian outline anew (geometry::extract_outline); a
        // deformed 3D soil is not a body of revolution, and meshing its volume is not written.
        const bool quarter = p.soil_domain.geometry == geometry::SoilDomain::Geometry::quarter_cylinder;
        if (p.blow_sequence.remeshing.enabled)
          throw std::invalid_argument(std::string("Remeshing/Enable remeshing = true is not available with "
                                                  "Soil domain/Geometry = ") +
                                      (quarter ? "3D" : "3D half cylinder") +
                                      ": set Enable remeshing = false (3D runs keep their first mesh)");
        if (p.soil_domain.geometry == geometry::SoilDomain::Geometry::half_cylinder &&
            p.blow_sequence.run_mode == BlowSequenceParameters::RunMode::resistance_curve)
          throw std::invalid_argument("Blow sequence/Run mode = resistance curve is not available with Soil "
                                      "domain/Geometry = 3D half cylinder: its penetrator moves sideways "
                                      "and cannot be pushed along the axis alone; use Geometry = 3D");
        // The engine's symmetry planes: the cut faces (both of the half cylinder's lie in y = 0).
        std::vector<unsigned int> planes = {geometry::soil_boundary_id::symmetry_plane_y};
        if (quarter)
          planes.push_back(geometry::soil_boundary_id::symmetry_plane_x);
        for (const unsigned int plane : planes)
          if (std::count(p.engine.roller_boundary_ids.begin(), p.engine.roller_boundary_ids.end(), plane) ==
              0)
            p.engine.roller_boundary_ids.push_back(plane);
        p.engine.validate();
      }
    return p;
  }
} // namespace penetrator::impact
