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

source "${here}/paraview_programs.sh"
require_paraview_programs

state=${run_directory}/penetrator_run.pvsm
rm -f "${state}" "${image}"
with_x_display pvpython "${scripts}/open_run.py" "${run_directory}"
with_x_display pvbatch "${here}/render_state.py" "${state}" "${image}"
