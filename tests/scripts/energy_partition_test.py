"""The energy-partition table on the coarse case's golden curve.

Oracles:
- the FE quake is first_stop_depth_m - depth_m of the same row, Sneddon's
  quake is C F with C = (1 - nu^2) / (2 E R) = 0.91 / (2 20e6 0.0175)
  = 1.3e-6 m/N for the coarse file's soil and shell, to 1e-8 relative
  (the table writes 9 significant digits);
- the FE's share of the input spent on failure and its resistance over
  the set are (plastic + friction) / (W + gravity's work) and
  (plastic + friction) / set of the same row;
- the closed form's R(D) is read by linear interpolation: given a
  resistance.csv with R = k D exactly, R(D) times the set is k D s;
- a planted error (0.01 J more plastic work in blow 3 than the audit holds)
  is refused, naming the blow and the amount: the check that the table
  accounts for every blow's input is a check.
"""

import csv
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = SOURCE / "scripts" / "studies" / "energy_partition.py"
GOLDEN = SOURCE / "tests" / "impact" / "golden" / "coarse_five_blows" / "depth_vs_impact.csv"
PARAMETERS = SOURCE / "parameter_files" / "coarse_five_blows.prm"
SNEDDON_COMPLIANCE = (1 - 0.3**2) / (2 * 20e6 * 0.0175)  # m/N
RESISTANCE_SLOPE = 1.0e4  # N/m, the planted linear closed form


def make_run_directory(directory, plastic_work_change_in_blow_3=0.0):
    with open(GOLDEN, newline="") as source:
        rows = list(csv.DictReader(source))
    for row in rows:
        if row["blow"] == "3":
            row["plastic_work_J"] = repr(float(row["plastic_work_J"]) + plastic_work_change_in_blow_3)
    with open(directory / "depth_vs_impact.csv", "w", newline="") as target:
        writer = csv.DictWriter(target, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    with open(directory / "resistance.csv", "w") as resistance:
        resistance.write("depth_m,nose_resistance_N,shell_resistance_N,total_resistance_N\n")
        for k in range(0, 101):
            depth = 0.001 * k
            resistance.write("%r,0,0,%r\n" % (depth, RESISTANCE_SLOPE * depth))
    return rows


def run_script(directory):
    return subprocess.run([sys.executable, str(SCRIPT), "--blows", "1,3,5", "--parameters", str(PARAMETERS),
                           str(directory)], capture_output=True, text=True)


class EnergyPartitionTest(unittest.TestCase):
    def setUp(self):
        self.directory = pathlib.Path(tempfile.mkdtemp(prefix="energy_partition_test_"))

    def tearDown(self):
        shutil.rmtree(self.directory, ignore_errors=True)

    def test_quake_and_closed_form_columns(self):
        rows = {int(row["blow"]): row for row in make_run_directory(self.directory)}
        result = run_script(self.directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(self.directory / "energy_partition.csv", newline="") as table:
            written = {int(row["blow"]): row for row in csv.DictReader(table)}
        self.assertEqual(sorted(written), [1, 3, 5])
        for blow, row in written.items():
            source = rows[blow]
            depth, peak = float(source["depth_m"]), float(source["peak_force_N"])
            quake = float(source["first_stop_depth_m"]) - depth
            self.assertAlmostEqual(float(row["fe_quake_m"]), quake, delta=1e-8 * abs(quake) + 1e-15)
            self.assertAlmostEqual(float(row["sneddon_quake_m"]), SNEDDON_COMPLIANCE * peak,
                                   delta=1e-8 * SNEDDON_COMPLIANCE * peak)
            failure = float(source["plastic_work_J"]) + float(source["friction_work_J"])
            share = failure / (float(source["impact_energy_J"]) + float(source["gravity_work_J"]))
            self.assertAlmostEqual(float(row["fe_failure_share"]), share, delta=1e-8 * share)
            resistance = failure / float(source["increment_m"])
            self.assertAlmostEqual(float(row["fe_resistance_N"]), resistance, delta=1e-8 * resistance)
            expected = RESISTANCE_SLOPE * depth * float(source["increment_m"])
            self.assertAlmostEqual(float(row["closed_form_resistance_times_set_J"]), expected,
                                   delta=1e-8 * expected)
        self.assertIn("| plastic work in the soil |", (self.directory / "energy_partition.md").read_text())

    def test_a_term_the_table_misses_is_refused(self):
        make_run_directory(self.directory, plastic_work_change_in_blow_3=0.01)
        result = run_script(self.directory)
        self.assertEqual(result.returncode, 2, result.stdout)
        self.assertIn("blow 3:", result.stderr)
        self.assertIn("misses -0.01 J", result.stderr)
        self.assertFalse((self.directory / "energy_partition.csv").exists())


if __name__ == "__main__":
    unittest.main()
