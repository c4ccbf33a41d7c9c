"""The variant study's machinery on the coarse case: the guide-rod study, 2 blows.

What it checks, and the oracle of each:
- each variant ran with its own entry: its run.log records the guide-rod
  radius the study names (1, 2, 3 mm), and the rod hides a different length
  of the nose in each (sqrt(2 S r0 - r0^2), written in the run log);
- guide-rod.csv holds every variant's depth after blows 1 and 2 as its own
  depth_vs_impact.csv has it, its difference from the first variant as
  D / D_first - 1, and the rod's work summed over the blows, to the table's
  9 and 6 significant digits.
"""

import csv
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import unittest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
STUDY = SOURCE / "scripts" / "studies" / "variant_study.py"
WORK = pathlib.Path(os.environ.get("STUDY_TEST_DIRECTORY", "/tmp/variant_study_test"))
VARIANTS = {"rod_radius_2_mm": 0.002, "rod_radius_1_mm": 0.001, "rod_radius_3_mm": 0.003}
NOSE_SAGITTA = 2 * 2 * 0.0175  # S = 2 psi R of the coarse file's nose, m


def rows_of(path):
    with open(path, newline="") as table:
        return list(csv.DictReader(table))


class VariantStudyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        cls.result = subprocess.run(
            [sys.executable, str(STUDY), "--study", "guide-rod", "--blows", "2", "--report-blows", "1,2",
             "--ranks", "1", "--set", "Blow sequence/Rest=static solve",
             str(SOURCE / "parameter_files" / "coarse_five_blows.prm"), str(WORK)],
            capture_output=True, text=True)

    def test_study_finishes(self):
        self.assertEqual(self.result.returncode, 0, self.result.stdout + self.result.stderr)

    def test_every_variant_runs_with_its_rod(self):
        for name, radius in VARIANTS.items():
            log = (WORK / name / "run.log").read_text()
            recorded = re.search(r"set Guide-rod radius\s*=\s*(\S+)", log)
            self.assertIsNotNone(recorded, name)
            self.assertAlmostEqual(float(recorded.group(1)), radius, delta=1e-12)
            hidden = re.search(r"hides the lowest (\S+) mm of the nose", log)
            self.assertIsNotNone(hidden, name)
            # 6 significant digits written: 1e-4 mm.
            self.assertAlmostEqual(float(hidden.group(1)), 1e3 * math.sqrt(2 * NOSE_SAGITTA * radius - radius**2),
                                   delta=1e-4)

    def test_table_holds_the_variants_figures(self):
        table = {row["variant"]: row for row in rows_of(WORK / "guide-rod.csv")}
        self.assertEqual(sorted(table), sorted(name.replace("_", " ") for name in VARIANTS))
        first = {int(row["blow"]): row for row in rows_of(WORK / "rod_radius_2_mm" / "depth_vs_impact.csv")}
        for name in VARIANTS:
            row = table[name.replace("_", " ")]
            own = {int(r["blow"]): r for r in rows_of(WORK / name / "depth_vs_impact.csv")}
            for blow in (1, 2):
                depth = float(own[blow]["depth_m"])
                self.assertAlmostEqual(float(row["depth_after_%d_m" % blow]), depth, delta=1e-8 * depth)
                change = depth / float(first[blow]["depth_m"]) - 1
                self.assertAlmostEqual(float(row["difference_after_%d" % blow]), change,
                                       delta=1e-5 * abs(change) + 1e-12)
            rod_work = sum(float(own[blow]["rod_work_J"]) for blow in (1, 2))
            self.assertAlmostEqual(float(row["rod_work_J"]), rod_work, delta=1e-5 * abs(rod_work) + 1e-12)


if __name__ == "__main__":
    unittest.main()
