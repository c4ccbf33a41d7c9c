#include <deal.II/base/mpi.h>
#include <gtest/gtest.h>

// The engine calls MPI collectives even on a serial mesh (MPI_COMM_SELF), so
// every solver test initialises MPI.
int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 prints, so that a two-rank run reads like a one-rank run.
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    {
      auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
      delete listeners.Release(listeners.default_result_printer());
    }
  return RUN_ALL_TESTS();
}
