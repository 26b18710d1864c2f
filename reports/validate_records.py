"""The one record of `make validate` (reports/validate.py and its parts): what was measured
against what reference, with which tolerance, the verdict and the source."""
import math


def record(rule, check, quantity, measured, reference, tol, unit, kind, source, detail="",
           values=None):
    """One judged or info record; kind: relative, absolute, at_most, holds (a statement: measured
    1 or 0, what was seen in detail), info. `values`: the single measurements that `measured`
    summarises (e.g. one per placement), kept in the record when given."""
    if kind == "info":
        verdict = "info"
    elif measured is None or (isinstance(measured, float) and not math.isfinite(measured)):
        verdict = "not measured"
    elif kind == "relative":
        verdict = "PASS" if abs(measured / reference - 1.0) <= tol else "FAIL"
    elif kind == "absolute":
        verdict = "PASS" if abs(measured - reference) <= tol else "FAIL"
    elif kind == "at_most":
        verdict = "PASS" if measured <= tol else "FAIL"
    elif kind == "holds":  # measured: 1 when the statement holds, 0 when not
        verdict = "PASS" if measured == 1 else "FAIL"
    else:
        verdict = "info"
    out = {"rule": rule, "check": check, "quantity": quantity, "measured": measured,
           "reference": reference, "tolerance": tol, "unit": unit, "kind": kind,
           "verdict": verdict, "source": source, "detail": detail}
    if values is not None:
        out["values"] = values
    return out
