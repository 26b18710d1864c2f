"""Peridynamic fracture of a stored specimen in LAMMPS PERI (pair style peri/pmb), for `make
compare`: the same lattice, material and platen loading as sphrock, solved by bond-based
peridynamics, with the load and site of first cracking, the peak and the crack paths.

    /usr/bin/python3 -m reports.peri_fracture CASE --build build --out DIR \
        [--spacing DX] [--horizon-factor 3] [--platen-speed 0.044] [--max-displacement 5e-4]
        [--layers 7]

What it does:
- The lattice: `sphrock particles CASE` (the CGAL specimen, flaws removed), one layer of
  particles of volume dx^3 at z = 0. Nothing moves out of the plane, so the bonds stay in it:
  a body of thickness t = dx in plane strain (docs/compare.md, "Peridynamics").
- `--layers N` (N dx > 2 delta) makes it a slab of N layers, periodic along z, still moving in
  the plane only, with the 3D micromodulus c = 18 K / (pi delta^4) and s0 = sqrt(5 G_f / (9 K
  delta)), K = 2 E / 3; a lattice point's damage is the mean over its column (docs/compare.md,
  "The periodic slab").
- The material (docs/compare.md derives both from the strain energy and the fracture energy of
  the bonds in a disc, as Silling and Askari (2005) do in 3D, where the LAMMPS PERI guide,
  PDLammps_overview.pdf, gives c = 18 K / (pi delta^4)):
    micromodulus     c  = 48 E / (5 pi t delta^3)     (plane strain; bond-based: nu = 1/4)
    critical stretch s0 = sqrt(5 pi G_f / (12 E delta))
  with E, G_f (material.fracture_energy) from the case and delta = horizon_factor x dx.
  A case whose nu is not 1/4 is run with nu = 1/4 and the report says so.
- Flaws are free surfaces: bonds across a slot are not made. LAMMPS forms a bond for every pair
  within the pair's cutoff, so the particles within delta of each slot are given one type on
  each side of it, and the pair of the two types gets a cutoff below the slot's width: no bond
  crosses the slot (the two faces still touch through the contact force when it closes).
- The loading: the particles of the top and bottom rows are the platens, moved at
  +-platen_speed along y and free to slide along x (fix setforce NULL 0 0); the whole body
  starts with the homogeneous velocity field of that loading (velocity ramp, as sphrock's
  initial_velocity = "homogeneous"). The platen force is the force the body exerts on the
  platen particles (fix setforce's total), times dx^3 / t per unit thickness.
- The particles within delta of the platens keep their bonds (a no-fail zone, as peridynamic
  studies of compression use): else the first cracks start at the loaded corners.
- The run ends at the case's target shortening (loading.target_displacement, both platens, as
  sphrock counts it), once half the particles have cracked (the rest is rubble jammed between
  the platens: without this rule the 90 deg slot's run read 831 MPa from its contact forces,
  against a real peak of 4.2 MPa), or once the force has fallen below half its
  peak after the first broken particle.
- Outputs in DIR: series.csv (platen displacement, mean platen stress, broken particles),
  cracks.json (crack_extract's polylines, the same format as sphrock's, from the particles
  whose broken-bond fraction reached DAMAGE_FAILED, in the last damage record with at most
  10 % of them failed, as sphrock's reports choose their crack frame), summary.json.

Exit 0 on success, 1 on a failed run, 2 on bad input, 77 when LAMMPS or its PERI package is
missing (ctest: skipped).
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from reports import analysis, runio  # noqa: E402

DAMAGE_FAILED = 0.35  # broken-bond fraction at which a particle counts as cracked
DT_SAFETY = 0.5  # of the stable step sqrt(2 rho / sum V c / |xi|) (Silling and Askari 2005)
CHUNK_STEPS = 200  # the stop test and the damage record: every CHUNK_STEPS steps at most,
CHUNK_SHORTENING = 0.005  # and at least every 0.5 % of the target shortening
STOP_BELOW_PEAK = 0.5
FRAGMENTED = 0.5  # the run also ends once this fraction of the particles has cracked: the rest
# is rubble jammed between the platens, whose contact forces are not the specimen's strength


def available():
    """(True, "") when `lmp` runs and has the PERI package; else (False, why)."""
    exe = shutil.which("lmp")
    if not exe:
        return False, "LAMMPS (lmp) not installed: bash tools/deps.sh compare"
    r = subprocess.run([exe, "-h"], capture_output=True, text=True)
    if "peri/pmb" not in r.stdout:
        return False, f"{exe} has no PERI package (pair style peri/pmb)"
    return True, ""


def micromodulus(E, thickness, delta):
    """Plane-strain bond-based micromodulus c [N/m^6]: W_PD = W_elastic under equal biaxial
    stretch, for bonds in a disc of radius delta in a layer of thickness t."""
    return 48.0 * E / (5.0 * math.pi * thickness * delta ** 3)


def lattice_correction(dx, delta, dim=2):
    """Continuum over discrete family sum of |xi| on the square (dim 2) or simple cubic (dim 3)
    lattice, with LAMMPS's partial volumes near the horizon (pair_peri_pmb.cpp: a bond of length
    r within dx/2 of delta counts (delta + dx/2 - r) / dx of its volume): the micromodulus is
    multiplied by this so that a homogeneous stretch stores the continuum's energy. The
    continuum's integral of |xi| is 2 pi delta^3 / 3 over the disc, pi delta^4 over the sphere."""
    n = int(math.ceil(delta / dx)) + 1
    grid = np.meshgrid(*[np.arange(-n, n + 1)] * dim)
    r = dx * np.sqrt(sum(g ** 2 for g in grid)).ravel()
    r = r[(r > 0) & (r <= delta)]
    scale = np.where(np.abs(r - delta) <= dx / 2, (delta + dx / 2 - r) / dx, 1.0)
    continuum = 2 * math.pi * delta ** 3 / 3 if dim == 2 else math.pi * delta ** 4
    return continuum / (dx ** dim * float(np.sum(r * scale)))


