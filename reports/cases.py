#!/usr/bin/python3
"""`make cases`: the seed's five examples (Ren et al. 2023, section 4), run, measured and set
against each claim of the seed; the particle-number study of example 1 (seed section 4.4).

    /usr/bin/python3 reports/cases.py --build build [--only 1,4] [--skip-run] [--no-study]

Runs cases/example{1..5}*.toml with `build/sphrock run` (2 OpenMP threads, timed) into
runs/cases/, then writes reports/cases/: per example the maximum principal stress at 0.01, 0.02,
0.03, 0.06 mm (one row of four panels, like the seed's Figures 6 to 10), the damage map with
tensile and shear failures told apart and the extracted cracks (validation/crack_extract), force,
damaged fraction and kinetic/strain energy against displacement; the claims table; the
particle-number study (example 1 at 11,216 / 15,101 / 19,937 particles: onset displacement and
the Hausdorff distance between crack paths over the specimen width); report.md, index.html and
metrics.json. Every figure in the report is measured by this script from the run directories.
Exit status 0 when every run finished (claims that are not reproduced do not fail it), 1 when
a run or its analysis failed.
"""
import argparse
import glob
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import analysis  # noqa: E402
import runio  # noqa: E402
from document import Document  # noqa: E402

SEED_COUNTS = {1: 11216, 2: 11188, 3: 11156, 4: 23987, 5: 23811}
STUDY_COUNTS = (11216, 15101, 19937)
TITLES = {1: "Example 1: one inclined crack", 2: "Example 2: X-shaped cracks",
          3: "Example 3: double V cracks", 4: "Example 4: circular hole",
          5: "Example 5: hole and inclined crack"}
SPEED_TARGET_S = 60.0  # example 1 on 2 cores
# Thresholds of the verdicts (stated in the report):
ONSET_WINDOW = (1e-5, 2e-5)      # m: damage starts between 0.01 and 0.02 mm
FAIL_PEAK_MIN = 4.5e-5           # m: "near 0.06 mm": force peak not before 0.045 mm
FAIL_FORCE_RATIO = 0.7           # failed: end force <= 70 % of peak ...
FAIL_EXTENT = 0.8                # ... or a crack spanning >= 80 % of the height
TENSION_WINDOW = (0.2e6, 0.5e6)  # Pa: tensile stress before failure
WING_ANGLE = 30.0                # deg: wing crack path within this of the load axis
STUDY_ONSET_REL = 0.2            # particle number "matters little": onsets within 20 % ...
STUDY_HAUSDORFF = 0.1            # ... and crack paths within 10 % of the width


def mm(v, nd=4):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v * 1e3:.{nd}f} mm"


def mpa(v):
    return "n/a" if v is None or math.isnan(v) else f"{v / 1e6:.3f} MPa"


def verdict(ok):
    return "reproduced" if ok else "not reproduced"


def general_claims(k, m):
    rows = []
    o = m["onset_displacement"]
    ok = not math.isnan(o) and ONSET_WINDOW[0] <= o <= ONSET_WINDOW[1]
    rows.append([f"ex{k}", "damage starts between 0.01 and 0.02 mm", verdict(ok),
                 f"first failure at {mm(o)} (series: {mm(m['onset_displacement_series'])})",
                 m["figures"]["curves"]])
    if m["final_displacement"] < 0.9 * 6e-5:
        rows.append([f"ex{k}", "complete failure near 0.06 mm", "not measured",
                     f"the run stopped at {mm(m['final_displacement'])}; force peak at "
                     f"{mm(m['peak_force_displacement'])}, end/peak force {m['end_force_ratio']:.2f}",
                     m["figures"]["curves"]])
        failed = None
    else:
        failed = (m["end_force_ratio"] <= FAIL_FORCE_RATIO or
                  m["largest_crack_vertical_extent"] >= FAIL_EXTENT)
        ok = failed and m["peak_force_displacement"] >= FAIL_PEAK_MIN
        rows.append([f"ex{k}", "complete failure near 0.06 mm", verdict(ok),
                     f"force peak at {mm(m['peak_force_displacement'])}, end/peak force "
                     f"{m['end_force_ratio']:.2f}, largest crack spans "
                     f"{100 * m['largest_crack_vertical_extent']:.0f} % of the height, damaged "
                     f"{100 * m['damaged_fraction_end']:.1f} % at {mm(m['final_displacement'])}",
                     m["figures"]["damage"]])
    s = m["s1_max_at_0.01mm"]
    ok = not math.isnan(s) and TENSION_WINDOW[0] <= s <= TENSION_WINDOW[1]
    rows.append([f"ex{k}", "tensile stress before failure 0.2 to 0.5 MPa", verdict(ok),
                 f"max principal stress of intact particles at {mm(m['frames']['0.01mm'])}: "
                 f"{mpa(s)} (99th percentile {mpa(m['s1_p99_at_0.01mm'])}; "
                 f"{m['failed_at_0.01mm']} failed by then)", m["figures"]["stress"]])
    return rows


