#pragma once

#include <cmath>
#include <cstdint>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <memory>
#include <stdexcept>
#include <string>

namespace penetrator::solver
{
  /**
   * Assembly of nodal contributions whose result does not depend on the order
   * in which they are added, so that a mesh split over any number of MPI ranks
   * assembles bit for bit what one rank does. Floating-point addition is not
   * associative, and a node on a partition boundary receives its neighbours'
   * share after its own; in a contact problem, whose stick-slip and rebound
   * dynamics amplify a difference in the last bit to 1e-5 of the depth within
   * one blow, that is enough to separate the runs.
   *
   * Each contribution is rounded to an integer multiple n of a quantum q (a
   * power of two, 2^-52 of the given scale), n is split into two limbs,
   * n = high 2^26 + low, and each limb is summed in a double, where integers
   * below 2^53 add exactly, in any order. The value is q (high 2^26 + low).
   * Contributions up to 2^10 times the scale and up to 2^13 of them per entry
   * are exact; a larger one (a solution that has blown up) is left out and
   * marks the sum as out of range, for the caller to stop every rank alike.
   * The rounding is 2^-53 of the scale, like double precision at the
   * scale's magnitude.
   */
  class OrderIndependentSum
  {
  public:
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /** @param scale A magnitude typical of the largest contributions, the same on every rank. */
    OrderIndependentSum(const std::shared_ptr<const dealii::Utilities::MPI::Partitioner> &partitioner,
                        const double scale)
        : high(partitioner)
        , low(partitioner)
    {
      const int exponent = std::ilogb(scale > 0.0 && std::isfinite(scale) ? scale : 1.0);
      quantum = std::ldexp(1.0, exponent - 52);
      inverse_quantum = std::ldexp(1.0, 52 - exponent);
      limit = std::ldexp(1.0, exponent + 10);
    }

    void zero()
    {
      high = 0.0;
      low = 0.0;
      out_of_range = false;
    }

    /** Whether a contribution on this rank was too large since zero() (not collective). */
    bool lost_a_contribution() const { return out_of_range; }

    /** Throws std::runtime_error naming @p what on every rank if any rank lost a contribution. Collective. */
    void throw_if_lost(const std::string &what, const MPI_Comm communicator) const
    {
      if (dealii::Utilities::MPI::max(out_of_range ? 1 : 0, communicator) > 0)
        throw std::runtime_error(what + " beyond " + std::to_string(limit) +
                                 " in the order-independent assembly: the solution has blown up");
    }

    /** Adds @p value to the entry of local index @p i (owned or ghost). */
    void add(const unsigned int i, const double value)
    {
      if (!(std::abs(value) < limit))
        {
          out_of_range = true;
          return;
        }
      const std::int64_t n = std::llrint(value * inverse_quantum);
      const std::int64_t high_limb = n >> 26; // floor division, so the low limb is in [0, 2^26)
      high.local_element(i) += static_cast<double>(high_limb);
      low.local_element(i) += static_cast<double>(n - high_limb * (std::int64_t(1) << 26));
    }

    /** Sends the ghost entries to their owners (collective). */
    void compress()
    {
      high.compress_start(0, dealii::VectorOperation::add);
      low.compress_start(1, dealii::VectorOperation::add);
      high.compress_finish(dealii::VectorOperation::add);
      low.compress_finish(dealii::VectorOperation::add);
    }

    /** The sum at owned local index @p i, after compress(). */
    double value(const unsigned int i) const
    {
      return quantum * (high.local_element(i) * 67108864.0 + low.local_element(i));
    }

  private:
    Vector high, low;
    double quantum, inverse_quantum, limit;
    bool out_of_range = false;
  };
} // namespace penetrator::solver
