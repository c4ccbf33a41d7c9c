#!/bin/bash
# Makes the run directory the ParaView checks read: a short finite-element
# run of the penetrator executable, the coarse case cut to two blows, with the
# plastic-strain threshold the checks use, and the closed form's failure
# mechanism series (WRITE_FAILURE_MECHANISM) if the run did not write it.
# usage: make_penetrator_run.sh PENETRATOR COARSE_PRM RUN_DIRECTORY THRESHOLD WRITE_FAILURE_MECHANISM
set -euo pipefail
penetrator=$1 coarse=$2 run_directory=$3 threshold=$4 write_failure_mechanism=$5
rm -rf "$run_directory"
mkdir -p "$(dirname "$run_directory")"
parameters="$run_directory.prm"
{
  cat "$coarse"
  printf 'subsection Impacts\n  set Number of impacts = 2\nend\n'
  printf 'subsection Output\n  set Plastic strain threshold = %s\n  set Plot format = none\nend\n' "$threshold"
} > "$parameters"
"$penetrator" --output-directory "$run_directory" "$parameters"
if [[ ! -f "$run_directory/closed_form_failure_mechanism.pvd" ]]; then
  "$write_failure_mechanism" "$parameters" "$run_directory"
fi
