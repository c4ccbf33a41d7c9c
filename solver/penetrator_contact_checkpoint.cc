#include "base/binary_record.h"
#include "base/rank_failure.h"
#include "solver/penetrator_contact_implementation.h"

#include <deal.II/base/mpi.h>

#include <array>
#include <cstdint>
#include <deal.II/base/mpi.h>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

// The contact's checkpoint: the body's state, the contact history of every
// node and the energies, so that a resumed run continues bit for bit.
namespace penetrator::solver
{
  namespace
  {
    const std::string contact_state_kind = "penetrator contact state";
    constexpr std::uint32_t contact_state_version = 2; // 2: kinematic contact (method, correction energy)

    // save_state() writes ContactEnergies field by field: a field added to it must be saved too.
    static_assert(sizeof(ContactEnergies) == 13 * sizeof(double),
                  "ContactEnergies changed: update PenetratorContact::save_state() and load_state()");

    std::array<double *, 13> energy_fields(ContactEnergies &e)
    {
      return {{&e.friction_dissipation, &e.kinematic_correction_energy, &e.stored_penalty_energy, &e.work_on_soil, &e.rod_work_on_soil,
               &e.work_on_body, &e.penalty_update_energy, &e.body_kinetic, &e.body_kinetic_input,
               &e.body_gravity_work, &e.body_damping_work, &e.body_step_change_energy, &e.drive_work}};
    }

    /// A vector's length, then its numbers, so that the reader can size it.
    template <typename T>
    void write_vector(base::BinaryWriter &out, const std::vector<T> &values)
    {
      out.value<std::uint64_t>(values.size());
      out.array(values.data(), values.size());
    }

    template <typename T>
    void read_vector(base::BinaryReader &in, std::vector<T> &values)
    {
      values.resize(in.value<std::uint64_t>());
      in.array(values.data(), values.size());
    }

    template <int dim, typename Vectors>
    void write_points(base::BinaryWriter &out, const Vectors &values)
    {
      std::vector<double> flat;
      flat.reserve(dim * values.size());
      for (const auto &value : values)
        for (unsigned int d = 0; d < dim; ++d)
          flat.push_back(value[d]);
      write_vector(out, flat);
    }

    template <int dim, typename Vectors>
    void read_points(base::BinaryReader &in, Vectors &values)
    {
      std::vector<double> flat;
      read_vector(in, flat);
      values.resize(flat.size() / dim);
      for (std::size_t i = 0; i < values.size(); ++i)
        for (unsigned int d = 0; d < dim; ++d)
          values[i][d] = flat[i * dim + d];
    }

    template <int dim>
    void write_tensor(base::BinaryWriter &out, const Tensor<1, dim> &value)
    {
      for (unsigned int d = 0; d < dim; ++d)
        out.value(value[d]);
    }

    template <int dim>
    void read_tensor(base::BinaryReader &in, Tensor<1, dim> &value)
    {
      for (unsigned int d = 0; d < dim; ++d)
        value[d] = in.value<double>();
    }
  } // namespace

  template <int dim>
  void PenetratorContact<dim>::save_state(std::ostream &stream) const
  {
    const Implementation &m = *impl;
    base::BinaryWriter out;
    out.string(state_signature());
    for (const Tensor<1, dim> *tensor : {&m.state.position, &m.state.velocity, &m.state.acceleration,
                                         &m.force_on_body, &m.body_damping_force, &m.drive_previous_force})
      write_tensor(out, *tensor);
    for (const double value :
         {m.state.previous_time_step, m.initial_tip_height, m.last_time, m.rod_force, m.body_damping,
          m.local_friction, m.local_stored, m.local_work_on_soil, m.local_penalty_update, m.local_rod_work,
          m.local_correction})
      out.value(value);
    ContactEnergies body_energies = m.body_energies;
    for (const double *value : energy_fields(body_energies))
      out.value(*value);
    out.value<std::uint8_t>(m.checked_start);
    out.value<std::uint8_t>(m.velocity_prescribed);
    out.value<std::uint32_t>(m.n_active);
    for (const std::vector<double> *values :
         {&m.masses, &m.normal_stiffness, &m.applied_stiffness, &m.penetration})
      write_vector(out, *values);
    for (const std::vector<Tensor<1, dim>> *values :
         {&m.tangential_force, &m.previous_force, &m.previous_rod_force})
      write_points<dim>(out, *values);
    write_points<dim>(out, m.last_positions);
    base::write_record(stream, contact_state_kind, contact_state_version, out.bytes());
  }

