#include "base/binary_record.h"
#include "base/checkpoint_directory.h"
#include "base/rank_failure.h"
#include "impact/finite_element_penetration_implementation.h"

#include <deal.II/base/mpi.h>
#include <fstream>
#include <stdexcept>
#include <string>

// FiniteElementPenetration's checkpoint: the model of a run saved between
// blows and made again from it, bit for bit, by `penetrator --resume`.
namespace penetrator::impact
{
  namespace
  {
    namespace fs = std::filesystem;

    const std::string model_file_name = "soil_model.bin";
    const std::string model_kind = "penetrator soil model";
    /// 2: the mesh's dimension comes first (Soil domain/Geometry). 3: the shell-gap table.
    constexpr std::uint32_t model_version = 3;

    /// What rank 0 saves for every rank: the coarse mesh, the far field's offset, the output series.
    template <int dim>
    struct SharedModelState
    {
      geometry::SoilMesh<dim> mesh;
      double bottom_displacement_offset = 0.0;
      std::vector<std::pair<double, std::string>> penetrator_frames;
      std::vector<std::pair<double, solver::PlasticZone>> plastic_zone_rows;
      std::vector<solver::ShellGapTable::Frame> shell_gap_frames;
    };

    template <int dim>
    std::string encode(const SharedModelState<dim> &state)
    {
      base::BinaryWriter out;
      out.value<std::uint32_t>(dim);
      const geometry::SoilMesh<dim> &mesh = state.mesh;
      out.value<std::uint64_t>(mesh.vertices.size());
      for (const dealii::Point<dim> &vertex : mesh.vertices)
        for (unsigned int d = 0; d < dim; ++d)
          out.value(vertex[d]);
      out.value<std::uint64_t>(mesh.cells.size());
      for (const auto &cell : mesh.cells)
        out.array(cell.data(), cell.size());
      out.value<std::uint64_t>(mesh.boundary_faces.size());
      for (const auto &face : mesh.boundary_faces)
        out.array(face.data(), face.size());
      out.array(mesh.boundary_face_ids.data(), mesh.boundary_face_ids.size());
      out.value(state.bottom_displacement_offset);
      out.value<std::uint64_t>(state.penetrator_frames.size());
      for (const auto &[time_value, file] : state.penetrator_frames)
        {
          out.value(time_value);
          out.string(file);
        }
      out.value<std::uint64_t>(state.plastic_zone_rows.size());
      for (const auto &[blow, zone] : state.plastic_zone_rows)
        {
          for (const double value : {blow, zone.depth_below_tip_m, zone.radius_m, zone.volume_m3})
            out.value(value);
          out.value<std::uint64_t>(zone.n_cells);
        }
      out.value<std::uint64_t>(state.shell_gap_frames.size());
      for (const solver::ShellGapTable::Frame &frame : state.shell_gap_frames)
        {
          out.value(frame.time_value);
          out.value(frame.shell_axial_force_N);
          out.value<std::uint64_t>(frame.stations.size());
          for (const solver::ShellGapStation &station : frame.stations)
            for (const double value : {station.depth_below_surface_m, station.height_above_shoulder_m, station.gap_m})
              out.value(value);
        }
      return out.bytes();
    }

    template <int dim>
    SharedModelState<dim> decode(const std::string &bytes)
    {
      base::BinaryReader in(bytes, "the " + model_kind);
      if (const auto saved_dim = in.value<std::uint32_t>(); saved_dim != dim)
        throw std::invalid_argument("the " + model_kind + " is of a " + std::to_string(saved_dim) +
                                    "-dimensional mesh, this run's Soil domain/Geometry makes a " +
                                    std::to_string(dim) + "-dimensional one");
      SharedModelState<dim> state;
      geometry::SoilMesh<dim> &mesh = state.mesh;
      mesh.vertices.resize(in.value<std::uint64_t>());
      for (dealii::Point<dim> &vertex : mesh.vertices)
        for (unsigned int d = 0; d < dim; ++d)
          vertex[d] = in.value<double>();
      mesh.cells.resize(in.value<std::uint64_t>());
      for (auto &cell : mesh.cells)
        in.array(cell.data(), cell.size());
      mesh.boundary_faces.resize(in.value<std::uint64_t>());
      for (auto &face : mesh.boundary_faces)
        in.array(face.data(), face.size());
      mesh.boundary_face_ids.resize(mesh.boundary_faces.size());
      in.array(mesh.boundary_face_ids.data(), mesh.boundary_face_ids.size());
      state.bottom_displacement_offset = in.value<double>();
      state.penetrator_frames.resize(in.value<std::uint64_t>());
      for (auto &[time_value, file] : state.penetrator_frames)
        {
          time_value = in.value<double>();
          file = in.string();
        }
      state.plastic_zone_rows.resize(in.value<std::uint64_t>());
      for (auto &[blow, zone] : state.plastic_zone_rows)
        {
          for (double *value : {&blow, &zone.depth_below_tip_m, &zone.radius_m, &zone.volume_m3})
            *value = in.value<double>();
          zone.n_cells = in.value<std::uint64_t>();
        }
      state.shell_gap_frames.resize(in.value<std::uint64_t>());
      for (solver::ShellGapTable::Frame &frame : state.shell_gap_frames)
        {
          frame.time_value = in.value<double>();
          frame.shell_axial_force_N = in.value<double>();
          frame.stations.resize(in.value<std::uint64_t>());
          for (solver::ShellGapStation &station : frame.stations)
            for (double *value : {&station.depth_below_surface_m, &station.height_above_shoulder_m, &station.gap_m})
              *value = in.value<double>();
        }
      if (!in.at_end())
        throw std::invalid_argument("the " + model_kind + " holds more data than this program reads");
      return state;
    }

