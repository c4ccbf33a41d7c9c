// Runs that survive (`penetrator --resume RUN_DIR`): the coarse case
// (parameter_files/coarse_five_blows.prm, cut to four blows) killed with
// SIGKILL at several moments and resumed ends exactly as the uninterrupted
// run. Oracle: the uninterrupted run of the same parameters on the same rank
// count; the comparison is byte for byte on the tables and the ParaView
// series (less the writer's timestamp line and remeshing.csv's wall time),
// so a lost, repeated or changed blow or frame shows.
// - inside a blow: killed from outside 0.3 s after checkpoint 3 (blow 2) is
//   on disk, in blow 3 (a blow takes over a second; the test requires only
//   that blow 4 has not ended);
// - while writing a checkpoint: PENETRATOR_KILL_DURING_CHECKPOINT=3 kills
//   the run halfway through checkpoint 3 (the model's files written, the
//   run's not), leaving checkpoints/0003.partial; and, with blows of 10 J
//   that bury the shoulder in blow 3, halfway through checkpoint 5, so
//   that the shell gap's rows of blow 3 are carried over;
// - around a remesh (two ranks, three blows, remeshed below a scaled
//   Jacobian of 0.3, i.e. after blow 1): killed while writing the checkpoint after the remesh
//   (the resume does the remesh again) and while writing the next one (the
//   resume starts from the remeshed mesh).
// - in 3D (Soil domain/Geometry = 3D, parameter_files/coarse_3d.prm, two
//   ranks, two blows): killed while writing checkpoint 3 (after blow 2).
// Refusals: a resume with a changed physical parameter names the entry and
// both values; on another rank count it names both counts. A resume may
// extend the run (Impacts/Number of impacts), and then equals the longer
// uninterrupted run. Only the newest two checkpoints stay, and the log
// reports each one's size and write time.

#include "tests/support/penetrator_run_support.h"

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

namespace
{
  namespace fs = std::filesystem;
  using penetrator::testing::read;
  using penetrator::testing::RunResult;

  const std::string coarse_file =
      std::string(PENETRATOR_SOURCE_DIR) + "/parameter_files/coarse_five_blows.prm";
  const std::string two_ranks = std::string(MPIEXEC_EXECUTABLE) + " -np 2";
  // On the fixed mesh: the checkpoints counted below are one a blow.
  const std::string four_blows = "subsection Impacts\nset Number of impacts = 4\nend\n"
                                 "subsection Remeshing\nset Enable remeshing = false\nend\n";
  // Blows of 10 J: the coarse case's tip passes the nose length l = 46.3 mm
  // in blow 3 (47.7 mm), so shell_gap.csv has rows from blow 3 on.
  const std::string buried_shoulder = "subsection Impacts\nset Impact energy = 10\nend\n";
  // Remeshed after blow 1 only, as the checkpoint numbers below count it
  // (with the penetration through the plastic re-landings, as measured).
  const std::string remeshed =
      "subsection Remeshing\nset Enable remeshing = true\n"
      "set Minimum scaled Jacobian = 0.3\nset Minimum stable step fraction = 0\nend\n"
      "subsection Blow sequence\nset Penetration phase = plastic re-landings\nend\n";

  /// The run's results as the comparison sees them: file name -> content.
  std::map<std::string, std::string> results(const fs::path &run)
  {
    std::map<std::string, std::string> files;
    // solution_energy.csv: the engine's running energy totals at every frame, which the per-blow
    // differences of depth_vs_impact.csv would not show.
    std::vector<std::string> names = {
        "depth_vs_impact.csv",     "comparison.csv",     "closed_form_from_fe_start.csv",
        "plastic_zone_solver.csv", "solution.pvd",       "penetrator.pvd",
        "solution.xdmf",           "solution_energy.csv", "shell_gap.csv"};
    // The frames' data: soil (every rank's piece) and penetrator.
    for (const auto &entry : fs::directory_iterator(run))
      if (entry.path().extension() == ".vtu")
        names.push_back(entry.path().filename().string());
    for (const std::string &name : names)
      {
        // deal.II's headers carry the time of writing. Not with std::regex: it recurses once a character,
        // and a 3D frame's data line is megabytes long.
        std::istringstream lines(read(run / name));
        std::string line, kept;
        while (std::getline(lines, line))
          if (line.find("This file was generated") == std::string::npos)
            kept += line + '\n';
        files[name] = kept;
      }
    if (fs::exists(run / "remeshing.csv"))
      {
        // All but the last column, the wall time.
        static const std::regex wall_time(",[^,\n]*\n");
        files["remeshing.csv"] = std::regex_replace(read(run / "remeshing.csv"), wall_time, "\n");
      }
    return files;
  }

