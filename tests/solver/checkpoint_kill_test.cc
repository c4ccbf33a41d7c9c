// A run killed with SIGKILL and resumed from its last complete checkpoint
// ends exactly where the uninterrupted run ends. This executable starts
// itself again as the run that is killed (a fresh process, so that it has its
// own MPI): it checkpoints the engine every `interval` steps and dies either
// between checkpoints or halfway through writing one. Oracle: the
// uninterrupted run; the resumed run must match it bit for bit (==).

#include "base/checkpoint_directory.h"
#include "solver/explicit_dynamics.h"
#include "tests/solver/checkpoint_test_support.h"

#include <csignal>
#include <cstring>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace
{
  using namespace dealii;
  using namespace penetrator::solver;
  using namespace penetrator::base;
  using namespace penetrator::solver::testing::checkpoint;
  namespace boundary = penetrator::solver::testing::boundary;
  namespace fs = std::filesystem;

  constexpr unsigned int cells = 16, interval = 40, total_steps = 200;
  /// The killed run dies after this step, between checkpoints 2 and 3 ...
  constexpr unsigned int kill_step = 100;
  /// ... or halfway through writing this checkpoint.
  constexpr unsigned int torn_checkpoint = 3;
  const char *const killed_run_flag = "--killed-run";

  struct Scenario
  {
    Triangulation<2> mesh;
    std::unique_ptr<ExplicitDynamics<2>> engine;

    Scenario()
    {
      GridGenerator::subdivided_hyper_rectangle(mesh, {cells, cells}, Point<2>(0.0, -depth),
                                                Point<2>(width, 0.0), true);
      engine = std::make_unique<ExplicitDynamics<2>>(
          mesh, parameters({}, {boundary::outer, boundary::bottom}), soil());
      install_loads(*engine);
    }
  };

  fs::path engine_file(const fs::path &checkpoint)
  {
    return checkpoint / rank_file_name("engine", 0);
  }

  /// Steps to `last_step`, checkpointing every `interval` steps; a torn run dies inside checkpoint
  /// `torn_checkpoint`.
  void run_with_checkpoints(ExplicitDynamics<2> &engine, const fs::path &run_directory,
                            const unsigned int last_step, const bool torn)
  {
    CheckpointWriter writer(run_directory, MPI_COMM_SELF);
    while (engine.step_number() < last_step)
      {
        engine.advance();
        if (engine.step_number() % interval != 0)
          continue;
        const unsigned int number = engine.step_number() / interval;
        const fs::path directory = writer.begin(number);
        if (torn && number == torn_checkpoint)
          {
            const std::string state = saved(engine);
            std::ofstream out(engine_file(directory), std::ios::binary);
            out.write(state.data(), state.size() / 2);
            out.flush();
            std::raise(SIGKILL);
          }
        {
          std::ofstream out(engine_file(directory), std::ios::binary);
          engine.save_state(out);
        }
        writer.commit();
      }
  }

  /// The run that is killed: started by the test as `this-executable --killed-run between|torn DIR`.
  [[noreturn]] void killed_run(const std::string &mode, const fs::path &run_directory)
  {
    Scenario scenario;
    start(*scenario.engine);
    run_with_checkpoints(*scenario.engine, run_directory, mode == "torn" ? total_steps : kill_step,
                         mode == "torn");
    std::raise(SIGKILL);
    std::abort();
  }

  class KilledRun : public ::testing::TestWithParam<std::string>
  {
  };
} // namespace

TEST_P(KilledRun, ResumesToTheUninterruptedResult)
{
  const std::string mode = GetParam();
  const fs::path run_directory =
      fs::temp_directory_path() / ("checkpoint_kill_test_" + std::to_string(::getpid()) + "_" + mode);
  fs::remove_all(run_directory);

  std::string executable = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> arguments = {executable, killed_run_flag, mode, run_directory.string()};
  std::vector<char *> argv;
  for (std::string &argument : arguments)
    argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t child;
  ASSERT_EQ(::posix_spawn(&child, executable.c_str(), nullptr, nullptr, argv.data(), environ), 0);

  Scenario uninterrupted;
  start(*uninterrupted.engine);
  for (unsigned int n = 0; n < total_steps; ++n)
    uninterrupted.engine->advance();

  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run to be killed ended otherwise";
  const auto last = last_complete_checkpoint(run_directory);
  ASSERT_EQ(last, mode == "torn" ? torn_checkpoint - 1 : kill_step / interval);

  Scenario resumed;
  {
    std::ifstream in(engine_file(checkpoint_path(run_directory, *last)), std::ios::binary);
    resumed.engine->load_state(in);
  }
  ASSERT_EQ(resumed.engine->step_number(), *last * interval);
  run_with_checkpoints(*resumed.engine, run_directory, total_steps, false);
  EXPECT_EQ(last_complete_checkpoint(run_directory), total_steps / interval);
  expect_identical(observe(*uninterrupted.engine, cells), observe(*resumed.engine, cells));
  fs::remove_all(run_directory);
}

INSTANTIATE_TEST_SUITE_P(BetweenCheckpointsAndWhileWritingOne, KilledRun,
                         ::testing::Values("between", "torn"));

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc == 4 && std::strcmp(argv[1], killed_run_flag) == 0)
    killed_run(argv[2], argv[3]);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
