#pragma once

#include <mpi.h>
#include <optional>
#include <string>
#include <utility>

namespace penetrator::base
{
  /**
   * For a collective step that can fail on some ranks only (reading a
   * rank's file, checking its part of a state): every rank passes its own
   * `failure` (empty: none) and gets the same answer, the lowest rank that
   * failed and its message, or nothing; so that all ranks throw alike and
   * none waits in a later collective call. Collective.
   */
  std::optional<std::pair<unsigned int, std::string>> first_failed_rank(const std::string &failure,
                                                                        MPI_Comm communicator);
} // namespace penetrator::base
