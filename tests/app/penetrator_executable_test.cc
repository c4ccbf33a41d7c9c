// The penetrator executable as a user runs it: bad input is refused with one
// line naming the entry, its value and the allowed range, and leaves no
// output; good input writes the documented files.

#include "tests/support/penetrator_run_support.h"

#include <cmath>
#include <regex>
#include <vector>

namespace fs = std::filesystem;

namespace
{
  const std::string reference_file =
      std::string(PENETRATOR_SOURCE_DIR) + "/parameter_files/reference_psi2.prm";
  const std::string sweep_file = std::string(PENETRATOR_SOURCE_DIR) + "/parameter_files/sweep_psi.prm";
  const std::string coarse_file =
      std::string(PENETRATOR_SOURCE_DIR) + "/parameter_files/coarse_five_blows.prm";

  using penetrator::testing::read;
  using penetrator::testing::RunResult;
  using penetrator::testing::write;

  // These tests are about the closed-form model and the parameter file; the
  // finite-element runs have their own test (blow_sequence_run_test).
  std::string closed_form_only(const std::string &content)
  {
    return content + "\nsubsection Blow sequence\n  set Run finite-element model = false\nend\n";
  }

  class PenetratorExecutable : public penetrator::testing::PenetratorRun
  {
  protected:
    // The reference file with one entry of one subsection replaced.
    std::string reference_with(const std::string &subsection, const std::string &entry,
                               const std::string &value) const
    {
      std::istringstream input(read(reference_file));
      std::ostringstream output;
      std::string line, current;
      bool replaced = false;
      while (std::getline(input, line))
        {
          std::smatch match;
          if (std::regex_match(line, match, std::regex(R"(\s*subsection\s+(.*\S)\s*)")))
            current = match[1];
          if (current == subsection &&
              std::regex_match(line, std::regex(R"(\s*set\s+)" + entry + R"(\s*=.*)")))
            {
              line = "  set " + entry + " = " + value;
              replaced = true;
            }
          output << line << '\n';
        }
      EXPECT_TRUE(replaced) << subsection << "/" << entry << " is not in the reference file";
      return closed_form_only(output.str());
    }
  };

  struct BadInput
  {
    std::string name;
    std::string subsection, entry, value;
    std::vector<std::string> expected_in_message;
  };

  const std::vector<BadInput> bad_inputs = {
      {"psi_below_half",
       "Penetrator",
       "Caliber radius head",
       "0.4",
       {"Penetrator/Caliber radius head", "0.4", "[0.5, inf)"}},
      {"zero_radius", "Penetrator", "Shell radius", "0", {"Penetrator/Shell radius", "= 0 m", "(0, inf) m"}},
      {"negative_radius",
       "Penetrator",
       "Shell radius",
       "-0.01",
       {"Penetrator/Shell radius", "-0.01", "(0, inf)"}},
      {"shell_shorter_than_nose", "Penetrator", "Total length", "0.04", {"Penetrator/Total length", "0.04"}},
      {"zero_friction_angle",
       "Soil",
       "Friction angle",
       "0",
       {"Soil/Friction angle", "= 0 deg", "(0, 90) deg"}},
      {"right_friction_angle", "Soil", "Friction angle", "90", {"Soil/Friction angle", "90", "(0, 90) deg"}},
      {"obtuse_friction_angle",
       "Soil",
       "Friction angle",
       "120",
       {"Soil/Friction angle", "120", "(0, 90) deg"}},
      {"negative_cohesion", "Soil", "Cohesion", "-5", {"Soil/Cohesion", "-5 Pa", "[0, inf) Pa"}},
      {"dilatancy_above_friction",
       "Soil",
       "Dilatancy angle",
       "50",
       {"Soil/Dilatancy angle", "50", "[0, 45] deg"}},
      {"minimum_density_above_density",
       "Soil",
       "Minimum density",
       "2000",
       {"Soil/Minimum density", "2000 kg/m^3", "[0, 1800) kg/m^3"}},
      {"critical_state_above_peak",
       "Soil",
       "Critical state friction angle",
       "50",
       {"Soil/Critical state friction angle", "50 deg", "0 or (0, 45] deg"}},
      {"incompressible", "Soil", "Poisson's ratio", "0.5", {"Soil/Poisson's ratio", "0.5", "(-1, 0.5)"}},
      {"zero_stiffness", "Soil", "Young's modulus", "0", {"Soil/Young's modulus", "(0, inf) Pa"}},
      {"cut_off_above_apex",
       "Soil",
       "Tension cut-off",
       "1e5",
       {"Soil/Tension cut-off", "100000 Pa", "[0, 8000] Pa"}},
      {"zero_impact_energy",
       "Impacts",
       "Impact energy",
       "0",
       {"Impacts/Impact energy", "= 0 J", "(0, inf) J"}},
      {"negative_impact_energy",
       "Impacts",
       "Impact energy",
       "-1",
       {"Impacts/Impact energy", "-1 J", "(0, inf) J"}},
      {"malformed_number", "Penetrator", "Mass", "0.4.2", {"Mass", "0.4.2", "Double"}},
      {"word_for_number", "Soil", "Cohesion", "eight", {"Cohesion", "eight", "Double"}},
      {"not_a_number", "Soil", "Density", "nan", {"Density", "nan", "Double"}},
  };

