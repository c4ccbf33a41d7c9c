#!/usr/bin/env bash
# Makes the ParaView state of a run with scripts/paraview/open_run.py, then
# opens that state in a fresh pvbatch as the GUI would and renders it
# (render_state.py checks that the picture is not blank).
#
#   check_open_run.sh RUN_DIRECTORY IMAGE
# Exits 77 (ctest: skipped) when ParaView's pvbatch or xvfb-run is missing.
set -euo pipefail

if (($# != 2)); then
  echo "usage: $0 RUN_DIRECTORY IMAGE" >&2
  exit 2
fi
run_directory=$1
image=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scripts=$(cd "${here}/../../scripts/paraview" && pwd)

for program in pvbatch pvpython xvfb-run; do
  if ! command -v "${program}" >/dev/null; then
    echo "SKIPPED: ${program} not found (Debian packages python3-paraview and xvfb, installed by scripts/setup.sh)"
    exit 77
  fi
done

state=${run_directory}/penetrator_run.pvsm
rm -f "${state}" "${image}"
# -noreset: see check_plastic_zone.sh.
xvfb_arguments=(-a -s "-noreset -screen 0 1280x1024x24")
xvfb-run "${xvfb_arguments[@]}" pvpython "${scripts}/open_run.py" "${run_directory}"
xvfb-run "${xvfb_arguments[@]}" pvbatch "${here}/render_state.py" "${state}" "${image}"
