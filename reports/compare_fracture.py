"""`make compare`, its fracture part: the same specimens cracked by sphrock (both damage rules),
by bond-based peridynamics in LAMMPS PERI (reports/peri_fracture.py) and by AT2 phase-field
fracture in DOLFINx (reports/phase_field.py), side by side.

    /usr/bin/python3 -m reports.compare_fracture --build build [--only intact,slot_45]
        [--rules stress_free,crack_band] [--jobs N] [--threads N] [--reuse]
        [--peri-layers 7] [--out reports/compare] [--runs runs/compare]

The specimens go --jobs at a time (default: the machine's cores), each specimen's runs in turn,
sphrock's with --threads OpenMP threads (default: the cores over --jobs).

Specimens (FRACTURE_CASES): example 1, example 4, and the single-flaw angle series of
cases/strength (intact, one 16 x 1.2 mm slot at 0, 30, 45, 60, 90 deg), each at its case's
spacing. Every run uses 2e-8 m per platen per step (RATE_SETS: four times Ren et al.'s rate, as
docs/validation.md's strength table) and runs to 0.5 mm of shortening or until the force has
fallen below half its peak after the first failure, as the angle series' cases do. The
peridynamic run moves its platens at the speed of the sphrock run of the same specimen
(displacement per step / its dt), to the same shortening; the phase field, quasi-static, takes
load steps of PF_STEP on a mesh of size PF_H_OVER_L x l.

Per specimen and method: the particles, the mean platen stress at the first crack (sphrock:
the last series row before a failed particle; peridynamics: the first record with a broken
particle) and at the peak, the peak over the intact specimen's of the same method, where the
first cracks sit, the crack polylines (crack_extract, in the frame sphrock's reports choose:
reports/analysis.crack_frame) and the wall time. Between every pair of methods: the Hausdorff
distance of the crack sets over W (crack_extract hausdorff). A figure per specimen overlays the
paths. Writes OUT/fracture.json and OUT/fracture_<case>.png; reports.compare puts the tables in
its report. --reuse keeps a run whose summary.json says it finished (status ok).
`--peri-layers N` runs the peridynamics as a periodic slab of N layers (peri_fracture
--layers; make compare keeps one layer, about 40 times cheaper: docs/compare.md).
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys

import numpy as np

from reports import analysis, fem_elastic, peri_fracture, runio
from reports.document import fmt

FRACTURE_CASES = {
    "example1_inclined_crack": "cases/example1_inclined_crack.toml",
    "example4_circular_hole": "cases/example4_circular_hole.toml",
    **{n: f"cases/strength/{n}.toml"
       for n in ("intact", "slot_0", "slot_30", "slot_45", "slot_60", "slot_90")}}
RULES = ("stress_free", "crack_band")
# A frame every FRAME_EVERY up to the target: the examples' own frames end at 0.06 mm, before
# a crack_band crack has opened to damage 0.5 (runio.cracked).
TARGET, FRAME_EVERY = 5e-4, 2e-5  # [m]
RATE_SETS = ["loading.displacement_per_step=2e-8", f"loading.target_displacement={TARGET!r}",
             "loading.stop_below_peak_fraction=0.5",
             "output.frames=[" + ", ".join(f"{FRAME_EVERY * k:.6g}" for k in
                                          range(1, int(round(TARGET / FRAME_EVERY)) + 1)) + "]"]
METHOD_COLOURS = {"stress_free": "tab:blue", "crack_band": "tab:green", "peridynamics": "tab:red",
                  "phase_field": "tab:purple"}
PF_STEP = 2.5e-6  # [m] the phase-field load step (shortening): about 30 steps to example 1's peak
PF_H_OVER_L = 1.0  # the phase-field mesh size over l in make compare (docs/compare.md: at 0.5)


def sph_fracture(build, case, rundir, rule, threads, reuse, sets=()):
    """One sphrock fracture run and its measures."""
    done = os.path.join(rundir, "summary.json")
    ran = None
    if not (reuse and os.path.exists(done) and runio.read_summary(rundir).get("status") == "ok"):
        ran = analysis.run_case(build, case, rundir,
                                RATE_SETS + list(sets) + [f"material.damage_rule={rule}"],
                                threads, timeout=4 * 3600)
        if ran["rc"] != 0:
            raise RuntimeError(f"sphrock run exited {ran['rc']}: {ran['stderr'][-400:]}")
    s = runio.read_summary(rundir)
    cfg = runio.read_config(rundir)
    series = runio.read_series(rundir)
    width, height = runio.specimen_size(cfg)
    stress = 0.5 * (series["force_top"] + series["force_bottom"]) / width
    intact = series["damaged"] == 0
    frames = runio.read_pvd(rundir)
    final = runio.read_frame(frames[-1][1])
    crack_d, crack_f, crack_frac = analysis.crack_frame(frames, final)
    dx = runio.spacing(cfg)
    cracks = runio.extract_cracks(build, crack_f, dx, rundir)
    onset = runio.failed(final)
    fd = final.get("failure_displacement", np.full(len(final["x0"]), np.nan))
    first_sites = []
    if onset.any() and np.isfinite(fd[onset]).any():
        first = onset & (fd <= np.nanmin(fd[onset]) * (1 + 1e-9))
        first_sites = analysis.clusters(final["x0"][first], 2 * dx)
    return {
        "method": rule, "particles": int(s["particles"]), "spacing": dx,
        "peak_stress": s["peak_force"] / width, "peak_displacement": s["peak_force_displacement"],
        "first_crack_stress": float(stress[intact][-1]) if intact.any() and not intact.all()
        else None,
        "first_crack_displacement": s.get("first_damage_displacement"),
        "first_crack_sites": first_sites, "cracks": len(cracks.get("cracks", [])),
        "cracks_json": os.path.join(rundir, "cracks.json"), "crack_displacement": crack_d,
        "crack_frame_cracked_fraction": crack_frac, "status": s.get("status"),
        "message": s.get("message", ""), "dt": s["dt"],
        "displacement_per_step": float(cfg["loading"]["displacement_per_step"]),
        "target": float(cfg["loading"]["target_displacement"]),
        "wall_s": s.get("wall_seconds") if ran is None else ran["wall_s"],
        "reused": ran is None, "threads": threads, "width": width, "height": height}


def method_run(module, method, build, case, rundir, reuse, options):
    """`python3 -m reports.<module> CASE --build B --out RUNDIR OPTIONS` (peri_fracture or
    phase_field) unless --reuse finds its summary.json; returns the summary."""
    done = os.path.join(rundir, "summary.json")
    reused = reuse and os.path.exists(done)
    if not reused:
        r = subprocess.run([sys.executable, "-m", f"reports.{module}", case, "--build", build,
                            "--out", rundir] + options, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{module} exited {r.returncode}: "
                               f"{(r.stderr or r.stdout)[-400:]}")
    with open(done) as f:
        s = json.load(f)
    s["method"], s["reused"] = method, reused
    return s


def peri_run(build, case, rundir, platen_speed, max_displacement, reuse, spacing=None,
             layers=1):
    options = ["--platen-speed", repr(platen_speed), "--max-displacement",
               repr(max_displacement), "--layers", str(layers)] + (
                   ["--spacing", repr(spacing)] if spacing else [])
    return method_run("peri_fracture", "peridynamics", build, case, rundir, reuse, options)


def phase_field_run(build, case, rundir, max_displacement, reuse, h_over_l=PF_H_OVER_L):
    steps = max(4, int(math.ceil(max_displacement / PF_STEP)))
    options = ["--steps", str(steps), "--max-displacement", repr(max_displacement),
               "--h-over-l", repr(h_over_l)]
    return method_run("phase_field", "phase_field", build, case, rundir, reuse, options)


def overlay_figure(out, name, methods):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(methods), figsize=(2.6 * len(methods), 5.2), sharey=True)
    axes = np.atleast_1d(axes)
    rings = []  # the flaws' outlines, from a peridynamic or phase-field run's outline.json
    for r in methods.values():
        path = os.path.join(os.path.dirname(r["cracks_json"]), "particles", "outline.json")
        if os.path.exists(path):
            with open(path) as f:
                rings = [h for pc in json.load(f)["pieces"] for h in pc["holes"]]
            break
    for ax, (m, r) in zip(axes, methods.items()):
        for ring in rings:
            q = np.asarray(ring + ring[:1]) * 1e3
            ax.plot(q[:, 0], q[:, 1], "-", color="0.5", lw=0.8)
        with open(r["cracks_json"]) as f:
            c = json.load(f)
        for crack in c.get("cracks", []):
            for path in crack["paths"]:
                p = np.asarray(path)
                ax.plot(p[:, 0] * 1e3, p[:, 1] * 1e3, "-", lw=1, color=METHOD_COLOURS.get(m, "k"))
        for sx, sy in r.get("first_crack_sites", []):
            ax.plot(sx * 1e3, sy * 1e3, "k*", ms=8)
        ax.set_title(f"{m}\n(at {r['crack_displacement'] * 1e3:.3g} mm)", fontsize=8)
        ax.set_aspect("equal")
        ax.set_xlim(0, r.get("width", 0.05) * 1e3)
        ax.set_ylim(0, r.get("height", 0.1) * 1e3)
        ax.set_xlabel("x [mm]")
    axes[0].set_ylabel("y [mm]")
    path = f"fracture_{name}.png"
    fig.savefig(os.path.join(out, path), dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path


def one_specimen(build, name, case, runs, rules, threads, reuse, quick_sets, peri_spacing_factor,
                 pf_h_over_l, have_peri, have_pf, log, peri_layers=1):
    """One specimen by every method, in turn (the peridynamic and phase-field runs take the
    platen speed and the end of loading from the first sphrock run): (result, problems)."""
    r = {"case": case, "methods": {}}
    problems = []
    for rule in rules:
        try:
            m = sph_fracture(build, case, os.path.join(runs, name, f"fracture_{rule}"), rule,
                             threads, reuse, quick_sets)
        except Exception as e:  # noqa: BLE001  -- reported, the study goes on
            problems.append(f"{name} {rule}: {type(e).__name__}: {e}")
            continue
        r["methods"][rule] = m
        log(f"{name} {rule}: peak {m['peak_stress'] / 1e6:.3g} MPa, {m['wall_s']:.0f} s")
    sph = next(iter(r["methods"].values()), None)
    if have_peri:
        speed = (sph["displacement_per_step"] / sph["dt"]) if sph else 0.044
        spacing = None
        if peri_spacing_factor and sph:
            spacing = sph["spacing"] * peri_spacing_factor
        try:
            # a slab runs in its own directory, so that --reuse never takes a layer for a slab
            pdir = "fracture_peridynamics" + (f"_{peri_layers}_layers" if peri_layers > 1 else "")
            m = peri_run(build, case, os.path.join(runs, name, pdir), speed,
                         sph["target"] if sph else TARGET, reuse, spacing, peri_layers)
            m["width"], m["height"] = (sph["width"], sph["height"]) if sph else (0.05, 0.1)
            r["methods"]["peridynamics"] = m
            log(f"{name} peridynamics: peak {m['peak_stress'] / 1e6:.3g} MPa, "
                f"{m['wall_s']:.0f} s")
        except Exception as e:  # noqa: BLE001
            problems.append(f"{name} peridynamics: {type(e).__name__}: {e}")
    if have_pf and sph:
        try:
            m = phase_field_run(build, case, os.path.join(runs, name, "fracture_phase_field"),
                                sph["target"], reuse, pf_h_over_l)
            m["width"], m["height"] = sph["width"], sph["height"]
            r["methods"]["phase_field"] = m
            log(f"{name} phase field: peak {m['peak_stress'] / 1e6:.3g} MPa, "
                f"{m['wall_s']:.0f} s")
        except Exception as e:  # noqa: BLE001
            problems.append(f"{name} phase field: {type(e).__name__}: {e}")
    names = list(r["methods"])
    r["hausdorff"] = {}
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            ma, mb = r["methods"][a], r["methods"][b]
            try:
                h = runio.hausdorff(build, ma["cracks_json"], mb["cracks_json"],
                                    ma.get("width", 0.05))
                r["hausdorff"][f"{a} / {b}"] = h
            except Exception as e:  # noqa: BLE001
                problems.append(f"{name} Hausdorff {a}/{b}: {e}")
    return r, problems


def study(build, out, runs, only=(), rules=RULES, threads=2, reuse=False, quick_sets=(),
          peri_spacing_factor=None, pf_h_over_l=PF_H_OVER_L, log=print, jobs=1, peri_layers=1):
    """Every specimen by every method: ({case: {"methods": {...}, "hausdorff": {...}}},
    problems). `jobs` specimens at once, each run with `threads` OpenMP threads (sphrock)."""
    cases = {n: c for n, c in FRACTURE_CASES.items() if not only or n in only}
    os.makedirs(out, exist_ok=True)
    have_peri, why = peri_fracture.available()
    have_pf, why_pf = fem_elastic.available()
    results, problems = {}, []
    if not have_peri:
        problems.append(f"peridynamics skipped: {why}")
    if not have_pf:
        problems.append(f"phase field skipped: {why_pf}")
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {name: pool.submit(one_specimen, build, name, case, runs, rules, threads,
                                     reuse, quick_sets, peri_spacing_factor, pf_h_over_l,
                                     have_peri, have_pf, log, peri_layers)
                   for name, case in cases.items()}
        for name, fut in futures.items():  # in the specimens' order, whichever ends first
            results[name], p = fut.result()
            problems += p
    for name, r in results.items():  # matplotlib in this thread only
        if r["methods"]:
            r["figure"] = overlay_figure(out, name, r["methods"])
    for method in set(m for r in results.values() for m in r["methods"]):
        base = results.get("intact", {}).get("methods", {}).get(method)
        for r in results.values():
            m = r["methods"].get(method)
            if m and base:
                m["over_intact"] = m["peak_stress"] / base["peak_stress"]
    return results, problems


def _mpa(v):
    return "-" if v is None else f"{v / 1e6:.3g}"


def report_sections(doc, fracture):
    """The fracture table, the cost per method, the Hausdorff distances and the overlays, into
    reports.compare's Document."""
    layers = sorted({r["methods"]["peridynamics"].get("layers", 1) for r in fracture.values()
                     if "peridynamics" in r["methods"]})
    slab = ("one layer, bonds in the plane" if layers in ([], [1]) else
            "a periodic slab of " + " / ".join(map(str, layers)) + " layer(s), the 3D material")
    doc.h("Fracture: sphrock's two damage rules, peridynamics (LAMMPS PERI) and phase field "
          "(DOLFINx)")
    doc.p("The same lattice, material and platen speed; 2e-8 m per platen per step (four times "
          "Ren et al.'s rate). Stresses are the mean platen stress (force / W). First crack: the "
          "last record before the first cracked point (sphrock: a failed particle; "
          "peridynamics: a particle that lost 35 % of its bonds; phase field: d >= 0.95). "
          "Peridynamics is bond-based "
          f"(pair peri/pmb, nu = 1/4, horizon 3 dx, critical stretch from G_f; {slab}); the "
          "phase field is AT2 with the spectral split and a history field, l = 27 E G_f / (256 "
          "f_t^2) (docs/compare.md).")
    rows = []
    for name, r in fracture.items():
        for m, v in r["methods"].items():
            sites = "; ".join(f"({x * 1e3:.1f}, {y * 1e3:.1f})"
                              for x, y in v.get("first_crack_sites", [])[:4])
            size = (f"{v['particles']} particles" if "particles" in v else
                    f"{v.get('elements', '-')} cells (h {v.get('mesh_size', 0) * 1e3:.2g} mm)")
            rows.append([name, m, size, _mpa(v.get("first_crack_stress")),
                         _mpa(v["peak_stress"]), fmt(v.get("over_intact"), 3),
                         fmt(v["peak_displacement"] * 1e3, 3), sites or "-",
                         str(v.get("cracks", "-")), fmt(v.get("wall_s"), 3) +
                         (" (reused)" if v.get("reused") else "")])
    doc.table(["specimen", "method", "size", "first crack [MPa]", "peak [MPa]",
               "peak / intact", "at shortening [mm]", "first cracks at [mm]", "cracks",
               "wall [s]"], rows)
    doc.h("Cost per method")
    rows = []
    for method in sorted({m for r in fracture.values() for m in r["methods"]}):
        runs = [r["methods"][method] for r in fracture.values() if method in r["methods"]]
        walls = [v["wall_s"] for v in runs if v.get("wall_s") is not None]
        reused = sum(1 for v in runs if v.get("reused"))
        rows.append([method, str(len(runs)), fmt(sum(walls), 4), fmt(max(walls), 3) if walls
                     else "-", f"{reused} reused" if reused else ""])
    threads = sorted({v.get("threads") for r in fracture.values() for v in r["methods"].values()
                      if v.get("threads")})
    doc.p(f"Wall time of the runs (sphrock: {'/'.join(map(str, threads)) or '-'} OpenMP "
          "thread(s); peridynamics: one LAMMPS process; phase field: one process, MUMPS), the "
          "machine's load as it was: with --jobs above 1 the specimens' runs share the cores.")
    doc.table(["method", "specimens", "total wall [s]", "longest [s]", ""], rows)
    doc.h("Crack paths: Hausdorff distance over W between the methods")
    rows = []
    for name, r in fracture.items():
        for pair, h in r.get("hausdorff", {}).items():
            rows.append([name, pair, fmt(h.get("normalised"), 3),
                         f"{h.get('paths_a', '-')} / {h.get('paths_b', '-')}"])
    doc.table(["specimen", "methods", "Hausdorff / W", "paths"], rows)
    for name, r in fracture.items():
        if r.get("figure"):
            doc.figure(r["figure"], f"{name}: crack paths by method (stars: first cracks).")


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="python3 -m reports.compare_fracture",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="reports/compare")
    ap.add_argument("--runs", default="runs/compare")
    ap.add_argument("--only", default="")
    ap.add_argument("--rules", default=",".join(RULES))
    ap.add_argument("--jobs", type=int, default=0,
                    help="specimens at once (default: the machine's cores)")
    ap.add_argument("--threads", type=int, default=0,
                    help="OpenMP threads of each sphrock run (default: the cores over --jobs)")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--peri-layers", type=int, default=1,
                    help="the peridynamics as a periodic slab of N layers (default 1: one layer)")
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    only = [n.strip() for n in a.only.split(",") if n.strip()]
    unknown = [n for n in only if n not in FRACTURE_CASES]
    if unknown:
        print(f"compare_fracture: no fracture case {', '.join(unknown)} "
              f"(cases: {', '.join(FRACTURE_CASES)})", file=sys.stderr)
        return 2
    cores = os.cpu_count() or 1
    jobs = a.jobs or cores
    results, problems = study(a.build, a.out, a.runs, only,
                              [r for r in a.rules.split(",") if r],
                              a.threads or max(1, cores // jobs), a.reuse, jobs=jobs,
                              peri_layers=a.peri_layers)
    with open(os.path.join(a.out, "fracture.json"), "w") as f:
        json.dump({"results": results, "problems": problems}, f, indent=1, default=str)
    for p in problems:
        print("  " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
