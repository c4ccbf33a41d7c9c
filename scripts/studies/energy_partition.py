#!/usr/bin/env python3
"""Where a blow's energy goes in the finite-element run, against the closed form.

    scripts/studies/energy_partition.py [--blows 10,50,100] [--parameters FILE.prm] RUN_DIR

The closed form (docs/closed_form_model.md) puts all of W, with the weight's
work over the set, into the soil's resistance times the set. A finite-element
blow spends it on more: plastic work, interface friction, waves radiated
through the boundary, the soil's motion damped in the settling (the static
rest's share included), bulk viscosity, elastic energy left locked in, and
the elastic quake it stores at the first stop and gives back, and, with
Blow sequence/Rest = static solve, what the static solve takes out. This script
reads RUN_DIR/depth_vs_impact.csv (every term of each blow's audit,
docs/finite_element_model.md, Energy audit) and writes, for each blow asked,

    RUN_DIR/energy_partition.csv   the terms in J and as fractions of the input
    RUN_DIR/energy_partition.md    the same as a table, with the FE quake
                                   against Sneddon's C F^2 / 2, the closed
                                   form's resistance times the FE set, and
                                   the FE set over the closed form's split
                                   into two factors: the share of the input
                                   the FE spends on the soil's failure, and
                                   the closed form's resistance over the
                                   FE's (plastic + friction work per set)

Before writing it checks that the terms it lists account for each blow's
input to within that blow's own audit residual; a term the audit gains and
this table lacks stops it with the blow and the amount.
"""

import argparse
import bisect
import csv
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import study_runs  # noqa: E402

# The audit's sinks (docs/finite_element_model.md, Energy audit), in the
# order of the table, with the words a reader needs.
SINKS = [
    ("plastic_work_J", "plastic work in the soil"),
    ("friction_work_J", "friction on the penetrator"),
    ("absorbed_J", "waves radiated through the boundary"),
    ("damping_work_J", "soil motion damped in the settling"),
    ("rest_energy_J", "kinetic and unbalanced energy the static rest removes"),
    ("viscous_work_J", "bulk viscosity"),
    ("contact_correction_J", "kinematic contact's corrections"),
    ("elastic_energy_change_J", "elastic energy left in the soil and springs"),
    ("kinetic_energy_change_J", "kinetic energy left moving"),
]
SOURCES = [("impact_energy_J", "the blow's energy W"), ("gravity_work_J", "gravity's work")]
# What the check allows beyond the blow's residual: the CSV's 12 digits.
ROUND_OFF_J = 1e-9


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_directory", help="a finished finite-element run's output directory")
    parser.add_argument("--blows", default="10,50,100", help="the blows to tabulate (default: %(default)s)")
    parser.add_argument("--parameters", help="the run's parameter file, if RUN_DIR has no run.log")
    arguments = parser.parse_args(argv)
    try:
        arguments.blows = [int(blow) for blow in arguments.blows.split(",")]
    except ValueError as error:
        parser.error("--blows takes comma-separated blow numbers: %s" % error)
    return arguments


def flat_punch_compliance(parameters):
    """Sneddon's C = (1 - nu^2) / (2 E R) in m/N, R the shell radius."""
    youngs_modulus = float(parameters["Soil/Young's modulus"])
    poissons_ratio = float(parameters["Soil/Poisson's ratio"])
    radius = float(parameters["Penetrator/Shell radius"])
    return (1 - poissons_ratio**2) / (2 * youngs_modulus * radius)


def closed_form_resistance(resistance_table):
    """R(D) of the closed form in N, linear between the rows of resistance.csv."""
    rows = study_runs.read_depth_curve(resistance_table)
    depths = [row["depth_m"] for row in rows]
    forces = [row["total_resistance_N"] for row in rows]

    def resistance(depth):
        k = min(max(bisect.bisect_right(depths, depth), 1), len(depths) - 1)
        weight = (depth - depths[k - 1]) / (depths[k] - depths[k - 1])
        return forces[k - 1] + weight * (forces[k] - forces[k - 1])

    return resistance


def checked_rows(curve, blows):
    """The rows of @p blows, each checked to be accounted for by SINKS and SOURCES."""
    rows = {int(row["blow"]): row for row in curve}
    missing = [blow for blow in blows if blow not in rows]
    if missing:
        raise ValueError("the run has no blow %s (its last is %d)" % (missing, max(rows)))
    for blow, row in rows.items():
        if blow == 0:
            continue
        balance = sum(row[c] for c, _ in SOURCES) - sum(row[c] for c, _ in SINKS)
        if abs(balance - row["energy_residual_J"]) > ROUND_OFF_J:
            raise ValueError(
                "blow %d: the listed terms leave %.6g J, its audit residual is %.6g J: the table misses "
                "%.3g J of the audit (a new term, or a column changed)"
                % (blow, balance, row["energy_residual_J"], balance - row["energy_residual_J"]))
    return [rows[blow] for blow in blows]