  class BadEntry : public PenetratorExecutable, public ::testing::WithParamInterface<BadInput>
  {
  };

  void expect_refused(const RunResult &result, const std::vector<std::string> &expected,
                      const fs::path &output)
  {
    EXPECT_NE(result.exit_status, 0);
    // One line: the message, then nothing.
    EXPECT_EQ(std::count(result.standard_error.begin(), result.standard_error.end(), '\n'), 1)
        << result.standard_error;
    EXPECT_EQ(result.standard_error.rfind("penetrator: error: ", 0), 0u) << result.standard_error;
    for (const auto &text : expected)
      EXPECT_NE(result.standard_error.find(text), std::string::npos)
          << "'" << text << "' missing from: " << result.standard_error;
    EXPECT_FALSE(fs::exists(output)) << "output written despite the error";
  }
} // namespace

TEST_P(BadEntry, IsRefusedWithOneLineAndNoOutput)
{
  const auto &bad = GetParam();
  write(scratch / "bad.prm", reference_with(bad.subsection, bad.entry, bad.value));
  const RunResult result =
      run("--output-directory '" + (scratch / "out").string() + "' '" + (scratch / "bad.prm").string() + "'");
  expect_refused(result, bad.expected_in_message, scratch / "out");
}

INSTANTIATE_TEST_SUITE_P(Entries, BadEntry, ::testing::ValuesIn(bad_inputs),
                         [](const auto &info) { return info.param.name; });

TEST_F(PenetratorExecutable, RefusesAnUnknownEntry)
{
  write(scratch / "bad.prm", "subsection Penetrator\n  set Mas = 0.42\nend\n");
  expect_refused(
      run("--output-directory '" + (scratch / "out").string() + "' '" + (scratch / "bad.prm").string() + "'"),
      {"Mas", "No entry with name"}, scratch / "out");
}

TEST_F(PenetratorExecutable, RefusesAnUnknownSubsection)
{
  write(scratch / "bad.prm", "subsection Penetrater\n  set Mass = 0.42\nend\n");
  expect_refused(
      run("--output-directory '" + (scratch / "out").string() + "' '" + (scratch / "bad.prm").string() + "'"),
      {"Penetrater", "no such subsection"}, scratch / "out");
}

TEST_F(PenetratorExecutable, RefusesAMissingParameterFile)
{
  expect_refused(run("--output-directory '" + (scratch / "out").string() + "' '" +
                     (scratch / "missing.prm").string() + "'"),
                 {"cannot read the parameter file", "missing.prm", "No such file"}, scratch / "out");
}

TEST_F(PenetratorExecutable, RefusesAnUnreadableParameterFile)
{
  // A directory in place of the file: unreadable even for root, who ignores
  // permission bits.
  fs::create_directories(scratch / "directory.prm");
  expect_refused(run("--output-directory '" + (scratch / "out").string() + "' '" +
                     (scratch / "directory.prm").string() + "'"),
                 {"cannot read the parameter file", "directory.prm"}, scratch / "out");
}

TEST_F(PenetratorExecutable, RefusesAnOutputDirectoryThatCannotBeCreated)
{
  write(scratch / "plain_file", "");
  const fs::path impossible = scratch / "plain_file" / "out";
  expect_refused(run("--output-directory '" + impossible.string() + "' '" + reference_file + "'"),
                 {"Output/Output directory", impossible.string(), "cannot be created"}, impossible);
}

TEST_F(PenetratorExecutable, RefusesASweepValueOutOfRangeBeforeWritingAnything)
{
  std::string content = read(sweep_file);
  content = std::regex_replace(content, std::regex("Values    = .*"), "Values    = 1, 2, 0.3");
  write(scratch / "sweep.prm", content);
  expect_refused(run("--output-directory '" + (scratch / "out").string() + "' '" +
                     (scratch / "sweep.prm").string() + "'"),
                 {"Penetrator/Caliber radius head", "0.3", "[0.5, inf)"}, scratch / "out");
}