  template <int dim>
  void PenetratorContact<dim>::load_state(std::istream &stream)
  {
    Implementation &m = *impl;
    // What can refuse the stream (kind, version, checksum, setup) is checked
    // before the state is touched; the reading after it can fail only by a
    // program error (a writer and reader of the same version that disagree).
    std::string failure, payload;
    try
      {
        payload = base::read_record(stream, contact_state_kind, contact_state_version);
        if (base::BinaryReader(payload, "the " + contact_state_kind).string() != state_signature())
          throw std::invalid_argument(
              "it was written for another setup: another rank count or partition of the soil's nodes, "
              "another penetrator mass or weight, guide rod, friction angle, contact method, penalty factor or CFL "
              "factor");
        base::BinaryReader in(payload, "the " + contact_state_kind);
        in.string();
        for (Tensor<1, dim> *tensor : {&m.state.position, &m.state.velocity, &m.state.acceleration,
                                       &m.force_on_body, &m.body_damping_force, &m.drive_previous_force})
          read_tensor(in, *tensor);
        for (double *value : {&m.state.previous_time_step, &m.initial_tip_height, &m.last_time, &m.rod_force,
                              &m.body_damping, &m.local_friction, &m.local_stored, &m.local_work_on_soil,
                              &m.local_penalty_update, &m.local_rod_work, &m.local_correction})
          *value = in.value<double>();
        for (double *value : energy_fields(m.body_energies))
          *value = in.value<double>();
        m.checked_start = in.value<std::uint8_t>() != 0;
        m.velocity_prescribed = in.value<std::uint8_t>() != 0;
        m.n_active = in.value<std::uint32_t>();
        for (std::vector<double> *values :
             {&m.masses, &m.normal_stiffness, &m.applied_stiffness, &m.penetration})
          read_vector(in, *values);
        for (std::vector<Tensor<1, dim>> *values :
             {&m.tangential_force, &m.previous_force, &m.previous_rod_force})
          read_points<dim>(in, *values);
        read_points<dim>(in, m.last_positions);
        if (!in.at_end())
          throw std::invalid_argument("the " + contact_state_kind +
                                      " holds more data than this contact reads");
      }
    catch (const std::exception &error)
      {
        failure = error.what();
      }
    if (const auto failed = base::first_failed_rank(failure, m.communicator))
      throw std::invalid_argument("cannot load the contact state of rank " + std::to_string(failed->first) +
                                  ": " + failed->second);
  }

  template <int dim>
  std::string PenetratorContact<dim>::state_signature() const
  {
    const Implementation &m = *impl;
    base::BinaryWriter out;
    out.value<std::uint32_t>(dim);
    out.value<std::uint32_t>(dealii::Utilities::MPI::n_mpi_processes(m.communicator));
    out.value<std::uint32_t>(dealii::Utilities::MPI::this_mpi_process(m.communicator));
    out.value<std::uint64_t>(m.masses.size());
    for (const double value :
         {m.body.mass, m.body.gravity, m.guide_rod_radius, m.friction_coefficient,
          m.parameters.penalty_factor, m.parameters.tangential_penalty_ratio, m.cfl_safety_factor})
      out.value(value);
    for (const bool free : m.body.free_directions)
      out.value<std::uint8_t>(free);
    out.value<std::uint8_t>(static_cast<std::uint8_t>(m.parameters.method));
    out.value<std::uint8_t>(static_cast<std::uint8_t>(m.parameters.penalty_frequency));
    return out.bytes();
  }

  template void PenetratorContact<2>::save_state(std::ostream &) const;
  template void PenetratorContact<3>::save_state(std::ostream &) const;
  template void PenetratorContact<2>::load_state(std::istream &);
  template void PenetratorContact<3>::load_state(std::istream &);
  template std::string PenetratorContact<2>::state_signature() const;
  template std::string PenetratorContact<3>::state_signature() const;
} // namespace penetrator::solver
