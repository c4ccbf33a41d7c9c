#!/usr/bin/env bash
# Runs scripts/paraview/plastic_zone.py as a user does (xvfb-run -a pvbatch)
# on a run directory and checks what it wrote against the solver's own
# measure in that directory (compare_plastic_zone.py), the framing of its
# section pictures and that they follow the zone (check_zone_pictures.py),
# and that it wrote the animation.
#
#   check_plastic_zone.sh RUN_DIRECTORY THRESHOLD OUTPUT_DIRECTORY BLOW...
# THRESHOLD "from-run-log" calls the script without --threshold, as a user
# may: it must then take the run's own threshold from its run.log (the run is
# made with one other than the script's fallback, so taking the fallback
# fails the comparison with the solver's measure).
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
margin=0.3
threshold_option=(--threshold "${threshold}")
if [[ ${threshold} == from-run-log ]]; then
  threshold_option=()
fi
with_x_display pvbatch "${scripts}/plastic_zone.py" "${run_directory}" "${threshold_option[@]}" \
  --blows "$@" --output-directory "${output_directory}" --image-size "${width}" "${height}" \
  --margin "${margin}" --animation --zone-masks

shopt -s nullglob
images=("${output_directory}"/plastic_zone_section_blow_*.png "${output_directory}"/plastic_zone_revolved_blow_*.png)
if ((${#images[@]} != 2 * $#)); then
  echo "FAILED: ${#images[@]} images in ${output_directory} for the $# blows $* (a section and a revolved view each)"
  exit 1
fi
animation=${output_directory}/plastic_zone_section.ogv
if [[ ! -s ${animation} ]]; then
  echo "FAILED: no animation ${animation}"
  exit 1
fi
pvpython "${here}/compare_plastic_zone.py" "${run_directory}/plastic_zone_solver.csv" \
  "${output_directory}/plastic_zone.csv" "${width}" "${height}" "${images[@]}"
pvpython "${here}/check_zone_pictures.py" "${run_directory}/plastic_zone_solver.csv" "${margin}" \
  "${output_directory}" "$@"
