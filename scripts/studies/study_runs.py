"""Runs of the penetrator that differ from a base parameter file in a few entries.

A study (mesh convergence, remeshing schedule, guide rod) is a set of such
runs. Each run gets a parameter file of its own in the study's directory:
the base file followed by the entries it changes, which ParameterHandler
takes in order, so the later value wins. A run that already finished is
read, not run again; one interrupted is resumed from its checkpoints, so a
study stopped overnight goes on where it was.
"""

import csv
import dataclasses
import os
import pathlib
import subprocess
import sys
import time

REPOSITORY_ROOT = pathlib.Path(__file__).resolve().parents[2]


@dataclasses.dataclass
class Run:
    """One run of a study: a name, the entries it changes, its directory."""

    name: str
    changes: dict  # "Subsection/Entry" -> value, as written in a .prm file
    directory: pathlib.Path


@dataclasses.dataclass
class RunResult:
    run: Run
    blows: list  # one dict per row of depth_vs_impact.csv, values as float
    parameters: dict  # "Subsection/Entry" -> value, from the run's run.log
    exit_status: int  # of the last attempt; 0 also for a run read as finished

    def depth_after(self, blow):
        """The depth after @p blow in m, or None if the run did not reach it."""
        for row in self.blows:
            if int(row["blow"]) == blow:
                return row["depth_m"]
        return None

    def last_blow(self):
        return int(self.blows[-1]["blow"]) if self.blows else 0

    def soil_cells(self):
        """The soil cells of the run's first mesh, from its run.log."""
        for line in self._log_lines("run.log"):
            if "soil cells" in line:
                return int(line.split("soil cells")[0].split(",")[-1])
        return None

    def wall_time(self):
        """The run's wall time in s: every invocation's "where the time went" line."""
        marker = "where the time went: "
        return sum(float(line.split(marker)[1].split()[0]) for line in self._log_lines("stdout.log")
                   if marker in line)

    def largest_audit_residual(self):
        """The largest |energy residual| of a blow in J."""
        return max((abs(row["energy_residual_J"]) for row in self.blows), default=float("nan"))

    def remeshes(self):
        table = self.run.directory / "remeshing.csv"
        return max(0, len(table.read_text().splitlines()) - 1) if table.exists() else 0

    def _log_lines(self, name):
        log = self.run.directory / name
        return log.read_text().splitlines() if log.exists() else []

    def column_sum(self, column):
        """The sum of a column over the blows, blow 0 (the settling) left out."""
        return sum(row[column] for row in self.blows if int(row["blow"]) >= 1)


def parameter_override_text(changes):
    """The subsection blocks that set @p changes ("A/B/Entry" -> value)."""
    lines = []
    for path, value in changes.items():
        *subsections, entry = path.split("/")
        if not subsections:
            raise ValueError("'%s' names no subsection: write it as Subsection/Entry" % path)
        lines += ["subsection %s" % name for name in subsections]
        lines.append("  set %s = %s" % (entry, value))
        lines += ["end"] * len(subsections)
    return "\n".join(lines) + "\n"


def parse_parameter_text(text):
    """The entries of a .prm text as "Subsection/Entry" -> value.

    A run.log's parameter section ends at its "# Results" line; the log of
    the run that follows is not read.
    """
    entries, subsections = {}, []
    for line in text.splitlines():
        if line.startswith("# Results"):
            break
        words = line.split("#", 1)[0].strip()
        if words.startswith("subsection "):
            subsections.append(words[len("subsection "):].strip())
        elif words == "end" and subsections:
            subsections.pop()
        elif words.startswith("set ") and "=" in words:
            entry, value = words[4:].split("=", 1)
            entries["/".join(subsections + [entry.strip()])] = value.strip()
    return entries


def read_parameter_log(path):
    return parse_parameter_text(pathlib.Path(path).read_text())


def read_depth_curve(path):
    with open(path, newline="") as table:
        rows = []
        for row in csv.DictReader(table):
            rows.append({key: _number(value) for key, value in row.items()})
        return rows


def _number(text):
    try:
        return float(text)
    except ValueError:
        return text


def _is_finished(directory, blows):
    curve = directory / "depth_vs_impact.csv"
    return (directory / "run.log").exists() and curve.exists() and \
        any(int(row["blow"]) == blows for row in read_depth_curve(curve))