  void expect_same_results(const fs::path &resumed, const fs::path &uninterrupted)
  {
    const auto expected = results(uninterrupted), actual = results(resumed);
    for (const auto &[name, content] : expected)
      {
        ASSERT_FALSE(content.empty()) << name << " of the uninterrupted run is empty";
        ASSERT_EQ(actual.count(name), 1u) << "the resumed run has no " << name;
        EXPECT_TRUE(actual.at(name) == content) << name << " of the resumed run differs:\n"
                                                << actual.at(name) << "\nexpected:\n"
                                                << content;
      }
  }

  class ResumedRun : public penetrator::testing::PenetratorRun
  {
  protected:
    /// The coarse case with entries appended (a later `set` of an entry wins), as NAME.prm.
    fs::path write_case(const std::string &appended, const std::string &name) const
    {
      const fs::path file = scratch / (name + ".prm");
      penetrator::testing::write(file, read(coarse_file) + "\n" + appended);
      return file;
    }

    /// @p launcher may start with `env VARIABLE=VALUE`, which puts it in the run's environment.
    RunResult run_case(const std::string &appended, const std::string &name,
                       const std::string &launcher = "") const
    {
      const fs::path file = write_case(appended, name);
      return run("--output-directory '" + (scratch / name).string() + "' '" + file.string() + "'", launcher);
    }

    RunResult resume(const std::string &name, const std::string &launcher = "",
                     const std::string &parameter_file = "") const
    {
      return run("--resume '" + (scratch / name).string() + "' " + parameter_file, launcher);
    }
  };
} // namespace

TEST_F(ResumedRun, KilledInsideABlowEndsAsTheUninterruptedRun)
{
  ASSERT_EQ(run_case(four_blows, "uninterrupted").exit_status, 0);

  // The executable itself, so that its pid is the run's: SIGKILL to an mpirun would orphan its ranks.
  const fs::path file = write_case(four_blows, "killed");
  const fs::path output = scratch / "killed.out";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
    {
      const int fd = ::open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      const std::string directory = (scratch / "killed").string();
      ::execl(PENETRATOR_EXECUTABLE, PENETRATOR_EXECUTABLE, "--output-directory", directory.c_str(),
              file.c_str(), static_cast<char *>(nullptr));
      ::_exit(127);
    }
  // Checkpoint 3 follows blow 2; a blow of the coarse case takes over a second, so 0.3 s later blow 3 runs.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (read(output).find("checkpoint 3 (") == std::string::npos &&
         std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed:\n" << read(output);
  ASSERT_EQ(read(output).find("blow 4 of 4"), std::string::npos) << "killed too late:\n" << read(output);

  const RunResult resumed = resume("killed");
  ASSERT_EQ(resumed.exit_status, 0) << resumed.standard_error;
  EXPECT_NE(resumed.standard_output.find("resuming"), std::string::npos) << resumed.standard_output;
  expect_same_results(scratch / "killed", scratch / "uninterrupted");
  // run.log holds the killed run's log up to its checkpoint and the resumed run's, each blow once.
  const std::string log = read(scratch / "killed" / "run.log");
  for (const std::string blow : {"blow 1 of 4:", "blow 2 of 4:", "blow 3 of 4:", "blow 4 of 4:"})
    {
      EXPECT_NE(log.find(blow), std::string::npos) << blow << " is not logged:\n" << log;
      EXPECT_EQ(log.find(blow), log.rfind(blow)) << blow << " is logged twice:\n" << log;
    }
}

