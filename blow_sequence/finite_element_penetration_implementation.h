#pragma once

// The state of FiniteElementPenetration, shared by the files that implement
// it by concern (the blows, the remeshing). Include it only from those.

#include "blow_sequence/finite_element_penetration.h"
#include "geometry/penetrator_surface_mesh.h"
#include "geometry/rigid_surface.h"
#include "geometry/soil_mesh.h"
#include "solver/explicit_dynamics.h"
#include "solver/penetration_energy_audit.h"
#include "solver/penetrator_contact.h"
#include "solver/penetrator_surface_output.h"
#include "solver/plastic_zone.h"

#include <deal.II/distributed/tria.h>
#include <functional>
#include <memory>

namespace penetrator::blow_sequence
{
  /// The cumulative terms the per-blow audit takes differences of.
  struct EnergyTotals
  {
    solver::PenetrationEnergyTerms terms;
    double rod_work = 0.0;
    double bottom_displacement = 0.0; ///< mean vertical displacement of the soil's bottom, m
  };

  struct FiniteElementPenetration::Implementation
  {
    /// The model on @p soil_mesh (the same on every rank) in geostatic equilibrium, the penetrator at its
    /// embedment.
    Implementation(const RunParameters &parameters, MPI_Comm communicator, geometry::SoilMesh<2> soil_mesh);

    EnergyTotals energy_totals() const;
    double kinetic_energy() const;
    /// The viscous damper on the penetrator during a damped settling, N s/m.
    double settling_body_damping() const;
    /**
     * Runs from the current state until rest; the body's velocity is already
     * set. With `settling_only` (the re-equilibration after a remesh) the
     * damped settling starts at once, whatever Blow sequence/Settling says.
     */
    BlowRecord run_until_rest(unsigned int blow, const EnergyTotals &before,
                              const std::function<void(double)> &frame_writer, bool settling_only = false);
    /**
     * The penetrator on the current soil engine, in the given state; soil
     * nodes may start inside it by up to `penetration_tolerance` (m).
     */
    std::unique_ptr<solver::PenetratorContact<2>> make_contact(const solver::RigidBodyState<2> &state,
                                                               double penetration_tolerance);

    RunParameters parameters;
    MPI_Comm communicator;
    /// The soil's coarse mesh as gmsh made it and its triangulation, replaced by each remesh.
    geometry::SoilMesh<2> soil_mesh;
    std::unique_ptr<dealii::parallel::distributed::Triangulation<2>> triangulation;
    geometry::PenetratorBoundaryMesh<2> penetrator_mesh;
    std::unique_ptr<geometry::RigidSurface<2>> surface;
    std::unique_ptr<solver::ExplicitDynamics<2>> soil;
    std::unique_ptr<solver::PenetratorContact<2>> contact;
    std::unique_ptr<solver::PenetratorSurfaceOutput<2>> penetrator_output;
    std::unique_ptr<solver::PlasticZoneTable> plastic_zone_table;
    double weight_gravity; ///< gravity acting on the penetrator, m/s^2 (0 without Include weight)
    /// Mean vertical displacement of the soil's bottom when the current mesh was made, m (remeshes reset it).
    double bottom_displacement_offset = 0.0;
    /// The engine's stable time step when the current mesh was made, s (remeshes reset it).
    double fresh_mesh_stable_time_step = 0.0;
  };

} // namespace penetrator::blow_sequence