def feature_hits(m, prefix, key):
    f = {n: v for n, v in m["features"].items() if n.startswith(prefix) or prefix in n}
    return {n: v.get(key, {}) for n, v in f.items()}


def specific_claim(k, m):
    feats = m["features"]
    if k == 1:
        tips = [(n, p, r) for n, p, r in _feature_points(m) if "_tip" in n]
        wings = []
        for c in m["cracks"]:
            near = min((math.dist(c["initiation_point"], p) / r for n, p, r in tips), default=9)
            a = c["path_angle_from_load_axis"]
            if near <= 1.0 and a is not None and a <= WING_ANGLE and c["tensile"] >= c["shear"]:
                wings.append(c)
        desc = "; ".join(f"{c['particles']} particles from ({c['initiation_point'][0] * 1e3:.1f}, "
                         f"{c['initiation_point'][1] * 1e3:.1f}) mm at {mm(c['initiation_displacement'])},"
                         f" path {c['path_angle_from_load_axis']:.0f} deg from the load axis"
                         for c in wings) or "none"
        return ["ex1", "wing-shaped zones grow from the crack (tips, toward the load axis)",
                verdict(len(wings) >= 1),
                f"tensile cracks starting at a flaw tip and running within {WING_ANGLE:.0f} deg of "
                f"the load axis: {len(wings)} ({desc}); {len(m['cracks'])} cracks of >= "
                f"{analysis.MIN_CRACK} particles in all", m["figures"]["damage"]]
    if k == 2:
        tips = {n: v for n, v in feats.items() if "_tip" in n}
        at2 = sum(1 for v in tips.values() if v.get("0.02mm", {}).get("zone_particles", 0) > 0)
        at1 = sum(1 for v in tips.values() if v.get("0.01mm", {}).get("zone_particles", 0) > 0)
        e2 = sum(v.get("0.02mm", {}).get("zone_vertical_extent", 0) for v in tips.values())
        e3 = sum(v.get("0.03mm", {}).get("zone_vertical_extent", 0) for v in tips.values())
        if "0.03mm" not in m["frames"]:
            return ["ex2", "stress concentration at the four tips, growing up and down",
                    "not measured", f"tips with a tensile zone at 0.02 mm: {at2} of {len(tips)} "
                    f"(at 0.01 mm: {at1}); "
                    f"the run stopped before 0.03 mm, so growth was not measured",
                    m["figures"]["stress"]]
        return ["ex2", "stress concentration at the four tips, growing up and down",
                verdict(at2 >= 4 and len(tips) >= 4 and e3 > e2),
                f"tips with a tensile zone (s1 >= {analysis.ZONE_FRACTION:.2f} of the strength) "
                f"at 0.02 mm: {at2} of {len(tips)} (at 0.01 mm: {at1}); summed vertical extent "
                f"{e2 * 1e3:.2f} mm at 0.02 mm, {e3 * 1e3:.2f} mm at 0.03 mm",
                m["figures"]["stress"]]
    if k == 3:
        j = {n: v for n, v in feats.items() if "junction" in n}
        o = {n: v for n, v in feats.items() if "outer_tip" in n}
        jz = [v.get("0.02mm", {}).get("zone_particles", 0) for v in j.values()]
        oz = [v.get("0.02mm", {}).get("zone_particles", 0) for v in o.values()]
        jz1 = [v.get("0.01mm", {}).get("zone_particles", 0) for v in j.values()]
        oz1 = [v.get("0.01mm", {}).get("zone_particles", 0) for v in o.values()]
        ok = bool(jz) and all(z > 0 for z in jz) and len(oz) >= 2 and all(z > 0 for z in oz)
        return ["ex3", "tension at the V junction and the outer tips", verdict(ok),
                f"tensile-zone particles near the junction(s) at 0.02 mm: {jz}; near the outer "
                f"tips: {oz} (at 0.01 mm: {jz1} and {oz1})", m["figures"]["stress"]]
    if k == 4:
        poles = _feature_points(m)
        hit = {}
        for n, p, r in poles:
            if not ("roof" in n or "floor" in n):
                continue
            cs = [c for c in m["cracks"] if math.dist(c["initiation_point"], p) <= r and
                  c["tensile"] >= c["shear"]]
            hit[n] = cs
        ok = any("roof" in n and v for n, v in hit.items()) and any(
            "floor" in n and v for n, v in hit.items())
        desc = ", ".join(f"{n}: {len(v)} crack(s)" +
                         (f" from {mm(min(c['initiation_displacement'] for c in v))}" if v else "")
                         for n, v in hit.items())
        return ["ex4", "tensile cracks from the roof and floor of the hole", verdict(ok),
                desc or "no hole in the case", m["figures"]["damage"]]
    if k == 5:
        fo = m["flaw_onset"]
        slot = [v for n, v in fo.items() if "slot" in n]
        hole = [v for n, v in fo.items() if "hole" in n]
        s = min([v for v in slot if v is not None], default=None)
        h = min([v for v in hole if v is not None], default=None)
        ok = s is not None and (h is None or s < h)
        return ["ex5", "the crack fails before the hole", verdict(ok),
                f"first failure within 3 dx of the slot at {mm(s)}, of the hole at {mm(h)}",
                m["figures"]["damage"]]
    return None


