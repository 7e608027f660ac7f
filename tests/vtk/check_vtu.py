#!/usr/bin/env python3
"""Independent reader of the VTK section: meshio reads section.vtu (and the
fields.pvd collection is parsed as XML) written by the vtk_section test, and
the counts, cell type and probe values are compared with section_probe.txt.
Exit 0 pass, 1 fail, 77 skip (meshio not importable)."""
import os
import sys
import xml.etree.ElementTree as ET

SKIP = 77
REL_TOL = 1e-12      # values are written with 17 significant digits
PHI_TOL = 1e-9       # V
N_DIM = 3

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
    for name in ("displacement", "potential", "pressure", "reference_position"):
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


main()
if failures:
    print(f"{failures} check(s) failed")
sys.exit(1 if failures else 0)