TEST_F(PenetratorExecutable, RefusesASweepOfAnUnknownEntry)
{
  std::string content = read(sweep_file);
  content = std::regex_replace(content, std::regex("Parameter = .*"), "Parameter = Penetrator/Colour");
  write(scratch / "sweep.prm", content);
  expect_refused(run("--output-directory '" + (scratch / "out").string() + "' '" +
                     (scratch / "sweep.prm").string() + "'"),
                 {"Parameter sweep/Parameter", "Penetrator/Colour"}, scratch / "out");
}

TEST_F(PenetratorExecutable, RefusesAnUnknownOption)
{
  const RunResult result = run("--frobnicate '" + reference_file + "'");
  EXPECT_NE(result.exit_status, 0);
  EXPECT_NE(result.standard_error.find("unknown option '--frobnicate'"), std::string::npos);
  EXPECT_NE(result.standard_error.find("usage: penetrator"), std::string::npos);
}

TEST_F(PenetratorExecutable, ReferenceRunWritesTheDocumentedFiles)
{
  const fs::path out = scratch / "reference";
  write(scratch / "reference.prm", closed_form_only(read(reference_file)));
  const RunResult result =
      run("--output-directory '" + out.string() + "' '" + (scratch / "reference.prm").string() + "'");
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_EQ(result.standard_error, "");

  for (const char *file :
       {"closed_form.csv", "resistance.csv", "run.log", "depth_vs_impact.png", "depth_vs_impact.gp"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  for (const auto &entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();

  // closed_form.csv: the header of the issue, blows 0..100, depths rising.
  std::istringstream csv(read(out / "closed_form.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "blow,depth_m,increment_m,stage");
  std::vector<double> depths;
  while (std::getline(csv, line))
    {
      std::istringstream row(line);
      std::string blow, depth;
      std::getline(row, blow, ',');
      std::getline(row, depth, ',');
      EXPECT_EQ(std::stoul(blow), depths.size());
      depths.push_back(std::stod(depth));
    }
  ASSERT_EQ(depths.size(), 101u);
  // docs/design.md: the reference set gives about 160 mm after 100 blows.
  EXPECT_NEAR(depths.back(), 0.160, 0.010);

  // The terminal and run.log report the depth and the impacts to 1 m, with units.
  for (const std::string &text : {result.standard_output, read(out / "run.log")})
    {
      EXPECT_TRUE(std::regex_search(text, std::regex(R"(depth after 100 impacts of 1 J\s*= 15\d\.\d+ mm)")))
          << text;
      EXPECT_TRUE(std::regex_search(text, std::regex(R"(impacts to reach the target depth 1 m = \d+)")))
          << text;
    }
  // run.log starts with the parameters actually used.
  EXPECT_NE(read(out / "run.log").find("set Caliber radius head"), std::string::npos);

  // PNG signature: the plot is a real image.
  EXPECT_EQ(read(out / "depth_vs_impact.png").substr(1, 3), "PNG");
}

TEST_F(PenetratorExecutable, PrintedDefaultsAreACompleteDocumentedParameterFile)
{
  const RunResult printed = run("--print-parameters");
  ASSERT_EQ(printed.exit_status, 0);
  // Every entry is preceded by its documentation, and every real-valued
  // entry's documentation names its unit and range.
  std::istringstream lines(printed.standard_output);
  std::string line, documentation;
  unsigned int entries = 0;
  while (std::getline(lines, line))
    {
      if (std::regex_match(line, std::regex(R"(\s*#.*)")))
        documentation += line;
      else if (std::regex_match(line, std::regex(R"(\s*set .*)")))
        {
          ++entries;
          EXPECT_FALSE(documentation.empty()) << "undocumented: " << line;
          documentation.clear();
        }
      else if (line.find_first_not_of(' ') == std::string::npos)
        continue;
      else
        documentation.clear();
    }
  // The fifteen subsections' 85 entries (update when entries are added).
  EXPECT_EQ(entries, 85u);
  for (const char *subsection :
       {"Penetrator", "Soil", "Environment", "Impacts", "Closed-form model", "Output", "Parameter sweep",
        "Soil domain", "Mesh", "Time stepping", "Boundary conditions", "Contact", "Blow sequence",
        "Resistance curve", "Remeshing"})
    EXPECT_NE(printed.standard_output.find(std::string("subsection ") + subsection), std::string::npos)
        << subsection;

  // The defaults are the reference case: running them gives the same curve.
  write(scratch / "defaults.prm", closed_form_only(printed.standard_output));
  ASSERT_EQ(run("--output-directory '" + (scratch / "defaults").string() + "' '" +
                (scratch / "defaults.prm").string() + "'")
                .exit_status,
            0);
  write(scratch / "reference.prm", closed_form_only(read(reference_file)));
  ASSERT_EQ(run("--output-directory '" + (scratch / "reference").string() + "' '" +
                (scratch / "reference.prm").string() + "'")
                .exit_status,
            0);
  EXPECT_EQ(read(scratch / "defaults" / "closed_form.csv"), read(scratch / "reference" / "closed_form.csv"));
}

TEST_F(PenetratorExecutable, SweepRowsEqualSeparateRuns)
{
  // Oracle: one ordinary run per value with the swept entry set in the
  // parameter file; the sweep must reproduce each run's last depth.
  const fs::path out = scratch / "sweep";
  ASSERT_EQ(run("--output-directory '" + out.string() + "' '" + sweep_file + "'").exit_status, 0);
  std::istringstream csv(read(out / "sweep.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "parameter,value,depth_after_impacts_m,impacts_to_target_depth");
  std::vector<std::string> values;
  double previous_depth = 0;
  while (std::getline(csv, line))
    {
      std::istringstream row(line);
      std::string parameter, value, depth;
      std::getline(row, parameter, ',');
      std::getline(row, value, ',');
      std::getline(row, depth, ',');
      EXPECT_EQ(parameter, "\"Penetrator/Caliber radius head\"");
      values.push_back(value);

      write(scratch / "single.prm", reference_with("Penetrator", "Caliber radius head", value));
      const fs::path single = scratch / ("single_" + value);
      ASSERT_EQ(
          run("--output-directory '" + single.string() + "' '" + (scratch / "single.prm").string() + "'")
              .exit_status,
          0);
      const std::string curve = read(single / "closed_form.csv");
      const std::string last_row = curve.substr(curve.rfind('\n', curve.size() - 2) + 1);
      const double single_depth = std::stod(last_row.substr(last_row.find(',') + 1));
      EXPECT_NEAR(std::stod(depth), single_depth, 1e-11) << "psi = " << value;
      // A more slender nose goes deeper (the study's trend).
      EXPECT_GT(std::stod(depth), previous_depth);
      previous_depth = std::stod(depth);
    }
  EXPECT_EQ(values, (std::vector<std::string>{"0.75", "1", "1.5", "2", "3", "4"}));
}

// What the finite-element model can start from is checked with the other
// entries, before any mesh is built or anything is written: these runs keep
// the finite-element model on (the coarse case), and a later `set` of an
// entry wins.
namespace
{
  std::string coarse_with(const std::string &subsection, const std::string &settings)
  {
    return read(coarse_file) + "\nsubsection " + subsection + "\n" + settings + "\nend\n";
  }
} // namespace

TEST_F(PenetratorExecutable, RefusesAnEmbedmentBeyondWhatTheGuideRodHides)
{
  // Oracle: the nose profile r(beta) = S (1 - sin beta), z(beta) = S cos beta
  // (S = 2 psi R = 0.07 m) reaches the rod's radius r0 = 0.002 m at
  // z = sqrt(2 S r0 - r0^2) = sqrt(2.76e-4) m = 16.6132 mm (printed to 6 digits).
  write(scratch / "deep.prm", coarse_with("Impacts", "  set Initial embedment = 0.03"));
  expect_refused(run("--output-directory '" + (scratch / "out").string() + "' '" +
                     (scratch / "deep.prm").string() + "'"),
                 {"Impacts/Initial embedment", "= 0.03 m", "[0, 0.0166132] m", "inside the penetrator"},
                 scratch / "out");
  // Just inside the bound the run gets past the parameters (and is stopped by a
  // blow duration no settling fits in, to keep the test short).
  write(scratch / "shallow.prm",
        coarse_with("Impacts", "  set Initial embedment = 0.0166\n  set Number of impacts = 0") +
            "\nsubsection Blow sequence\n  set Maximum blow duration = 1e-4\nend\n");
  const RunResult shallow = run("--output-directory '" + (scratch / "shallow").string() + "' '" +
                                (scratch / "shallow.prm").string() + "'");
  EXPECT_EQ(shallow.standard_error.find("Impacts/Initial embedment"), std::string::npos)
      << shallow.standard_error;
  EXPECT_NE(shallow.standard_error.find("Blow sequence/Maximum blow duration"), std::string::npos)
      << shallow.standard_error;
}

TEST_F(PenetratorExecutable, RefusesAFiniteElementRunWithoutGuideRod)
{
  write(scratch / "rodless.prm", coarse_with("Soil domain", "  set Guide-rod radius = 0"));
  expect_refused(run("--output-directory '" + (scratch / "out").string() + "' '" +
                     (scratch / "rodless.prm").string() + "'"),
                 {"Soil domain/Guide-rod radius", "= 0 m", "(0, 0.0175) m", "singular"}, scratch / "out");
  // The closed-form model alone has no rod and runs.
  write(scratch / "closed_form.prm",
        closed_form_only(coarse_with("Soil domain", "  set Guide-rod radius = 0")));
  EXPECT_EQ(run("--output-directory '" + (scratch / "closed_form").string() + "' '" +
                (scratch / "closed_form.prm").string() + "'")
                .exit_status,
            0);
}

TEST_F(PenetratorExecutable, WarnsOfTheTimeStepOfANearlyIncompressibleSoil)
{
  // Oracle for the step: the engine's own stable step of the coarse mesh,
  // which the warning reports with the P-wave speed sqrt(M / rho), M =
  // E (1 - nu) / ((1 + nu) (1 - 2 nu)) = 20e6 * 0.52 / (1.48 * 0.04) Pa
  // = 1.757e8 Pa and rho = 1800 kg/m^3: 312.4 m/s. Only the settling is
  // run, and a blow duration no settling fits in stops it at once.
  write(scratch / "stiff.prm", coarse_with("Soil", "  set Poisson's ratio = 0.48") +
                                   "\nsubsection Impacts\n  set Number of impacts = 0\nend\n"
                                   "subsection Blow sequence\n  set Maximum blow duration = 1e-4\nend\n");
  const RunResult result = run("--output-directory '" + (scratch / "out").string() + "' '" +
                               (scratch / "stiff.prm").string() + "'");
  EXPECT_NE(result.exit_status, 0);
  const std::regex warning(
      R"(warning: Soil/Poisson's ratio = 0\.48 is above 0\.45 \(allowed \(-1, 0\.5\)\).*P-wave speed sqrt\(M / rho\) = 312\.4 m/s.*stable time step .* = \d(\.\d+)?e-0\d s)");
  EXPECT_TRUE(std::regex_search(result.standard_output, warning)) << result.standard_output;
  EXPECT_TRUE(std::regex_search(read(scratch / "out" / "run.log"), warning))
      << read(scratch / "out" / "run.log");

  // nu = 0.3 (the coarse case) warns of nothing.
  write(scratch / "usual.prm",
        read(scratch / "stiff.prm") + "\nsubsection Soil\n  set Poisson's ratio = 0.3\nend\n");
  const RunResult usual = run("--output-directory '" + (scratch / "usual").string() + "' '" +
                              (scratch / "usual.prm").string() + "'");
  EXPECT_EQ(usual.standard_output.find("warning"), std::string::npos) << usual.standard_output;
}

TEST_F(PenetratorExecutable, RefusesTheStaticRestWithTheKinematicContact)
{
  write(scratch / "bad.prm", read(reference_file) +
                                 "\nsubsection Contact\n  set Method = kinematic\nend\n"
                                 "subsection Blow sequence\n  set Rest = static solve\nend\n");
  expect_refused(
      run("--output-directory '" + (scratch / "out").string() + "' '" + (scratch / "bad.prm").string() + "'"),
      {"Blow sequence/Rest = static solve", "Contact/Method = penalty"}, scratch / "out");
}

TEST_F(PenetratorExecutable, RefusesAStaticRestOutOfRange)
{
  // Entries the reference file does not set, appended to it.
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"set Rest solve tolerance = 2", {"Blow sequence/Rest solve tolerance", "2", "(0, 1)"}},
      {"set Rest solve start = 1.5", {"Blow sequence/Rest solve start", "1.5", "[0, 1]"}}};
  for (const auto &[entry, expected] : cases)
    {
      SCOPED_TRACE(entry);
      write(scratch / "bad.prm", read(reference_file) + "\nsubsection Blow sequence\n  " + entry + "\nend\n");
      expect_refused(run("--output-directory '" + (scratch / "out").string() + "' '" +
                         (scratch / "bad.prm").string() + "'"),
                     expected, scratch / "out");
    }
}
