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

With several runs per code, case and mesh (run_held.sh with REPEAT=N), the
times are medians, with the fastest and slowest run in brackets, and the
ratio is the median of the per-pair ratios (run k of hfdea against run k of
FEniCSx, which ran right after it).

Usage: /usr/bin/python3 compare_held.py RUNS.txt
"""
import statistics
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


def spread(v):
    return "%.3f (%.3f-%.3f)" % (statistics.median(v), min(v), max(v))


def main(path):
    rows = read(path)
    cases, meshes = [], {}
    for r in rows:
        if r["case"] not in cases:
            cases.append(r["case"])
        meshes.setdefault(r["case"], [])
        if r["mesh"] not in meshes[r["case"]]:
            meshes[r["case"]].append(r["mesh"])
    print("%-8s %-7s %7s %24s %24s %7s %11s %12s %10s %9s" % (
        "case", "mesh", "dofs", "hfdea s (whole process)", "FEniCSx s (solve)", "ratio",
        "Newton h/F", "peak MiB h/F", "|h - F|", "disc."))
    for c in cases:
        ms = meshes[c]
        for i, m in enumerate(ms):
            h = [r for r in rows if r["case"] == c and r["mesh"] == m and r["code"] == "hfdea"]
            f = [r for r in rows if r["case"] == c and r["mesh"] == m and r["code"] == "fenicsx"]
            nxt = [r for r in rows if r["case"] == c and i + 1 < len(ms) and r["mesh"] == ms[i + 1]
                   and r["code"] == "hfdea"]
            disc = max(rel(h[0], nxt[0], k) for k in KEYS) if nxt else float("nan")
            ht = [float(r["wall_s"]) for r in h]
            if not f:
                print("%-8s %-7s %7s %24s %24s" % (c, m, h[0]["dofs"], spread(ht), "-"))
                continue
            ft = [float(r["solve_s"]) for r in f]
            ratio = statistics.median([b / a for a, b in zip(ht, ft)])
            diff = max(rel(h[0], f[0], k) for k in KEYS)
            print("%-8s %-7s %7s %24s %24s %6.1fx %5s/%-5s %5.0f/%-6.0f %10.1e %9.1e" % (
                c, m, h[0]["dofs"], spread(ht), spread(ft), ratio, h[0]["newton"], f[0]["newton"],
                max(float(r["peak_kb"]) for r in h) / 1024,
                max(float(r["peak_kb"]) for r in f) / 1024, diff, disc))
    loads = [float(r["load"]) for r in rows if "load" in r]
    if loads:
        print("load average (1 min) after each FEniCSx run: %.1f to %.1f" % (min(loads),
                                                                           max(loads)))


if __name__ == "__main__":
    main(sys.argv[1])
