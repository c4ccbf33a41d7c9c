#include "impact/run_checkpoint.h"

#include "base/binary_record.h"
#include "base/checkpoint_directory.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace penetrator::impact
{
  namespace
  {
    namespace fs = std::filesystem;

    const std::string run_state_file_name = "run_state.bin";
    const std::string run_state_kind = "penetrator run state";
    // 2: RemeshRecord's returned energy and points in place of the
    // projections' CG iterations (the bounded transfer); 3: its outcome in
    // place of accepted (a refused remesh says why); 4:
    // BlowRecord::contact_correction_work (the kinematic contact); 5: its
    // peak lateral force and lateral offset (the 3D half cylinder); 6:
    // RemeshRecord::within_blow (remeshes within a blow).
    // 7: BlowPhases' static rest (rest_method, its iterations, residual, energy, wall time and depth change).
    constexpr std::uint32_t run_state_version = 7;

    // The records are saved field by field (visit_fields): a field added to them must be visited too.
    static_assert(
        sizeof(BlowPhases) == 88 && sizeof(BlowRecord) == 320 && sizeof(RemeshRecord) == 520,
        "BlowRecord, BlowPhases or RemeshRecord changed: update visit_fields() in run_checkpoint.cc");

    /// Calls @p visit with every field of @p record, in a fixed order (Record may be const).
    template <typename Record, typename Visit>
    std::enable_if_t<std::is_same_v<std::remove_const_t<Record>, BlowRecord>> visit_fields(Record &r,
                                                                                           Visit &&visit)
    {
      visit(r.blow);
      for (auto *value : {&r.depth,
                          &r.increment,
                          &r.peak_force,
                          &r.impact_energy,
                          &r.plastic_work,
                          &r.friction_work,
                          &r.contact_correction_work,
                          &r.absorbed,
                          &r.elastic_energy_change,
                          &r.kinetic_energy_change,
                          &r.gravity_work,
                          &r.viscous_work,
                          &r.damping_work,
                          &r.energy_residual,
                          &r.rod_work,
                          &r.peak_rod_force,
                          &r.bottom_displacement,
                          &r.bottom_drift,
                          &r.simulated_time,
                          &r.phases.penetration_time,
                          &r.phases.first_stop_depth,
                          &r.phases.settling_time,
                          &r.phases.flight_time,
                          &r.min_scaled_jacobian,
                          &r.max_aspect_ratio,
                          &r.peak_lateral_force,
                          &r.lateral_offset,
                          &r.phases.rest_residual,
                          &r.phases.rest_energy,
                          &r.phases.rest_wall_time,
                          &r.phases.rest_depth_change})
        visit(*value);
      for (auto *value : {&r.steps, &r.phases.stops, &r.phases.penetration_steps, &r.phases.settling_steps,
                          &r.phases.rest_iterations})
        visit(*value);
      auto rest_method = static_cast<std::uint8_t>(r.phases.rest_method);
      visit(rest_method);
      if constexpr (!std::is_const_v<Record>)
        {
          if (rest_method > static_cast<std::uint8_t>(RestMethod::damped_settling_then_static_solve))
            throw std::invalid_argument("a blow record names an unknown rest method " +
                                        std::to_string(rest_method));
          r.phases.rest_method = static_cast<RestMethod>(rest_method);
        }
    }

    template <typename Record, typename Visit>
    std::enable_if_t<std::is_same_v<std::remove_const_t<Record>, RemeshRecord>> visit_fields(Record &r,
                                                                                             Visit &&visit)
    {
      visit(r.blow);
      // The enumerator as its number (refusal_reason is in the saved log only).
      auto outcome = static_cast<std::uint8_t>(r.outcome);
      visit(outcome);
      if constexpr (!std::is_const_v<Record>)
        {
          if (outcome > static_cast<std::uint8_t>(RemeshOutcome::reequilibration_failed))
            throw std::invalid_argument("a remesh record names an unknown outcome " +
                                        std::to_string(outcome));
          r.outcome = static_cast<RemeshOutcome>(outcome);
        }
      auto within_blow = static_cast<std::uint8_t>(r.within_blow);
      visit(within_blow);
      if constexpr (!std::is_const_v<Record>)
        r.within_blow = within_blow != 0;
      visit(r.contact_vertices_moved);
      for (auto *value : {&r.cells_before, &r.cells_after, &r.points_returned, &r.points_pulled_inside})
        visit(*value);
      for (auto *value :
           {&r.min_scaled_jacobian_before, &r.min_scaled_jacobian_after, &r.max_aspect_ratio_before,
            &r.max_aspect_ratio_after, &r.axial_force_before, &r.axial_force_after, &r.stored_energy_before,
            &r.stored_energy_after, &r.mass_before, &r.projected_mass, &r.mass_after, &r.remeshing_energy,
            &r.returned_energy, &r.largest_contact_move, &r.wall_time})
        visit(*value);
      visit_fields(r.reequilibration, visit);
    }

    template <typename Record>
    void write_records(base::BinaryWriter &out, const std::vector<Record> &records)
    {
      out.value<std::uint64_t>(records.size());
      for (const Record &record : records)
        visit_fields(record, [&](const auto &field) { out.value(field); });
    }

    template <typename Record>
    std::vector<Record> read_records(base::BinaryReader &in)
    {
      std::vector<Record> records(in.value<std::uint64_t>());
      for (Record &record : records)
        visit_fields(record,
                     [&](auto &field) { field = in.value<std::remove_reference_t<decltype(field)>>(); });
      return records;
    }

    std::string read_file(const fs::path &path)
    {
      std::ifstream in(path, std::ios::binary);
      if (!in)
        throw std::invalid_argument("cannot read " + path.string());
      std::ostringstream content;
      content << in.rdbuf();
      return content.str();
    }

    void write_file(const fs::path &path, const std::string &content)
    {
      std::ofstream out(path, std::ios::binary);
      out << content;
      if (!out.flush())
        throw std::runtime_error("cannot write " + path.string());
    }
  } // namespace

  void write_run_checkpoint_files(const RunCheckpoint &checkpoint)
  {
    write_file(checkpoint.parameter_file(), checkpoint.parameter_text);
    base::BinaryWriter out;
    out.value<std::uint32_t>(checkpoint.n_ranks);
    const BlowSequenceProgress &progress = checkpoint.progress;
    out.value<std::uint8_t>(static_cast<std::uint8_t>(progress.stage));
    out.value<std::uint32_t>(progress.frames_written);
    write_records(out, progress.records);
    write_records(out, progress.remeshes);
    out.string(progress.log);
    std::ostringstream record;
    base::write_record(record, run_state_kind, run_state_version, out.bytes());
    write_file(checkpoint.directory / run_state_file_name, record.str());
  }

  RunCheckpoint read_last_run_checkpoint(const fs::path &run_directory)
  {
    const std::optional<unsigned int> last = base::last_complete_checkpoint(run_directory);
    if (!last)
      throw std::invalid_argument("'" + run_directory.string() +
                                  "' holds no complete checkpoint (checkpoints/NNNN): only a blow sequence "
                                  "that completed its settling can be resumed");
    RunCheckpoint checkpoint;
    checkpoint.number = *last;
    checkpoint.directory = base::checkpoint_path(run_directory, *last);
    try
      {
        if (!fs::is_regular_file(checkpoint.parameter_file()))
          throw std::invalid_argument(checkpoint.parameter_file().string() + " is missing");
        std::istringstream record(read_file(checkpoint.directory / run_state_file_name));
        const std::string payload = base::read_record(record, run_state_kind, run_state_version);
        base::BinaryReader in(payload, "the " + run_state_kind);
        checkpoint.n_ranks = in.value<std::uint32_t>();
        BlowSequenceProgress &progress = checkpoint.progress;
        const auto stage = in.value<std::uint8_t>();
        if (stage > static_cast<std::uint8_t>(CheckpointStage::after_remesh))
          throw std::invalid_argument("the " + run_state_kind + " names an unknown stage");
        progress.stage = static_cast<CheckpointStage>(stage);
        progress.frames_written = in.value<std::uint32_t>();
        progress.records = read_records<BlowRecord>(in);
        progress.remeshes = read_records<RemeshRecord>(in);
        progress.log = in.string();
        if (!in.at_end())
          throw std::invalid_argument("the " + run_state_kind + " holds more data than this program reads");
        if (progress.records.empty())
          throw std::invalid_argument("the " + run_state_kind + " holds no blow");
      }
    catch (const std::exception &error)
      {
        throw std::invalid_argument("cannot resume from " + checkpoint.directory.string() + ": " +
                                    error.what());
      }
    return checkpoint;
  }

  unsigned long long directory_size(const fs::path &directory)
  {
    unsigned long long size = 0;
    for (const fs::directory_entry &entry : fs::directory_iterator(directory))
      if (entry.is_regular_file())
        size += entry.file_size();
    return size;
  }
} // namespace penetrator::impact
