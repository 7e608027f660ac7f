#!/usr/bin/env python3
"""Independent reader of the VTK section: meshio reads section.vtu and
revolved.vtu (and the fields.pvd collection is parsed as XML) written by the
vtk_section test, and the counts, cell types and probe values are compared
with section_probe.txt: exactly the values the C code computed, and
approximately the analytic long tube (field V/(r ln(b/a)), stretches, charge
eps E).  Exit 0 pass, 1 fail, 77 skip (meshio not importable)."""
import math
import os
import sys
import xml.etree.ElementTree as ET

SKIP = 77
REL_TOL = 1e-12      # values are written with 17 significant digits
PHI_TOL = 1e-9       # V
N_DIM = 3
ANALYTIC_REL_TOL = 5e-3  # FEM nodal gradients vs the long tube (as test_vtk.c)

try:
    import meshio
except ImportError as err:
    print(f"SKIP: python3 cannot import meshio ({err}); install python3-meshio")
    sys.exit(SKIP)

failures = 0


def check(cond, what):
    global failures
    if not cond:
        print(f"FAIL: {what}")
        failures += 1


def close(got, want, tol, what):
    check(abs(got - want) <= tol, f"{what}: got {got!r}, want {want!r} (tol {tol:g})")


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "."
    probe = {}
    with open(os.path.join(d, "section_probe.txt")) as f:
        for line in f:
            k, v = line.split()
            probe[k] = float(v)
    mesh = meshio.read(os.path.join(d, "section.vtu"))
    n_points = len(mesh.points)
    print(f"meshio {meshio.__version__}: {n_points} points, cells "
          f"{[(c.type, len(c.data)) for c in mesh.cells]}")
    check(n_points == int(probe["n_points"]), f"point count {n_points}")
    check(len(mesh.cells) == 1 and mesh.cells[0].type == "quad9",
          f"one block of quad9 cells: {[c.type for c in mesh.cells]}")
    n_cells = sum(len(c.data) for c in mesh.cells)
    check(n_cells == int(probe["n_cells"]), f"cell count {n_cells}")
    check(mesh.points.shape[1] == N_DIM, "3-D points")
    for name in ("displacement", "potential", "pressure", "reference_position",
                 "electric_field", "electric_field_magnitude", "hoop_stretch",
                 "axial_stretch", "radial_stretch", "surface_charge_density"):
        check(name in mesh.point_data, f"point data {name}")
    if failures:
        return
    phi = mesh.point_data["potential"].reshape(-1)
    u = mesh.point_data["displacement"]
    ref = mesh.point_data["reference_position"]
    p = mesh.point_data["pressure"].reshape(-1)
    i, o, c = int(probe["inner_node"]), int(probe["outer_node"]), int(probe["centre_node"])
    print(f"inner node {i}: phi = {phi[i]:.6f} V, u = ({u[i][0]:.6e}, {u[i][1]:.6e}) m; "
          f"outer node {o}: phi = {phi[o]:.6f} V; centre node {c}: p = {p[c]:.6e} Pa")
    close(phi[i], probe["voltage"], PHI_TOL, "inner potential")
    close(phi[o], 0.0, PHI_TOL, "outer potential")
    for node, tag in ((i, "inner"), (o, "outer")):
        for k, comp in enumerate(("ur", "uz")):
            want = probe[f"{tag}_{comp}"]
            close(u[node][k], want, REL_TOL * max(abs(want), 1e-12), f"{tag} {comp}")
        check(u[node][2] == 0.0, f"{tag} u_theta component is 0")
    close(ref[i][0], probe["inner_R"], REL_TOL * probe["inner_R"], "inner R")
    close(ref[i][1], probe["inner_Z"], REL_TOL * max(abs(probe["inner_Z"]), 1e-12), "inner Z")
    want_p = probe["centre_pressure"]
    close(p[c], want_p, 1e-10 * max(abs(want_p), 1.0), "centre pressure (bilinear)")
    # points are the current configuration
    cur = ref + u
    worst = max(abs(a - b) for a, b in zip(mesh.points.reshape(-1), cur.reshape(-1)))
    check(worst <= REL_TOL * abs(mesh.points).max(), f"points = reference + displacement ({worst:g})")
    # every cell is counter-clockwise in (r, z) (positive signed area of its corners)
    for cell in mesh.cells[0].data:
        x = mesh.points[cell[:4], 0]
        y = mesh.points[cell[:4], 1]
        area = 0.5 * sum(x[k] * y[(k + 1) % 4] - x[(k + 1) % 4] * y[k] for k in range(4))
        check(area > 0.0, f"cell {list(cell)} counter-clockwise (area {area:g})")
    # the collection lists both snapshots with relative file names
    root = ET.parse(os.path.join(d, "fields.pvd")).getroot()
    sets = root.findall("./Collection/DataSet")
    check(root.get("type") == "Collection" and len(sets) == 2, "pvd with 2 datasets")
    for ds in sets:
        f = ds.get("file")
        check(not os.path.isabs(f) and os.path.exists(os.path.join(d, f)), f"pvd file {f}")
    print(f"pvd: {[(ds.get('timestep'), ds.get('file')) for ds in sets]}")
    check_gradients(mesh, probe, i, o, c)
    check_revolved(d, mesh, probe, i)


