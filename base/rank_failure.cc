#include "base/rank_failure.h"

#include <deal.II/base/mpi.h>
#include <vector>

namespace penetrator::base
{
  std::optional<std::pair<unsigned int, std::string>> first_failed_rank(const std::string &failure,
                                                                        const MPI_Comm communicator)
  {
    const std::vector<std::string> failures = dealii::Utilities::MPI::all_gather(communicator, failure);
    for (unsigned int rank = 0; rank < failures.size(); ++rank)
      if (!failures[rank].empty())
        return std::make_pair(rank, failures[rank]);
    return std::nullopt;
  }
} // namespace penetrator::base