TEST_F(ResumedRun, KilledWhileWritingACheckpointEndsAsTheUninterruptedRun)
{
  ASSERT_EQ(run_case(four_blows, "uninterrupted").exit_status, 0);
  const RunResult killed = run_case(four_blows, "killed", "env PENETRATOR_KILL_DURING_CHECKPOINT=3");
  ASSERT_NE(killed.exit_status, 0);
  EXPECT_TRUE(fs::is_directory(scratch / "killed" / "checkpoints" / "0003.partial"));
  EXPECT_FALSE(fs::exists(scratch / "killed" / "checkpoints" / "0003"));

  const RunResult resumed = resume("killed");
  ASSERT_EQ(resumed.exit_status, 0) << resumed.standard_error;
  EXPECT_NE(resumed.standard_output.find("from checkpoint 2 (blow 1 of 4 done)"), std::string::npos)
      << resumed.standard_output;
  expect_same_results(scratch / "killed", scratch / "uninterrupted");

  // The newest two are kept; each is reported with its size and the time it took.
  std::set<std::string> kept;
  for (const auto &entry : fs::directory_iterator(scratch / "killed" / "checkpoints"))
    kept.insert(entry.path().filename().string());
  EXPECT_EQ(kept, (std::set<std::string>{"0004", "0005"}));
  EXPECT_TRUE(std::regex_search(resumed.standard_output,
                                std::regex("checkpoint 5 \\(after blow 4\\): [0-9.]+ MB in [0-9.]+ s")))
      << resumed.standard_output;
}

TEST_F(ResumedRun, KilledWithTheShoulderBuriedCarriesTheShellGapOver)
{
  ASSERT_EQ(run_case(four_blows + buried_shoulder, "uninterrupted").exit_status, 0);
  const std::string gaps = read(scratch / "uninterrupted" / "shell_gap.csv");
  ASSERT_NE(gaps.find("\n3,"), std::string::npos) << "the shoulder was not buried in blow 3:\n" << gaps;
  const RunResult killed =
      run_case(four_blows + buried_shoulder, "killed", "env PENETRATOR_KILL_DURING_CHECKPOINT=5");
  ASSERT_NE(killed.exit_status, 0);
  const RunResult resumed = resume("killed");
  ASSERT_EQ(resumed.exit_status, 0) << resumed.standard_error;
  EXPECT_NE(resumed.standard_output.find("from checkpoint 4 (blow 3 of 4 done)"), std::string::npos)
      << resumed.standard_output;
  expect_same_results(scratch / "killed", scratch / "uninterrupted");
}

// Two ranks, three blows, remeshed after blow 1: checkpoints 1 (blow 0), 2
// (blow 1), 3 (the remesh after blow 1), 4 (blow 2), 5 (blow 3).
TEST_F(ResumedRun, KilledAroundARemeshEndsAsTheUninterruptedRun)
{
  const std::string three_blows = "subsection Impacts\nset Number of impacts = 3\nend\n";
  ASSERT_EQ(run_case(three_blows + remeshed, "uninterrupted", two_ranks).exit_status, 0);
  ASSERT_TRUE(fs::exists(scratch / "uninterrupted" / "remeshing.csv"));
  for (const unsigned int torn : {3u, 4u})
    {
      const std::string name = "killed_in_checkpoint_" + std::to_string(torn);
      const RunResult killed =
          run_case(three_blows + remeshed, name,
                   "env PENETRATOR_KILL_DURING_CHECKPOINT=" + std::to_string(torn) + " " + two_ranks);
      ASSERT_NE(killed.exit_status, 0);
      const RunResult resumed = resume(name, two_ranks);
      ASSERT_EQ(resumed.exit_status, 0) << resumed.standard_error;
      EXPECT_NE(resumed.standard_output.find(torn == 3 ? "(after blow 1;" : "(after blow 1 and its remesh;"),
                std::string::npos)
          << resumed.standard_output;
      SCOPED_TRACE(name);
      expect_same_results(scratch / name, scratch / "uninterrupted");
    }
}