def rel(got, want, tol, what):
    close(got, want, tol * max(abs(want), 1e-300), what)


def check_gradients(mesh, probe, i, o, c):
    pd = mesh.point_data
    e = pd["electric_field"]
    emag = pd["electric_field_magnitude"].reshape(-1)
    sig = pd["surface_charge_density"].reshape(-1)
    lt = pd["hoop_stretch"].reshape(-1)
    lz = pd["axial_stretch"].reshape(-1)
    lr = pd["radial_stretch"].reshape(-1)
    print(f"inner node {i}: e = ({e[i][0]:.6e}, {e[i][1]:.3e}) V/m, lambda_theta {lt[i]:.6f}, "
          f"lambda_z {lz[i]:.6f}, lambda_r {lr[i]:.6f}, sigma {sig[i]:.6e} C/m^2; "
          f"outer node {o}: e_r {e[o][0]:.6e} V/m, sigma {sig[o]:.6e} C/m^2")
    # exactly what the C code computed (17 digits)
    rel(e[i][0], probe["inner_e_r"], REL_TOL, "inner e_r")
    rel(e[o][0], probe["outer_e_r"], REL_TOL, "outer e_r")
    rel(lz[i], probe["inner_lam_z"], REL_TOL, "inner axial stretch")
    rel(lt[i], probe["inner_lam_t"], REL_TOL, "inner hoop stretch")
    rel(lr[i], probe["inner_lam_r"], REL_TOL, "inner radial stretch")
    rel(lt[o], probe["outer_lam_t"], REL_TOL, "outer hoop stretch")
    rel(sig[i], probe["inner_sigma"], REL_TOL, "inner charge density")
    rel(sig[o], probe["outer_sigma"], REL_TOL, "outer charge density")
    rel(emag[i], math.hypot(e[i][0], e[i][1]), REL_TOL, "field magnitude")
    # the long tube
    a = mesh.points[i][0]
    b = mesh.points[o][0]
    V = probe["voltage"]
    rel(e[i][0], V / (a * math.log(b / a)), ANALYTIC_REL_TOL, "inner field vs V/(a ln(b/a))")
    rel(e[o][0], V / (b * math.log(b / a)), ANALYTIC_REL_TOL, "outer field vs V/(b ln(b/a))")
    rel(lz[i], probe["analytic_lambda_z"], ANALYTIC_REL_TOL, "axial stretch vs long tube")
    rel(lt[o], probe["analytic_b_over_B"], ANALYTIC_REL_TOL, "hoop stretch b/B vs long tube")
    rel(lt[i], a / probe["inner_R"], REL_TOL, "hoop stretch = r/R")
    rel(sig[i], probe["permittivity"] * V / (a * math.log(b / a)), ANALYTIC_REL_TOL,
        "inner charge vs eps E(a)")
    rel(sig[i] / -sig[o], b / a, ANALYTIC_REL_TOL, "inner/outer charge density = b/a")
    # zero off the electrodes: every node that is not on the inner or outer surface
    r_nodes = sorted(set(round(x, 12) for x in mesh.point_data["reference_position"][:, 0]))
    inside = [k for k, R in enumerate(mesh.point_data["reference_position"][:, 0])
              if r_nodes[0] < round(R, 12) < r_nodes[-1]]
    check(len(inside) > 0 and all(sig[k] == 0.0 for k in inside),
          f"charge density 0 at the {len(inside)} nodes inside the wall")
    check(sig[c] == 0.0, "charge density 0 at an element centre")


