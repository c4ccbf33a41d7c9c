#!/usr/bin/env bash
# Runs scripts/paraview/plastic_zone.py as a user does (xvfb-run -a pvbatch)
# on a run directory and checks what it wrote against the solver's own
# measure in that directory (compare_plastic_zone.py).
#
#   check_plastic_zone.sh RUN_DIRECTORY THRESHOLD OUTPUT_DIRECTORY BLOW...
# Exits 77 (ctest: skipped) when ParaView's pvbatch or xvfb-run is missing.
set -euo pipefail

if (($# < 4)); then
  echo "usage: $0 RUN_DIRECTORY THRESHOLD OUTPUT_DIRECTORY BLOW..." >&2
  exit 2
fi
run_directory=$1
threshold=$2
output_directory=$3
shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scripts=$(cd "${here}/../../scripts/paraview" && pwd)

source "${here}/paraview_programs.sh"
require_paraview_programs

rm -rf "${output_directory}"
width=640
height=480
with_x_display pvbatch "${scripts}/plastic_zone.py" "${run_directory}" --threshold "${threshold}" \
  --blows "$@" --output-directory "${output_directory}" --image-size "${width}" "${height}"

shopt -s nullglob
images=("${output_directory}"/plastic_zone_blow_*.png)
if ((${#images[@]} != $#)); then
  echo "FAILED: ${#images[@]} images in ${output_directory} for the $# blows $*"
  exit 1
fi
pvpython "${here}/compare_plastic_zone.py" "${run_directory}/plastic_zone_solver.csv" \
  "${output_directory}/plastic_zone.csv" "${width}" "${height}" "${images[@]}"