def bond_bulk_modulus(E):
    """K = E / (3 (1 - 2 nu)) at the bond-based model's nu = 1/4 in 3D: 2 E / 3."""
    return E / 1.5


def micromodulus_3d(E, delta):
    """Bond-based micromodulus in 3D, c = 18 K / (pi delta^4) (the LAMMPS PERI guide,
    PDLammps_overview.pdf; Silling and Askari 2005)."""
    return 18.0 * bond_bulk_modulus(E) / (math.pi * delta ** 4)


def critical_stretch_3d(G, E, delta):
    """s0 = sqrt(5 G / (9 K delta)): breaking every bond across a unit area in 3D takes
    pi c s0^2 delta^5 / 10 = G with c = 18 K / (pi delta^4)."""
    return math.sqrt(5.0 * G / (9.0 * bond_bulk_modulus(E) * delta))


def critical_stretch(G, E, delta):
    """s0 such that breaking every bond across a unit crack area takes G [J/m^2] (plane
    strain, the micromodulus above)."""
    return math.sqrt(5.0 * math.pi * G / (12.0 * E * delta))


def stable_dt(x, c, volume, rho, delta):
    """sqrt(2 rho / sum_j V c / |xi|) over the particle with the fullest family."""
    i = int(np.argmin(np.linalg.norm(x - x.mean(axis=0), axis=1)))
    r = np.linalg.norm(x - x[i], axis=1)
    fam = (r > 0) & (r <= delta)
    return math.sqrt(2.0 * rho / float(np.sum(volume * c / r[fam])))


def slot_types(x, flaws, delta):
    """Atom types: 1 for the body, and 2 + 2k / 3 + 2k for the particles within delta of slot
    k on either side of its axis. Returns (types, [(type_a, type_b, slot width)])."""
    types = np.ones(len(x), dtype=int)
    pairs = []
    for fl in flaws:
        for p, q, hw in runio.flaw_segments(fl):
            ta, tb = 2 + len(pairs) * 2, 3 + len(pairs) * 2
            near = runio.distance_to_segment(x, p, q) < delta + hw
            d = q - p
            side = d[0] * (x[:, 1] - p[1]) - d[1] * (x[:, 0] - p[0])
            types[near & (side > 0)] = ta
            types[near & (side <= 0)] = tb
            pairs.append((ta, tb, 2 * hw))
    return types, pairs


def write_data(path, x, types, ntypes, volume, rho, dx, case, layers=1):
    """The atoms: the lattice x at z = 0, or in `layers` layers dx apart (atom id k + l n for
    the particle k of layer l), in a box of `layers` dx along z."""
    lo, hi = x.min(axis=0) - 2 * dx, x.max(axis=0) + 2 * dx
    with open(path, "w") as f:
        f.write(f"LAMMPS data file: sphrock's lattice of {case}, {layers} layer(s) from z = 0\n\n")
        f.write(f"{len(x) * layers} atoms\n{ntypes} atom types\n\n")
        f.write(f"{lo[0]:.9g} {hi[0]:.9g} xlo xhi\n{lo[1]:.9g} {hi[1]:.9g} ylo yhi\n")
        f.write(f"{-dx / 2:.9g} {(layers - 0.5) * dx:.9g} zlo zhi\n\nAtoms # peri\n\n")
        k = 1
        for layer in range(layers):
            for (px, py), t in zip(x, types):
                f.write(f"{k} {t} {volume:.9g} {rho:.9g} {px:.9g} {py:.9g} {layer * dx:.9g}\n")
                k += 1


