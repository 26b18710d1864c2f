"""`make compare`: the same specimens by other methods, side by side. The elastic part
(reports/compare_elastic.py): every stored specimen solved by FEM (P2 plane strain in DOLFINx)
on a Gmsh mesh of the polygon sphrock cut, refined three times, and the SPH stress fields before
damage at three spacings against the finest FEM field. The fracture part
(reports/compare_fracture.py): example 1, example 4 and the single-flaw angle series by
sphrock's two damage rules, by peridynamics (LAMMPS PERI) and by phase field (DOLFINx).

    /usr/bin/python3 -m reports.compare --build build [--only example4_circular_hole,...]
        [--sph-spacings 2,1.5,1] [--sph-cases PREFIX,...] [--jobs N] [--threads N] [--no-sph]
        [--no-fracture] [--no-elastic] [--reuse] [--elastic-from OLD/compare.json]
        [--peri-layers 7]
        [--out reports/compare]

The elastic SPH runs go --jobs at a time (default: the machine's cores), each with --threads
OpenMP threads (default: the cores over --jobs); the fracture part runs --jobs specimens at a
time, each specimen's runs in turn.

Writes OUT/report.md, OUT/index.html, OUT/compare.json and OUT/error_<case>[_hole_ghosts].png
(the SPH error field at the finest spacing, for each hole-edge treatment). Judged: the FEM's
apparent modulus settled (last two levels within 0.1 %), and every SPH L2 error falling with
the spacing (a positive order). Exit 0 when every solve and run finished, 1 otherwise, 2 when
DOLFINx or Gmsh is missing. --no-elastic skips the elastic part, --no-fracture the fracture part.

The finite plate with a hole of verify_kirsch_finite_plate, which is not a case file, is built
from its dimensions (compare_elastic.finite_plate_study), when --only is not given.
"""
import argparse
import json
import os
import sys
import time

from reports import compare_elastic, compare_fracture, fem_elastic
from reports.compare_elastic import DISC_RADIUS, FEM_LEVELS
from reports.document import Document, fmt


def plate_section(doc, plate):
    doc.h("The finite plate with a hole (verify_kirsch_finite_plate's plate)")
    doc.p(f"a / dx = 10.5, W = 85 dx, H = 169 dx, d/W = {plate['d_over_w']:.4f}, the same "
          "platens, P2; point values at the hole edge over sigma_n. Peterson/Pilkey's factor "
          f"for this d/W (remote stress, not platens): {plate['peterson_ktg']:.4f}. SPH "
          "(docs/verification.md, verify_kirsch_finite_plate at a / dx = 10.5): 3.016 with the "
          "free edge, 3.267 with hole ghosts.")
    rows = [[str(r["level"]), str(r["cells"]), str(r["dofs"]), fmt(r["side_wall"], 6),
             fmt(r["roof"], 5)] for r in plate["levels"]]
    rows.append(["order", "", "", fmt(plate["order"], 3), ""])
    doc.table(["level", "cells", "unknowns", "side-wall -s_yy / sigma_n", "roof s_xx / sigma_n"],
              rows)


