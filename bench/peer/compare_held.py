"""Table of the issue-16 peer comparison (bench/peer/run_held.sh): per case
and mesh, the unknowns, hfdea's whole process (wall) against FEniCSx's solve
time (the reference state and the nine levels, Python imports, form
compilation and setup excluded), the ratio, Newton iterations, peak memory of
both processes, and the agreement of the two codes at 2 kV: the largest
relative difference of the inner and outer radial strain and the blocked
force.  Both discretize the same problem identically (Q2/Q1/Q2, 3 x 3 Gauss
points, the same unknowns but hfdea's V_e and w rows), so their
discretization error is equal when that difference is at the solvers'
tolerance; disc. is the relative change of those quantities from the mesh to
the next finer one (hfdea's), the discretization error's size.

Usage: /usr/bin/python3 compare_held.py RUNS.txt
"""
import sys

KEYS = ("inner", "outer", "blocked")


def read(path):
    rows = []
    for line in open(path):
        if "code=" not in line:
            continue
        rows.append(dict(kv.split("=", 1) for kv in line.split() if "=" in kv))
    return rows


def rel(a, b, k):
    return abs(float(a[k]) - float(b[k])) / abs(float(b[k]))


def main(path):
    rows = read(path)
    cases = []
    for r in rows:
        if r["case"] not in cases:
            cases.append(r["case"])
    print("%-8s %-7s %7s %9s %9s %7s %11s %12s %10s %9s" % (
        "case", "mesh", "dofs", "hfdea s", "FEniCSx s", "ratio", "Newton h/F", "peak MiB h/F",
        "|h - F|", "disc."))
    for c in cases:
        h = [r for r in rows if r["case"] == c and r["code"] == "hfdea"]
        f = {r["mesh"]: r for r in rows if r["case"] == c and r["code"] == "fenicsx"}
        for i, r in enumerate(h):
            x = f.get(r["mesh"])
            nxt = h[i + 1] if i + 1 < len(h) else None
            disc = max(rel(r, nxt, k) for k in KEYS) if nxt else float("nan")
            if x is None:
                print("%-8s %-7s %7s %9.3f %9s" % (c, r["mesh"], r["dofs"], float(r["wall_s"]), "-"))
                continue
            diff = max(rel(r, x, k) for k in KEYS)
            print("%-8s %-7s %7s %9.3f %9.3f %6.1fx %5s/%-5s %5.0f/%-6.0f %10.1e %9.1e" % (
                c, r["mesh"], r["dofs"], float(r["wall_s"]), float(x["solve_s"]),
                float(x["solve_s"]) / float(r["wall_s"]), r["newton"], x["newton"],
                float(r["peak_kb"]) / 1024, float(x["peak_kb"]) / 1024, diff, disc))


if __name__ == "__main__":
    main(sys.argv[1])
