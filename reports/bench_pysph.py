#!/usr/bin/python3
"""PySPH 1.0b1 against sphrock on the oscillating plate (issue 3, benchmark).

Times PySPH's pysph/examples/solid_mech/oscillating_plate.py --openmp (Debian python3-pysph;
install it with `bash tools/deps.sh --pysph` or `apt-get install -y python3-pysph`) for
STEPS + 100 and for 100 steps (the difference removes start-up and Cython compilation), runs
sphrock's bench_solver on the same set-up (1593 particles, cubic spline, h = 1.3 dx, 2 threads),
and prints both particle-steps per second and their ratio (target: sphrock >= 10x PySPH).

Run:   reports/bench_pysph.py [--build build] [--steps 1000]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

EXAMPLE = "/usr/lib/python3/dist-packages/pysph/examples/solid_mech/oscillating_plate.py"
PARTICLES = 1593


def time_pysph(steps, outdir):
    env = dict(os.environ, OMP_NUM_THREADS="2")
    cmd = ["/usr/bin/python3", EXAMPLE, "--openmp", "--disable-output", "--max-steps", str(steps),
           "-d", outdir]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--steps", type=int, default=1000)
    a = ap.parse_args()
    if not os.path.exists(EXAMPLE):
        sys.exit("PySPH not installed: apt-get install -y python3-pysph (or tools/deps.sh --pysph)")
    with tempfile.TemporaryDirectory() as d:
        time_pysph(10, d)  # compile and cache the Cython extension
        t_short = time_pysph(100, d)
        t_long = time_pysph(100 + a.steps, d)
    pysph_rate = PARTICLES * a.steps / (t_long - t_short)
    bench = os.path.join(a.build, "bench", "bench_solver")
    out = subprocess.run([bench, "--benchmark_filter=BM_ElasticStep(Threaded)?/1/",
                          "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    print(f"PySPH 1.0b1 --openmp: {a.steps} steps in {t_long - t_short:.2f} s "
          f"= {pysph_rate / 1e6:.3f} M particle-steps/s ({PARTICLES} particles)")
    for b in json.loads(out)["benchmarks"]:
        ours = b["items_per_second"]
        how = ("2 threads from 512 particles" if "Threaded" in b["name"]
               else "default numerics: serial below 4096 particles")
        print(f"sphrock bench_solver ({how}): {ours / 1e6:.3f} M particle-steps/s, "
              f"{b['bytes_per_particle']:.0f} bytes/particle; "
              f"ratio sphrock / PySPH: {ours / pysph_rate:.2f} (target >= 10)")


if __name__ == "__main__":
    main()
