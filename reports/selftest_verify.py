"""Self-test of the verification verdicts (reports.known_misses) and of `reports.verify`'s exit
status on synthetic records, run by ctest (label validation; no build needed):

    /usr/bin/python3 -m reports.selftest_verify        (from the repository root)

A known miss within its guard exits 0; one worse than its guard, a listed record that passes
(unexpected pass) and an unlisted failure exit non-zero, each named; the shipped
verification/known_misses.toml parses and its documented values are known misses of their
targets; the report opens with its summary and known misses and ends with the full table; a
program that skips itself (exit 77) gives an unjudged record, one that crashes a failing one.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

from reports import known_misses as km
from reports.selftest_checks import Checks

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PY = sys.executable


def record(check, quantity, measured, reference, tol=0.05, kind="relative", unit="-"):
    """A record as lib/analysis/results.cpp judges it."""
    if kind == "relative":
        ok = abs(measured - reference) <= tol * abs(reference)
    elif kind == "absolute":
        ok = abs(measured - reference) <= tol
    elif kind == "at_least":
        ok = measured >= reference
    elif kind == "at_most":
        ok = measured <= reference
    else:
        ok = True
    ok = ok and (kind == "info" or math.isfinite(measured))
    return {"check": check, "quantity": quantity, "measured": measured, "reference": reference,
            "tolerance": tol, "kind": kind, "unit": unit, "pass": bool(ok), "note": "", "meta": {}}


ROOF = {"check": "kirsch_corrected", "quantity": "roof_hoop", "measured": 0.92, "guard": 0.91,
        "reason": "free hole edge", "doc": "docs/verification.md", "documented_at": "abc"}


def test_verdicts(check):
    known = km.parse([ROOF])
    roof = lambda m: record("kirsch_corrected", "roof_hoop", m, 1.0)  # noqa: E731
    cases = [
        (roof(0.92), km.KNOWN, "documented value: known miss"),
        (roof(0.915), km.KNOWN, "better than documented, still failing: known miss"),
        (roof(0.91), km.KNOWN, "at the guard: known miss"),
        (roof(0.905), km.FAIL, "beyond the guard: FAIL"),
        (roof(0.97), km.UNEXPECTED, "passes: unexpected pass"),
        (roof(1.08), km.FAIL, "fails on the other side of the reference: FAIL"),
        (roof(float("nan")), km.FAIL, "not a number: FAIL"),
    ]
    for r, want, what in cases:
        got = km.verdict(r, known.get((r["check"], r["quantity"])))[0]
        check(got == want, f"verdict {what} (measured {r['measured']}: {got})")
    side = record("kirsch_corrected", "side_wall_hoop", -2.86, -3.0)
    check(km.verdict(side)[0] == km.PASS, "unlisted passing record: PASS")
    check(km.verdict(record("x", "y", 2.7, 3.149))[0] == km.FAIL, "unlisted failure: FAIL")
    check(km.verdict(record("x", "y", 1.0, 0.0, kind="info"))[0] == km.INFO, "info record: info")
    # A guard above the reference (a period too long) and a negative reference.
    period = {"check": "p", "quantity": "cubic/period", "measured": 0.2765, "guard": 0.279,
              "reason": "r", "doc": "d"}
    kp = km.parse([period])[("p", "cubic/period")]
    check(km.verdict(record("p", "cubic/period", 0.2765, 0.2565), kp)[0] == km.KNOWN,
          "period above the reference, within its guard: known miss")
    check(km.verdict(record("p", "cubic/period", 0.2800, 0.2565), kp)[0] == km.FAIL,
          "period beyond its guard: FAIL")
    neg = km.parse([dict(period, check="n", quantity="wall", measured=-2.80, guard=-2.75)])
    check(km.verdict(record("n", "wall", -2.78, -3.0), neg[("n", "wall")])[0] == km.KNOWN,
          "negative reference, magnitude low within its guard: known miss")
    bad = km.parse([dict(ROOF, guard=0.95)])  # guard between the documented value and the target
    check(km.verdict(roof(0.92), bad[("kirsch_corrected", "roof_hoop")])[0] == km.FAIL,
          "an entry whose guard is on the wrong side: FAIL (entry contradicts the record)")


def test_classification(check):
    known = km.parse([ROOF])
    recs = [record("kirsch_corrected", "roof_hoop", 0.92, 1.0),
            record("kirsch_corrected", "side_wall_hoop", -2.86, -3.0)]
    cl = km.classify(recs, known)
    check(cl.exit_status() == 0, "known miss within its guard: exit status 0")
    check(cl.check_verdicts() == {"kirsch_corrected": km.KNOWN}, "the check's verdict: known miss")
    cl = km.classify(recs[1:], known)
    check(cl.exit_status() == 1 and cl.stale, "check ran without the listed record: stale, exit 1")
    cl = km.classify([record("other", "q", 1.0, 1.0)], known)
    check(cl.exit_status() == 0 and cl.entries[0][2] == "not run",
          "listed check not run (--only, --quick): not run, exit 0")
    for entry, what in ((dict(ROOF, guard="x"), "a guard that is not a number"),
                        ({k: v for k, v in ROOF.items() if k != "doc"}, "a missing key"),
                        (dict(ROOF, extra=1), "an unknown key")):
        try:
            km.parse([entry])
            check(False, f"an entry with {what} is refused")
        except km.KnownMissError:
            check(True, f"an entry with {what} is refused")
    try:
        km.parse([ROOF, ROOF])
        check(False, "a record listed twice is refused")
    except km.KnownMissError:
        check(True, "a record listed twice is refused")


def test_shipped_list(check):
    """verification/known_misses.toml: parses; every documented value is a known miss of its
    target (references and tolerances as the programs judge them)."""
    targets = {("kirsch_corrected", "roof_hoop"): (1.0, 0.05),
               ("kirsch_finite_plate", "side_wall_peak_over_gross"): (3.237, 0.05),
               ("oscillating_plate", "quintic/period"): (0.2565, 0.05),
               ("oscillating_plate", "cubic/period"): (0.2565, 0.05)}
    known = km.load(km.DEFAULT_PATH)
    check(set(known) == set(targets), f"shipped list names the 4 known misses ({sorted(known)})")
    for key, e in known.items():
        ref, tol = targets.get(key, (math.nan, 0.05))
        v = km.verdict(record(*key, e["measured"], ref, tol), e)
        check(v[0] == km.KNOWN, f"shipped {key[0]} / {key[1]}: documented {e['measured']} is a "
                                f"known miss of {ref} ({v[0]}: {v[1]})")


def run_verify(tmp, name, records, toml):
    """reports.verify --raw on one fake program's records: (exit status, stdout + stderr, md)."""
    raw, out = os.path.join(tmp, name, "raw"), os.path.join(tmp, name, "out")
    os.makedirs(os.path.join(raw, "verify_fake"))
    with open(os.path.join(raw, "verify_fake", "fake.json"), "w") as f:
        json.dump(records, f)
    with open(os.path.join(raw, "verify_fake", "fake_series.csv"), "w") as f:
        f.write("# fake\nx,y,y_exact\n0,0,0\n1,1.1,1\n2,2.1,2\n")
    km_path = os.path.join(tmp, name, "known_misses.toml")
    with open(km_path, "w") as f:
        f.write(toml)
    r = subprocess.run([PY, "-m", "reports.verify", "--raw", raw, "--out", out,
                        "--known-misses", km_path], cwd=ROOT, capture_output=True, text=True)
    md_path = os.path.join(out, "report.md")
    md = open(md_path).read() if os.path.exists(md_path) else ""
    return r.returncode, r.stdout + r.stderr, md


