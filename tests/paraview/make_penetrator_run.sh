#!/bin/bash
# Makes the run directory the ParaView checks read: a short finite-element
# run of the penetrator executable, a coarse case cut to BLOWS blows (default
# two), with the plastic-strain threshold the checks use (the run writes the
# closed form's failure mechanism series beside its own plastic zone).
# usage: make_penetrator_run.sh PENETRATOR COARSE_PRM RUN_DIRECTORY THRESHOLD [BLOWS]
set -euo pipefail
penetrator=$1 coarse=$2 run_directory=$3 threshold=$4 blows=${5:-2}
rm -rf "$run_directory"
mkdir -p "$(dirname "$run_directory")"
parameters="$run_directory.prm"
{
  cat "$coarse"
  printf 'subsection Impacts\n  set Number of impacts = %s\nend\n' "$blows"
  printf 'subsection Output\n  set Plastic strain threshold = %s\n  set Plot format = none\nend\n' "$threshold"
} > "$parameters"
"$penetrator" --output-directory "$run_directory" "$parameters"