def _feature_points(m):
    cfg = {"flaws": m["flaws"]}
    return analysis.features(cfg, m["dx"])


def target_sets(target):
    """--set items that stop a run at `target` [m], with frames at the seed's displacements
    below it, half of it and itself."""
    if target is None:
        return []
    frames = sorted({f for f in analysis.SEED_FRAMES if f < target} | {target / 2, target})
    return [f"loading.target_displacement={target!r}",
            "output.frames=[" + ",".join(repr(f) for f in frames) + "]"]


def case_file(folder, k):
    """cases/example{k}.toml, else the one cases/example{k}_*.toml that is not a study variant."""
    exact = os.path.join(folder, f"example{k}.toml")
    if os.path.exists(exact):
        return exact
    found = [f for f in sorted(glob.glob(os.path.join(folder, f"example{k}_*.toml")))
             if not any(str(n) in os.path.basename(f) or f"_{round(n / 1000)}k." in f
                        for n in STUDY_COUNTS)]
    return found[0] if found else exact


def study_spacing(base_dx, base_n, target):
    """Spacing that gives about `target` particles when base_dx gave base_n (N ~ 1/dx^2)."""
    return base_dx * math.sqrt(base_n / target)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--cases", default="cases", help="folder of example{1..5}*.toml")
    ap.add_argument("--runs", default="runs/cases", help="run directories")
    ap.add_argument("--out", default="reports/cases")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--only", default="1,2,3,4,5", help="examples, comma separated")
    ap.add_argument("--skip-run", action="store_true", help="measure existing run directories")
    ap.add_argument("--no-study", action="store_true", help="skip the particle-number study")
    ap.add_argument("--set", action="append", default=[], help="override for every run")
    ap.add_argument("--target", type=float, default=None,
                    help="examples: platen displacement [m] to run to (default: the case's, "
                         "0.06 mm); claims beyond it read 'not measured'")
    ap.add_argument("--study-target", type=float, default=None,
                    help="particle study: platen displacement [m] to run to and compare at "
                         "(default: the case's own target)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    examples = [int(s) for s in a.only.split(",") if s.strip()]
    metrics, runs, problems = {}, {}, []

    def do(name, case, sets, title, crack_at=None):
        rundir = os.path.join(a.runs, name)
        if not a.skip_run:
            if not os.path.exists(case):
                problems.append(f"{name}: case file {case} missing")
                return None
            r = analysis.run_case(a.build, case, rundir, list(a.set) + list(sets), a.threads)
            runs[name] = r
            print(f"{name}: rc {r['rc']}, {r['wall_s']:.1f} s", flush=True)
            if r["rc"] != 0:
                problems.append(f"{name}: sphrock run exited {r['rc']}: {r['stderr'][-400:]}")
        try:
            m = analysis.analyse(a.build, rundir, a.out, name, title, crack_at)
        except (runio.RunError, OSError, KeyError, ValueError) as e:
            problems.append(f"{name}: analysis failed: {e}")
            return None
        m["wall_s"] = runs.get(name, {}).get("wall_s", m.get("wall_seconds_summary"))
        metrics[name] = m
        return m

    for k in examples:
        do(f"example{k}", case_file(a.cases, k), target_sets(a.target), TITLES[k])

    study = []
    if not a.no_study and 1 in examples and "example1" in metrics:
        base = metrics["example1"]
        st = a.study_target
        study_sets = target_sets(st)
        if st is not None:  # the base run measured at the study's displacement
            try:
                wall = base["wall_s"]
                base = analysis.analyse(a.build, os.path.join(a.runs, "example1"), a.out,
                                        "example1_at_study", "Example 1 (study frame)", st)
                base["wall_s"] = wall
            except (runio.RunError, OSError, KeyError, ValueError) as e:
                problems.append(f"example1 at the study displacement: {e}")
        study.append((base["particles"], "example1", base))
        for target in STUDY_COUNTS[1:]:
            name = f"example1_n{target}"
            found = sorted(glob.glob(os.path.join(a.cases, f"example1*{target}*.toml")) +
                           glob.glob(os.path.join(a.cases, f"example1*_{round(target / 1000)}k.toml")))
            if found:
                case, sets = found[0], []
            else:
                dx = study_spacing(base["dx"], base["particles"], target)
                case, sets = case_file(a.cases, 1), [f"specimen.spacing={dx:.6g}"]
            m = do(name, case, sets + study_sets, f"Example 1 at about {target} particles", st)
            if m:
                m["study_case"], m["study_sets"] = case, sets
                study.append((m["particles"], name, m))

    # ---- the report ----
    doc = Document("sphrock: the seed's five examples (Ren et al. 2023, section 4)")
    doc.p("Generated by `make cases` (reports/cases.py). Every number below was measured by this "
          "script from the run directories under " + a.runs + "; the verdict thresholds are "
          "listed at the end. Stress contours: maximum in-plane principal stress, Pa, tension "
          "positive, on the reference positions; black dots are failed particles (D = 0).")
    if problems:
        doc.h("Problems")
        for p in problems:
            doc.p("- " + p)
    doc.h("Runs")
    rows = []
    for name, m in metrics.items():
        k = int(name[7]) if name[7].isdigit() else None
        rows.append([name, m["particles"], SEED_COUNTS.get(k, "") if name[8:] == "" else "",
                     f"{m['dx'] * 1e3:.4f}", m["steps"], f"{m['dt']:.3g}" if m["dt"] else "",
                     f"{m['wall_s']:.1f}" if m["wall_s"] is not None else "n/a",
                     f"{runs[name]['cpu_s']:.1f}" if name in runs else "n/a", m["status"],
                     mm(m["onset_displacement"]), f"{m['wave_over_strain_max_elastic']:.3f}",
                     f"{m['force_imbalance_max_prepeak']:.3f}",
                     f"{m['wave_over_strain_max_prepeak']:.3f}",
                     "yes" if m["quasi_static_prepeak"] else "NO",
                     f"{m['kinetic_over_strain_max']:.2e}",
                     f"{runs[name]['load_average_1min_end']:.1f}" if name in runs else "n/a"])
    doc.table(["run", "particles", "seed's count", "dx [mm]", "steps", "dt [s]",
               f"wall [s] ({a.threads} threads)", "CPU [s]", "status", "first damage",
               "max wave KE/SE before damage", "max |Ft-Fb|/F pre-peak", "max wave KE/SE pre-peak", "quasi-static pre-peak",
               "max KE/SE past 10 %", "load avg at end"], rows)
    if "example1" in metrics:
        w = metrics["example1"]["wall_s"]
        cpu = runs.get("example1", {}).get("cpu_s")
        doc.p(f"Speed target: example 1 in at most {SPEED_TARGET_S:.0f} s on 2 cores: measured "
              f"{w:.1f} s wall" + (f", {cpu:.1f} s CPU (CPU / {a.threads} = {cpu / a.threads:.1f} s, "
                                   "the wall time of an otherwise idle machine)" if cpu else "") +
              ": " + ("PASS" if w <= SPEED_TARGET_S else "FAIL")
              if w is not None else "Speed: example 1 wall time not measured (--skip-run).")
    doc.p("Quasi-static check (../shared/REFERENCES.md section 9), on the rows from 10 % of the "
          "force peak's displacement up to the peak: the platen force balance |Ft - Fb| / max(|Ft|, "
          "|Fb|) and the wave kinetic energy over the strain energy, both at most "
          f"{analysis.QS_FORCE:.2f} / {analysis.QS_ENERGY:.2f} for 'yes'. The wave kinetic energy is "
          "that of v - v_hom, v_hom the platens' homogeneous compression field (the loading motion "
          "itself is not a wave; lib/homogeneous_compression.hpp). Past the peak the specimen "
          "breaks dynamically: the last column, the total kinetic over strain energy past 10 % of the "
          "final displacement, shows it. The column 'before damage' is the wave energy ratio of the "
          "elastic phase alone (10 % of the first failure's displacement up to it): near the peak "
          "the cracks themselves grow dynamically and radiate waves.")

    doc.h("Claims of the seed")
    claims = []
    for k in examples:
        m = metrics.get(f"example{k}")
        if m is None:
            claims.append([f"ex{k}", "all claims", "not reproduced", "the run or its analysis failed", ""])
            continue
        claims += general_claims(k, m)
        c = specific_claim(k, m)
        if c:
            claims.append(c)
    doc.table(["example", "claim", "verdict", "measured", "image"], claims)

    for k in examples:
        m = metrics.get(f"example{k}")
        if m is None:
            continue
        doc.h(TITLES[k], 3)
        doc.img(m["figures"]["stress"], f"example {k}: maximum principal stress at the seed's "
                "four displacements (frame displacement in each title)")
        doc.img(m["figures"]["damage"], f"example {k}: tensile (red) and shear (blue) failures, "
                "crack paths (black; dashed: branches), initiation points (stars) and directions")
        doc.img(m["figures"]["damage_final"], f"example {k}: failures at the end of the run")
        doc.img(m["figures"]["curves"], f"example {k}: platen forces, damaged fraction, "
                "kinetic/strain energy")
        doc.p(f"Cracks (>= {analysis.MIN_CRACK} particles) at {mm(m['crack_frame'])}, damaged "
              f"fraction {100 * m['crack_frame_damaged_fraction']:.1f} %; "
              f"{m['crack_clusters_all']} failed clusters in all.")
        doc.table(["crack", "particles", "tensile/shear", "initiation point [mm]", "starts at",
                   "initiation angle [deg from x]", "main path [mm]", "path vs load axis [deg]"],
                  [[i + 1, c["particles"], f"{c['tensile']}/{c['shear']}",
                    f"({c['initiation_point'][0] * 1e3:.2f}, {c['initiation_point'][1] * 1e3:.2f})",
                    mm(c["initiation_displacement"]),
                    "n/a" if c["initiation_angle_deg"] is None else f"{c['initiation_angle_deg']:.1f}",
                    f"{c['length'] * 1e3:.2f}",
                    "n/a" if c["path_angle_from_load_axis"] is None
                    else f"{c['path_angle_from_load_axis']:.1f}"] for i, c in enumerate(m["cracks"][:12])])

    if study:
        doc.h("Particle-number study (example 1; seed section 4.4, Figure 13)")
        if a.study_target is not None:
            doc.p(f"Study runs go to {a.study_target * 1e3:g} mm of platen displacement (not the "
                  f"seed's 0.06 mm: run time).")
        doc.p("Crack paths of each run are taken in its crack frame (the last frame with at most "
              f"{100 * analysis.CRACK_FRACTION:.0f} % damaged; column 'crack frame').")
        study.sort()
        finest = study[-1]
        rows, onsets, dists = [], [], []
        for n, name, m in study:
            h = runio.hausdorff(a.build, m["cracks_json"], finest[2]["cracks_json"], m["width"])
            m["hausdorff_to_finest"] = h
            onsets.append(m["onset_displacement"])
            if name != finest[1]:
                dists.append(h.get("normalised"))
            rows.append([name, n, f"{m['dx'] * 1e3:.4f}", mm(m["onset_displacement"]),
                         mm(m["crack_frame"]), len(m["cracks"]),
                         "-" if name == finest[1] else
                         ("n/a" if h.get("normalised") is None else f"{h['normalised']:.4f}"),
                         m["figures"]["damage"]])
        doc.table(["run", "particles", "dx [mm]", "first damage", "crack frame", "cracks",
                   f"Hausdorff to {finest[0]} particles / width", "image"], rows)
        ok_onset = all(not math.isnan(o) for o in onsets) and (
            max(onsets) - min(onsets) <= STUDY_ONSET_REL * max(onsets))
        ok_path = bool(dists) and all(d is not None and d <= STUDY_HAUSDORFF for d in dists)
        doc.p(f"Seed's claim 'particle number has little influence': onset spread within "
              f"{100 * STUDY_ONSET_REL:.0f} %: {verdict(ok_onset)}; crack paths within "
              f"{STUDY_HAUSDORFF:.2f} of the width (Hausdorff): {verdict(ok_path)}.")
        for n, name, m in study:
            doc.img(m["figures"]["stress"], f"{name} ({n} particles)")

    slot_runs = [os.path.join(a.runs, n) for n in metrics if n.startswith("example1")]
    if slot_runs:
        vdir = os.path.join(a.out, "validation")
        r = subprocess.run([sys.executable, os.path.join(HERE, "..", "validation",
                                                         "compare_initiation.py"),
                            "--build", a.build, "--out", vdir] + slot_runs,
                           capture_output=True, text=True)
        doc.h("Wing-crack initiation against theory and experiment (validation/)")
        doc.p("validation/compare_initiation.py on the example 1 runs: the first crack from a flaw "
              "tip, its initiation direction against the flaw plane (maximum tangential stress: "
              "70.5 deg) and its path against the load axis (experiments: parallel). Reference "
              "values and their status (derived / read / recalled) are in "
              "validation/wing_crack_reference.csv.")
        md = os.path.join(vdir, "initiation.md")
        if os.path.exists(md):
            with open(md) as f:
                lines = [ln.strip().strip("|").split("|") for ln in f if ln.startswith("|")]
            if len(lines) > 2:
                doc.table([c.strip() for c in lines[0]], [[c.strip() for c in ln] for ln in lines[2:]])
        doc.code(r.stdout.strip() or r.stderr.strip())

    doc.h("Verdict thresholds")
    doc.p(f"Onset: first failure displacement (the smallest failure_displacement of the final "
          f"frame) in [{ONSET_WINDOW[0] * 1e3:g}, {ONSET_WINDOW[1] * 1e3:g}] mm. Complete failure: "
          f"end force <= {FAIL_FORCE_RATIO} of the peak or a crack spanning >= "
          f"{100 * FAIL_EXTENT:.0f} % of the height, with the force peak not before "
          f"{FAIL_PEAK_MIN * 1e3:g} mm. Tension before failure: max principal stress of intact "
          f"particles in the frame nearest 0.01 mm within [0.2, 0.5] MPa. Cracks: clusters of "
          f">= {analysis.MIN_CRACK} failed particles linked within 1.5 dx (lib/cracks). Tensile "
          f"zone: intact particles with s1 >= {analysis.ZONE_FRACTION} of the tensile strength, "
          f"counted within max(4 dx, 0.15 L) of a slot tip (0.3 R of a hole pole). Wing crack: "
          f"starts within that radius of a tip, mostly tensile, main path within "
          f"{WING_ANGLE:.0f} deg of the load axis. Cracks are extracted in the last frame whose "
          f"damaged fraction is at most {analysis.CRACK_FRACTION} (later the failed region is a "
          f"zone, not a crack), else the first frame with damage.")
    doc.write(a.out)
    runio.write_metrics(a.out, {"metrics": metrics, "runs": runs, "problems": problems,
                                "claims": claims})
    print(f"wrote {a.out}/report.md, index.html, metrics.json; {len(problems)} problem(s)")
    for p in problems:
        print("  " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