def test_exit_status(check):
    toml = ('[[miss]]\ncheck = "kirsch_corrected"\nquantity = "roof_hoop"\nmeasured = 0.92\n'
            'guard = 0.91\nreason = "free hole edge"\ndoc = "docs/verification.md"\n')
    side = record("kirsch_corrected", "side_wall_hoop", -2.86, -3.0, unit="p")
    roof = lambda m: record("kirsch_corrected", "roof_hoop", m, 1.0, unit="p")  # noqa: E731
    with tempfile.TemporaryDirectory() as tmp:
        rc, log, md = run_verify(tmp, "within", [side, roof(0.92)], toml)
        check(rc == 0, f"known miss within its guard: reports.verify exits 0 (got {rc}: {log[-300:]})")
        check("known miss: kirsch_corrected / roof_hoop" in log, "the known miss is printed")
        order = [md.find(h) for h in ("## Summary", "## Known misses", "## Plots", "## All records")]
        check(all(k >= 0 for k in order) and order == sorted(order),
              f"report order: summary, known misses, plots, full records last ({order})")
        check("| kirsch_corrected | roof_hoop | 0.92 p | 1 p ± 5 % | 0.91 |" in md,
              "known-miss row: measured, target, guard")
        check("[fake](plots/fake.png)" in md, "summary links the check's plot")
        rc, log, _ = run_verify(tmp, "worse", [side, roof(0.90)], toml)
        check(rc != 0 and "FAILING checks: kirsch_corrected" in log and "guard" in log,
              f"known miss worse than its guard: non-zero, named (got {rc})")
        rc, log, _ = run_verify(tmp, "passes", [side, roof(0.99)], toml)
        check(rc != 0 and "UNEXPECTED PASS kirsch_corrected / roof_hoop" in log,
              f"known miss that passes: non-zero, 'unexpected pass' (got {rc})")
        bad = record("fake_bad", "ktg", 2.7, 3.149)
        rc, log, md = run_verify(tmp, "unlisted", [side, roof(0.92), bad], toml)
        check(rc != 0 and "FAILING checks: fake_bad" in log,
              f"unlisted failure: non-zero, named (got {rc})")
        check("| fake_bad | ktg | 2.7 | 3.149 | ± 5 % | - | FAIL |" in md, "full table row FAIL")


def test_skipped_program(check):
    from reports import verify_runs
    skip = verify_runs.exit_status_record("verify_x", {"exit_code": 77, "log": "skipped: no X"},
                                          [], {})
    check(skip is not None and skip["kind"] == "info" and skip["pass"] and "no X" in skip["note"],
          f"a program that exits 77 gives an unjudged 'skipped' record ({skip})")
    crash = verify_runs.exit_status_record("verify_x", {"exit_code": 3, "log": "boom"}, [], {})
    check(crash is not None and not crash["pass"], "a program that exits 3 with no records fails")


def main():
    check = Checks()
    for t in (test_verdicts, test_classification, test_shipped_list, test_exit_status,
              test_skipped_program):
        print(f"== {t.__name__}")
        t(check)
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
