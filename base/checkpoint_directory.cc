#include "base/checkpoint_directory.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <deal.II/base/mpi.h>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace penetrator::base
{
  namespace
  {
    namespace fs = std::filesystem;

    // The writer also serves serial programs that never initialise MPI.
    bool with_mpi()
    {
      return dealii::Utilities::MPI::job_supports_mpi();
    }

    unsigned int this_rank(const MPI_Comm communicator)
    {
      return with_mpi() ? dealii::Utilities::MPI::this_mpi_process(communicator) : 0;
    }

    unsigned int n_ranks(const MPI_Comm communicator)
    {
      return with_mpi() ? dealii::Utilities::MPI::n_mpi_processes(communicator) : 1;
    }

    const std::string manifest_name = "manifest.txt";
    const std::string manifest_title = "penetrator checkpoint manifest, format 1";
    const std::string partial_suffix = ".partial";
    const std::string obsolete_suffix = ".obsolete";

    std::string padded(const unsigned int number)
    {
      std::ostringstream name;
      name << std::setw(4) << std::setfill('0') << number;
      return name.str();
    }

    /// The number a checkpoint directory's name stands for; nothing for any other name.
    std::optional<unsigned int> checkpoint_number(const std::string &name)
    {
      if (name.empty() || name.size() > 9 ||
          !std::all_of(name.begin(), name.end(), [](const unsigned char c) { return std::isdigit(c); }))
        return std::nullopt;
      const auto number = static_cast<unsigned int>(std::stoul(name));
      if (padded(number) != name)
        return std::nullopt;
      return number;
    }

    /// Forces a file's data, or a directory's entries, to the disk.
    void flush_to_disk(const fs::path &path, const bool directory)
    {
      const int descriptor = ::open(path.c_str(), O_RDONLY | (directory ? O_DIRECTORY : 0));
      if (descriptor < 0)
        throw std::runtime_error("cannot open '" + path.string() + "' to flush it to disk");
      const bool flushed = ::fsync(descriptor) == 0;
      ::close(descriptor);
      if (!flushed)
        throw std::runtime_error("cannot flush '" + path.string() + "' to disk");
    }

    /// The checkpoint directories (named by a bare number) under `checkpoints`, newest first.
    std::vector<unsigned int> numbered_directories(const fs::path &checkpoints)
    {
      std::vector<unsigned int> numbers;
      std::error_code error;
      for (const fs::directory_entry &entry : fs::directory_iterator(checkpoints, error))
        if (const auto number = checkpoint_number(entry.path().filename().string());
            number && entry.is_directory())
          numbers.push_back(*number);
      std::sort(numbers.rbegin(), numbers.rend());
      return numbers;
    }

    /// Whether `directory` holds the manifest of checkpoint `number` and every file it lists, whole.
    bool is_complete(const fs::path &directory, const unsigned int number)
    {
      std::ifstream manifest(directory / manifest_name);
      std::string line;
      if (!std::getline(manifest, line) || line != manifest_title)
        return false;
      std::string key;
      unsigned int stored_number;
      if (!(manifest >> key >> stored_number) || key != "checkpoint" || stored_number != number)
        return false;
      while (manifest >> key)
        {
          if (key == "end")
            return true;
          std::string name;
          std::uintmax_t size;
          if (key != "file" || !(manifest >> std::quoted(name) >> size))
            return false;
          std::error_code error;
          if (fs::file_size(directory / name, error) != size || error)
            return false;
        }
      return false;
    }

    /**
     * Runs `work` on rank 0 and makes every rank return when it is done, or
     * throw what it threw (std::invalid_argument stays one, anything else
     * becomes std::runtime_error), so that no rank is left waiting.
     */
    void run_on_root(const MPI_Comm communicator, const std::function<void()> &work)
    {
      enum Outcome : int
      {
        done,
        refused,
        failed
      };
      int outcome = done;
      std::string message;
      if (this_rank(communicator) == 0)
        try
          {
            work();
          }
        catch (const std::invalid_argument &error)
          {
            outcome = refused;
            message = error.what();
          }
        catch (const std::exception &error)
          {
            outcome = failed;
            message = error.what();
          }
      if (n_ranks(communicator) > 1)
        {
          outcome = dealii::Utilities::MPI::broadcast(communicator, outcome, 0);
          message = dealii::Utilities::MPI::broadcast(communicator, message, 0);
        }
      if (outcome == refused)
        throw std::invalid_argument(message);
      if (outcome == failed)
        throw std::runtime_error(message);
    }

    /// Renames first, so that an interrupted removal leaves no directory that looks like a checkpoint.
    void remove_checkpoint(const fs::path &checkpoints, const unsigned int number)
    {
      const fs::path obsolete = checkpoints / (padded(number) + obsolete_suffix);
      fs::remove_all(obsolete);
      fs::rename(checkpoints / padded(number), obsolete);
      fs::remove_all(obsolete);
    }
  } // namespace

  CheckpointWriter::CheckpointWriter(const std::filesystem::path &run_directory, const MPI_Comm communicator,
                                     const unsigned int n_kept)
      : checkpoints(run_directory / "checkpoints")
      , communicator(communicator)
      , n_kept(n_kept)
  {
    if (n_kept == 0)
      throw std::invalid_argument("the number of checkpoints kept = 0 is outside the allowed range [1, inf)");
  }

  std::filesystem::path CheckpointWriter::begin(const unsigned int number)
  {
    const fs::path partial = checkpoints / (padded(number) + partial_suffix);
    run_on_root(communicator, [&]() {
      // The new directory's own entry must reach the disk too, or a power loss could lose all checkpoints.
      if (fs::create_directories(checkpoints))
        flush_to_disk(checkpoints.parent_path(), true);
      for (const unsigned int existing : numbered_directories(checkpoints))
        if (existing >= number && is_complete(checkpoints / padded(existing), existing))
          throw std::invalid_argument(
              "'" + checkpoints.string() + "' already holds checkpoint " + std::to_string(existing) +
              ", so checkpoint " + std::to_string(number) +
              " would mix two runs: resume from it, or use an empty output directory");
      // Leftovers of an interrupted run: unfinished, half-deleted or damaged checkpoints.
      for (const fs::directory_entry &entry : fs::directory_iterator(checkpoints))
        {
          const auto existing = checkpoint_number(entry.path().filename().string());
          if (!existing || *existing >= number)
            fs::remove_all(entry.path());
        }
      fs::create_directory(partial);
    });
    open_number = number;
    return partial;
  }

  void CheckpointWriter::commit()
  {
    if (!open_number)
      throw std::logic_error("CheckpointWriter::commit() without a begin()");
    const unsigned int number = *open_number;
    open_number.reset();
    // Every rank has closed its files before rank 0 lists and flushes them.
    if (with_mpi())
      MPI_Barrier(communicator);
    run_on_root(communicator, [&]() {
      const fs::path partial = checkpoints / (padded(number) + partial_suffix);
      std::vector<fs::path> files;
      for (const fs::directory_entry &entry : fs::directory_iterator(partial))
        if (entry.is_regular_file())
          files.push_back(entry.path());
      std::sort(files.begin(), files.end());

      std::ostringstream manifest;
      manifest << manifest_title << "\ncheckpoint " << number << '\n';
      for (const fs::path &file : files)
        {
          flush_to_disk(file, false);
          manifest << "file " << std::quoted(file.filename().string()) << ' ' << fs::file_size(file) << '\n';
        }
      manifest << "end\n";
      const fs::path manifest_path = partial / manifest_name;
      {
        std::ofstream out(manifest_path, std::ios::trunc);
        out << manifest.str();
        out.close();
        if (!out)
          throw std::runtime_error("cannot write '" + manifest_path.string() + "'");
      }
      flush_to_disk(manifest_path, false);
      flush_to_disk(partial, true);
      // The one atomic step that makes the checkpoint complete.
      fs::rename(partial, checkpoints / padded(number));
      flush_to_disk(checkpoints, true);

      unsigned int kept = 0;
      for (const unsigned int existing : numbered_directories(checkpoints))
        if (kept < n_kept && is_complete(checkpoints / padded(existing), existing))
          ++kept;
        else
          remove_checkpoint(checkpoints, existing);
    });
  }

  std::filesystem::path checkpoint_path(const std::filesystem::path &run_directory, const unsigned int number)
  {
    return run_directory / "checkpoints" / padded(number);
  }

  std::optional<unsigned int> last_complete_checkpoint(const std::filesystem::path &run_directory)
  {
    const fs::path checkpoints = run_directory / "checkpoints";
    for (const unsigned int number : numbered_directories(checkpoints))
      if (is_complete(checkpoints / padded(number), number))
        return number;
    return std::nullopt;
  }

  std::string rank_file_name(const std::string &stem, const unsigned int rank)
  {
    return stem + "_rank_" + padded(rank) + ".bin";
  }
} // namespace penetrator::base
