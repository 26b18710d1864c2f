"""Phase-field fracture of a stored specimen in DOLFINx 0.5 (AT2, spectral split, history
field, staggered), for `make compare`: the same polygon, material and platens as sphrock's, with
the load and site of first cracking, the peak and the crack paths.

    /usr/bin/python3 -m reports.phase_field CASE --build build --out DIR \
        [--h-over-l 0.5] [--steps 100] [--max-displacement U]

The model (docs/compare.md, "Phase field", writes it out and derives the length scale):
- energy  (1 - d)^2 psi+(eps) + psi-(eps) + G_f / (2 l) (d^2 + l^2 |grad d|^2), plane strain;
  psi+ the tensile part of the strain energy by the spectral split (principal strains, the
  out-of-plane one zero);
- the hybrid scheme: the displacement problem with the isotropic degradation ((1 - d)^2 + k)
  C : eps (linear), the damage driven by the history H = max over the load steps of psi+
  (which also keeps d from healing):  (G_f / l + 2 H) d - G_f l lap d = 2 H;
- the length scale from the tensile strength: the homogeneous AT2 solution in 1D peaks at
  sigma_c = (9 / 16) sqrt(E G_f / (3 l)), so l = 27 E G_f / (256 f_t^2) (1.05 mm for example
  1's E = 5 GPa, G_f = 2 J/m^2, f_t = 1 MPa);
- staggered: at each load step the two problems alternate until d changes by less than
  D_TOL (at most MAX_ITERATIONS); P1 for both on a Gmsh mesh of sphrock's outline (outline.json
  of `sphrock particles`), size h = h_over_l x l everywhere (cracks may run anywhere);
- the platens as in reports/fem_elastic.py: u_y = -+U/2 on the top and bottom edges, free to
  slide, one bottom vertex held in x; the force is the top reaction. The load grows in --steps
  equal increments to the case's target shortening (loading.target_displacement) and stops
  once the force has fallen below half its peak after the first crack.
- a crack: the vertices with d >= D_CRACK; crack_extract turns them into polylines (the same
  format as sphrock's) in the last step with at most 10 % of the vertices cracked (the crack
  frame rule of reports/analysis.py).
Outputs in DIR: series.csv (shortening, mean stress, cracked vertices, iterations),
cracks.json, summary.json. Exit 0, 1 on a failed solve, 2 on bad input, 77 when DOLFINx or Gmsh
is missing.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from reports import analysis, fem_elastic, runio  # noqa: E402

D_CRACK = 0.95  # a vertex with d at least this is cracked
D_TOL = 1e-3  # the staggered iterations stop when d changes by less than this (max norm)
MAX_ITERATIONS = 60
RESIDUAL_STIFFNESS = 1e-6  # k: what a broken cell keeps of its stiffness
STOP_BELOW_PEAK = 0.5


def length_scale(E, G, ft):
    """AT2's l for a 1D strength f_t: sigma_c = (9/16) sqrt(E G / (3 l))."""
    return 27.0 * E * G / (256.0 * ft * ft)


