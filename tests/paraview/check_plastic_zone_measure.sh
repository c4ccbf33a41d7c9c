#!/usr/bin/env bash
# Runs scripts/paraview/plastic_zone.py without pictures (plain pvpython) on
# a run directory and checks its table against the solver's own measure in
# that directory (compare_plastic_zone.py): for a 3D run, whose quarter
# cylinder the script must count four times, as the solver does.
#
#   check_plastic_zone_measure.sh RUN_DIRECTORY OUTPUT_DIRECTORY
# Exits 77 (ctest: skipped) when ParaView's pvpython is missing.
set -euo pipefail

if (($# != 2)); then
  echo "usage: $0 RUN_DIRECTORY OUTPUT_DIRECTORY" >&2
  exit 2
fi
run_directory=$1
output_directory=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scripts=$(cd "${here}/../../scripts/paraview" && pwd)
if ! command -v pvpython >/dev/null; then
  echo "SKIPPED: pvpython not found (Debian package python3-paraview, installed by scripts/setup.sh)"
  exit 77
fi

rm -rf "${output_directory}"
pvpython "${scripts}/plastic_zone.py" "${run_directory}" --no-images --output-directory "${output_directory}"
pvpython "${here}/compare_plastic_zone.py" "${run_directory}/plastic_zone_solver.csv" \
  "${output_directory}/plastic_zone.csv" 0 0