def lammps_input(p):
    """The LAMMPS input: p holds the numbers (see run())."""
    lines = [
        "# written by reports/peri_fracture.py: bond-based peridynamics of a sphrock specimen",
        "units si", "dimension 3", f"boundary s s {'p' if p['layers'] > 1 else 'f'}",
        "atom_style peri",
        "atom_modify map array", f"lattice sc {p['dx']:.9g}",
        f"read_data {p['data']}",
        "pair_style peri/pmb",
        f"pair_coeff * * {p['c']:.9g} {p['delta']:.9g} {p['s0']:.9g} 0.0"]
    for ta, tb, w in p["slot_pairs"]:
        lines.append(f"pair_coeff {ta} {tb} {p['c']:.9g} {0.99 * w:.9g} {p['s0']:.9g} 0.0")
    # the platens' zones (delta deep) keep their bonds: no cracks start at the loaded corners
    lines.append(f"pair_coeff {p['platen_type']} * {p['c']:.9g} {p['delta']:.9g} 1.0 0.0")
    ylo, yhi = p["y_rows"]
    lines += [
        f"neighbor {0.2 * p['dx']:.9g} bin", "neigh_modify every 10 delay 0 check yes",
        f"region top block INF INF {yhi:.9g} INF INF INF units box",
        f"region bot block INF INF INF {ylo:.9g} INF INF units box",
        "group top region top", "group bot region bot",
        f"velocity all ramp vy {p['v']:.9g} {-p['v']:.9g} y {p['y0']:.9g} {p['y1']:.9g} "
        "units box",
        f"velocity all ramp vx {-p['vx']:.9g} {p['vx']:.9g} x {p['x0']:.9g} {p['x1']:.9g} "
        "sum yes units box",
        "velocity all set NULL NULL 0.0 units box",
        "fix ftop top setforce NULL 0.0 0.0", "fix fbot bot setforce NULL 0.0 0.0",
        "fix plane all setforce NULL NULL 0.0",
        "fix nve all nve",
        "compute dmg all damage/atom",
        f"variable broken atom c_dmg>={DAMAGE_FAILED}",
        "compute nbroken all reduce sum v_broken", "variable nb equal c_nbroken",
        f"variable stress equal (f_ftop[2]-f_fbot[2])*0.5*{p['force_scale']:.9g}",
        f"variable disp equal time*{2 * p['v']:.9g}",  # total shortening, as sphrock's
        f"timestep {p['dt']:.9g}",
        "thermo_style custom step time v_disp v_stress c_nbroken",
        f"thermo {p['chunk']}",
        f"fix series all print {p['series_every']} \"${{disp}} ${{stress}} ${{nb}}\" "
        "file series.txt screen no title \"# platen_displacement mean_stress broken\"",
        f"dump damage all custom {p['chunk']} damage.txt id c_dmg",
        "dump_modify damage format float %.4g",
        "variable peak internal 0.0",
        f"variable below equal {STOP_BELOW_PEAK}*v_peak",
        "run 0",
        "label chunk",
        f"run {p['chunk']} pre no post no",
        "if \"${stress} > ${peak}\" then \"variable peak internal ${stress}\"",
        "if \"${nb} > 0 && ${stress} < ${below}\" then "
        "\"print 'sphrock-peri: stopped below half the peak'\" \"jump SELF done\"",
        f"if \"${{nb}} > {FRAGMENTED * p['n']:.0f}\" then "
        "\"print 'sphrock-peri: fragmented'\" \"jump SELF done\"",
        f"if \"${{disp}} >= {p['max_disp']:.9g}\" then "
        "\"print 'sphrock-peri: reached the maximum displacement'\" \"jump SELF done\"",
        "jump SELF chunk",
        "label done"]
    return "\n".join(lines) + "\n"


