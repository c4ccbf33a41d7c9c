#!/usr/bin/env python3
"""How much a numerical choice moves the curve: one case run with variants.

    scripts/studies/variant_study.py --study NAME [options] BASE.prm STUDY_DIR

NAME is one of the studies below; each runs BASE.prm once for each of its
variants (the first is the base file as it is) in STUDY_DIR/<variant>/,
resumed if interrupted, and writes

    STUDY_DIR/<NAME>.csv   per variant: the depth after the reported blows,
                           its difference from the first variant, the guide
                           rod's work, the remeshes, the largest audit
    STUDY_DIR/<NAME>.md    the same as a table
    STUDY_DIR/<NAME>.png   every variant's curve

docs/trust_the_curve.md gives the reference case's figures. The exit status
is 0 only when every variant reached the last blow.
"""

import argparse
import csv
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import study_runs  # noqa: E402

STUDIES = {
    # When the mesh is made anew (docs/finite_element_model.md, Remeshing):
    # the quality thresholds that trigger it halved and doubled in the
    # direction of remeshing earlier and later, and on every blow.
    "remeshing-schedule": [
        ("default", {}),
        ("remesh earlier", {"Remeshing/Minimum scaled Jacobian": "0.4", "Remeshing/Maximum aspect ratio": "5"}),
        # The in-blow threshold must lie between the floor (0.05) and the Jacobian threshold.
        ("remesh later", {"Remeshing/Minimum scaled Jacobian": "0.1", "Remeshing/Maximum aspect ratio": "20",
                          "Remeshing/In-blow remesh threshold": "0.075"}),
        ("after every blow", {"Remeshing/Every number of blows": "1", "Remeshing/Reject a worse mesh": "false"}),
    ],
    # The guide rod that keeps the axis open below the tip.
    "guide-rod": [
        ("rod radius 2 mm", {"Soil domain/Guide-rod radius": "0.002"}),
        ("rod radius 1 mm", {"Soil domain/Guide-rod radius": "0.001"}),
        ("rod radius 3 mm", {"Soil domain/Guide-rod radius": "0.003"}),
    ],
}


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("base_file", help="the case's parameter file")
    parser.add_argument("study_directory", help="where the variants' runs and the study's tables go")
    parser.add_argument("--study", required=True, choices=sorted(STUDIES), help="which variants to run")
    study_runs.add_run_arguments(parser)
    arguments = parser.parse_args(argv)
    study_runs.check_run_arguments(parser, arguments)
    return arguments


def variant_directory_name(name):
    return name.replace(" ", "_")


def write_tables(results, arguments, directory):
    first = results[0]
    columns = ["variant", "changes", "last_blow"]
    columns += ["depth_after_%d_m" % blow for blow in arguments.report_blows]
    columns += ["difference_after_%d" % blow for blow in arguments.report_blows]
    columns += ["rod_work_J", "remeshes", "largest_audit_residual_J", "wall_time_s"]

    def difference(result, blow):
        depth, reference = result.depth_after(blow), first.depth_after(blow)
        return None if depth is None or reference is None else depth / reference - 1

    temporary = directory / (arguments.study + ".csv.part")
    with open(temporary, "w", newline="") as table:
        writer = csv.writer(table)
        writer.writerow(columns)
        for result in results:
            writer.writerow([result.run.name, "; ".join("%s = %s" % item for item in result.run.changes.items()),
                             result.last_blow()]
                            + ["" if result.depth_after(b) is None else "%.9g" % result.depth_after(b)
                               for b in arguments.report_blows]
                            + ["" if difference(result, b) is None else "%.6g" % difference(result, b)
                               for b in arguments.report_blows]
                            + ["%.6g" % result.column_sum("rod_work_J"), result.remeshes(),
                               "%.3g" % result.largest_audit_residual(), "%.0f" % result.wall_time()])
    temporary.replace(directory / (arguments.study + ".csv"))

    lines = ["# Study %s of %s, %d blows" % (arguments.study, arguments.base_file, arguments.blows), ""]
    if arguments.changes:
        lines += ["Every variant also sets: " + "; ".join("`%s = %s`" % item for item in arguments.changes.items()),
                  ""]
    header = ["variant", "last blow"] + ["D%d" % b for b in arguments.report_blows]
    header += ["rod's work", "remeshes", "largest audit residual", "wall time"]
    lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for result in results:
        cells = [result.run.name, str(result.last_blow())]
        for blow in arguments.report_blows:
            change = difference(result, blow)
            cells.append("%s mm" % study_runs.format_depth(result.depth_after(blow)) +
                         ("" if change is None or result is first else " (%+.2f %%)" % (100 * change)))
        cells += ["%.3g J" % result.column_sum("rod_work_J"), str(result.remeshes()),
                  "%.2g J" % result.largest_audit_residual(), "%.0f s" % result.wall_time()]
        lines.append("| " + " | ".join(cells) + " |")
    (directory / (arguments.study + ".md")).write_text("\n".join(lines) + "\n")


def main(argv):
    arguments = parse_arguments(argv)
    directory = pathlib.Path(arguments.study_directory)
    directory.mkdir(parents=True, exist_ok=True)
    print("study %s of %s: %d blows" % (arguments.study, arguments.base_file, arguments.blows), flush=True)
    runs = []
    for name, variant_changes in STUDIES[arguments.study]:
        changes = dict(arguments.changes)
        changes.update(variant_changes)
        runs.append(study_runs.Run(name, changes, directory / variant_directory_name(name)))
    results = study_runs.run_all(arguments.base_file, runs, arguments.blows, arguments.ranks)
    write_tables(results, arguments, directory)
    study_runs.plot_depth_curves(results, directory / (arguments.study + ".png"))
    print((directory / (arguments.study + ".md")).read_text())
    return 0 if all(result.last_blow() == arguments.blows for result in results) else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (RuntimeError, ValueError, OSError) as error:
        print("variant_study: error: %s" % error, file=sys.stderr)
        sys.exit(2)
