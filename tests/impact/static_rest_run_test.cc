// Blow sequence/Rest = static solve on the coarse case
// (parameter_files/coarse_five_blows.prm), 3 blows, as a user runs it.
// - Every blow comes to rest by the static solve (rest_method), its audit
//   closed: |energy_residual_J| <= 1e-3 J (of W = 1 J), the bound of the
//   blows' time discretisation (docs/finite_element_model.md, Energy audit);
//   the static solve's share is booked as rest_energy_J.
// - Oracle of the depth: the same blows with the damped settling. Measured
//   (docs/measurements.md, The static rest): the static rest of blow 1 is
//   0.13 mm shallower (the soil's kinetic energy at the first stop no longer
//   drives plastic flow in the settling), 0.5 % of the depth, and after 10
//   blows 0.67 % (39.37 against 39.64 mm); tolerance 1 % after 3 blows.
// - A solve that cannot converge (Rest solve maximum iterations = 1, planted)
//   falls back to the damped settling from the same state, says so in the
//   log, and the run goes on to its last blow with the damped settling's
//   curve.
// - 1 and 2 ranks: the solves' linear algebra differs with the partition, so
//   the curves agree to the solve's tolerance, not to the bit. Measured on
//   the coarse case over 10 blows: Rest solve tolerance 3e-3, 1e-3, 3e-4 and
//   1e-4 give 39.545, 39.563, 39.556 and 39.557 mm, a scatter of 5e-4 of the
//   depth; bound 1e-3 after 3 blows.
// - A run with the static rest killed in a checkpoint and resumed ends as
//   the uninterrupted one, bit for bit (the solve is deterministic on the same
//   ranks).

#include "tests/support/penetrator_run_support.h"

#include <cmath>

namespace
{
  using penetrator::testing::read;
  using penetrator::testing::read_table;
  using penetrator::testing::RunResult;
  using penetrator::testing::Table;

  const std::string coarse_file =
      std::string(PENETRATOR_SOURCE_DIR) + "/parameter_files/coarse_five_blows.prm";
  const std::string three_blows = "subsection Impacts\nset Number of impacts = 3\nend\n";
  const std::string static_rest = "subsection Blow sequence\nset Rest = static solve\nend\n";
  const std::string two_ranks = std::string(MPIEXEC_EXECUTABLE) + " -np 2";
  const std::string static_rest_one_iteration =
      "subsection Blow sequence\nset Rest = static solve\nset Rest solve maximum iterations = 1\nend\n";

  class StaticRestRun : public penetrator::testing::PenetratorRun
  {
  protected:
    RunResult run_coarse(const std::string &appended, const std::string &name)
    {
      return run_file(read(coarse_file) + "\n" + three_blows + appended, name, "");
    }
  };

  TEST_F(StaticRestRun, BlowsRestByTheStaticSolveWithTheirAuditClosed)
  {
    const RunResult solved = run_coarse(static_rest, "static");
    ASSERT_EQ(solved.exit_status, 0) << solved.standard_error;
    const RunResult damped = run_coarse("", "damped");
    ASSERT_EQ(damped.exit_status, 0) << damped.standard_error;

    const Table blows = read_table(scratch / "static" / "depth_vs_impact.csv");
    const Table reference = read_table(scratch / "damped" / "depth_vs_impact.csv");
    ASSERT_EQ(blows.rows.size(), 4u);
    ASSERT_EQ(reference.rows.size(), 4u);
    for (unsigned int blow = 0; blow < blows.rows.size(); ++blow)
      {
        EXPECT_EQ(blows.text[blow].at("rest_method"), "static solve") << "blow " << blow;
        EXPECT_EQ(reference.text[blow].at("rest_method"), "damped settling") << "blow " << blow;
        EXPECT_GT(blows.rows[blow].at("rest_iterations"), 0.0);
        EXPECT_LE(std::abs(blows.rows[blow].at("energy_residual_J")), 1e-3) << "blow " << blow;
        // The static rest steps less of the settling than the damped one (Rest solve start).
        EXPECT_LT(blows.rows[blow].at("settling_steps"), reference.rows[blow].at("settling_steps"));
      }
    for (unsigned int blow = 1; blow < blows.rows.size(); ++blow)
      EXPECT_GT(blows.rows[blow].at("rest_energy_J"), 0.0) << "blow " << blow;
    const double depth = blows.rows.back().at("depth_m");
    const double damped_depth = reference.rows.back().at("depth_m");
    EXPECT_NEAR(depth / damped_depth, 1.0, 0.01) << depth << " against " << damped_depth << " m";
  }