def check_revolved(d, section, probe, i):
    mesh = meshio.read(os.path.join(d, "revolved.vtu"))
    seg = int(probe["segments"])
    n2 = len(section.points)
    n_cells = sum(len(c.data) for c in mesh.cells)
    print(f"revolved: {len(mesh.points)} points, cells "
          f"{[(c.type, len(c.data)) for c in mesh.cells]}")
    check(len(mesh.points) == n2 * seg, f"revolved point count {len(mesh.points)}")
    check(len(mesh.cells) == 1 and mesh.cells[0].type == "hexahedron",
          f"one block of hexahedra: {[c.type for c in mesh.cells]}")
    check(n_cells == 4 * int(probe["n_cells"]) * seg, f"revolved cell count {n_cells}")
    if failures:
        return
    u2 = section.point_data["displacement"]
    e2 = section.point_data["electric_field"]
    for k in range(seg):
        th = 2 * math.pi * k / seg
        P = i + k * n2
        x, y, z = mesh.points[P]
        rel(math.hypot(x, y), section.points[i][0], REL_TOL, f"segment {k}: radius")
        close(math.atan2(y, x) % (2 * math.pi), th % (2 * math.pi), 1e-12, f"segment {k}: angle")
        rel(z, section.points[i][1], REL_TOL, f"segment {k}: z")
        u = mesh.point_data["displacement"][P]
        e = mesh.point_data["electric_field"][P]
        for got, want, what in ((u, u2[i], "displacement"), (e, e2[i], "field")):
            rel(got[0], want[0] * math.cos(th), REL_TOL, f"segment {k}: {what} x") \
                if abs(math.cos(th)) > 1e-9 else check(abs(got[0]) <= 1e-9 * abs(want[0]), "x")
            rel(got[1], want[0] * math.sin(th), REL_TOL, f"segment {k}: {what} y") \
                if abs(math.sin(th)) > 1e-9 else check(abs(got[1]) <= 1e-9 * abs(want[0]), "y")
            rel(got[2], want[1], REL_TOL, f"segment {k}: {what} z") \
                if want[1] != 0 else check(abs(got[2]) <= 1e-6 * abs(want[0]), "z")
        for name in ("potential", "surface_charge_density", "hoop_stretch"):
            check(mesh.point_data[name].reshape(-1)[P] ==
                  section.point_data[name].reshape(-1)[i], f"segment {k}: {name} copied")
    # every hexahedron has positive volume (the sum of 6 tetrahedra, 0-6 diagonal)
    tets = ((0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6))
    total = 0.0
    bad = 0
    for cell in mesh.cells[0].data:
        v = 0.0
        for t in tets:
            p0, p1, p2, p3 = (mesh.points[cell[q]] for q in t)
            a1 = p1 - p0
            a2 = p2 - p0
            a3 = p3 - p0
            v += (a1[0] * (a2[1] * a3[2] - a2[2] * a3[1]) - a1[1] * (a2[0] * a3[2] - a2[2] * a3[0])
                  + a1[2] * (a2[0] * a3[1] - a2[1] * a3[0])) / 6.0
        bad += v <= 0.0
        total += v
    check(bad == 0, f"{bad} hexahedra with non-positive volume")
    # the polygonal body's volume approaches the wall's: pi (b^2 - a^2) l
    pts = section.points
    a, b = pts[:, 0].min(), pts[:, 0].max()
    length = pts[:, 1].max() - pts[:, 1].min()
    exact = math.pi * (b * b - a * a) * length
    polygon = 0.5 * seg * math.sin(2 * math.pi / seg) / math.pi
    print(f"revolved volume {total:.6e} m^3, polygon of {seg} sides x pi (b^2-a^2) l = "
          f"{polygon * exact:.6e} m^3")
    rel(total, polygon * exact, 1e-3, "revolved volume")


main()
if failures:
    print(f"{failures} check(s) failed")
sys.exit(1 if failures else 0)