def read_damage_dumps(path, n):
    """(times [step index], damage (frames, n)) from the LAMMPS custom dump."""
    steps, frames = [], []
    with open(path) as f:
        lines = f.read().split("ITEM: TIMESTEP\n")[1:]
    for block in lines:
        rows = block.split("\n")
        steps.append(int(rows[0]))
        k = rows.index("ITEM: ATOMS id c_dmg")
        d = np.zeros(n)
        data = np.loadtxt(rows[k + 1:k + 1 + n], ndmin=2)
        d[data[:, 0].astype(int) - 1] = data[:, 1]
        frames.append(d)
    return np.array(steps), np.array(frames)


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="python3 -m reports.peri_fracture",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacing", type=float, default=None,
                    help="lattice spacing [m] (default: the case's)")
    ap.add_argument("--horizon-factor", type=float, default=3.0, help="delta / dx")
    ap.add_argument("--platen-speed", type=float, default=0.044,
                    help="each platen's speed [m/s] (sphrock's cases: 5e-9 m per step at "
                         "dt 1.14e-7 s)")
    ap.add_argument("--max-displacement", type=float, default=None,
                    help="largest shortening (both platens) [m] (default: the case's "
                         "loading.target_displacement)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks (mpirun -np)")
    ap.add_argument("--layers", type=int, default=1,
                    help="1: one layer, bonds in the plane (the 2D micromodulus); N > 2 delta / "
                         "dx: a slab of N layers, periodic along z (the 3D micromodulus)")
    return ap.parse_args(argv)