  TEST_F(StaticRestRun, ASolveThatCannotConvergeFallsBackToTheDampedSettling)
  {
    const RunResult fallback = run_coarse(static_rest_one_iteration, "fallback");
    ASSERT_EQ(fallback.exit_status, 0) << fallback.standard_error;
    EXPECT_NE(fallback.standard_output.find("the static rest failed after 1 iterations, the blow came to rest "
                                            "by the damped settling: no static equilibrium within 1 Newton "
                                            "iterations"),
              std::string::npos)
        << fallback.standard_output;
    const Table blows = read_table(scratch / "fallback" / "depth_vs_impact.csv");
    ASSERT_EQ(blows.rows.size(), 4u);
    for (unsigned int blow = 0; blow < blows.rows.size(); ++blow)
      {
        EXPECT_EQ(blows.text[blow].at("rest_method"), "damped settling after static solve") << "blow " << blow;
        EXPECT_GT(blows.rows[blow].at("settling_steps"), 0.0);
        EXPECT_EQ(blows.rows[blow].at("rest_energy_J"), 0.0);
        EXPECT_LE(std::abs(blows.rows[blow].at("energy_residual_J")), 1e-3) << "blow " << blow;
      }
    // The failed solve left the state as it found it: the damped settling's curve, bit for bit.
    const RunResult damped = run_coarse("", "damped");
    ASSERT_EQ(damped.exit_status, 0) << damped.standard_error;
    const Table reference = read_table(scratch / "damped" / "depth_vs_impact.csv");
    for (unsigned int blow = 0; blow < blows.rows.size(); ++blow)
      EXPECT_EQ(blows.text[blow].at("depth_m"), reference.text[blow].at("depth_m")) << "blow " << blow;
  }

  TEST_F(StaticRestRun, OneAndTwoRanksAgreeToTheSolvesTolerance)
  {
    const RunResult one = run_coarse(static_rest, "one_rank");
    ASSERT_EQ(one.exit_status, 0) << one.standard_error;
    const RunResult two = run_file(read(coarse_file) + "\n" + three_blows + static_rest, "two_ranks", two_ranks);
    ASSERT_EQ(two.exit_status, 0) << two.standard_error;
    const Table a = read_table(scratch / "one_rank" / "depth_vs_impact.csv");
    const Table b = read_table(scratch / "two_ranks" / "depth_vs_impact.csv");
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (unsigned int blow = 0; blow < a.rows.size(); ++blow)
      {
        EXPECT_EQ(b.text[blow].at("rest_method"), "static solve") << "blow " << blow;
        EXPECT_NEAR(b.rows[blow].at("depth_m") / a.rows[blow].at("depth_m"), 1.0, 1e-3) << "blow " << blow;
      }
  }

  TEST_F(StaticRestRun, KilledAndResumedEndsAsTheUninterruptedRun)
  {
    const std::string content = read(coarse_file) + "\n" + three_blows + static_rest;
    const RunResult uninterrupted = run_file(content, "uninterrupted", two_ranks);
    ASSERT_EQ(uninterrupted.exit_status, 0) << uninterrupted.standard_error;
    const RunResult killed = run_file(content, "killed", "env PENETRATOR_KILL_DURING_CHECKPOINT=3 " + two_ranks);
    ASSERT_NE(killed.exit_status, 0);
    const RunResult resumed = run("--resume '" + (scratch / "killed").string() + "'", two_ranks);
    ASSERT_EQ(resumed.exit_status, 0) << resumed.standard_error;
    const Table a = read_table(scratch / "uninterrupted" / "depth_vs_impact.csv");
    const Table b = read_table(scratch / "killed" / "depth_vs_impact.csv");
    ASSERT_EQ(a.rows.size(), b.rows.size());
    // All but the wall time of the solves.
    for (unsigned int blow = 0; blow < a.rows.size(); ++blow)
      for (const auto &[column, text] : a.text[blow])
        if (column != "rest_wall_time_s")
          EXPECT_EQ(b.text[blow].at(column), text) << column << ", blow " << blow;
  }
} // namespace
