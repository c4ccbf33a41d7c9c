// The finite-element blow sequence as a user runs it (parameter_files/
// coarse_five_blows.prm, 5 blows on a coarse mesh), on the fixed mesh and
// with the penetration through the plastic re-landings, the settings these
// figures were measured with (the shipped defaults, first stop with
// remeshing, are tested in remeshing_run_test.cc and measured on the
// reference run, docs/measurements.md, Reference run: 100 blows):
// - the per-blow energy audit, every term booked where it arises, closes to
//   1e-3 of the impact energy with the penetration through the plastic
//   re-landings, on the fixed mesh and remeshed as shipped (what remains is
//   the time discretisation, mostly of the contact's entries and exits at
//   each re-landing: measured at most 3.8e-4 W and 2.5e-4 W on 6ad4662; it
//   was 2.2e-3 W before each penalty spring took its own node's stable
//   step), and when the penetration ends at the first stop (measured at most
//   6.4e-4 W);
// - the far field holds: the bottom of the soil moves by less than a
//   hundredth of the blow's increment (far-field springs);
// - the damped settling gives the depth of the full dynamics within 1 % after
//   5 blows (issue 13's criterion; measured +0.16 %);
// - 1 and 2 MPI ranks give the same depths to 1e-8 relative (the ranks
//   differ only in the order of floating-point sums);
// - the files of the issue with their headers, and comparison.csv is the
//   FE depth over the closed-form depth of closed_form.csv;
// - comparison.csv also holds the closed-form curve from the FE settled depth
//   and the ratio of increments, and the plot shows that curve and the
//   closed form with the elastic quake (comparison.csv's last column);
// - depth_vs_impact.csv has the current (deformed) mesh's quality;
// - bad runs stop with one line naming the cause and keep the blows done.

#include "tests/support/penetrator_run_support.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <vector>

namespace
{
  namespace fs = std::filesystem;
  using penetrator::testing::read;
  using penetrator::testing::read_table;
  using penetrator::testing::RunResult;
  using penetrator::testing::Table;

  const std::string coarse_file =
      std::string(PENETRATOR_SOURCE_DIR) + "/parameter_files/coarse_five_blows.prm";
  const std::string two_ranks = std::string(MPIEXEC_EXECUTABLE) + " -np 2";

  // The coarse case on its fixed mesh, penetrating through the plastic re-landings.
  std::string fixed_mesh_coarse()
  {
    return read(coarse_file) + "\nsubsection Remeshing\nset Enable remeshing = false\nend\n"
                               "subsection Blow sequence\nset Penetration phase = plastic re-landings\nend\n";
  }

  class BlowSequenceRun : public penetrator::testing::PenetratorRun
  {
  protected:
    // The fixed-mesh coarse case with entries appended (a later `set` of an entry wins).
    std::string coarse_with(const std::string &subsection, const std::string &settings) const
    {
      return fixed_mesh_coarse() + "\nsubsection " + subsection + "\n" + settings + "\nend\n";
    }
  };

