#!/usr/bin/env bash
# Benchmark of the finite-element blows: runs BLOWS blows (default 20) of a
# parameter file (default: the reference case) on RANKS MPI ranks (default 2)
# and prints the wall time and steps per blow, and with Blow sequence/Rest =
# static solve the rest solves' iterations and time a blow, from the run's
# own progress lines and depth_vs_impact.csv.
#
#   benchmarks/benchmark_blows.sh [parameter file] [blows] [ranks]
set -euo pipefail

repository_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
parameter_file=${1:-${repository_root}/parameter_files/reference_psi2.prm}
blows=${2:-20}
ranks=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "${work}"' EXIT

{
  cat "${parameter_file}"
  printf '\nsubsection Impacts\n  set Number of impacts = %s\nend\n' "${blows}"
} > "${work}/case.prm"

start=$(date +%s.%N)
PENETRATOR_RANKS=${ranks} "${repository_root}/scripts/run.sh" --output-directory "${work}/run" "${work}/case.prm" \
  > "${work}/log.txt"
end=$(date +%s.%N)

python3 - "${work}" "${blows}" "${ranks}" "${start}" "${end}" <<'PYTHON'
import csv, re, sys
work, blows, ranks, start, end = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
log = open(f"{work}/log.txt").read()
seconds = [float(s) * (60.0 if unit == "min" else 1.0)
           for s, unit in re.findall(r"blow \d+ of \d+: .* in ([0-9.]+) (s|min)", log)]
rows = list(csv.DictReader(open(f"{work}/run/depth_vs_impact.csv")))[1:]
steps = [int(float(r["steps"])) for r in rows]
penetration = [int(float(r["penetration_steps"])) for r in rows]
print(f"blows: {len(rows)} on {ranks} rank(s), {rows[0]['blow']}..{rows[-1]['blow']}")
print(f"wall time per blow: mean {sum(seconds) / len(seconds):.2f} s, max {max(seconds):.2f} s")
print(f"steps per blow: mean {sum(steps) / len(steps):.0f} (penetration {sum(penetration) / len(penetration):.0f}, "
      f"settling {(sum(steps) - sum(penetration)) / len(steps):.0f})")
rests = [r for r in rows if r["rest_method"] in ("static solve", "damped settling then static solve")]
if rests:
    iterations = [int(float(r["rest_iterations"])) for r in rests]
    rest_seconds = [float(r["rest_wall_time_s"]) for r in rests]
    print(f"static rests: {len(rests)} of {len(rows)} blows, iterations a blow mean {sum(iterations) / len(iterations):.1f} "
          f"(max {max(iterations)}), time a blow mean {sum(rest_seconds) / len(rest_seconds):.2f} s "
          f"(max {max(rest_seconds):.2f} s)")
fallbacks = sum(r["rest_method"] == "damped settling after static solve" for r in rows)
if fallbacks:
    print(f"static rests that fell back to the damped settling: {fallbacks}")
print(f"depth after blow {rows[-1]['blow']}: {float(rows[-1]['depth_m']) * 1e3:.3f} mm")
print(f"whole run (mesh, settling under the weight, output): {end - start:.1f} s")
PYTHON
