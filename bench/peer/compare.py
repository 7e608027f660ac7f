"""Table of the peer comparison from the key=value lines of bench_peer_hfdea
and fenicsx_fiber.py (bench/peer/run.sh).

error = max over the 2 kV axial, inner and outer radial strains (relative to
the loaded 0 V state) of |strain - analytic| / |analytic|, the analytic long
tube being hfdea's `model: analytic` (incompressible).  Both FEM codes solve
the nearly incompressible problem (kappa = 1000 mu0), whose own exact answer
differs from the incompressible tube by ~5e-4: that model error, the same for
both codes, dominates `error` and even grows under refinement (the coarse mesh
is "closer" to the incompressible answer).  So the table also gives
disc.error, the same measure against a reference solution: FEniCSx on a mesh
twice as fine in both directions as the finest matched one (the `code=reference`
line run.sh writes; the other code, not hfdea's own), or, without it, FEniCSx
on the finest matched mesh: the discretization error.  "Equal error" below
uses disc.error; errors that differ by less than DISC_FLOOR count as equal
(both solvers stop at a max-norm residual of 1e-10, which leaves the strains
uncertain at about that level).  The fastest of the repeated runs of a case is
kept.

Usage: /usr/bin/python3 compare.py HFDEA.txt FENICSX.txt
"""
import sys

KEYS = ("axial", "inner", "outer")
# disc.errors that differ by less than this count as equal (relative strain;
# the solvers' 1e-10 residual tolerance leaves ~1e-10 in the strains)
DISC_FLOOR = 1e-8


def read(path):
    rows = []
    for line in open(path):
        if not line.startswith("code="):
            continue
        rows.append(dict(kv.split("=", 1) for kv in line.split()))
    return rows


def main(hfdea_path, fenicsx_path):
    rows = read(hfdea_path) + read(fenicsx_path)
    analytic = next(r for r in rows if r["code"] == "analytic")
    reference = next((r for r in rows if r["code"] == "reference"), None)
    best = {}
    for r in rows:
        if r["code"] in ("analytic", "reference"):
            continue
        for k in ("setup_s", "solve_s", "assembly_s", "lu_s"):
            r[k] = float(r[k])
        r["error"] = max(abs(float(r[k]) - float(analytic[k])) / abs(float(analytic[k]))
                         for k in KEYS)
        key = (r["code"], r["mesh"])
        if key not in best or r["solve_s"] < best[key]["solve_s"]:
            best[key] = r
    fx = [r for (c, m), r in best.items() if c == "fenicsx"]
    ref = reference or (max(fx, key=lambda r: int(r["dofs"])) if fx else None)
    for r in best.values():
        r["disc"] = (max(abs(float(r[k]) - float(ref[k])) / abs(float(ref[k])) for k in KEYS)
                     if ref else float("nan"))
    meshes = []
    for code, mesh in best:
        if mesh not in meshes:
            meshes.append(mesh)
    print("analytic long tube at 2 kV: axial %s, inner %s, outer %s" %
          tuple(analytic[k] for k in KEYS))
    if ref is not None:
        print("disc.error against FEniCSx %s (%s unknowns): axial %s, inner %s, outer %s" %
              ((ref["mesh"], ref["dofs"]) + tuple(ref[k] for k in KEYS)))
    hdr = ("mesh", "code", "dofs", "Newton", "per level", "setup s", "solve s", "assembly s",
           "LU s", "error", "disc.error", "solve ratio", "total ratio")
    print("%-6s %-8s %6s %6s %-28s %8s %8s %10s %8s %10s %10s %11s %11s" % hdr)
    for mesh in meshes:
        h, f = best.get(("hfdea", mesh)), best.get(("fenicsx", mesh))
        for r in (h, f):
            if r is None:
                continue
            ratio = tot = ""
            if r is h and f is not None:
                ratio = "%.1fx" % (f["solve_s"] / h["solve_s"])
                tot = "%.1fx" % ((f["setup_s"] + f["solve_s"]) / (h["setup_s"] + h["solve_s"]))
            lu = r.get("lu", "")
            print("%-6s %-8s %6s %6s %-28s %8.4f %8.4f %10.4f %8.4f %10.3e %10.3e %11s %11s" % (
                mesh, r["code"], r["dofs"], r["newton"], r["per_level"], r["setup_s"],
                r["solve_s"], r["assembly_s"], r["lu_s"], r["error"], r["disc"], ratio, tot))
    def as_good(h, f):
        return h["disc"] <= f["disc"] + DISC_FLOOR

    print("\nspeed ratio at equal error (FEniCSx solve time / solve time of the cheapest hfdea "
          "mesh\nwhose disc.error is equal or better):")
    hs = sorted((r for (c, m), r in best.items() if c == "hfdea"), key=lambda r: r["solve_s"])
    ok_all = True
    for mesh in meshes:
        f = best.get(("fenicsx", mesh))
        if f is None:
            continue
        h = next((r for r in hs if as_good(r, f)), None)
        hm = best.get(("hfdea", mesh))
        if hm is None or not as_good(hm, f):
            ok_all = False
        if h is None:
            print("  FEniCSx %-6s disc.error %.3e: no hfdea mesh as accurate" % (mesh, f["disc"]))
            continue
        print("  FEniCSx %-6s disc.error %.3e solve %8.4f s | hfdea %-6s disc.error %.3e solve "
              "%8.4f s: %.1fx" % (mesh, f["disc"], f["solve_s"], h["mesh"], h["disc"],
                                  h["solve_s"], f["solve_s"] / h["solve_s"]))
    print("hfdea's error equal or better on every matched mesh: %s" % ("yes" if ok_all else "no"))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
