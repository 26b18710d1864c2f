"""Ren et al.'s (2023) sensitivity sweeps (their section 5, Figures 14 to 16) on example 1's
flaw, one run per value in one process, with the stress rows and the wing-crack comparison of
every run (`make sweep` runs the ensemble over strength fields instead: workflow/Snakefile,
reports.ensemble_report; reports.flow_measure reuses this module's measures).

    /usr/bin/python3 -m reports.sweep --build build [--only angle,width,length] [--skip-run]
                                      [--set specimen.spacing=1e-3]   (coarser, for a quick look)

Crack angle 15..75 deg step 15 (from the horizontal, as the paper), width 0.6 / 1.2 / 1.8 /
2.4 mm, length 5..25 mm step 5: each the case file cases/sweeps/<sweep>_<value>.toml when it
exists (angle_15, width_0p6mm, length_5mm), else a `sphrock run` of the base case (example 1)
with `--set flaws[1].<key>=<value>`; run directories in runs/sweep/. Measured per run: the
maximum principal stress of intact particles at 0.01 mm (the paper's "maximum tensile stress"),
the displacement of first damage, the initiation angle of the first crack from a flaw tip (from
the horizontal, and from the flaw), its path angle from the load axis. Writes reports/sweep/,
summary first: one row per sweep, then one figure per measure and sweep, the wing-crack
comparison (reports.initiation) of the angle sweep, and the table of every run last; the damage
map of every run, report.md, index.html, metrics.json. A width below the lattice spacing is cut
at the spacing (lib/geometry/specimen.hpp), so 0.6 mm may be wider in the run than its nominal
value.
"""
import argparse
import glob
import math
import os
import sys

from reports import analysis, initiation, plots, runio
from reports.document import Document, Thumb

SWEEPS = {
    "angle": ("angle", [15.0, 30.0, 45.0, 60.0, 75.0], 1.0, "crack angle from horizontal [deg]"),
    "width": ("width", [0.6e-3, 1.2e-3, 1.8e-3, 2.4e-3], 1e3, "crack width [mm]"),
    "length": ("length", [5e-3, 10e-3, 15e-3, 20e-3, 25e-3], 1e3, "crack length [mm]"),
}
MTS_DEG = 70.5
MEASURE_ERRORS = (runio.RunError, OSError, KeyError, ValueError)


def base_case(folder):
    for pat in ("sweep_base.toml", "sweeps/base*.toml", "example1.toml", "example1_*.toml"):
        found = sorted(glob.glob(os.path.join(folder, pat)))
        found = [f for f in found if not any(c.isdigit() for c in os.path.basename(f)[8:12])] \
            if pat.startswith("example1_") else found
        if found:
            return found[0]
    return os.path.join(folder, "example1.toml")


def template(folder, sweep, value):
    """The case file's own sweep template, cases/sweeps/<sweep>_<value>.toml (angle_15,
    width_0p6mm, length_5mm), or None."""
    label = f"{value:g}" if sweep == "angle" else f"{value:g}".replace(".", "p") + "mm"
    path = os.path.join(folder, "sweeps", f"{sweep}_{label}.toml")
    return path if os.path.exists(path) else None


def first_tip_crack(m):
    tips = [(p, r) for n, p, r in analysis.features({"flaws": m["flaws"]}, m["dx"]) if "_tip" in n]
    for c in m["cracks"]:
        if any(math.dist(c["initiation_point"], p) <= r for p, r in tips):
            return c
    return None


def run_point(a, base, sweep, v, problems):
    """Runs (unless --skip-run) and measures one sweep value; its metrics or None."""
    key, _, scale, _ = SWEEPS[sweep]
    name = f"{sweep}_{v * scale:g}"
    rundir = os.path.join(a.runs, name)
    wall = None
    if not a.skip_run:
        tpl = template(a.cases, sweep, v * scale)
        case, sets = (tpl, []) if tpl else (base, [f"flaws[1].{key}={v!r}"])
        r = analysis.run_noted(a.build, case, rundir, list(a.set) + sets, a.threads, name,
                               problems, accept=(0,))
        wall = r["wall_s"]
    try:
        m = analysis.analyse(a.build, rundir, a.out, name, f"{sweep} = {v * scale:g}")
    except MEASURE_ERRORS as e:
        problems.append(f"{name}: analysis failed: {e}")
        return None
    m["wall_s"] = wall
    return m


def point_measures(m):
    """What a sweep plots of one run: s1 [MPa], onset [mm], initiation angle from x, from the
    flaw, path from the load axis [deg] (None where there is no tip crack)."""
    c = first_tip_crack(m)
    fl = (m["flaws"] or [{}])[0]
    a_x = None if c is None or c["initiation_angle_deg"] is None else c["initiation_angle_deg"] % 180
    flaw_angle = float(fl.get("angle", 0)) % 180
    return {"s1": m["s1_max_at_0.01mm"] / 1e6, "onset": m["onset_displacement"] * 1e3,
            "angle_x": a_x,
            "from_flaw": None if a_x is None else runio.acute_between(a_x, flaw_angle),
            "path": None if c is None else c["path_angle_from_load_axis"]}


def run_sweep(a, base, sweep, problems, allm):
    """Every value of one sweep: {name, xs, points, rows, failed}."""
    _, values, scale, _ = SWEEPS[sweep]
    res = {"name": sweep, "xs": [], "points": [], "rows": [], "failed": 0, "runs": len(values)}
    na = lambda v: "n/a" if v is None else f"{v:.1f}"  # noqa: E731
    for v in values:
        m = run_point(a, base, sweep, v, problems)
        if m is None:
            res["failed"] += 1
            continue
        allm[m["name"]] = m
        p = point_measures(m)
        res["xs"].append(v * scale)
        res["points"].append(p)
        res["rows"].append([m["name"], m["particles"], f"{p['s1']:.3f}", f"{p['onset']:.4f}",
                            na(p["angle_x"]), na(p["from_flaw"]), na(p["path"]), na(m["wall_s"]),
                            Thumb(m["figures"]["damage"], m["name"])])
    return res


