#pragma once

#include "solver/energy_balance.h"
#include "solver/penetrator_contact.h"

namespace penetrator::solver
{
  /**
   * The cumulative energy terms of a soil engine with a penetrator in contact
   * (J, axisymmetric: of the whole body of revolution), each from the place
   * where it is booked: the soil's material and nodal terms from the engine
   * (EnergyBalance), the contact's and the body's from PenetratorContact
   * (ContactEnergies). The contact's work on the soil appears in neither
   * list: the engine books it as external work from the forces it applied,
   * the contact from the forces it computed, and the audit takes the
   * contact's springs and friction instead; so a contact force that is
   * applied but not booked (or booked but not applied) leaves a residual.
   * The contact must be the engine's only source of external nodal forces
   * (no tractions, no other callback): the engine's external work does not
   * enter.
   */
  struct PenetrationEnergyTerms
  {
    /// Soil and penetrator, less the kinetic energy central differences add when the step changes.
    double kinetic = 0.0;
    /// Soil elastic energy change, far-field springs and contact penalty springs.
    double stored = 0.0;
    double plastic = 0.0;
    double viscous = 0.0;
    double friction = 0.0;
    /// What the kinematic contact's corrections took out (ContactEnergies::kinematic_correction_energy).
    double contact_correction = 0.0;
    double absorbed = 0.0;
    /// Settling damping on soil and body.
    double damping = 0.0;
    /// Gravity on soil and penetrator, the supports of the initial stress and the held geostatic load.
    double gravity = 0.0;
    /// What the blows gave the penetrator (ContactEnergies::body_kinetic_input).
    double input = 0.0;
    /// What the remeshes' state transfers added to the soil (EnergyBalance::remeshing_energy).
    double remeshing = 0.0;

    /// input + remeshing + gravity - (kinetic + stored + plastic + viscous + friction + contact_correction +
    /// absorbed + damping).
    double residual() const
    {
      return input + remeshing + gravity -
             (kinetic + stored + plastic + viscous + friction + contact_correction + absorbed + damping);
    }
  };

  inline PenetrationEnergyTerms penetration_energy_terms(const EnergyBalance &soil,
                                                         const ContactEnergies &contact)
  {
    PenetrationEnergyTerms e;
    e.kinetic = soil.kinetic + contact.body_kinetic - soil.step_change_energy -
                contact.body_step_change_energy - soil.initial_kinetic;
    // Re-scaling the penalty springs at a blow's start changes their energy without work.
    e.stored = soil.elastic_energy_change + soil.boundary_spring_energy + contact.stored_penalty_energy -
               contact.penalty_update_energy;
    e.plastic = soil.plastic_dissipation;
    e.viscous = soil.viscous_dissipation;
    e.friction = contact.friction_dissipation;
    e.contact_correction = contact.kinematic_correction_energy;
    e.absorbed = soil.absorbed;
    e.damping = soil.damping_work + contact.body_damping_work;
    e.gravity = soil.gravity_work + soil.held_load_work + soil.support_work + contact.body_gravity_work;
    e.input = contact.body_kinetic_input;
    e.remeshing = soil.remeshing_energy;
    return e;
  }
} // namespace penetrator::solver