    /// Throws on every rank if reading @p checkpoint failed on any.
    void throw_if_resume_failed(const std::string &failure, const fs::path &checkpoint, MPI_Comm communicator)
    {
      if (const auto failed = base::first_failed_rank(failure, communicator))
        throw std::invalid_argument("cannot resume the finite-element model from " + checkpoint.string() +
                                    ": " + failed->second);
    }

    /// Every rank reads the shared file; the first failure, on any rank, is thrown on all.
    template <int dim>
    SharedModelState<dim> read_shared_state(const fs::path &checkpoint, MPI_Comm communicator)
    {
      SharedModelState<dim> state;
      std::string failure;
      try
        {
          std::ifstream in(checkpoint / model_file_name, std::ios::binary);
          if (!in)
            throw std::invalid_argument("cannot open " + (checkpoint / model_file_name).string());
          state = decode<dim>(base::read_record(in, model_kind, model_version));
        }
      catch (const std::exception &error)
        {
          failure = error.what();
        }
      throw_if_resume_failed(failure, checkpoint, communicator);
      return state;
    }

    fs::path rank_file(const fs::path &checkpoint, MPI_Comm communicator)
    {
      return checkpoint /
             base::rank_file_name("soil", dealii::Utilities::MPI::this_mpi_process(communicator));
    }

    /// The model of @p checkpoint, made again on the saved mesh.
    template <int dim>
    std::unique_ptr<PenetrationModel<dim>> resumed_model(const RunParameters &parameters,
                                                         MPI_Comm communicator, const fs::path &checkpoint)
    {
      SharedModelState<dim> shared = read_shared_state<dim>(checkpoint, communicator);
      auto m = std::make_unique<PenetrationModel<dim>>(parameters, communicator, std::move(shared.mesh));
      m->bottom_displacement_offset = shared.bottom_displacement_offset;
      m->penetrator_output->continue_series(std::move(shared.penetrator_frames));
      m->plastic_zone_table->continue_table(std::move(shared.plastic_zone_rows));
      m->shell_gap_table->continue_table(std::move(shared.shell_gap_frames));

      std::ifstream in(rank_file(checkpoint, communicator), std::ios::binary);
      const std::string failure =
          in ? std::string() : "cannot open " + rank_file(checkpoint, communicator).string();
      throw_if_resume_failed(failure, checkpoint, communicator);
      // Both loads are collective and refuse on every rank alike.
      m->soil->load_state(in);
      m->contact->load_state(in);
      return m;
    }

    template <int dim>
    void save_model(const PenetrationModel<dim> &m, const fs::path &checkpoint)
    {
      std::string failure;
      try
        {
          if (dealii::Utilities::MPI::this_mpi_process(m.communicator) == 0)
            {
              SharedModelState<dim> shared;
              shared.mesh = m.soil_mesh;
              shared.bottom_displacement_offset = m.bottom_displacement_offset;
              shared.penetrator_frames = m.penetrator_output->written_frames();
              shared.plastic_zone_rows = m.plastic_zone_table->written_rows();
              shared.shell_gap_frames = m.shell_gap_table->written_frames();
              std::ofstream out(checkpoint / model_file_name, std::ios::binary);
              base::write_record(out, model_kind, model_version, encode(shared));
              if (!out.flush())
                throw std::runtime_error("cannot write " + (checkpoint / model_file_name).string());
            }
          std::ofstream out(rank_file(checkpoint, m.communicator), std::ios::binary);
          m.soil->save_state(out);
          m.contact->save_state(out);
          if (!out.flush())
            throw std::runtime_error("cannot write " + rank_file(checkpoint, m.communicator).string());
        }
      catch (const std::exception &error)
        {
          failure = error.what();
        }
      if (const auto failed = base::first_failed_rank(failure, m.communicator))
        throw std::runtime_error("writing the checkpoint failed: " + failed->second);
    }
  } // namespace

  FiniteElementPenetration::FiniteElementPenetration(const RunParameters &parameters, MPI_Comm communicator,
                                                     const fs::path &checkpoint)
      : impl(std::make_unique<Implementation>())
  {
    if (parameters.soil_domain.geometry == geometry::SoilDomain::Geometry::axisymmetric)
      impl->model = resumed_model<2>(parameters, communicator, checkpoint);
    else
      impl->model = resumed_model<3>(parameters, communicator, checkpoint);
  }

  void FiniteElementPenetration::save_checkpoint(const fs::path &checkpoint) const
  {
    impl->visit([&](const auto &m) { save_model(m, checkpoint); });
  }
} // namespace penetrator::impact
