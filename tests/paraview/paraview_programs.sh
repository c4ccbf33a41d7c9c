# Sourced by the ParaView checks: ParaView's programs and the X display they render on.

# Exits 77 (ctest: skipped) with a clear message when a program is missing.
require_paraview_programs() {
  local program
  for program in pvbatch pvpython xvfb-run; do
    if ! command -v "${program}" >/dev/null; then
      echo "SKIPPED: ${program} not found (Debian packages python3-paraview and xvfb, installed by scripts/setup.sh)"
      exit 77
    fi
  done
}

# Runs a command under a fresh Xvfb. -noreset: an X server that resets when
# its last client leaves drops the connections made meanwhile, and ParaView
# connects more than once.
with_x_display() {
  xvfb-run -a -s "-noreset -screen 0 1280x1024x24" "$@"
}
