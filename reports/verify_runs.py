"""Running the verification programs and collecting their result records (used by
reports.verify).

A program BUILD/verification/verify_X runs as `verify_X [--quick] --out RAW/verify_X`; it writes
JSON arrays of records (lib/analysis/results.hpp: {check, quantity, measured, reference,
tolerance, kind, unit, pass, note, meta}) and exits 1 when a judged record fails. collect()
reads them all, adds per-program meta (program, exit code, wall time, command, commit, machine,
threads, mode) and adds a FAILING record for a program that crashed, timed out, wrote nothing,
or whose exit status disagrees with its records.
"""
import concurrent.futures
import glob
import json
import os
import platform
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Expected to run longest: started first, so that the lanes finish together.
LONGEST_FIRST = ("oscillating_plate", "convergence", "kirsch", "bar_compression")


# ---------------------------------------------------------------- run information
def git_commit():
    try:
        c = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"],
                           capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return (c + ("-dirty" if dirty else "")) if c else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def machine():
    cpu = platform.processor() or ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s (%s, %d cores)" % (platform.node(), cpu or platform.machine(), os.cpu_count() or 1)


def threads():
    return os.environ.get("OMP_NUM_THREADS") or str(os.cpu_count() or 1)


def run_info(quick, jobs, wall_s, raw):
    return {"commit": git_commit(), "machine": machine(), "threads": threads(),
            "mode": ("quick" if quick else "full") + ", %d parallel lanes" % jobs,
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "wall_s": wall_s,
            "raw": raw}


# ---------------------------------------------------------------- running
def find_programs(build, only=(), skip=()):
    progs = sorted(p for p in glob.glob(os.path.join(build, "verification", "verify_*"))
                   if os.path.isfile(p) and os.access(p, os.X_OK))
    if only:
        progs = [p for p in progs if any(o in os.path.basename(p) for o in only)]
    return [p for p in progs if not any(s in os.path.basename(p) for s in skip)]


def _clean(out):
    os.makedirs(out, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*")):
        if os.path.isfile(old):
            os.remove(old)


def run_one(p, raw, quick, timeout):
    """Runs one program into RAW/<name>; returns (name, {exit_code, wall_s, dir, log, command})."""
    name = os.path.basename(p)
    out = os.path.join(raw, name)
    _clean(out)
    cmd = [p] + (["--quick"] if quick else []) + ["--out", out]
    env = dict(os.environ)
    # Spinning OpenMP threads slowed runs five-fold on a loaded 2-core machine.
    env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    print("== %s" % " ".join(cmd), flush=True)
    t0 = time.monotonic()
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
        code, log = r.returncode, r.stdout + r.stderr
    except subprocess.TimeoutExpired as e:
        out_so_far = (e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes)
                      else (e.stdout or ""))
        code, log = "timeout", out_so_far + "\ntimed out after %g s" % timeout
    wall = time.monotonic() - t0
    with open(os.path.join(out, "log.txt"), "w") as f:
        f.write(log)
    print("   %s: exit %s, %.1f s" % (name, code, wall), flush=True)
    return name, {"exit_code": code, "wall_s": wall, "dir": out, "log": log,
                  "command": " ".join([name] + cmd[1:])}


def run_programs(progs, raw, quick, timeout, jobs=1):
    """Runs the programs in `jobs` parallel lanes (most of them are serial below 4096
    particles), longest first; returns {program: run}. Wall times are measured with the lanes
    sharing the machine."""
    def rank(p):
        n = os.path.basename(p)
        return next((k for k, key in enumerate(LONGEST_FIRST) if key in n), len(LONGEST_FIRST))
    ordered = sorted(progs, key=rank)
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        done = list(pool.map(lambda p: run_one(p, raw, quick, timeout), ordered))
    return dict(sorted(done))


# ---------------------------------------------------------------- collecting
def failing_record(check, quantity, note, meta):
    return {"check": check, "quantity": quantity, "measured": None, "reference": None,
            "tolerance": None, "kind": "program", "unit": "", "pass": False, "note": note,
            "meta": dict(meta)}


def read_result_file(path, meta):
    """The records of one JSON result file with meta added; a failing record when the file
    cannot be read."""
    try:
        with open(path) as fh:
            recs = json.load(fh)
        if not isinstance(recs, list):
            raise ValueError("not a JSON array")
    except (OSError, ValueError) as e:
        return [failing_record(os.path.basename(path)[:-5], "result file",
                               "unreadable: %s" % e, meta)]
    for r in recs:
        r["meta"] = dict(r.get("meta") or {}, **meta)
    return recs


def exit_status_record(prog, run, got, meta):
    """A failing record when the program's exit status disagrees with its records, else None."""
    code = run["exit_code"]
    tail = "\n".join(run["log"].strip().splitlines()[-5:])
    if code == 77 and not got:  # the program skipped itself (a missing optional package)
        return dict(failing_record(prog, "skipped", "exit 77, skipped: %s" % tail, meta),
                    kind="info", **{"pass": True})
    if not got:
        return failing_record(prog, "result records",
                              "exit %s and no result file; log: %s" % (code, tail), meta)
    if code not in (0, 1):  # 1 = a judged record failed, reported by that record
        return failing_record(prog, "program exit",
                              "exit %s (crash or timeout); log: %s" % (code, tail), meta)
    if code == 1 and all(r.get("pass") for r in got):
        return failing_record(prog, "program exit", "exit 1 though every record passed", meta)
    if code == 0 and not all(r.get("pass") for r in got):
        return failing_record(prog, "program exit", "exit 0 though a record failed", meta)
    return None


def collect(raw, runs, quick):
    """Every record of every result file under RAW; runs ({program: run}, possibly empty) adds
    the per-program meta and the exit-status checks."""
    common = {"commit": git_commit(), "machine": machine(), "threads": threads(),
              "mode": "quick" if quick else "full"}
    dirs = sorted({os.path.dirname(f)
                   for f in glob.glob(os.path.join(raw, "**", "*.json"), recursive=True)}
                  | {r["dir"] for r in runs.values()})
    records = []
    for d in dirs:
        prog = os.path.basename(d) if os.path.abspath(d) != os.path.abspath(raw) else ""
        run = runs.get(prog)
        meta = dict(common, program=prog or "(collected)")
        if run:
            meta.update(wall_s="%.2f" % run["wall_s"], exit_code=str(run["exit_code"]),
                        command=run["command"])
        got = [r for f in sorted(glob.glob(os.path.join(d, "*.json")))
               for r in read_result_file(f, meta)]
        records.extend(got)
        extra = exit_status_record(prog, run, got, meta) if run else None
        if extra:
            records.append(extra)
    return records


def save(path, records, info):
    with open(path + ".tmp", "w") as f:
        json.dump({"run": info, "records": records}, f, indent=1)
    os.replace(path + ".tmp", path)


def load(path):
    """(records, run information) of a results.json."""
    with open(path) as f:
        doc = json.load(f)
    return doc["records"], doc["run"]
