"""The peak load of Ren et al.'s (2023) example 1 at about 11k and 20k particles, under each
damage rule, run past the peak: the crack_band rule's fracture energy should make the peak
independent of the particle size (the fracture issue's target: a change of at most 5 %), where
Ren et al.'s stress_free rule, a switch without a fracture energy, need not.

Run:    /usr/bin/python3 -m reports.peak_convergence --build build
Shows:  reports/peak_convergence/{index.html,report.md,metrics.json}: per rule and
        resolution the particles, the peak mean stress (peak force / W), its displacement and
        the first damage, and the change of the peak from 11k to 20k particles.
The runs load at 2e-8 m per platen per step (four times the case's 5e-9 m) up to 0.3 mm, where
the crack_band peak (about 0.18 mm at 1 mm spacing) is passed; reports/rate_study.py measures
what the rate changes. A run stopped after the specimen has come apart (a particle leaving its
bounds, exit 3) keeps its peak: the summary's peak comes from the steps before the stop.
"""
import argparse
import os
import sys

from . import analysis, runio
from .document import Document

CASES = [("11k", "cases/example1_inclined_crack.toml"),
         ("20k", "cases/example1_inclined_crack_20k.toml")]
RULES = ["stress_free", "crack_band"]
TARGET = 0.05  # largest relative change of the crack_band peak
WIDTH = 0.05   # example 1's W [m]


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="python3 -m reports.peak_convergence", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--runs", default="runs/peak_convergence")
    ap.add_argument("--out", default="reports/peak_convergence")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rules", default=",".join(RULES))
    ap.add_argument("--step", type=float, default=2e-8, help="displacement per platen per step")
    ap.add_argument("--to", type=float, default=3e-4, help="target platen displacement [m]")
    ap.add_argument("--skip-run", action="store_true")
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    os.makedirs(a.out, exist_ok=True)
    out, rows, problems, met = {}, [], [], True
    for rule in a.rules.split(","):
        peaks = []
        for tag, case in CASES:
            rundir = os.path.join(a.runs, rule, tag)
            sets = [f"material.damage_rule={rule}", f"loading.displacement_per_step={a.step!r}",
                    f"loading.target_displacement={a.to!r}", "output.frames=[]"]
            if not a.skip_run:
                r = analysis.run_case(a.build, case, rundir, sets, a.threads)
                print(f"{rule} {tag}: rc {r['rc']}, {r['wall_s']:.1f} s", flush=True)
                if r["rc"] not in (0, 3):
                    problems.append(f"{rule} {tag}: exit {r['rc']}: {r['stderr'][-300:]}")
            try:
                s = runio.read_summary(rundir)
            except Exception as e:  # noqa: BLE001 - reported, not fatal
                problems.append(f"{rule} {tag}: no summary: {e}")
                continue
            peak = s["peak_force"] / WIDTH
            peaks.append(peak)
            out.setdefault(rule, {})[tag] = {
                "particles": s["particles"], "peak_mean_stress": peak,
                "peak_displacement": s["peak_force_displacement"],
                "first_damage_displacement": s.get("first_damage_displacement"),
                "status": s["status"], "message": s.get("message", "")}
            rows.append([rule, tag, s["particles"], f"{peak / 1e6:.3f}",
                         f"{s['peak_force_displacement'] * 1e3:.4f}",
                         "-" if s.get("first_damage_displacement") is None
                         else f"{s['first_damage_displacement'] * 1e3:.4f}", s["status"]])
        if len(peaks) == 2:
            change = abs(peaks[1] - peaks[0]) / peaks[0]
            out[rule]["peak_change"] = change
            judged = rule == "crack_band"
            ok = change <= TARGET
            met = met and (ok or not judged)
            rows.append([rule, "change", "", f"{100 * change:.2f} %", "", "",
                         ("met" if ok else "not met") if judged else "reported"])
    doc = Document("Peak load against resolution: example 1, both damage rules")
    doc.p(f"Loading {a.step:g} m per platen per step to {a.to * 1e3:g} mm; peak mean stress = "
          f"peak force / W. Target (crack_band): the peak changes by at most "
          f"{100 * TARGET:g} % from about 11k to 20k particles.")
    doc.table(["rule", "resolution", "particles", "peak [MPa]", "at [mm]", "first damage [mm]",
               "status / target"], rows)
    if problems:
        doc.h("Problems")
        doc.bullets(problems)
    doc.write(a.out)
    runio.write_metrics(a.out,
                        {"runs": out, "problems": problems, "step": a.step, "to": a.to})
    print("peak convergence: " + ("target met" if met and not problems else "target NOT met"))
    return 0 if met and not problems else 1


if __name__ == "__main__":
    sys.exit(main())