// The 3D model's checkpoint: its hexahedral mesh, the quarter-cylinder
// engine and the revolved contact, and the penetrator's 3D surface series.
TEST_F(ResumedRun, A3DRunKilledWhileWritingACheckpointEndsAsTheUninterruptedRun)
{
  const std::string three_d = read(std::string(PENETRATOR_SOURCE_DIR) + "/parameter_files/coarse_3d.prm") +
                              "\nsubsection Impacts\nset Number of impacts = 2\nend\n";
  ASSERT_EQ(run_file(three_d, "uninterrupted", two_ranks).exit_status, 0);
  const RunResult killed =
      run_file(three_d, "killed", "env PENETRATOR_KILL_DURING_CHECKPOINT=3 " + two_ranks);
  ASSERT_NE(killed.exit_status, 0);
  const RunResult resumed = resume("killed", two_ranks);
  ASSERT_EQ(resumed.exit_status, 0) << resumed.standard_error;
  EXPECT_NE(resumed.standard_output.find("from checkpoint 2 (blow 1 of 2 done)"), std::string::npos)
      << resumed.standard_output;
  EXPECT_NE(resumed.standard_output.find("3D quarter cylinder"), std::string::npos)
      << resumed.standard_output;
  expect_same_results(scratch / "killed", scratch / "uninterrupted");
}

TEST_F(ResumedRun, RefusesChangedPhysicsAndAnotherRankCountAndMayExtendTheRun)
{
  const std::string one_blow = "subsection Impacts\nset Number of impacts = 1\nend\n";
  ASSERT_EQ(run_case(one_blow, "short").exit_status, 0);

  const fs::path changed = write_case(one_blow + "subsection Soil\nset Cohesion = 9000\nend\n", "changed");
  const RunResult refused = resume("short", "", "'" + changed.string() + "'");
  EXPECT_EQ(refused.exit_status, 1);
  EXPECT_NE(refused.standard_error.find("Soil/Cohesion = 9000 (the checkpointed run: 8000)"),
            std::string::npos)
      << refused.standard_error;

  const RunResult other_ranks = resume("short", two_ranks);
  EXPECT_EQ(other_ranks.exit_status, 1);
  EXPECT_NE(other_ranks.standard_error.find("ran on 1 MPI rank(s) and cannot be resumed on 2"),
            std::string::npos)
      << other_ranks.standard_error;

  // Extended to two blows, it is the two-blow run.
  const std::string two_blows = "subsection Impacts\nset Number of impacts = 2\nend\n";
  ASSERT_EQ(run_case(two_blows, "two_blows").exit_status, 0);
  const fs::path extended = write_case(two_blows, "extended");
  const RunResult resumed = resume("short", "", "'" + extended.string() + "'");
  ASSERT_EQ(resumed.exit_status, 0) << resumed.standard_error;
  expect_same_results(scratch / "short", scratch / "two_blows");

  // Fewer blows than the run was started for: refused, naming the entry and the allowed range.
  const fs::path fewer = write_case("subsection Impacts\nset Number of impacts = 1\nend\n", "fewer");
  const RunResult shortened = resume("short", "", "'" + fewer.string() + "'");
  EXPECT_EQ(shortened.exit_status, 1);
  EXPECT_NE(shortened.standard_error.find("Impacts/Number of impacts = 1"), std::string::npos)
      << shortened.standard_error;
  EXPECT_NE(shortened.standard_error.find("(allowed: 2 or more"), std::string::npos)
      << shortened.standard_error;

  const RunResult elsewhere =
      run("--resume '" + (scratch / "short").string() + "' --output-directory elsewhere");
  EXPECT_EQ(elsewhere.exit_status, 1);
  EXPECT_NE(elsewhere.standard_error.find("--output-directory cannot be combined with --resume"),
            std::string::npos)
      << elsewhere.standard_error;

  const RunResult nothing = run("--resume '" + (scratch / "no_such_run").string() + "'");
  EXPECT_EQ(nothing.exit_status, 1);
  EXPECT_NE(nothing.standard_error.find("holds no complete checkpoint"), std::string::npos)
      << nothing.standard_error;
}
