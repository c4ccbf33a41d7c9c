#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deal.II/base/mpi.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace penetrator::solver
{
  /**
   * The sum of every rank's @p values, the same bit for bit whatever the
   * number of ranks and the order of the values: the scalar counterpart of
   * OrderIndependentSum (order_independent_sum.h), for totals a result
   * depends on (a mass that scales a field, say), where MPI's reduction of
   * per-rank partial sums rounds differently on 1 and 2 ranks.
   *
   * Each value is rounded to a multiple n of 2^-52 times the largest |value|
   * on any rank (its power of two: the rounding of a double at that
   * magnitude), n is split into limbs n = high 2^26 + low, and the limbs are
   * summed as 64-bit integers, exactly in any order for up to 2^36 values.
   * Throws std::runtime_error naming @p what on every rank for a non-finite
   * value. Collective.
   */
  inline double order_independent_total(const std::vector<double> &values, const std::string &what,
                                        const MPI_Comm communicator)
  {
    double largest = 0.0;
    for (const double value : values)
      largest = std::isfinite(value) ? std::max(largest, std::abs(value)) : INFINITY;
    largest = dealii::Utilities::MPI::max(largest, communicator);
    if (!std::isfinite(largest))
      throw std::runtime_error(what + ": a total of non-finite values");
    if (largest == 0.0)
      return 0.0;
    const int exponent = std::ilogb(largest);
    std::array<std::int64_t, 2> limbs = {{0, 0}};
    for (const double value : values)
      {
        const std::int64_t n = std::llrint(std::ldexp(value, 52 - exponent));
        const std::int64_t high = n >> 26; // floor division: the low limb is in [0, 2^26)
        limbs[0] += high;
        limbs[1] += n - high * (std::int64_t(1) << 26);
      }
    MPI_Allreduce(MPI_IN_PLACE, limbs.data(), 2, MPI_INT64_T, MPI_SUM, communicator);
    return std::ldexp(static_cast<double>(limbs[0]) * 67108864.0 + static_cast<double>(limbs[1]),
                      exponent - 52);
  }
} // namespace penetrator::solver