def main(argv):
    arguments = parse_arguments(argv)
    directory = pathlib.Path(arguments.run_directory)
    parameters = study_runs.read_parameter_log(arguments.parameters or directory / "run.log")
    compliance = flat_punch_compliance(parameters)
    resistance = closed_form_resistance(directory / "resistance.csv")
    rows = checked_rows(study_runs.read_depth_curve(directory / "depth_vs_impact.csv"), arguments.blows)

    columns = ["blow", "depth_m", "set_m"] + [c for c, _ in SOURCES] + [c for c, _ in SINKS]
    columns += ["energy_residual_J", "fe_quake_m", "sneddon_quake_m", "fe_quake_energy_J",
                "sneddon_quake_energy_J", "closed_form_resistance_N", "closed_form_resistance_times_set_J",
                "fe_failure_share", "fe_resistance_N"]
    table = []
    for row in rows:
        peak = row["peak_force_N"]
        quake = row["first_stop_depth_m"] - row["depth_m"]
        closed_form_force = resistance(row["depth_m"])
        failure_work = row["plastic_work_J"] + row["friction_work_J"]
        table.append([int(row["blow"]), row["depth_m"], row["increment_m"]]
                     + [row[c] for c, _ in SOURCES] + [row[c] for c, _ in SINKS]
                     + [row["energy_residual_J"], quake, compliance * peak,
                        0.5 * peak * quake, 0.5 * compliance * peak**2, closed_form_force,
                        closed_form_force * row["increment_m"],
                        failure_work / (row["impact_energy_J"] + row["gravity_work_J"]),
                        failure_work / row["increment_m"] if row["increment_m"] > 0 else float("nan")])
    temporary = directory / "energy_partition.csv.part"
    with open(temporary, "w", newline="") as output:
        writer = csv.writer(output)
        writer.writerow(columns)
        for values in table:
            writer.writerow([values[0]] + ["%.9g" % v for v in values[1:]])
    temporary.replace(directory / "energy_partition.csv")

    blows = [values[0] for values in table]
    lines = ["# Where the energy of a blow goes: %s" % directory, "",
             "Each term is the blow's total; the percentages are of W + gravity's work.", "",
             "| term | " + " | ".join("blow %d" % blow for blow in blows) + " |",
             "|---|" + "---|" * len(blows)]

    def line(label, values, unit="J", share=True):
        cells = []
        for value, row in zip(values, rows):
            text = "%.4f %s" % (value, unit)
            if share:
                text += " (%.1f %%)" % (100 * value / (row["impact_energy_J"] + row["gravity_work_J"]))
            cells.append(text)
        lines.append("| %s | %s |" % (label, " | ".join(cells)))

    for column, label in SOURCES:
        line(label, [row[column] for row in rows], share=False)
    for column, label in SINKS:
        line(label, [row[column] for row in rows])
    line("audit residual", [row["energy_residual_J"] for row in rows])
    lines += ["", "| the quake and the closed form | " + " | ".join("blow %d" % b for b in blows) + " |",
              "|---|" + "---|" * len(blows)]
    k = columns.index("fe_quake_m")
    lines.append("| depth after the blow | " + " | ".join("%.3f mm" % (1e3 * v[1]) for v in table) + " |")
    lines.append("| FE set | " + " | ".join("%.3f mm" % (1e3 * v[2]) for v in table) + " |")
    lines.append("| FE peak force F | " + " | ".join("%.0f N" % row["peak_force_N"] for row in rows) + " |")
    lines.append("| FE quake (first stop - rest depth) | " + " | ".join("%.3f mm" % (1e3 * v[k]) for v in table)
                 + " |")
    lines.append("| Sneddon's quake C F, C = %.3g m/N | " % compliance
                 + " | ".join("%.3f mm" % (1e3 * v[k + 1]) for v in table) + " |")
    lines.append("| FE quake energy F q / 2 | " + " | ".join("%.4f J" % v[k + 2] for v in table) + " |")
    lines.append("| Sneddon's C F^2 / 2 | " + " | ".join("%.4f J" % v[k + 3] for v in table) + " |")
    lines.append("| closed form's R(D) at the FE depth | " + " | ".join("%.0f N" % v[k + 4] for v in table)
                 + " |")
    lines.append("| R(D) times the FE set (the closed form's use of W + gravity's work) | "
                 + " | ".join("%.4f J" % v[k + 5] for v in table) + " |")
    lines.append("| the FE's share of the input spent on failure, (plastic + friction) / (W + gravity's work) | "
                 + " | ".join("%.3f" % v[k + 6] for v in table) + " |")
    lines.append("| the FE soil's resistance over the set, (plastic + friction) / set | "
                 + " | ".join("%.0f N" % v[k + 7] for v in table) + " |")
    lines.append("| FE set over the closed form's (W + gravity's work) / R(D): share times R(D) / FE resistance | "
                 + " | ".join("%.3f" % (v[k + 6] * v[k + 4] / v[k + 7]) for v in table) + " |")
    (directory / "energy_partition.md").write_text("\n".join(lines) + "\n")
    print((directory / "energy_partition.md").read_text())
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (ValueError, OSError, KeyError) as error:
        print("energy_partition: error: %s" % error, file=sys.stderr)
        sys.exit(2)
