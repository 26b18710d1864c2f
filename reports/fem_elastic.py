"""The FEM reference for the elastic field of a specimen: P2 plane strain in DOLFINx 0.5 on a Gmsh
mesh of the polygon sphrock itself cut (outline.json, written by `sphrock particles`).

The loading is that of sphrock's platens before any damage: the top edge moves down by delta/2
and the bottom edge up by delta/2 (imposed normal displacement), both free to slide (no shear
traction), and one point of the bottom edge is held in x to remove the rigid translation. The
rest of the boundary, flaws included, is traction-free. Linear elasticity: every stress scales
with delta, so the reports quote stresses over the nominal stress F / W.

    /usr/bin/python3 -m reports.fem_elastic runs/example4-particles/outline.json \
        --E 10e9 --nu 0.25 --h 2e-3 --levels 4

prints, per refinement level, the element count, the nominal stress and the strain energy;
refine() halves h (and the size near the flaws) at each level, and convergence() estimates the
observed order from three levels.

Imports of dolfinx, gmsh, mpi4py and petsc4py happen inside the functions, so that the reports
that only read records need none of them (tools/deps.sh compare installs them).
"""
import argparse
import json
import logging
import math
import sys

import numpy as np


class FemUnavailable(RuntimeError):
    """DOLFINx or Gmsh is missing (bash tools/deps.sh compare installs them)."""


def available():
    """(True, "") when dolfinx, gmsh, mpi4py and petsc4py import, else (False, the reason)."""
    try:
        import dolfinx  # noqa: F401
        import gmsh  # noqa: F401
        import mpi4py  # noqa: F401
        import petsc4py  # noqa: F401
    except ImportError as e:
        return False, f"{e.name or e}: not installed (as root: bash tools/deps.sh compare)"
    # FFCx's just-in-time compiler logs every C build at INFO on the root logger.
    logging.getLogger().setLevel(logging.WARNING)
    return True, ""


def read_outline(path):
    with open(path) as f:
        o = json.load(f)
    for key in ("pieces", "width", "height", "dx"):
        if key not in o:
            raise ValueError(f"{path}: no '{key}' (is this a sphrock outline.json?)")
    if not o["pieces"]:
        raise ValueError(f"{path}: 'pieces' is empty")
    return o


def flaw_tips(outline):
    """The points where a flaw concentrates stress: each slot's two tips (centre +- L/2 along its
    angle), each X crack's four, each double V's arm ends, each hole's roof, floor and the two
    side walls (the Kirsch points). Returns a list of (label, x, y)."""
    tips = []
    for k, f in enumerate(outline.get("flaws", [])):
        name = f"{f['type']} {k + 1}"
        cx, cy = f["centre"]
        t = f["type"]

        def along(angle, r):
            a = math.radians(angle)
            return cx + r * math.cos(a), cy + r * math.sin(a)

        if t == "slot":
            for s, lab in ((1, "tip+"), (-1, "tip-")):
                tips.append((f"{name} {lab}", *along(f["angle"], s * 0.5 * f["length"])))
        elif t == "x_crack":
            for ang, lab in ((f["angle"], "a"), (f["angle2"], "b")):
                for s in (1, -1):
                    tips.append((f"{name} {lab}{'+' if s > 0 else '-'}",
                                 *along(ang, s * 0.5 * f["length"])))
        elif t == "double_v":
            for ang, lab in ((f["angle"], "arm a"), (f["angle2"], "arm b")):
                tips.append((f"{name} {lab} inner", *along(ang, f["gap"])))
                tips.append((f"{name} {lab} outer", *along(ang, f["gap"] + f["length"])))
        elif t == "hole":
            r = f["radius"]
            tips += [(f"{name} roof", cx, cy + r), (f"{name} floor", cx, cy - r),
                     (f"{name} left wall", cx - r, cy), (f"{name} right wall", cx + r, cy)]
    return tips


