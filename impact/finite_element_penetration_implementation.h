#pragma once

// The state of FiniteElementPenetration, shared by the files that implement
// it by concern (the blows, the remeshing). Include it only from those.

#include "geometry/penetrator_surface_mesh.h"
#include "geometry/revolved_surface.h"
#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "impact/finite_element_penetration.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetration_energy_audit.h"
#include "solver/penetrator_contact.h"
#include "solver/penetrator_surface_output.h"
#include "solver/plastic_zone.h"
#include "solver/shell_gap.h"

#include <deal.II/distributed/tria.h>
#include <functional>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

namespace penetrator::impact
{
  /// The cumulative terms the per-blow audit takes differences of.
  struct EnergyTotals
  {
    solver::PenetrationEnergyTerms terms;
    double rod_work = 0.0;
    double bottom_displacement = 0.0; ///< mean vertical displacement of the soil's bottom, m
  };

  /**
   * The finite-element model in @p dim dimensions: the axisymmetric meridian
   * plane (dim = 2), or the quarter or half cylinder (dim = 3, Soil domain/
   * Geometry = 3D or 3D half cylinder). A 3D domain holds its share of
   * everything extensive: the penetrator's mass and weight, the soil's mass,
   * the contact force, every energy; the strike velocity sqrt(2 W / M) and
   * the settling damper's critical ratio are those of the whole. What it
   * reports (BlowRecord, ResistanceSample, the plastic zone's volume) is of
   * the whole body, so all geometries write the same tables.
   */
  template <int dim>
  struct PenetrationModel
  {
    /// The part of the body of revolution the domain holds (geometry::SoilDomain::whole_body_share).
    double whole_body_share() const { return parameters.soil_domain.whole_body_share(); }
    /// Whether the penetrator moves sideways (along x): in the 3D half cylinder.
    bool moves_sideways() const
    {
      return parameters.soil_domain.geometry == geometry::SoilDomain::Geometry::half_cylinder;
    }
    /// The penetrator's surface as the contact sees it: the meridian, or its surface of revolution.
    using Surface = std::conditional_t<dim == 2, geometry::RigidSurface<2>, geometry::RevolvedSurface>;

    /// The model on @p soil_mesh (the same on every rank) in geostatic equilibrium, the penetrator at its
    /// embedment.
    PenetrationModel(const RunParameters &parameters, MPI_Comm communicator,
                     geometry::SoilMesh<dim> soil_mesh);

    /// The domain's terms (a quarter of the whole in 3D).
    EnergyTotals energy_totals() const;
    double kinetic_energy() const;
    /// The viscous damper on the domain's penetrator during a damped settling, N s/m.
    double settling_body_damping() const;
    /**
     * Runs from the current state until rest; the body's velocity is already
     * set. With `settling_only` (the re-equilibration after a remesh) the
     * damped settling starts at once, whatever Blow sequence/Settling says.
     * With `remesh_in_place` (Remeshing/Remesh within a blow) a mesh that
     * reaches Remeshing/In-blow remesh threshold is remeshed by it (at most
     * Maximum remeshes within a blow times) and the blow goes on on the new
     * mesh; each remesh is appended to remeshes_within_blows and its
     * transfer's energy booked in the blow's audit.
     */
    BlowRecord run_until_rest(unsigned int blow, const EnergyTotals &before,
                              const std::function<void(double)> &frame_writer, bool settling_only = false,
                              const std::function<RemeshRecord()> &remesh_in_place = {});
    /**
     * The penetrator on the current soil engine, in the given state; soil
     * nodes may start inside it by up to `penetration_tolerance` (m).
     */
    std::unique_ptr<solver::PenetratorContact<dim>> make_contact(const solver::RigidBodyState<dim> &state,
                                                                 double penetration_tolerance);
    /// FiniteElementPenetration::strike().
    BlowRecord strike(unsigned int blow, const std::function<void(double)> &frame_writer,
                      const std::function<RemeshRecord()> &remesh_in_place = {});
    /// FiniteElementPenetration::write_frame().
    void write_frame(unsigned int frame, double time_value);
    /// FiniteElementPenetration::push_at_constant_speed().
    ResistanceCurve push_at_constant_speed(double push_speed, double maximum_depth, double recording_interval,
                                           const std::function<void(const ResistanceSample &)> &on_record);
    /// Tip depth below the original surface, m.
    double tip_depth() const { return -contact->tip_height(); }

    RunParameters parameters;
    MPI_Comm communicator;
    /// The soil's coarse mesh as gmsh made it and its triangulation, replaced by each remesh.
    geometry::SoilMesh<dim> soil_mesh;
    std::unique_ptr<dealii::parallel::distributed::Triangulation<dim>> triangulation;
    std::unique_ptr<Surface> surface;
    std::unique_ptr<solver::ExplicitDynamics<dim>> soil;
    std::unique_ptr<solver::PenetratorContact<dim>> contact;
    std::unique_ptr<solver::PenetratorSurfaceOutput<dim>> penetrator_output;
    std::unique_ptr<solver::PlasticZoneTable> plastic_zone_table;
    std::unique_ptr<solver::ShellGapTable> shell_gap_table;
    double weight_gravity; ///< gravity acting on the penetrator, m/s^2 (0 without Include weight)
    /// Mean vertical displacement of the soil's bottom when the current mesh was made, m (remeshes reset it).
    double bottom_displacement_offset = 0.0;
    /// The engine's stable time step when the current mesh was made, s (remeshes reset it).
    double fresh_mesh_stable_time_step = 0.0;
    /// The remeshes made within blows, until FiniteElementPenetration::take_remeshes_within_blows().
    std::vector<RemeshRecord> remeshes_within_blows;
  };

  /**
   * FiniteElementPenetration::remesh() of @p model; with @p within_blow in
   * the middle of blow @p blow: the penetrator's state kept, no
   * re-equilibration, and a new mesh worse than the current one always
   * refused. Defined in finite_element_remeshing.cc.
   */
  RemeshRecord remesh_soil(PenetrationModel<2> &model, unsigned int blow, bool take_a_worse_mesh,
                           bool within_blow);

  /** The model of the run's Soil domain/Geometry; the public members dispatch to it. */
  struct FiniteElementPenetration::Implementation
  {
    std::variant<std::unique_ptr<PenetrationModel<2>>, std::unique_ptr<PenetrationModel<3>>> model;

    /// @p action(model) on the run's model, whichever its dimension.
    template <typename Action>
    decltype(auto) visit(Action &&action) const
    {
      return std::visit([&](const auto &m) -> decltype(auto) { return action(*m); }, model);
    }
    /// The axisymmetric model; std::logic_error for a 3D one (only the axisymmetric model remeshes).
    PenetrationModel<2> &axisymmetric() const
    {
      if (const auto *m = std::get_if<std::unique_ptr<PenetrationModel<2>>>(&model))
        return **m;
      throw std::logic_error("only the axisymmetric model is remeshed (Soil domain/Geometry = 3D)");
    }
    /// What remeshes the model within blow @p blow: nothing unless Remeshing/Remesh within a blow.
    std::function<RemeshRecord()> remesh_within(const unsigned int blow)
    {
      const RemeshingParameters &remeshing = visit(
          [](const auto &m) -> const RemeshingParameters & { return m.parameters.blow_sequence.remeshing; });
      if (!remeshing.enabled || !remeshing.within_blow)
        return {};
      return [this, blow] { return remesh_soil(axisymmetric(), blow, false, true); };
    }
  };

} // namespace penetrator::impact
