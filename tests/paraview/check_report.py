"""The ending the ParaView checks share: what passed and what failed, then the exit status."""

import sys


def finish(failures, checks):
    """Prints the tally of `checks` checks and each failure, and exits 1 if any failed."""
    print(f"{checks - len(failures)} passed, {len(failures)} failed")
    for failure in failures:
        print("FAILED: " + failure)
    sys.exit(1 if failures else 0)
