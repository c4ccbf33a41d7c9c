#!/usr/bin/env python3
"""The depth after N blows on three meshes, with its discretisation error bar.

    scripts/studies/mesh_convergence_study.py [options] BASE.prm STUDY_DIR

runs BASE.prm on three meshes whose every size (near the axis, far away,
the penetrator's surface) is scaled with the near-axis size of the level,
so that the meshes are refined systematically, as Richardson extrapolation
needs. Each level is a run of its own in STUDY_DIR/<level>/, resumed if it
was interrupted. Then it writes, for every reported blow:

    STUDY_DIR/mesh_convergence.csv   the three depths, the observed order,
                                     the extrapolated depth and the GCI
    STUDY_DIR/mesh_convergence.md    the same as a table, with each level's
                                     cells, audit, remeshes and wall time
    STUDY_DIR/mesh_convergence.png   the three curves and the extrapolated
                                     depths with their error bars

docs/trust_the_curve.md gives the method and the reference case's figures.
The exit status is 0 only when all three levels reached the last blow.
"""

import argparse
import csv
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import grid_convergence  # noqa: E402
import study_runs  # noqa: E402

SCALED_MESH_SIZES = ("Mesh/Size near the axis", "Mesh/Size far away", "Mesh/Penetrator surface mesh size")


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("base_file", help="the case's parameter file")
    parser.add_argument("study_directory", help="where the levels' runs and the study's tables go")
    parser.add_argument("--levels", default="0.004,0.002,0.001",
                        help="the levels' near-axis sizes in m, any order (default: %(default)s)")
    study_runs.add_run_arguments(parser)
    arguments = parser.parse_args(argv)
    try:
        arguments.levels = sorted(float(size) for size in arguments.levels.split(","))
    except ValueError as error:
        parser.error("--levels takes comma-separated sizes in m: %s" % error)
    if len(arguments.levels) != 3 or arguments.levels[0] <= 0 or len(set(arguments.levels)) != 3:
        parser.error("--levels needs three different positive sizes, got %s" % arguments.levels)
    study_runs.check_run_arguments(parser, arguments)
    for path in arguments.changes:
        if path in SCALED_MESH_SIZES:
            parser.error("--set cannot change %s: the levels set it" % path)
    return arguments


def level_runs(base_file, levels, changes, study_directory):
    """One run a level, with every mesh size scaled as the near-axis size."""
    base = study_runs.effective_parameters(base_file)
    base_near_axis = float(base[SCALED_MESH_SIZES[0]])
    runs = []
    for size in levels:
        scale = size / base_near_axis
        level_changes = dict(changes)
        for entry in SCALED_MESH_SIZES:
            level_changes[entry] = "%.6g" % (float(base[entry]) * scale)
        runs.append(study_runs.Run("h = %g mm" % (1e3 * size), level_changes,
                                   pathlib.Path(study_directory) / ("h_%gmm" % (1e3 * size))))
    return runs


def checked_spacing(result):
    """The level's near-axis size as its own run.log records it.

    The study reads it back rather than trusting its directory names, so a
    level's run swapped for another's is caught instead of extrapolated.
    """
    recorded = result.parameters.get(SCALED_MESH_SIZES[0])
    expected = float(result.run.changes[SCALED_MESH_SIZES[0]])
    if recorded is None:
        raise RuntimeError("%s has no run.log with Mesh/Size near the axis: the run did not finish"
                           % result.run.directory)
    if abs(float(recorded) - expected) > 1e-9 * expected:
        raise RuntimeError("%s ran with Mesh/Size near the axis = %s, not the level's %g: "
                           "its run is not this level's" % (result.run.directory, recorded, expected))
    return float(recorded)


def analyse(results, report_blows):
    """One GridConvergence a reported blow that all three levels reached."""
    spacings = [checked_spacing(result) for result in results]
    analyses = {}
    for blow in report_blows:
        depths = [result.depth_after(blow) for result in results]
        if None not in depths:
            analyses[blow] = grid_convergence.grid_convergence(spacings, depths)
    return analyses


