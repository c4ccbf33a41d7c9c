#!/usr/bin/env bash
# Runs the penetrator executable on every core of this machine (at most
# PENETRATOR_RANKS MPI ranks, default: the number of cores), with the same
# curve as one rank. All arguments go to build/penetrator, e.g.
#
#   scripts/run.sh parameter_files/reference_psi2.prm
#   PENETRATOR_RANKS=1 scripts/run.sh --output-directory out my_case.prm
set -euo pipefail

repository_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_directory=${BUILD_DIR:-${repository_root}/build}
ranks=${PENETRATOR_RANKS:-$(nproc)}

# Open MPI refuses to start as root unless told that it is meant.
if ((EUID == 0)); then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
# nproc counts hardware threads, which Open MPI may not count as slots.
export OMPI_MCA_rmaps_base_oversubscribe=1
exec mpirun -np "${ranks}" "${build_directory}/penetrator" "$@"
