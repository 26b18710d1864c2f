"""Self-test of the flaw shift of the resolution and rate studies (runio.shifted_flaw, used by
`reports.peak_convergence --shifts` and `reports.rate_study --flaw-shift`), on this build's
`sphrock particles` (under a second): moving example 1's slot by a quarter of the spacing along
x must move its centre by exactly that, change which lattice points it removes (the slot as cut
is wider), keep its nominal size, give no --set for a zero shift, and refuse a case without a
flaw.

    /usr/bin/python3 -m reports.selftest_flaw_shift --build build      (from the repository root)
"""
import argparse
import os
import sys

from reports import runio
from reports.selftest_checks import Checks

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EX1 = os.path.join(ROOT, "cases", "example1_inclined_crack.toml")
INTACT = os.path.join(ROOT, "cases", "strength", "intact.toml")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build", default="build")
    a = ap.parse_args(argv)
    checks = Checks()
    base = runio.resolved_config(a.build, EX1)
    dx = runio.spacing(base)
    checks(runio.shifted_flaw(base, 0.0) == [], "a zero shift sets nothing")
    sets = runio.shifted_flaw(base, 0.25)
    shifted = runio.resolved_config(a.build, EX1, sets)
    (x0, y0), (x1, y1) = base["flaws"][0]["centre"], shifted["flaws"][0]["centre"]
    checks(abs(x1 - x0 - 0.25 * dx) < 1e-12 * dx and y1 == y0,
           f"the centre moves by 0.25 dx along x ({x0:.9g} -> {x1:.9g}, dx {dx:.6g})")
    cut0, cut1 = base["derived"]["flaws"][0], shifted["derived"]["flaws"][0]
    checks(cut1["removed_points"] != cut0["removed_points"],
           f"the shifted slot removes other points ({cut0['removed_points']} -> "
           f"{cut1['removed_points']})")
    checks(cut1["effective_width"] > cut0["effective_width"],
           f"example 1's slot as cut is wider after the shift ({cut0['effective_width']:.4g} -> "
           f"{cut1['effective_width']:.4g} m)")
    checks(cut1["nominal_width"] == cut0["nominal_width"] and
           cut1["nominal_length"] == cut0["nominal_length"], "the nominal slot is unchanged")
    try:
        runio.shifted_flaw(runio.resolved_config(a.build, INTACT), 0.25)
        checks(False, "a case without a flaw is refused")
    except runio.RunError as e:
        checks("no flaw" in str(e), f"a case without a flaw is refused ({e})")
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