def run_study_case(base_file, run, blows, ranks, log=sys.stdout):
    """Runs (or resumes, or reads) one case; returns its RunResult."""
    run.directory.mkdir(parents=True, exist_ok=True)
    parameter_file = run.directory / "parameters.prm"
    changes = dict(run.changes)
    changes["Impacts/Number of impacts"] = str(blows)
    changes["Output/Output directory"] = str(run.directory.resolve())
    text = pathlib.Path(base_file).read_text()
    text += "\n# The study's changes to %s (scripts/studies/study_runs.py)\n" % base_file
    text += parameter_override_text(changes)
    # A finished run keeps the file it ran with.
    if not _is_finished(run.directory, blows):
        parameter_file.write_text(text)

    status_file = run.directory / "study_exit_status"
    exit_status = int(status_file.read_text()) if status_file.exists() else 0
    if _is_finished(run.directory, blows):
        print("  %s: finished before, read from %s" % (run.name, run.directory), file=log)
    elif exit_status != 0:
        # A run that stopped on its own (a mesh it cannot follow, a bad entry)
        # would stop the same way again.
        print("  %s: stopped before with exit status %d (delete %s to run it again)"
              % (run.name, exit_status, status_file), file=log)
    else:
        command = [str(REPOSITORY_ROOT / "scripts" / "run.sh")]
        if (run.directory / "checkpoints").is_dir() and any((run.directory / "checkpoints").iterdir()):
            command += ["--resume", str(run.directory)]
        command.append(str(parameter_file))
        print("  %s: %s" % (run.name, " ".join(command)), file=log, flush=True)
        environment = dict(os.environ, PENETRATOR_RANKS=str(ranks))
        with open(run.directory / "stdout.log", "a") as output:
            exit_status = subprocess.run(command, stdout=output, stderr=subprocess.STDOUT,
                                         env=environment).returncode
        if 0 < exit_status < 128:
            status_file.write_text("%d\n" % exit_status)  # not a kill: the run's own stop
        if exit_status != 0:
            # The penetrator's own error line, not mpirun's report after it.
            lines = (run.directory / "stdout.log").read_text().splitlines()
            errors = [line for line in lines if "error:" in line] or lines[-3:]
            print("  %s: stopped with exit status %d:" % (run.name, exit_status), file=log)
            for line in errors[-3:]:
                print("    " + line, file=log)

    curve = run.directory / "depth_vs_impact.csv"
    parameters_log = run.directory / "run.log"
    return RunResult(run, read_depth_curve(curve) if curve.exists() else [],
                     read_parameter_log(parameters_log) if parameters_log.exists() else {},
                     exit_status)


def format_depth(value):
    return "-" if value is None else "%.3f" % (1e3 * value)


def penetrator_executable():
    build = pathlib.Path(os.environ.get("BUILD_DIR", REPOSITORY_ROOT / "build"))
    return build / "penetrator"


def effective_parameters(base_file):
    """The entries a run of @p base_file uses: the file's over the defaults."""
    defaults = subprocess.run([str(penetrator_executable()), "--print-parameters"], check=True,
                              capture_output=True, text=True).stdout
    entries = parse_parameter_text(defaults)
    entries.update(parse_parameter_text(pathlib.Path(base_file).read_text()))
    return entries


def add_run_arguments(parser):
    """The options every study takes: blows, reported blows, ranks, common changes."""
    parser.add_argument("--blows", type=int, default=100, help="blows each run strikes (default: %(default)s)")
    parser.add_argument("--report-blows", default="10,50,100",
                        help="blows whose depths are reported (default: %(default)s)")
    parser.add_argument("--ranks", type=int, default=2, help="MPI ranks of each run (default: %(default)s)")
    parser.add_argument("--set", action="append", default=[], metavar="'Subsection/Entry=value'",
                        help="an entry every run changes, e.g. 'Blow sequence/Rest=static solve'")


def check_run_arguments(parser, arguments):
    """Checks and converts what add_run_arguments() declared; arguments.changes is the --set dict."""
    try:
        arguments.report_blows = [int(blow) for blow in arguments.report_blows.split(",")]
    except ValueError as error:
        parser.error("--report-blows takes comma-separated blow numbers: %s" % error)
    if arguments.blows < 1:
        parser.error("--blows must be 1 or more, got %d" % arguments.blows)
    if arguments.ranks < 1:
        parser.error("--ranks must be 1 or more, got %d" % arguments.ranks)
    bad = [blow for blow in arguments.report_blows if not 1 <= blow <= arguments.blows]
    if bad:
        parser.error("--report-blows must lie in [1, --blows = %d], got %s" % (arguments.blows, bad))
    arguments.changes = parse_changes(arguments.set, parser.error)


def run_all(base_file, runs, blows, ranks):
    """Runs (or resumes, or reads) every run in turn, reporting each; returns their RunResults."""
    results = []
    for run in runs:
        start = time.time()
        results.append(run_study_case(base_file, run, blows, ranks))
        print("  %s: blow %d of %d, %.0f s" % (run.name, results[-1].last_blow(), blows, time.time() - start),
              flush=True)
    return results


def parse_changes(settings, error):
    """--set 'Subsection/Entry=value' arguments as a dict; @p error reports a bad one."""
    changes = {}
    for setting in settings:
        if "=" not in setting or "/" not in setting.split("=", 1)[0]:
            error("--set takes 'Subsection/Entry=value', got '%s'" % setting)
        path, value = setting.split("=", 1)
        changes[path.strip()] = value.strip()
    return changes


def plot_depth_curves(results, path, decorate=None):
    """Every run's depth against blow in one picture; @p decorate adds to the axes."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
    except ImportError:
        print("  no matplotlib: %s not drawn (scripts/setup.sh installs python3-matplotlib)" % path)
        return
    figure, axes = pyplot.subplots(figsize=(7, 4.5))
    for result in results:
        axes.plot([row["blow"] for row in result.blows], [1e3 * row["depth_m"] for row in result.blows],
                  label=result.run.name)
    if decorate:
        decorate(axes)
    axes.set_xlabel("blow")
    axes.set_ylabel("depth of the tip (mm)")
    axes.grid(True, alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    pyplot.close(figure)
