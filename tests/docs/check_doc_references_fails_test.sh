#!/usr/bin/env bash
# The document check can fail: on a copy of the repository it passes, and
# with a reference to a docs file that does not exist planted in one C++
# comment it fails, naming that file and line and the missing target.
#
#   check_doc_references_fails_test.sh REPOSITORY_ROOT
#
# The copy leaves out the top-level build*/ and output/ (generated) and .git.
set -uo pipefail

if (($# != 1)) || [[ ! -d $1 ]]; then
  echo "usage: $0 REPOSITORY_ROOT" >&2
  exit 2
fi
repository=$(cd "$1" && pwd -P)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
check=${here}/check_doc_references.sh

scratch=$(mktemp -d)
trap 'rm -rf "${scratch}"' EXIT
copy=${scratch}/repository
mkdir -p "${copy}"
tar -C "${repository}" --exclude=./.git --exclude='./build*' --exclude=./output -cf - . |
  tar -C "${copy}" -xf - || {
  echo "FAILED: could not copy ${repository}"
  exit 1
}

# The unplanted copy passes.
if ! bash "${check}" "${copy}" >"${scratch}/clean.txt" 2>&1; then
  echo "FAILED: the check fails on the unplanted copy of ${repository}:"
  cat "${scratch}/clean.txt"
  exit 1
fi

# One C++ comment, in a header the check must read, points at a missing
# document. The name is put together here, so that this script itself does
# not hold the reference it plants.
target=$(find "${copy}" -name '*.h' -path '*/geometry/*' -print -quit)
if [[ -z ${target} ]]; then
  echo "FAILED: no geometry header to plant the reference in"
  exit 1
fi
missing="docs/"no_such_file.md
printf '\n// The nose is described in %s.\n' "${missing}" >>"${target}"
planted_line=$(wc -l <"${target}")
relative=${target#"${copy}/"}

if bash "${check}" "${copy}" >"${scratch}/planted.txt" 2>&1; then
  echo "FAILED: the check passes with ${missing} planted in ${relative}:${planted_line}"
  cat "${scratch}/planted.txt"
  exit 1
fi
if ! grep -qF "${relative}:${planted_line}: refers to ${missing}" "${scratch}/planted.txt"; then
  echo "FAILED: the check fails, but does not name ${relative}:${planted_line} and ${missing}:"
  cat "${scratch}/planted.txt"
  exit 1
fi
if (($(wc -l <"${scratch}/planted.txt") != 2)); then
  echo "FAILED: the planted reference should be the only problem (and the summary line):"
  cat "${scratch}/planted.txt"
  exit 1
fi

echo "check_doc_references_fails_test: passes on the copy, fails on the planted reference:"
head -1 "${scratch}/planted.txt"
exit 0