def make_mesh(outline, h, h_flaw, comm=None):
    """A triangle mesh of the outline: size h away from the flaws, h_flaw on and near them
    (a Gmsh Distance/Threshold field, growing to h over 20 h_flaw). Returns the dolfinx mesh."""
    import gmsh
    from mpi4py import MPI
    from dolfinx.io import gmshio

    comm = comm or MPI.COMM_SELF
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("specimen")
        geo = gmsh.model.geo
        hole_curves = []
        surfaces = []

        def loop(ring, size):
            pts = [geo.addPoint(x, y, 0.0, size) for x, y in ring]
            lines = [geo.addLine(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
            return geo.addCurveLoop(lines), lines

        for piece in outline["pieces"]:
            outer, _ = loop(piece["outer"], h)
            holes = []
            for ring in piece["holes"]:
                tag, lines = loop(ring, h_flaw)
                holes.append(tag)
                hole_curves += lines
            surfaces.append(geo.addPlaneSurface([outer] + holes))
        geo.synchronize()
        gmsh.model.addPhysicalGroup(2, surfaces, 1)
        if hole_curves and h_flaw < h:
            dist = gmsh.model.mesh.field.add("Distance")
            gmsh.model.mesh.field.setNumbers(dist, "CurvesList", hole_curves)
            gmsh.model.mesh.field.setNumber(dist, "NumPointsPerCurve", 20)
            thr = gmsh.model.mesh.field.add("Threshold")
            gmsh.model.mesh.field.setNumber(thr, "InField", dist)
            gmsh.model.mesh.field.setNumber(thr, "SizeMin", h_flaw)
            gmsh.model.mesh.field.setNumber(thr, "SizeMax", h)
            gmsh.model.mesh.field.setNumber(thr, "DistMin", 2.0 * h_flaw)
            gmsh.model.mesh.field.setNumber(thr, "DistMax", 20.0 * h_flaw)
            gmsh.model.mesh.field.setAsBackgroundMesh(thr)
            gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
        gmsh.model.mesh.generate(2)
        mesh, _, _ = gmshio.model_to_mesh(gmsh.model, comm, 0, gdim=2)
    finally:
        gmsh.finalize()
    return mesh


class Solution:
    """The solved field: stress evaluation at points, the reaction and the strain energy."""

    def __init__(self, mesh, u, sigma_expr, width, height, delta, cells):
        self.mesh, self.u, self.width, self.height, self.delta = mesh, u, width, height, delta
        self.cells = cells
        self._sigma = sigma_expr

    def stress_at(self, points):
        """sigma_xx, sigma_yy, sigma_xy at the points (n x 2), from the P2 displacement's
        gradient in the cell that holds each point; NaN for a point outside the mesh."""
        from dolfinx import geometry

        pts = np.zeros((len(points), 3))
        pts[:, :2] = points
        tree = geometry.BoundingBoxTree(self.mesh, self.mesh.topology.dim)
        cand = geometry.compute_collisions(tree, pts)
        hit = geometry.compute_colliding_cells(self.mesh, cand, pts)
        out = np.full((len(points), 3), np.nan)
        idx, cells = [], []
        for i in range(len(points)):
            c = hit.links(i)
            if len(c):
                idx.append(i)
                cells.append(c[0])
        if idx:
            vals = self._sigma.eval(pts[idx], np.array(cells, dtype=np.int32))
            vals = np.asarray(vals).reshape(len(idx), -1)
            out[idx] = vals[:, :3]
        return out


def platen_bcs(mesh, V, width, height):
    """sphrock's platens on the vector space V: u_y imposed on the top and bottom edges (the
    returned functions g_top, g_bottom hold the values; set their x.array), both free to slide,
    and one vertex of the bottom edge, the one nearest its middle, held in x against the rigid
    translation. Returns (bcs, g_top, g_bottom, top facets)."""
    from dolfinx import fem, mesh as dmesh

    tol = 1e-9 * height
    fdim = mesh.topology.dim - 1
    top = dmesh.locate_entities_boundary(mesh, fdim, lambda x: np.isclose(x[1], height, atol=tol))
    bottom = dmesh.locate_entities_boundary(mesh, fdim, lambda x: np.isclose(x[1], 0.0, atol=tol))
    Vy, _ = V.sub(1).collapse()
    g_top, g_bottom = fem.Function(Vy), fem.Function(Vy)
    bcs = [fem.dirichletbc(g, fem.locate_dofs_topological((V.sub(1), Vy), fdim, f), V.sub(1))
           for f, g in ((top, g_top), (bottom, g_bottom))]
    xb = mesh.geometry.x
    on_bottom = np.where(np.abs(xb[:, 1]) < tol)[0]
    if len(on_bottom) == 0:
        raise ValueError("the mesh has no vertex on the bottom edge y = 0")
    pin = xb[on_bottom[np.argmin(np.abs(xb[on_bottom, 0] - 0.5 * width))]]
    Vx, _ = V.sub(0).collapse()
    pin_dofs = fem.locate_dofs_geometrical(
        (V.sub(0), Vx), lambda x: np.isclose(x[0], pin[0], atol=tol) & np.isclose(x[1], pin[1],
                                                                                    atol=tol))
    bcs.append(fem.dirichletbc(fem.Function(Vx), pin_dofs, V.sub(0)))
    return bcs, g_top, g_bottom, top


def solve(mesh, E, nu, delta, width, height, plane="strain"):
    """P2 displacement for platen shortening delta (each side delta/2), free sliding. Returns a
    Solution with the nominal stress sigma_n = F / W (F the top reaction, compression positive)
    and the strain energy per unit thickness."""
    import ufl
    from dolfinx import fem, mesh as dmesh
    from dolfinx.fem.petsc import LinearProblem
    from petsc4py import PETSc

    V = fem.VectorFunctionSpace(mesh, ("Lagrange", 2))
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    if plane == "stress":
        lam = 2 * lam * mu / (lam + 2 * mu)
    eps = lambda w: ufl.sym(ufl.grad(w))  # noqa: E731
    sig = lambda w: 2 * mu * eps(w) + lam * ufl.tr(eps(w)) * ufl.Identity(2)  # noqa: E731
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    a = ufl.inner(sig(u), eps(v)) * ufl.dx
    L = ufl.inner(fem.Constant(mesh, PETSc.ScalarType((0.0, 0.0))), v) * ufl.dx
    bcs, g_top, g_bottom, top = platen_bcs(mesh, V, width, height)
    g_top.x.array[:], g_bottom.x.array[:] = -0.5 * delta, 0.5 * delta
    fdim = mesh.topology.dim - 1
    # A direct solve: MUMPS took 4.2 s where PETSc's own LU took 18.3 s (example 1's finest mesh,
    # 92,336 unknowns; one run each, a build beside both).
    problem = LinearProblem(a, L, bcs=bcs, petsc_options={
        "ksp_type": "preonly", "pc_type": "lu", "pc_factor_mat_solver_type": "mumps"})
    uh = problem.solve()
    # The reaction on the top edge and the strain energy.
    tags = dmesh.meshtags(mesh, fdim, np.sort(top).astype(np.int32),
                          np.ones(len(top), dtype=np.int32))
    ds = ufl.Measure("ds", domain=mesh, subdomain_data=tags)
    force = -fem.assemble_scalar(fem.form(sig(uh)[1, 1] * ds(1)))
    energy = 0.5 * fem.assemble_scalar(fem.form(ufl.inner(sig(uh), eps(uh)) * ufl.dx))
    S = fem.TensorFunctionSpace(mesh, ("DG", 1))
    sigma = fem.Function(S)
    sigma.interpolate(fem.Expression(sig(uh), S.element.interpolation_points()))
    n_cells = mesh.topology.index_map(mesh.topology.dim).size_local
    sol = Solution(mesh, uh, _Voigt(sigma), width, height, delta, n_cells)
    sol.force = force
    sol.nominal_stress = force / width
    sol.strain_energy = energy
    sol.dofs = V.dofmap.index_map.size_local * V.dofmap.index_map_bs
    return sol


class _Voigt:
    """The DG1 stress tensor function evaluated as (xx, yy, xy)."""

    def __init__(self, f):
        self.f = f

    def eval(self, pts, cells):
        v = np.asarray(self.f.eval(pts, cells)).reshape(len(cells), 4)
        return np.column_stack([v[:, 0], v[:, 3], v[:, 1]])


def principal_max(s):
    """The larger in-plane principal stress of rows (xx, yy, xy)."""
    c = 0.5 * (s[:, 0] + s[:, 1])
    r = np.sqrt((0.5 * (s[:, 0] - s[:, 1])) ** 2 + s[:, 2] ** 2)
    return c + r


def disc_average(sol, x, y, radius, n_r=32, n_theta=64):
    """The stress averaged over the part of a disc of the given radius that lies in the specimen
    (midpoint rule in polar coordinates, area weights r dr dtheta; points outside the mesh are
    left out): the tip measure that converges at a sharp corner, where the point value does
    not. The angular grid starts at 0 and is symmetric about both axes, so mirror-image points
    (a hole's roof and floor) are averaged alike."""
    dr, dt = radius / n_r, 2 * math.pi / n_theta
    r = (np.arange(n_r) + 0.5) * dr
    t = (np.arange(n_theta) + 0.5) * dt
    R, T = np.meshgrid(r, t, indexing="ij")
    pts = np.column_stack([x + (R * np.cos(T)).ravel(), y + (R * np.sin(T)).ravel()])
    w = R.ravel()
    s = sol.stress_at(pts)
    ok = ~np.isnan(s[:, 0])
    if not ok.any():
        return np.full(3, np.nan)
    return (s[ok] * w[ok, None]).sum(axis=0) / w[ok].sum()


def observed_order(values, ratio=2.0):
    """The observed order of convergence from three successive values on meshes refined by
    `ratio`: log(|v1 - v0| / |v2 - v1|) / log(ratio); NaN where the differences vanish."""
    v0, v1, v2 = values[-3:]
    d1, d2 = abs(v1 - v0), abs(v2 - v1)
    if d1 == 0 or d2 == 0:
        return float("nan")
    return math.log(d1 / d2) / math.log(ratio)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outline")
    ap.add_argument("--E", type=float, required=True)
    ap.add_argument("--nu", type=float, required=True)
    ap.add_argument("--delta", type=float, default=1e-5, help="platen shortening [m]")
    ap.add_argument("--h", type=float, default=None, help="coarsest size [m] (default W / 10)")
    ap.add_argument("--levels", type=int, default=3)
    a = ap.parse_args(argv)
    ok, why = available()
    if not ok:
        print(f"fem_elastic: {why}", file=sys.stderr)
        return 2
    o = read_outline(a.outline)
    h = a.h or o["width"] / 10
    for k in range(a.levels):
        hk = h / 2 ** k
        m = make_mesh(o, hk, hk / 8)
        s = solve(m, a.E, a.nu, a.delta, o["width"], o["height"])
        print(f"level {k}: h {hk:.3g} m, {s.cells} cells, {s.dofs} dofs, sigma_n "
              f"{s.nominal_stress:.6g} Pa, strain energy {s.strain_energy:.6g} J/m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