  TEST_F(BlowSequenceRun, OneAndTwoRanksGiveTheSameCurveAndTheAuditCloses)
  {
    const RunResult serial = run_file(fixed_mesh_coarse(), "serial");
    ASSERT_EQ(serial.exit_status, 0) << serial.standard_error;
    const RunResult parallel = run_file(fixed_mesh_coarse(), "parallel", two_ranks);
    ASSERT_EQ(parallel.exit_status, 0) << parallel.standard_error;

    const Table one = read_table(scratch / "serial" / "depth_vs_impact.csv");
    const Table two = read_table(scratch / "parallel" / "depth_vs_impact.csv");
    EXPECT_EQ(
        one.header.rfind("blow,depth_m,increment_m,peak_force_N,plastic_work_J,friction_work_J,absorbed_J,"
                         "energy_residual_J",
                         0),
        0u)
        << one.header;
    ASSERT_EQ(one.rows.size(), 6u);
    ASSERT_EQ(two.rows.size(), 6u);
    double previous_depth = 0.0;
    for (unsigned int blow = 0; blow < one.rows.size(); ++blow)
      {
        const auto &row = one.rows[blow];
        EXPECT_EQ(row.at("blow"), blow);
        EXPECT_NEAR(two.rows[blow].at("depth_m"), row.at("depth_m"), 1e-8 * row.at("depth_m")) << blow;
        if (blow == 0)
          {
            previous_depth = row.at("depth_m");
            continue;
          }
        // The audit, per blow.
        EXPECT_LE(std::abs(row.at("energy_residual_J")), 1e-3 * row.at("impact_energy_J")) << "blow " << blow;
        EXPECT_GT(row.at("viscous_work_J"), 0.0);
        // The damped settling takes out what the elastic re-landings leave (measured 0.8 to 2.4 % of W).
        EXPECT_GT(row.at("damping_work_J"), 0.004 * row.at("impact_energy_J"));
        EXPECT_LT(std::abs(row.at("bottom_drift_m")), 0.01 * row.at("increment_m")) << "blow " << blow;
        // The phases add up to the blow.
        EXPECT_EQ(row.at("penetration_steps") + row.at("settling_steps"), row.at("steps"));
        // The soil unloads elastically after the first stop: the penetrator rests above it.
        EXPECT_GE(row.at("first_stop_depth_m"), row.at("depth_m") - 1e-9) << "blow " << blow;
        // W less the kinetic energy of a penetrator 'at rest' whose velocity
        // the blow replaces: below the rest velocity 0.01 m/s, 1/2 M v^2 <
        // 2.1e-5 J, and the central-difference estimate 1/2 M v (v + dt a)
        // adds the rattling on the penalty springs, a few times that.
        EXPECT_NEAR(row.at("impact_energy_J"), 1.0, 1e-4);
        // The soil's strength stops the penetrator a little deeper each blow.
        EXPECT_GT(row.at("depth_m"), previous_depth);
        EXPECT_NEAR(row.at("increment_m"), row.at("depth_m") - previous_depth, 1e-12);
        EXPECT_GT(row.at("plastic_work_J"), 0.0);
        EXPECT_GT(row.at("friction_work_J"), 0.0);
        // At least the weight, and a blow's deceleration far more.
        EXPECT_GT(row.at("peak_force_N"), 0.42 * 9.81);
        previous_depth = row.at("depth_m");
      }

    const Table comparison = read_table(scratch / "serial" / "comparison.csv");
    const Table closed_form = read_table(scratch / "serial" / "closed_form.csv");
    EXPECT_EQ(comparison.header,
              "blow,fe_depth_m,closed_form_depth_m,ratio,closed_form_from_fe_start_depth_m,"
              "fe_increment_m,closed_form_increment_from_fe_start_m,increment_ratio,"
              "closed_form_with_quake_depth_m");
    ASSERT_EQ(comparison.rows.size(), 5u);
    // The closed-form curve from the FE settled depth (its values are checked
    // against the model in impact_outputs_test): it starts at blow 0 of the
    // FE run and its increments add up to its depths.
    const Table shifted = read_table(scratch / "serial" / "closed_form_from_fe_start.csv");
    EXPECT_EQ(shifted.header, "blow,depth_m,increment_m,stage");
    ASSERT_EQ(shifted.rows.size(), 6u);
    EXPECT_DOUBLE_EQ(shifted.rows[0].at("depth_m"), one.rows[0].at("depth_m"));
    double shifted_previous = one.rows[0].at("depth_m");
    for (const auto &row : comparison.rows)
      {
        const auto blow = static_cast<unsigned int>(row.at("blow"));
        EXPECT_DOUBLE_EQ(row.at("fe_depth_m"), one.rows[blow].at("depth_m"));
        EXPECT_DOUBLE_EQ(row.at("closed_form_depth_m"), closed_form.rows[blow].at("depth_m"));
        // The CSV holds 12 significant digits: a quotient of two such values is good to about 2e-12.
        EXPECT_NEAR(row.at("ratio"), row.at("fe_depth_m") / row.at("closed_form_depth_m"), 1e-11);
        EXPECT_DOUBLE_EQ(row.at("fe_increment_m"), one.rows[blow].at("increment_m"));
        EXPECT_DOUBLE_EQ(row.at("closed_form_from_fe_start_depth_m"), shifted.rows[blow].at("depth_m"));
        EXPECT_NEAR(row.at("closed_form_increment_from_fe_start_m"),
                    row.at("closed_form_from_fe_start_depth_m") - shifted_previous, 1e-11);
        EXPECT_GT(row.at("closed_form_increment_from_fe_start_m"), 0.0);
        EXPECT_NEAR(row.at("increment_ratio"),
                    row.at("fe_increment_m") / row.at("closed_form_increment_from_fe_start_m"),
                    1e-10 * std::abs(row.at("increment_ratio")));
        shifted_previous = row.at("closed_form_from_fe_start_depth_m");
        // The quake takes its share of every blow (its values: elastic_quake_test).
        EXPECT_LT(row.at("closed_form_with_quake_depth_m"), row.at("closed_form_depth_m"));
        EXPECT_GT(row.at("closed_form_with_quake_depth_m"), closed_form.rows[0].at("depth_m"));
      }
    // The current mesh's quality: the blows deform the mesh, so it changes
    // from blow to blow (the reference mesh's would not), and the aspect
    // ratio beside it.
    EXPECT_NE(one.header.find("min_scaled_jacobian,max_aspect_ratio"), std::string::npos) << one.header;
    EXPECT_NE(one.rows.back().at("min_scaled_jacobian"), one.rows.front().at("min_scaled_jacobian"));
    EXPECT_GE(one.rows.back().at("max_aspect_ratio"), 1.0);
    const std::string plot_script = read(scratch / "serial" / "depth_vs_impact.gp");
    EXPECT_NE(plot_script.find("started from the finite-element settled depth"), std::string::npos);
    // The quake-corrected closed form, drawn from comparison.csv's column 9
    // (closed_form_with_quake_depth_m, the header checked above).
    EXPECT_NE(plot_script.find("'comparison.csv' using 1:($9*1000)"), std::string::npos) << plot_script;
    EXPECT_NE(plot_script.find("title 'closed form with elastic quake'"), std::string::npos) << plot_script;

    // One ParaView frame per blow (blow 0 included), and the plot.
    const std::string pvd = read(scratch / "serial" / "solution.pvd");
    const std::regex data_set("<DataSet ");
    EXPECT_EQ(std::distance(std::sregex_iterator(pvd.begin(), pvd.end(), data_set), std::sregex_iterator()),
              6);
    EXPECT_EQ(read(scratch / "serial" / "depth_vs_impact.png").substr(1, 3), "PNG");
    // Progress on the terminal: blow k of N with the time left.
    EXPECT_TRUE(std::regex_search(serial.standard_output, std::regex(R"(blow 3 of 5: depth \d+\.\d+ mm)")))
        << serial.standard_output;
    EXPECT_NE(serial.standard_output.find("left"), std::string::npos);
  }

