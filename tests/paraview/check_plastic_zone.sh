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

for program in pvbatch pvpython xvfb-run; do
  if ! command -v "${program}" >/dev/null; then
    echo "SKIPPED: ${program} not found (Debian packages python3-paraview and xvfb, installed by scripts/setup.sh)"
    exit 77
  fi
done

rm -rf "${output_directory}"
width=640
height=480
# -noreset: an X server that resets when its last client leaves drops the
# connections made meanwhile, and pvbatch connects more than once.
xvfb-run -a -s "-noreset -screen 0 1280x1024x24" \
  pvbatch "${scripts}/plastic_zone.py" "${run_directory}" --threshold "${threshold}" \
  --blows "$@" --output-directory "${output_directory}" --image-size "${width}" "${height}"

images=()
for blow in "$@"; do
  images+=("${output_directory}/plastic_zone_blow_${blow}.png")
done
pvpython "${here}/compare_plastic_zone.py" "${run_directory}/plastic_zone_solver.csv" \
  "${output_directory}/plastic_zone.csv" "${width}" "${height}" "${images[@]}"