def run(a):
    t_start = time.monotonic()
    os.makedirs(a.out, exist_ok=True)
    pdir = os.path.join(a.out, "particles")
    cmd = [os.path.join(a.build, "sphrock"), "particles", a.case, "-o", pdir]
    if a.spacing:
        cmd += ["--set", f"specimen.spacing={a.spacing!r}"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        print(f"peri_fracture: {' '.join(cmd)}: {r.stderr.strip()}", file=sys.stderr)
        return 2
    config = runio.read_config(pdir)
    with open(os.path.join(pdir, "outline.json")) as f:
        outline = json.load(f)
    x = runio.read_frame(os.path.join(pdir, "particles.vtu"))["x0"]
    m = config["material"]
    max_disp = a.max_displacement or float(config["loading"]["target_displacement"])
    E, nu, rho = float(m["youngs_modulus"]), float(m["poisson_ratio"]), float(m["density"])
    G = float(m.get("fracture_energy", 2.0))
    dx = float(outline["dx"])
    W, H = float(outline["width"]), float(outline["height"])
    delta = a.horizon_factor * dx
    layers = a.layers
    if layers > 1 and layers * dx <= 2 * delta:
        print(f"peri_fracture: --layers {layers}: a periodic slab must be thicker than 2 delta "
              f"({2 * delta / dx:g} spacings), else a family holds images of itself",
              file=sys.stderr)
        return 2
    thickness, volume = dx * layers, dx ** 3
    if layers > 1:
        correction = lattice_correction(dx, delta, dim=3)
        c = micromodulus_3d(E, delta) * correction
        s0 = critical_stretch_3d(G, E, delta)
        # the stable step from the slab's fullest family: a sphere of the cubic lattice
        n = int(math.ceil(delta / dx))
        family = dx * np.stack(np.meshgrid(*[np.arange(-n, n + 1)] * 3), axis=-1).reshape(-1, 3)
    else:
        correction = lattice_correction(dx, delta)
        c = micromodulus(E, thickness, delta) * correction
        s0 = critical_stretch(G, E, delta)
        family = x
    types, slot_pairs = slot_types(x, outline.get("flaws", []), delta)
    ymin, ymax = x[:, 1].min(), x[:, 1].max()
    platen_type = 2 + 2 * len(slot_pairs)
    types[(x[:, 1] < ymin + delta) | (x[:, 1] > ymax - delta)] = platen_type
    dt = DT_SAFETY * stable_dt(family, c, volume, rho, delta)
    chunk = int(max(4, min(CHUNK_STEPS, CHUNK_SHORTENING * max_disp / (2 * a.platen_speed * dt))))
    nu_pd = 0.25
    rate = 2 * a.platen_speed / (ymax - ymin)
    p = dict(dx=dx, data="specimen.data", c=c, delta=delta, s0=s0, slot_pairs=slot_pairs,
             y_rows=(ymin + 0.5 * dx, ymax - 0.5 * dx), v=a.platen_speed,
             y0=ymin, y1=ymax, x0=x[:, 0].min(), x1=x[:, 0].max(),
             vx=0.5 * rate * nu_pd / (1 - nu_pd) * (x[:, 0].max() - x[:, 0].min()),
             platen_type=platen_type, force_scale=volume / thickness / W, dt=dt,
             n=len(x) * layers, layers=layers, chunk=chunk, series_every=max(1, chunk // 4),
             max_disp=max_disp)
    write_data(os.path.join(a.out, "specimen.data"), x, types, platen_type, volume,
               rho, dx, outline["case"], layers)
    with open(os.path.join(a.out, "in.peri"), "w") as f:
        f.write(lammps_input(p))
    lmp = ["lmp", "-in", "in.peri", "-log", "log.lammps", "-screen", "none"]
    if a.np > 1:
        lmp = ["mpirun", "--allow-run-as-root", "-np", str(a.np)] + lmp
    t0 = time.monotonic()
    r = subprocess.run(lmp, cwd=a.out, capture_output=True, text=True)
    wall = time.monotonic() - t0
    log = open(os.path.join(a.out, "log.lammps")).read() if os.path.exists(
        os.path.join(a.out, "log.lammps")) else ""
    if r.returncode != 0 or "sphrock-peri: " not in log:
        err = re.findall(r"ERROR.*", log + r.stdout + r.stderr)
        print(f"peri_fracture: LAMMPS failed (exit {r.returncode}): "
              f"{err[0] if err else (r.stderr or r.stdout)[-600:]}", file=sys.stderr)
        return 1
    stop = re.findall(r"^sphrock-peri: (.*)$", log, re.M)[-1]
    series = np.loadtxt(os.path.join(a.out, "series.txt"), ndmin=2)
    series[series[:, 0] <= 0, 2] = 0  # LAMMPS's damage/atom before the bonds exist (run 0)
    with open(os.path.join(a.out, "series.csv"), "w") as f:
        f.write("platen_displacement,mean_stress,broken\n")
        for u, s, b in series:
            f.write(f"{u:.9g},{s:.9g},{int(b)}\n")
    steps, dmg = read_damage_dumps(os.path.join(a.out, "damage.txt"), len(x) * layers)
    steps, dmg = steps[steps > 0], dmg[steps > 0]
    # a slab's column (one lattice point through the layers) by its mean damage
    dmg = dmg.reshape(len(steps), layers, len(x)).mean(axis=1)
    cracks = analysis.record_cracks(a.build, x, dmg >= DAMAGE_FAILED,
                                    steps * dt * 2 * a.platen_speed, dx, a.out, 2 * delta)
    intact_rows = series[:, 2] <= FRAGMENTED * len(x) * layers
    k_peak = int(np.argmax(np.where(intact_rows, series[:, 1], -np.inf)))
    summary = {
        "case": outline["case"], "method": "peridynamics (LAMMPS PERI, pair peri/pmb)",
        "particles": int(len(x) * layers), "layers": layers, "spacing": dx, "horizon": delta,
        "micromodulus": c,
        "lattice_correction": correction,
        "critical_stretch": s0, "fracture_energy": G, "youngs_modulus": E,
        "poisson_ratio_case": nu, "poisson_ratio_method": nu_pd, "dt": dt,
        "steps": int(round(series[-1, 0] / (2 * a.platen_speed * dt))), "platen_speed":
        a.platen_speed, "stop": stop, "peak_stress": float(series[k_peak, 1]),
        "peak_displacement": float(series[k_peak, 0]),
        **analysis.first_crack(series[:, 0], series[:, 1], series[:, 2]),
        "cracks_json": os.path.join(a.out, "cracks.json"), **cracks,
        "apparent_modulus": apparent_modulus(series, H, E, nu_pd),
        "lammps_wall_s": wall, "wall_s": time.monotonic() - t_start, "ranks": a.np}
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    return 0


def apparent_modulus(series, H, E, nu):
    """sigma_n H / (E' u) (u the shortening) fitted over the later half of the rows before
    the first broken particle."""
    u, s, b = series[:, 0], series[:, 1], series[:, 2]
    pre = (b == 0) & (u > 0)
    if pre.sum() < 4:
        return None
    k = np.nonzero(pre)[0]
    k = k[len(k) // 2:]  # the later half: past the start
    Ep = E / (1 - nu * nu)
    return float(np.polyfit(u[k], s[k], 1)[0] * H / Ep)


def main(argv=None):
    a = parse_args(argv)
    ok, why = available()
    if not ok:
        print(f"skipped: {why}")
        return 77
    if not os.path.exists(a.case):
        print(f"peri_fracture: case file {a.case}: not found", file=sys.stderr)
        return 2
    return run(a)


if __name__ == "__main__":
    sys.exit(main())