  // Issue 13's proof that the damped settling does not change the answer:
  // the same 5 blows in full dynamics (rebounds, re-landings, the waves left
  // to the absorbing boundaries) reach a depth within 1 % of the damped
  // settling's (measured: 34.45 mm against 34.50 mm, +0.16 %), in more steps.
  TEST_F(BlowSequenceRun, DampedSettlingGivesTheDepthOfTheFullDynamics)
  {
    const RunResult damped = run_file(fixed_mesh_coarse(), "damped");
    ASSERT_EQ(damped.exit_status, 0) << damped.standard_error;
    const RunResult full = run_file(coarse_with("Blow sequence", "set Settling = full dynamics"), "full");
    ASSERT_EQ(full.exit_status, 0) << full.standard_error;
    const Table fast = read_table(scratch / "damped" / "depth_vs_impact.csv");
    const Table slow = read_table(scratch / "full" / "depth_vs_impact.csv");
    ASSERT_EQ(fast.rows.size(), 6u);
    ASSERT_EQ(slow.rows.size(), 6u);
    const double fast_depth = fast.rows.back().at("depth_m"), full_depth = slow.rows.back().at("depth_m");
    std::printf("depth after 5 blows: damped settling %.4f mm, full dynamics %.4f mm (%+.2f %%)\n",
                fast_depth * 1e3, full_depth * 1e3, 100.0 * (fast_depth / full_depth - 1.0));
    EXPECT_NEAR(fast_depth, full_depth, 0.01 * full_depth);
    double fast_steps = 0.0, full_steps = 0.0;
    for (unsigned int blow = 1; blow < 6; ++blow)
      {
        fast_steps += fast.rows[blow].at("steps");
        full_steps += slow.rows[blow].at("steps");
        EXPECT_EQ(slow.rows[blow].at("damping_work_J"), 0.0);
        // Every re-landing adds the contact's entry and exit errors: measured up to 2.3e-3 W.
        EXPECT_LE(std::abs(slow.rows[blow].at("energy_residual_J")), 5e-3) << "blow " << blow;
      }
    EXPECT_LT(fast_steps, full_steps);
  }

