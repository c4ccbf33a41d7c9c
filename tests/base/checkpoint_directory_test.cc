// The checkpoint directory's promise: after a kill at any moment there is
// either the old or the new checkpoint, complete. Oracle: the content every
// file of checkpoint k must have (a pattern determined by k and the file),
// checked byte for byte in whatever last_complete_checkpoint() returns, after
// writer processes killed with SIGKILL in the middle of writing a file and at
// arbitrary moments of a stream of checkpoints. Serial (no MPI initialised), so
// that the writers can be forked.

#include "base/checkpoint_directory.h"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace
{
  namespace fs = std::filesystem;
  using namespace penetrator::base;

  constexpr unsigned int n_files = 3;
  constexpr std::size_t file_size = 1 << 16;

  /// The content of file `file` of checkpoint `number`.
  std::string content(const unsigned int number, const unsigned int file)
  {
    std::string bytes(file_size, '\0');
    for (std::size_t i = 0; i < file_size; ++i)
      bytes[i] = static_cast<char>((number * 131 + file * 17 + i) % 251);
    return bytes;
  }

  void write_file(const fs::path &directory, const unsigned int number, const unsigned int file,
                  const std::size_t size = file_size)
  {
    std::ofstream out(directory / rank_file_name("part", file), std::ios::binary);
    out.write(content(number, file).data(), size);
  }

  void write_checkpoint(CheckpointWriter &writer, const unsigned int number)
  {
    const fs::path directory = writer.begin(number);
    for (unsigned int file = 0; file < n_files; ++file)
      write_file(directory, number, file);
    writer.commit();
  }

  /// Whether checkpoint `number` holds exactly what write_checkpoint() wrote.
  bool holds_its_content(const fs::path &run, const unsigned int number)
  {
    for (unsigned int file = 0; file < n_files; ++file)
      {
        std::ifstream in(checkpoint_path(run, number) / rank_file_name("part", file), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (bytes != content(number, file))
          return false;
      }
    return true;
  }

  class CheckpointDirectory : public ::testing::Test
  {
  protected:
    void SetUp() override
    {
      run = fs::temp_directory_path() / ("checkpoint_directory_test_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
      fs::remove_all(run);
      fs::create_directories(run);
    }
    void TearDown() override { fs::remove_all(run); }

    /// Runs `work` in a child process and expects it to die by SIGKILL.
    template <typename Work>
    void run_killed(const Work &work)
    {
      const pid_t child = ::fork();
      ASSERT_GE(child, 0);
      if (child == 0)
        {
          work();
          ::_exit(0);
        }
      int status = 0;
      ASSERT_EQ(::waitpid(child, &status, 0), child);
      ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    }

    fs::path run;
  };
} // namespace

TEST_F(CheckpointDirectory, FindsTheLastCompleteAndKeepsTwo)
{
  EXPECT_FALSE(last_complete_checkpoint(run));
  CheckpointWriter writer(run, MPI_COMM_WORLD);
  for (unsigned int number = 1; number <= 5; ++number)
    {
      write_checkpoint(writer, number);
      ASSERT_EQ(last_complete_checkpoint(run), number);
      ASSERT_TRUE(holds_its_content(run, number));
    }
  unsigned int n_entries = 0;
  for ([[maybe_unused]] const auto &entry : fs::directory_iterator(run / "checkpoints"))
    ++n_entries;
  EXPECT_EQ(n_entries, 2U);
  EXPECT_TRUE(fs::is_directory(checkpoint_path(run, 4)));
  EXPECT_TRUE(holds_its_content(run, 4));
}

TEST_F(CheckpointDirectory, APartialCheckpointIsNeverTakenAsComplete)
{
  CheckpointWriter writer(run, MPI_COMM_WORLD);
  write_checkpoint(writer, 1);
  // All files and even a manifest, but not renamed: a kill just before the commit's rename.
  const fs::path partial = writer.begin(2);
  for (unsigned int file = 0; file < n_files; ++file)
    write_file(partial, 2, file);
  fs::copy_file(checkpoint_path(run, 1) / "manifest.txt", partial / "manifest.txt");
  EXPECT_EQ(last_complete_checkpoint(run), 1U);
}

TEST_F(CheckpointDirectory, ADamagedCheckpointIsSkipped)
{
  CheckpointWriter writer(run, MPI_COMM_WORLD);
  write_checkpoint(writer, 1);
  write_checkpoint(writer, 2);
  fs::resize_file(checkpoint_path(run, 2) / rank_file_name("part", 1), file_size / 2);
  EXPECT_EQ(last_complete_checkpoint(run), 1U);
  fs::remove(checkpoint_path(run, 1) / "manifest.txt");
  EXPECT_FALSE(last_complete_checkpoint(run));
}

TEST_F(CheckpointDirectory, KilledWhileWritingLeavesThePreviousCheckpoint)
{
  {
    CheckpointWriter writer(run, MPI_COMM_WORLD);
    write_checkpoint(writer, 1);
    write_checkpoint(writer, 2);
  }
  run_killed([&]() {
    CheckpointWriter writer(run, MPI_COMM_WORLD);
    const fs::path directory = writer.begin(3);
    write_file(directory, 3, 0);
    std::ofstream out(directory / rank_file_name("part", 1), std::ios::binary);
    out.write(content(3, 1).data(), file_size / 3);
    out.flush();
    std::raise(SIGKILL);
  });
  EXPECT_TRUE(fs::is_directory(run / "checkpoints" / "0003.partial"));
  ASSERT_EQ(last_complete_checkpoint(run), 2U);
  EXPECT_TRUE(holds_its_content(run, 2));

  // The resumed run writes checkpoint 3 again; the leftover goes.
  CheckpointWriter writer(run, MPI_COMM_WORLD);
  write_checkpoint(writer, 3);
  EXPECT_EQ(last_complete_checkpoint(run), 3U);
  EXPECT_TRUE(holds_its_content(run, 3));
  EXPECT_FALSE(fs::exists(run / "checkpoints" / "0003.partial"));
}

TEST_F(CheckpointDirectory, KilledAtArbitraryMomentsLeavesACompleteCheckpoint)
{
  // A writer that checkpoints as fast as it can is killed after a growing
  // delay, so that the kills fall into every phase: writing files, flushing,
  // the manifest, the rename, the removal of old checkpoints. Every time, the
  // run resumes from the last complete checkpoint, which must be whole. The
  // delays step by 6 ms through a few checkpoint cycles (tens of ms each,
  // mostly fsync), so their phases spread over the cycle.
  unsigned int resumed_from = 0;
  for (unsigned int round = 0; round < 25; ++round)
    {
      const pid_t child = ::fork();
      ASSERT_GE(child, 0);
      if (child == 0)
        {
          CheckpointWriter writer(run, MPI_COMM_WORLD);
          for (unsigned int number = resumed_from + 1;; ++number)
            write_checkpoint(writer, number);
        }
      std::this_thread::sleep_for(std::chrono::milliseconds(2 + 6 * round));
      ::kill(child, SIGKILL);
      int status = 0;
      ASSERT_EQ(::waitpid(child, &status, 0), child);
      const auto last = last_complete_checkpoint(run);
      if (last)
        {
          ASSERT_GE(*last, resumed_from) << "round " << round;
          ASSERT_TRUE(holds_its_content(run, *last)) << "round " << round << ", checkpoint " << *last;
          resumed_from = *last;
        }
      else
        ASSERT_EQ(resumed_from, 0U) << "round " << round << ": the complete checkpoint was lost";
    }
  EXPECT_GT(resumed_from, 0U);
}

TEST_F(CheckpointDirectory, RefusesToMixWithALaterCheckpoint)
{
  CheckpointWriter writer(run, MPI_COMM_WORLD);
  write_checkpoint(writer, 1);
  write_checkpoint(writer, 2);
  CheckpointWriter fresh_run(run, MPI_COMM_WORLD);
  EXPECT_THROW(fresh_run.begin(1), std::invalid_argument);
  EXPECT_THROW(fresh_run.begin(2), std::invalid_argument);
  EXPECT_EQ(last_complete_checkpoint(run), 2U);
  EXPECT_TRUE(holds_its_content(run, 2));
  EXPECT_THROW(CheckpointWriter(run, MPI_COMM_WORLD, 0), std::invalid_argument);
}