def draw_sweep(a, res):
    """The sweep's three figures: [(file, caption)]."""
    if not res["xs"]:
        return []
    sweep, label = res["name"], SWEEPS[res["name"]][3]
    col = lambda k: [p[k] for p in res["points"]]  # noqa: E731
    figs = []
    for what, ys, yl, ref in (
            ("s1", {"max s1 at 0.01 mm": col("s1")}, "max principal stress [MPa]", None),
            ("onset", {"first damage": col("onset")}, "displacement at first damage [mm]", None),
            ("angle", {"from the flaw": col("from_flaw"), "path from the load axis": col("path")},
             "angle [deg]", (MTS_DEG, "MTS 70.5 deg from the flaw"))):
        fig = f"sweep_{sweep}_{what}.png"
        plots.xy(res["xs"], ys, label, yl, os.path.join(a.out, fig), f"{sweep} sweep: {what}", ref)
        figs.append((fig, f"{sweep} sweep: {yl}"))
    return figs


def _span(vals, fmt):
    vals = [v for v in vals if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if not vals:
        return "n/a"
    return fmt.format(min(vals)) if min(vals) == max(vals) else \
        fmt.format(min(vals)) + " to " + fmt.format(max(vals))


def sweep_headline(res):
    col = lambda k: [p[k] for p in res["points"]]  # noqa: E731
    return (f"{len(res['points'])} runs; max s1 at 0.01 mm {_span(col('s1'), '{:.3f}')} MPa; "
            f"first damage {_span(col('onset'), '{:.4f}')} mm; initiation vs flaw "
            f"{_span(col('from_flaw'), '{:.0f}')} deg (MTS {MTS_DEG}); path vs load axis "
            f"{_span(col('path'), '{:.0f}')} deg")


def sweep_verdict(res, wing):
    if res["failed"]:
        return f"FAIL ({res['failed']} of {res['runs']} runs not measured)"
    if res["name"] == "angle" and wing:
        judged = [r for r in wing["records"] if r["kind"] != "info"]
        good = sum(r["pass"] for r in judged)
        ok = bool(judged) and good == len(judged)
        return f"{'reproduced' if ok else 'not reproduced'} ({good} of {len(judged)} initiation " \
               "records within tolerance)"
    return f"all {res['runs']} runs measured"


def report(a, base, results, figures, wing, problems):
    doc = Document("sphrock: sensitivity sweeps of the flaw (Ren et al. 2023, section 5)")
    doc.p(f"Generated by `make sweep` (reports.sweep). Base case {base}; overrides for every "
          f"run: {a.set or 'none'}. Every number was measured from the run directories under "
          f"{a.runs}; the table of every run is at the end.")
    doc.h("Summary")
    doc.table(["sweep", "headline figure", "verdict", "plot"],
              [[f"{r['name']} sweep", sweep_headline(r),
                sweep_verdict(r, wing if r["name"] == "angle" else None),
                Thumb(figures[r["name"]][-1][0], r["name"]) if figures[r["name"]] else "-"]
               for r in results])
    if problems:
        doc.h("Problems")
        doc.bullets(problems)
    for r in results:
        if figures[r["name"]]:
            doc.h(f"{r['name']} sweep")
            for fig, cap in figures[r["name"]]:
                doc.figure(fig, cap)
    if wing:
        doc.h("Wing-crack initiation against theory and experiment (angle sweep)")
        doc.table(initiation.HEAD, wing["rows"])
        doc.code("\n".join(wing["problems"] + initiation.record_lines(wing["records"])))
    doc.h("Runs: all measurements")
    for r in results:
        doc.h(f"{r['name']} sweep", 3)
        doc.table(["run", "particles", "max s1 at 0.01 mm [MPa]", "first damage [mm]",
                   "initiation angle from x [deg]", "initiation vs flaw [deg]",
                   "path vs load axis [deg]", "wall [s]", "damage map"], r["rows"])
    return doc


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="python3 -m reports.sweep", description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--cases", default="cases")
    ap.add_argument("--base", default=None, help="base case (default: see above)")
    ap.add_argument("--runs", default="runs/sweep")
    ap.add_argument("--out", default="reports/sweep")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--only", default="angle,width,length")
    ap.add_argument("--skip-run", action="store_true")
    ap.add_argument("--set", action="append", default=[])
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(argv)
    base = a.base or base_case(a.cases)
    os.makedirs(a.out, exist_ok=True)
    allm, problems = {}, []
    results = [run_sweep(a, base, s, problems, allm) for s in a.only.split(",") if s]
    figures = {r["name"]: draw_sweep(a, r) for r in results}
    angle = next((r for r in results if r["name"] == "angle" and r["xs"]), None)
    wing = None
    if angle:
        wing = initiation.compare(a.build, os.path.join(a.out, "validation"),
                                  [os.path.join(a.runs, f"angle_{x:g}") for x in angle["xs"]])
    report(a, base, results, figures, wing, problems).write(a.out)
    runio.write_metrics(a.out, {"metrics": allm, "problems": problems})
    print(f"wrote {a.out}/report.md, index.html; {len(problems)} problem(s)")
    for p in problems:
        print("  " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
