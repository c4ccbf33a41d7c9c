"""The mesh convergence study's machinery on the coarse case, 3 blows.

What it checks, and the oracle of each:
- every level ran with its own mesh: each level's run.log records the
  near-axis, far-away and surface sizes scaled from the coarse file's, and
  the soil cells grow by more than 2.5 between levels of ratio 2 (a 2D mesh
  has about 4 times the cells; a study whose changes did not reach the runs
  would give the same count three times);
- mesh_convergence.csv holds, for blows 1 and 3, the levels' depths as their
  depth_vs_impact.csv has them, and the order, extrapolation and GCI that
  the closed formulas for a constant ratio r = 2 give (computed here
  independently of scripts/studies/grid_convergence.py), to 1e-6 relative
  (the CSV's 6-9 significant digits);
- a planted swap of two levels' run directories is refused, naming the
  level, instead of being extrapolated.

The physics of 8 mm cells is not converged and not asserted: this test keeps
the study runnable; the study itself is the ctest of label study.
"""

import csv
import math
import os
import pathlib
import shutil
import subprocess
import sys
import unittest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
STUDY = SOURCE / "scripts" / "studies" / "mesh_convergence_study.py"
WORK = pathlib.Path(os.environ.get("STUDY_TEST_DIRECTORY", "/tmp/mesh_convergence_study_test"))
LEVELS = {"h_2mm": 0.002, "h_4mm": 0.004, "h_8mm": 0.008}
# The coarse file's own sizes at its 4 mm near the axis.
FAR_AWAY_PER_NEAR_AXIS = 0.03 / 0.004
SURFACE_PER_NEAR_AXIS = 0.002 / 0.004


def run_study(directory):
    return subprocess.run(
        [sys.executable, str(STUDY), "--levels", "0.008,0.004,0.002", "--blows", "3", "--report-blows", "1,3",
         "--ranks", "1", "--set", "Blow sequence/Rest=static solve",
         str(SOURCE / "parameter_files" / "coarse_five_blows.prm"), str(directory)],
        capture_output=True, text=True)


def recorded_entries(run_log):
    entries, subsection = {}, None
    for line in run_log.read_text().splitlines():
        if line.startswith("# Results"):
            break
        words = line.strip()
        if words.startswith("subsection "):
            subsection = words[len("subsection "):]
        elif words.startswith("set ") and subsection == "Mesh":
            name, value = words[4:].split("=", 1)
            entries[name.strip()] = float(value)
    return entries


def depth_after(directory, blow):
    with open(directory / "depth_vs_impact.csv", newline="") as table:
        for row in csv.DictReader(table):
            if int(row["blow"]) == blow:
                return float(row["depth_m"])
    raise AssertionError("%s has no blow %d" % (directory, blow))


class MeshConvergenceStudyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        cls.first = run_study(WORK)

    def test_study_finishes(self):
        self.assertEqual(self.first.returncode, 0, self.first.stdout + self.first.stderr)

    def test_every_level_runs_on_its_own_mesh(self):
        cells = []
        for name, size in LEVELS.items():
            recorded = recorded_entries(WORK / name / "run.log")
            self.assertAlmostEqual(recorded["Size near the axis"], size, delta=1e-9)
            self.assertAlmostEqual(recorded["Size far away"], FAR_AWAY_PER_NEAR_AXIS * size, delta=1e-9)
            self.assertAlmostEqual(recorded["Penetrator surface mesh size"], SURFACE_PER_NEAR_AXIS * size,
                                   delta=1e-9)
            log = (WORK / name / "run.log").read_text()
            cells.append(int(log.split(" soil cells")[0].rsplit(",", 1)[-1]))
        self.assertGreater(cells[0], 2.5 * cells[1])  # 2 mm against 4 mm
        self.assertGreater(cells[1], 2.5 * cells[2])  # 4 mm against 8 mm

    def test_table_holds_the_levels_depths_and_the_closed_formulas(self):
        with open(WORK / "mesh_convergence.csv", newline="") as table:
            rows = {int(row["blow"]): row for row in csv.DictReader(table)}
        self.assertEqual(sorted(rows), [1, 3])
        for blow, row in rows.items():
            depths = [depth_after(WORK / name, blow) for name in ("h_2mm", "h_4mm", "h_8mm")]
            for k, depth in enumerate(depths):
                self.assertAlmostEqual(float(row["depth_h%d_m" % (k + 1)]), depth, delta=1e-8 * depth)
            eps21, eps32 = depths[1] - depths[0], depths[2] - depths[1]
            if eps32 / eps21 > 1:
                order = math.log(eps32 / eps21) / math.log(2)
                extrapolated = depths[0] + (depths[0] - depths[1]) / (2**order - 1)
                gci = 1.25 * abs(eps21 / depths[0]) / (2**order - 1)
                self.assertEqual(row["behaviour"], "monotonic")
                self.assertAlmostEqual(float(row["observed_order"]), order, delta=1e-5 * abs(order))
                self.assertAlmostEqual(float(row["extrapolated_depth_m"]), extrapolated,
                                       delta=1e-6 * abs(extrapolated))
                self.assertAlmostEqual(float(row["gci_fine"]), gci, delta=1e-5 * gci)
            elif eps32 / eps21 > 0:
                self.assertEqual(row["behaviour"], "divergent")
                self.assertEqual(row["extrapolated_depth_m"], "nan")
            else:
                spread = (max(depths) - min(depths)) / 2
                self.assertEqual(row["behaviour"], "oscillatory")
                self.assertAlmostEqual(float(row["gci_fine"]), spread / depths[0], delta=1e-5)

    def test_swapped_level_is_refused(self):
        planted = WORK.with_name(WORK.name + "_swapped")
        shutil.rmtree(planted, ignore_errors=True)
        shutil.copytree(WORK, planted)
        (planted / "h_2mm").rename(planted / "swap")
        (planted / "h_4mm").rename(planted / "h_2mm")
        (planted / "swap").rename(planted / "h_4mm")
        second = run_study(planted)
        self.assertEqual(second.returncode, 2, second.stdout + second.stderr)
        self.assertIn("h_2mm ran with Mesh/Size near the axis = 0.004", second.stderr)
        self.assertNotIn("/scripts/run.sh", second.stdout)  # finished runs are read, not run again


if __name__ == "__main__":
    unittest.main()