def write_tables(results, analyses, study_directory, base_file, changes):
    directory = pathlib.Path(study_directory)
    columns = ["blow", "depth_h1_m", "depth_h2_m", "depth_h3_m", "h1_m", "h2_m", "h3_m", "behaviour",
               "observed_order", "extrapolated_depth_m", "gci_fine", "error_bar_m", "asymptotic_ratio"]
    temporary = directory / "mesh_convergence.csv.part"
    with open(temporary, "w", newline="") as table:
        writer = csv.writer(table)
        writer.writerow(columns)
        for blow, study in sorted(analyses.items()):
            writer.writerow([blow, *("%.9g" % v for v in study.values), *("%.6g" % h for h in study.spacings),
                             study.behaviour, "%.6g" % study.observed_order, "%.9g" % study.extrapolated,
                             "%.6g" % study.gci_fine, "%.6g" % study.error_bar(),
                             "%.6g" % study.asymptotic_ratio])
    temporary.replace(directory / "mesh_convergence.csv")

    lines = ["# Mesh convergence of %s" % base_file, ""]
    if changes:
        lines += ["Every level also sets: " + "; ".join("`%s = %s`" % item for item in changes.items()), ""]
    lines += ["| level | soil cells at the start | last blow | largest audit residual | remeshes | wall time |",
              "|---|---|---|---|---|---|"]
    for result in results:
        lines.append("| %s | %s | %d | %.2g J | %d | %.0f s |" % (
            result.run.name, result.soil_cells(), result.last_blow(), result.largest_audit_residual(),
            result.remeshes(), result.wall_time()))
    lines += ["", "| blow | h1 | h2 | h3 | behaviour | observed order p | extrapolated depth | GCI (fine) |",
              "|---|---|---|---|---|---|---|---|"]
    for blow, study in sorted(analyses.items()):
        lines.append("| %d | %s mm | %s mm | %s mm | %s | %s | %s | %s |" % (
            blow, *(study_runs.format_depth(v) for v in study.values), study.behaviour,
            "-" if study.behaviour != "monotonic" else "%.2f" % study.observed_order,
            "-" if study.behaviour != "monotonic" else "%s mm" % study_runs.format_depth(study.extrapolated),
            "none: the levels move apart as they refine" if study.behaviour == "divergent" else
            "%.2f %% (+- %.2f mm)" % (100 * study.gci_fine, 1e3 * study.error_bar())))
    (directory / "mesh_convergence.md").write_text("\n".join(lines) + "\n")


def plot(results, analyses, study_directory):
    """The levels' curves, and the extrapolated depths with their GCI."""
    monotonic = [(blow, study) for blow, study in sorted(analyses.items()) if study.behaviour == "monotonic"]

    def extrapolations(axes):
        # The GCI is the finest level's uncertainty, so its bar is drawn there.
        if monotonic:
            blows = [blow for blow, _ in monotonic]
            axes.errorbar(blows, [1e3 * study.values[0] for _, study in monotonic],
                          yerr=[1e3 * study.error_bar() for _, study in monotonic], fmt="k.", capsize=4,
                          label="finest level with its GCI")
            axes.plot(blows, [1e3 * study.extrapolated for _, study in monotonic], "kx",
                      label="Richardson extrapolation")

    study_runs.plot_depth_curves(results, pathlib.Path(study_directory) / "mesh_convergence.png", extrapolations)


def main(argv):
    arguments = parse_arguments(argv)
    directory = pathlib.Path(arguments.study_directory)
    directory.mkdir(parents=True, exist_ok=True)
    runs = level_runs(arguments.base_file, arguments.levels, arguments.changes, directory)
    print("mesh convergence of %s: %d blows on %s" % (
        arguments.base_file, arguments.blows, ", ".join(run.name for run in runs)), flush=True)
    results = study_runs.run_all(arguments.base_file, runs, arguments.blows, arguments.ranks)
    analyses = analyse(results, arguments.report_blows)
    write_tables(results, analyses, directory, arguments.base_file, arguments.changes)
    plot(results, analyses, directory)
    print((directory / "mesh_convergence.md").read_text())
    return 0 if all(result.last_blow() == arguments.blows for result in results) else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (RuntimeError, ValueError, OSError) as error:
        print("mesh_convergence_study: error: %s" % error, file=sys.stderr)
        sys.exit(2)
