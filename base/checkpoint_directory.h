#pragma once

#include <filesystem>
#include <mpi.h>
#include <optional>
#include <string>

namespace penetrator::base
{
  /**
   * Numbered checkpoints of a run in run_directory/checkpoints/NNNN (four
   * digits or more), such that a run killed at any moment (SIGKILL, power
   * loss) leaves either the previous or the new checkpoint complete:
   *
   * - begin(k) creates checkpoints/NNNN.partial, into which every rank
   *   writes its files (plain files, no subdirectories; per-rank names from
   *   rank_file_name());
   * - commit(k), after every rank has closed its files, makes rank 0 flush
   *   them to disk, write the manifest (every file with its size), rename the
   *   directory to checkpoints/NNNN and flush the rename, then delete all but
   *   the newest `n_kept` checkpoints (renamed to NNNN.obsolete first, so
   *   that a half-deleted one never looks complete).
   *
   * A directory counts as complete only under its bare number and with a
   * manifest whose files are all present with their sizes
   * (last_complete_checkpoint()). Leftovers of an interrupted run (*.partial,
   * *.obsolete) are removed by the next begin().
   *
   * begin() and commit() are collective over `communicator`; rank 0 does the
   * file-system work (the run directory must be shared by all ranks), and
   * every rank throws alike if it fails. Without MPI initialised the writer
   * works serially.
   */
  class CheckpointWriter
  {
  public:
    CheckpointWriter(const std::filesystem::path &run_directory, MPI_Comm communicator,
                     unsigned int n_kept = 2);

    /**
     * Prepares checkpoint `number` and returns the directory to write it into.
     * Throws std::invalid_argument if the run directory already holds a
     * complete checkpoint numbered `number` or higher (a run that did not
     * resume from it would overwrite or mix with it), std::runtime_error if
     * the directory cannot be created.
     */
    std::filesystem::path begin(unsigned int number);

    /// Makes the checkpoint begun last complete; every rank must have closed its files.
    void commit();

  private:
    std::filesystem::path checkpoints;
    MPI_Comm communicator;
    unsigned int n_kept;
    std::optional<unsigned int> open_number;
  };

  /// run_directory/checkpoints/NNNN, the place of complete checkpoint `number`.
  std::filesystem::path checkpoint_path(const std::filesystem::path &run_directory, unsigned int number);

  /// The number of the newest complete checkpoint in run_directory/checkpoints, if there is one.
  std::optional<unsigned int> last_complete_checkpoint(const std::filesystem::path &run_directory);

  /// The file name of one rank's part, `stem`_rank_RRRR.bin, e.g. engine_rank_0001.bin.
  std::string rank_file_name(const std::string &stem, unsigned int rank);
} // namespace penetrator::base
