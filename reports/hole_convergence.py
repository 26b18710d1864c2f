"""The applied stress at which the hole of cases/validation/hole.toml first fails at its roof or
floor, against the particle spacing. Kirsch's solution puts the roof's hoop stress at the applied
compression sigma on the surface and at sigma/2 (3 a^4/r^4 - a^2/r^2) at a distance r from the
centre; on a lattice the particles nearest the roof sit where the cut of the hole leaves them.
This study measures whether the failure stress approaches Kirsch's f_t as the spacing falls, and
where the first particle fails.

Every run loads at the platen speed of `make validate` (2e-8 m per platen per step at the case's
spacing, scaled with the spacing) to 0.04 mm of shortening, past the roof's first failure; the
damage rule does not matter before the first failure.

Run:    /usr/bin/python3 -m reports.hole_convergence --build build [--spacings 0.6667,0.5,0.3333]
Shows:  reports/hole_convergence/{index.html,report.md,metrics.json}: per spacing the particles,
        the first row's distance from the centre on the load axis (r1/a), Kirsch's failure
        stress for that row (f_t over the hoop factor at r1), where the first particle failed
        (its distance from the load axis and from the centre), and the measured applied stress
        at the first roof/floor failure, over f_t.
"""
import os
import sys

import numpy as np

from . import analysis, crack_types, runio
from .document import Document

CASE = "cases/validation/hole.toml"
STEP_AT_CASE = 2e-8  # displacement per platen per step at the case's spacing (make validate's)
TO = 4e-5  # total shortening of every run [m]


def hoop_factor(rho):
    """Kirsch: the hoop stress on the load axis at r = rho a, over the remote compression."""
    return 0.5 * (3.0 / rho ** 4 - 1.0 / rho ** 2)


def first_row(frame, centre, radius, dx):
    """r1 / a: the distance from the centre of the particle nearest the load axis above and
    below the hole (the column nearest the axis; two columns when the axis falls between)."""
    x0 = frame["x0"]
    off = np.abs(x0[:, 0] - centre[0])
    near = off <= off.min() + 1e-6 * dx
    r = np.hypot(x0[near, 0] - centre[0], x0[near, 1] - centre[1])
    return float(r[r > radius].min() / radius)


def first_failure(frame, centre, radius):
    """(|x - x_c|, r / a) of the particle that failed first (the smallest failure_displacement),
    or None without a failure."""
    fd = frame["failure_displacement"]
    if not np.isfinite(fd).any():
        return None
    k = int(np.nanargmin(fd))
    dx0 = frame["x0"][k] - np.asarray(centre)
    return float(abs(dx0[0])), float(np.hypot(*dx0) / radius)


def parse_args(argv):
    ap = runio.study_arguments("hole_convergence", __doc__)
    ap.add_argument("--spacings", default="6.666666666667e-4,5e-4,4e-4,3.333333333333e-4",
                    help="comma-separated specimen.spacing values [m], coarse to fine")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--skip-run", action="store_true", help="measure existing run directories")
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    os.makedirs(a.out, exist_ok=True)
    try:
        base = runio.resolved_config(a.build, CASE)
    except runio.RunError as e:
        sys.exit(str(e))
    dx_case = runio.spacing(base)
    hole = next(f for f in base["flaws"] if f.get("type") == "hole")
    centre, radius = hole["centre"], float(hole["radius"])
    ft = float(base["material"]["tensile_strength"])
    rows, out, problems = [], [], []
    for text in a.spacings.split(","):
        dx = float(text)
        rundir = os.path.join(a.runs, f"dx{dx * 1e3:.4f}mm")
        step = STEP_AT_CASE * dx / dx_case
        sets = [f"specimen.spacing={dx!r}", f"loading.displacement_per_step={step!r}",
                f"loading.target_displacement={TO!r}", f"output.frames=[{TO!r}]"]
        if not a.skip_run:
            r = analysis.run_noted(a.build, CASE, rundir, sets, a.threads,
                                   f"spacing {dx * 1e3:.4f} mm", problems, accept=(0,))
            if r["rc"] != 0:
                continue
        try:
            res = crack_types.classify_run(rundir)
        except (runio.RunError, OSError, KeyError, ValueError) as e:
            problems.append(f"spacing {dx:g}: measurement failed: {e}")
            continue
        roof = res["hole_sectors"][0]["roof/floor"]
        rho = first_row(res["frame"], centre, radius, dx)
        estimate = ft / hoop_factor(rho)
        measured = None if roof is None else roof["start_stress"]
        first = first_failure(runio.read_frame(runio.read_pvd(rundir)[-1][1]), centre, radius)
        out.append({"spacing": dx, "particles": len(res["frame"]["x0"]), "r1_over_a": rho,
                    "first_row_estimate": estimate, "roof_failure_stress": measured,
                    "roof_failure_displacement": None if roof is None else roof["start"],
                    "roof_first_mode": None if roof is None else roof["first_mode"],
                    "first_failure_off_axis": None if first is None else first[0],
                    "first_failure_r_over_a": None if first is None else first[1]})
        rows.append([f"{dx * 1e3:.4f}", len(res["frame"]["x0"]), f"{radius / dx:.1f}",
                     f"{rho:.4f}", f"{estimate / 1e6:.3f}",
                     "-" if first is None else f"{first[0] * 1e3:.3f} mm, {first[1]:.4f}",
                     "no failure" if measured is None else f"{measured / 1e6:.3f}",
                     "-" if measured is None else f"{measured / ft:.3f}",
                     "-" if roof is None else roof["first_mode"]])
    doc = Document("The hole's first roof/floor failure against the spacing")
    doc.p(f"Case {CASE}: a hole of radius {radius * 1e3:g} mm, f_t = {ft / 1e6:g} MPa. Kirsch's "
          "estimate of the applied stress at the first roof failure is f_t on the surface, and "
          "f_t over the hoop factor sigma_tt / sigma = (3 a^4/r^4 - a^2/r^2) / 2 for the first "
          "row of particles at r1.")
    doc.table(["spacing [mm]", "particles", "a / dx", "r1 / a", "first-row estimate [MPa]",
               "first failure: off the axis, r / a", "measured [MPa]", "measured / f_t",
               "first mode"], rows)
    if problems:
        doc.h("Problems")
        doc.bullets(problems)
    doc.write(a.out)
    runio.write_metrics(a.out, {"case": CASE, "runs": out, "problems": problems})
    for row in rows:
        print(" | ".join(str(c) for c in row))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