  // Without re-landings in the penetration (it ends at the first stop) the
  // contact enters and leaves far less often, and the audit closes to 1e-3 W
  // (measured at most 6.4e-4 W over these 5 blows).
  TEST_F(BlowSequenceRun, AuditClosesToATenthOfAPercentWithoutReLandings)
  {
    const RunResult result =
        run_file(coarse_with("Blow sequence", "set Penetration phase = first stop"), "stop");
    ASSERT_EQ(result.exit_status, 0) << result.standard_error;
    const Table table = read_table(scratch / "stop" / "depth_vs_impact.csv");
    ASSERT_EQ(table.rows.size(), 6u);
    for (const auto &row : table.rows)
      {
        EXPECT_LE(std::abs(row.at("energy_residual_J")), 1e-3) << "blow " << row.at("blow");
        EXPECT_LE(row.at("stops"), 1.0) << "the penetration ends at the first stop";
      }
  }

  // The coarse case as shipped (remeshed), penetrating through the re-landings.
  TEST_F(BlowSequenceRun, AuditClosesToATenthOfAPercentWithReLandingsRemeshed)
  {
    const RunResult result = run_file(
        read(coarse_file) + "\nsubsection Blow sequence\nset Penetration phase = plastic re-landings\nend\n",
        "remeshed_relandings");
    ASSERT_EQ(result.exit_status, 0) << result.standard_error;
    const Table table = read_table(scratch / "remeshed_relandings" / "depth_vs_impact.csv");
    ASSERT_EQ(table.rows.size(), 6u);
    double stops = 0.0;
    for (const auto &row : table.rows)
      {
        EXPECT_LE(std::abs(row.at("energy_residual_J")), 1e-3) << "blow " << row.at("blow");
        stops += row.at("stops");
      }
    EXPECT_GT(stops, 6.0) << "the blows did not re-land";
  }

  TEST_F(BlowSequenceRun, ABlowThatDoesNotComeToRestStopsTheRunAndKeepsTheBlowsDone)
  {
    // In full dynamics the settling under the weight takes 0.18 s and the
    // first blow, rebounds included, 0.44 s: a limit of 0.3 s lets the one
    // through and stops the other.
    const RunResult result = run_file(
        coarse_with("Blow sequence", "  set Settling = full dynamics\n  set Maximum blow duration = 0.3"),
        "restless");
    EXPECT_NE(result.exit_status, 0);
    EXPECT_NE(result.standard_error.find("Blow sequence/Maximum blow duration"), std::string::npos)
        << result.standard_error;
    EXPECT_NE(result.standard_error.find("blow 1"), std::string::npos) << result.standard_error;
    EXPECT_EQ(std::count(result.standard_error.begin(), result.standard_error.end(), '\n'), 1)
        << result.standard_error;
    const Table kept = read_table(scratch / "restless" / "depth_vs_impact.csv");
    ASSERT_EQ(kept.rows.size(), 1u);
    EXPECT_EQ(kept.rows[0].at("blow"), 0.0);
    EXPECT_NE(read(scratch / "restless" / "run.log").find("has not come to rest"), std::string::npos);
  }

  TEST_F(BlowSequenceRun, APenaltyThatMakesTheStepUnstableIsRefused)
  {
    const RunResult result = run_file(coarse_with("Contact", "  set Penalty factor = 5"), "penalty");
    EXPECT_NE(result.exit_status, 0);
    EXPECT_NE(result.standard_error.find("Contact/Penalty factor"), std::string::npos)
        << result.standard_error;
    EXPECT_FALSE(fs::exists(scratch / "penalty")) << "refused before any output";
  }
} // namespace