def solve(outline, E, nu, G, ft, target, steps, h_over_l, log=print):
    import ufl
    from dolfinx import fem, mesh as dmesh
    from dolfinx.fem.petsc import LinearProblem
    from petsc4py import PETSc

    W, H = float(outline["width"]), float(outline["height"])
    ell = length_scale(E, G, ft)
    h = h_over_l * ell
    msh = fem_elastic.make_mesh(outline, h, h)
    V = fem.VectorFunctionSpace(msh, ("Lagrange", 1))
    D = fem.FunctionSpace(msh, ("Lagrange", 1))
    Q = fem.FunctionSpace(msh, ("DG", 0))
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    eps = lambda w: ufl.sym(ufl.grad(w))  # noqa: E731
    sig = lambda w: 2 * mu * eps(w) + lam * ufl.tr(eps(w)) * ufl.Identity(2)  # noqa: E731
    pos = lambda x: 0.5 * (x + abs(x))  # noqa: E731

    u_h, d_h, hist, psi = fem.Function(V), fem.Function(D), fem.Function(Q), fem.Function(Q)
    d_prev_it = fem.Function(D)

    def psi_plus(w):
        e = eps(w)
        tr = e[0, 0] + e[1, 1]
        rad = ufl.sqrt(((e[0, 0] - e[1, 1]) / 2) ** 2 + e[0, 1] ** 2 + 1e-30)
        e1, e2 = tr / 2 + rad, tr / 2 - rad
        return 0.5 * lam * pos(tr) ** 2 + mu * (pos(e1) ** 2 + pos(e2) ** 2)

    psi_expr = fem.Expression(psi_plus(u_h), Q.element.interpolation_points())
    # the displacement problem
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    degr = (1 - d_h) ** 2 + RESIDUAL_STIFFNESS
    a_u = degr * ufl.inner(sig(u), eps(v)) * ufl.dx
    L_u = ufl.inner(fem.Constant(msh, PETSc.ScalarType((0.0, 0.0))), v) * ufl.dx
    bcs, g_top, g_bot, top = fem_elastic.platen_bcs(msh, V, W, H)
    fdim = msh.topology.dim - 1
    direct = {"ksp_type": "preonly", "pc_type": "lu", "pc_factor_mat_solver_type": "mumps"}
    u_problem = LinearProblem(a_u, L_u, bcs=bcs, u=u_h, petsc_options=direct)
    # the damage problem
    dd, w = ufl.TrialFunction(D), ufl.TestFunction(D)
    a_d = ((G / ell + 2 * hist) * dd * w + G * ell * ufl.inner(ufl.grad(dd), ufl.grad(w))) * ufl.dx
    L_d = 2 * hist * w * ufl.dx
    d_problem = LinearProblem(a_d, L_d, bcs=[], u=d_h, petsc_options=direct)
    tags = dmesh.meshtags(msh, fdim, np.sort(top).astype(np.int32),
                          np.ones(len(top), dtype=np.int32))
    ds = ufl.Measure("ds", domain=msh, subdomain_data=tags)
    force_form = fem.form(-degr * sig(u_h)[1, 1] * ds(1))

    hist_step = np.zeros_like(hist.x.array)
    rows, d_records, peak = [], [], 0.0
    cracked_before = False
    for k in range(1, steps + 1):
        U = target * k / steps
        g_top.x.array[:], g_bot.x.array[:] = -0.5 * U, 0.5 * U
        for it in range(1, MAX_ITERATIONS + 1):
            d_prev_it.x.array[:] = d_h.x.array
            u_problem.solve()
            psi.interpolate(psi_expr)
            hist.x.array[:] = np.maximum(hist_step, psi.x.array)
            d_problem.solve()
            d_h.x.array[:] = np.clip(d_h.x.array, 0.0, 1.0)
            change = float(np.max(np.abs(d_h.x.array - d_prev_it.x.array)))
            if change < D_TOL:
                break
        hist_step = hist.x.array.copy()
        stress = fem.assemble_scalar(force_form) / W
        cracked = int(np.sum(d_h.x.array >= D_CRACK))
        rows.append((U, stress, cracked, it))
        d_records.append(d_h.x.array.copy())
        peak = max(peak, stress)
        if k % 10 == 0:
            log(f"  step {k}: shortening {U * 1e3:.4g} mm, {stress / 1e6:.4g} MPa, "
                f"{cracked} cracked, {it} iterations")
        cracked_before = cracked_before or cracked > 0
        if cracked_before and stress < STOP_BELOW_PEAK * peak:
            break
    points = D.tabulate_dof_coordinates()[:, :2]
    cells = msh.topology.index_map(msh.topology.dim).size_local
    dofs = V.dofmap.index_map.size_local * 2 + D.dofmap.index_map.size_local
    return dict(rows=rows, d=np.array(d_records), points=points, ell=ell, h=h, cells=cells,
                dofs=dofs)


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="python3 -m reports.phase_field",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", required=True)
    ap.add_argument("--h-over-l", type=float, default=0.5, help="mesh size over l")
    ap.add_argument("--steps", type=int, default=100, help="load steps to the target")
    ap.add_argument("--max-displacement", type=float, default=None,
                    help="target shortening [m] (default: the case's target_displacement)")
    return ap.parse_args(argv)


def run(a):
    t0 = time.monotonic()
    os.makedirs(a.out, exist_ok=True)
    pdir = os.path.join(a.out, "particles")
    cmd = [os.path.join(a.build, "sphrock"), "particles", a.case, "-o", pdir]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        print(f"phase_field: {' '.join(cmd)}: {r.stderr.strip()}", file=sys.stderr)
        return 2
    config = runio.read_config(pdir)
    outline = fem_elastic.read_outline(os.path.join(pdir, "outline.json"))
    m = config["material"]
    E, nu = float(m["youngs_modulus"]), float(m["poisson_ratio"])
    G, ft = float(m.get("fracture_energy", 2.0)), float(m["tensile_strength"])
    target = a.max_displacement or float(config["loading"]["target_displacement"])
    if config.get("numerics", {}).get("plane", "strain") != "strain":
        print("phase_field: only plane strain is built", file=sys.stderr)
        return 2
    try:
        res = solve(outline, E, nu, G, ft, target, a.steps, a.h_over_l)
    except Exception as e:  # noqa: BLE001  -- a PETSc or mesh failure: say so, exit 1
        print(f"phase_field: the solve failed: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    rows = np.array(res["rows"])
    with open(os.path.join(a.out, "series.csv"), "w") as f:
        f.write("platen_displacement,mean_stress,cracked,iterations\n")
        for U, s, c, it in rows:
            f.write(f"{U:.9g},{s:.9g},{int(c)},{int(it)}\n")
    cracks = analysis.record_cracks(a.build, res["points"], res["d"] >= D_CRACK, rows[:, 0],
                                    res["h"], a.out, 2 * res["ell"])
    k_peak = int(np.argmax(rows[:, 1]))
    summary = {
        "case": outline["case"], "method": "phase field (DOLFINx, AT2, spectral split)",
        "elements": res["cells"], "dofs": res["dofs"], "length_scale": res["ell"],
        "mesh_size": res["h"], "steps": len(rows), "iterations": int(rows[:, 3].sum()),
        "peak_stress": float(rows[k_peak, 1]), "peak_displacement": float(rows[k_peak, 0]),
        **analysis.first_crack(rows[:, 0], rows[:, 1], rows[:, 2]),
        "cracks_json": os.path.join(a.out, "cracks.json"), **cracks,
        "apparent_modulus": float(rows[0, 1] * outline["height"] /
                                  (E / (1 - nu * nu) * rows[0, 0])),
        "wall_s": time.monotonic() - t0}
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    return 0


def main(argv=None):
    a = parse_args(argv)
    ok, why = fem_elastic.available()
    if not ok:
        print(f"skipped: {why}")
        return 77
    if not os.path.exists(a.case):
        print(f"phase_field: case file {a.case}: not found", file=sys.stderr)
        return 2
    return run(a)


if __name__ == "__main__":
    sys.exit(main())