def report(a, results, problems, wall, fracture=None, plate=None):
    doc = Document("sphrock: the same specimens by other methods, side by side (make compare)")
    doc.p("Elastic fields by FEM against SPH, and fracture by sphrock's two damage rules, "
          "peridynamics and phase field. Commands: `make compare` or `/usr/bin/python3 -m "
          f"reports.compare --build {a.build}`. Wall time of this report: {wall:.0f} s, with "
          f"{a.jobs} run(s) at a time of {a.threads} OpenMP thread(s) each on "
          f"{os.cpu_count()} core(s).")
    doc.h("FEM convergence, every stored specimen")
    doc.p("P2 plane strain, four meshes (h0 = W/8, about h0/8 along the flaws, halved at each "
          "level). Apparent modulus sigma_n H / (E' delta); the flaw points' measure is the "
          f"maximum principal stress averaged over a {DISC_RADIUS * 1e3:g} mm disc, over sigma_n. "
          "Order: observed, from the last three levels; the changes are relative, between the "
          "last two levels.")
    rows = []
    for name, r in results.items():
        f = r.get("fem")
        if not f:
            continue
        lv = f["levels"]
        exact = f["modulus_change_last"] < 1e-12
        tips = []
        for k, v in lv[-1]["tips"].items():
            prev = lv[-2]["tips"][k]
            tips.append(f"{k} {fmt(v, 4)} (change {fmt(abs(v - prev) / max(abs(v), 1e-12), 1)})")
        rows.append([name, f"{lv[-1]['cells']}", fmt(lv[-1]["apparent_modulus"], 6),
                     fmt(f["modulus_change_last"], 2),
                     "exact" if exact else fmt(f["orders"]["apparent_modulus"], 3),
                     "PASS" if f["modulus_settled"] else "FAIL", "; ".join(tips)])
    doc.table(["case", "cells (finest)", "apparent modulus", "last change", "order",
               "settled (0.1 %)", "flaw points: disc-averaged s1 / sigma_n (last change)"], rows)
    doc.h("SPH against the finest FEM field, 0.01 mm of shortening, damage off")
    rows = []
    for name, r in results.items():
        for variant, runs in r.get("sph", {}).items():
            for run in runs:
                fem_tips = r["fem"]["levels"][-1]["tips"]
                cells = []
                for k, v in run["tips"].items():
                    px, py, pv = run["peak_at"][k]
                    cells.append(f"{k} {fmt(v, 3)} (FEM {fmt(fem_tips.get(k), 3)}; largest "
                                 f"{fmt(pv, 3)} at ({px * 1e3:+.2f}, {py * 1e3:+.2f}) mm)")
                rows.append([name, variant, fmt(run["spacing"] * 1e3, 4), str(run["particles"]),
                             fmt(run["l2_relative"], 3), "; ".join(cells)])
            order = r.get("sph_order", {}).get(variant)
            if order is not None:
                rows.append([name, variant, "order", "", fmt(order, 3),
                             "PASS" if order > 0 else "FAIL"])
    doc.p("Flaw points: the particles' s1 averaged within the disc, over sigma_n, beside the "
          "FEM's; and the largest particle s1 within it, with its offset from the point.")
    doc.table(["case", "variant", "spacing [mm]", "particles", "L2 relative",
               "flaw points: SPH (FEM)"], rows)
    for name, r in results.items():
        figures = r.get("figures") or ({"no ghosts": r["figure"]} if r.get("figure") else {})
        for variant, path in figures.items():
            doc.figure(path, f"{name}, {variant}: the SPH stress error at the finest spacing, "
                             "over sigma_n (FEM scaled to the frame's shortening).")
    if plate:
        plate_section(doc, plate)
    if fracture:
        compare_fracture.report_sections(doc, fracture)
    if problems:
        doc.h("Problems")
        doc.bullets(problems)
    return doc


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="python3 -m reports.compare",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="reports/compare")
    ap.add_argument("--runs", default="runs/compare")
    ap.add_argument("--only", default="", help="cases, comma separated (default: all)")
    ap.add_argument("--sph-spacings", default="2,1.5,1",
                    help="SPH spacings as factors of the case's, coarse to fine")
    ap.add_argument("--sph-cases", default="",
                    help="SPH runs only for the cases whose names start so, comma separated "
                         "(default: every case)")
    ap.add_argument("--no-sph", action="store_true")
    ap.add_argument("--levels", type=int, default=FEM_LEVELS)
    ap.add_argument("--jobs", type=int, default=0,
                    help="runs at once: elastic SPH runs, fracture specimens (default: the "
                         "machine's cores)")
    ap.add_argument("--threads", type=int, default=0,
                    help="OpenMP threads of each sphrock run (default: the cores over --jobs)")
    ap.add_argument("--set", action="append", default=[], help="override for every SPH run")
    ap.add_argument("--no-fracture", action="store_true",
                    help="skip the fracture comparison (reports.compare_fracture)")
    ap.add_argument("--no-elastic", action="store_true", help="skip the FEM and elastic SPH part")
    ap.add_argument("--elastic-from", default="",
                    help="take the elastic part from an earlier compare.json (copy it first: "
                         "OUT/compare.json is rewritten)")
    ap.add_argument("--reuse", action="store_true",
                    help="keep fracture runs that finished before (summary.json status ok)")
    ap.add_argument("--peri-layers", type=int, default=1,
                    help="the peridynamics as a periodic slab of N layers (7 at delta = 3 dx; "
                         "default 1: one layer, about 40 times cheaper)")
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(argv)
    ok, why = fem_elastic.available()
    if not ok:
        print(f"compare: {why}", file=sys.stderr)
        return 2
    t0 = time.monotonic()
    cores = os.cpu_count() or 1
    cases = compare_elastic.case_files([n.strip() for n in a.only.split(",") if n.strip()])
    factors = [float(v) for v in a.sph_spacings.split(",") if v.strip()]
    os.makedirs(a.out, exist_ok=True)
    results, problems = {}, []
    stored = None
    if a.elastic_from:  # the elastic part of an earlier run, as its compare.json recorded it
        with open(a.elastic_from) as f:
            stored = json.load(f)
        results = stored.get("results") or {}
        a.no_elastic = True
    a.jobs = jobs = a.jobs or cores
    a.threads = threads = a.threads or max(1, cores // jobs)
    if not a.no_elastic:
        sph_cases = [p for p in a.sph_cases.split(",") if p]
        results, problems = compare_elastic.study(
            a.build, a.out, a.runs, cases, factors, a.set, sph_cases, a.no_sph, a.levels,
            threads, jobs)
    plate = stored.get("finite_plate") if stored else None
    if not a.no_elastic and not a.only:
        try:
            plate = compare_elastic.finite_plate_study(levels=a.levels)
            print(f"finite plate: side-wall peak {plate['levels'][-1]['side_wall']:.5g} "
                  f"sigma_n (Peterson/Pilkey {plate['peterson_ktg']:.4g})", flush=True)
        except Exception as e:  # noqa: BLE001
            problems.append(f"finite plate: FEM: {type(e).__name__}: {e}")
    fracture = None
    if not a.no_fracture:
        only = [n for n in cases if n in compare_fracture.FRACTURE_CASES]
        fracture, fp = compare_fracture.study(a.build, a.out, a.runs, only, threads=threads,
                                              reuse=a.reuse, jobs=jobs,
                                              peri_layers=a.peri_layers)
        problems += fp
    wall = time.monotonic() - t0
    report(a, results, problems, wall, fracture, plate).write(a.out)
    with open(os.path.join(a.out, "compare.json"), "w") as f:
        json.dump({"results": results, "finite_plate": plate, "fracture": fracture,
                   "problems": problems,
                   "wall_s": wall}, f, indent=1, default=str)
    print(f"wrote {a.out}/report.md, index.html, compare.json in {wall:.0f} s; "
          f"{len(problems)} problem(s)")
    for p in problems:
        print("  " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

