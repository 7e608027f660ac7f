"""Accuracy of transient runs against a reference run of the same scenario
(issue 16: the main job's tolerance is chosen by the accuracy it keeps).

The reference is the same scenario at a much tighter tolerance (e.g.
--set solver.rtol=1e-9 --set solver.atol=1e-13).  For each run directory the
script reads steady.csv and history.csv and prints, per strain column, the
largest difference from the reference relative to the reference column's
range (max - min over the run): in steady.csv over its rows, in history.csv
over all rows and over the ringing windows only (the first RING seconds after
each voltage step, where the hanging mass rings and IDA's steps are set).
History rows are matched by time (both runs write the same history grid).

A run passes when steady.csv's strains are within STEADY_TOL of their range
and history.csv's within HISTORY_TOL (the brief's budget: the paper's
measurements carry ~1e-2).  Exit status 1 if any run fails.

Usage: /usr/bin/python3 accuracy.py [--ring S] REF_DIR RUN_DIR...
"""
import csv
import sys

STRAINS = ("axial_strain", "inner_radial_strain", "outer_radial_strain", "thickness_strain")
STEADY_TOL = 1e-4   # of each steady column's range
HISTORY_TOL = 1e-3  # of each history column's range
RING_DEFAULT = 0.5  # s after a step: the mass's ~9 Hz ringing with zeta ~0.2


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def ring_mask(t, v, ring):
    """True for the rows within `ring` s after a change of the source."""
    steps = [t[i] for i in range(1, len(t)) if v[i] != v[i - 1]]
    out, j = [], 0
    for ti in t:
        while j + 1 < len(steps) and steps[j + 1] <= ti:
            j += 1
        out.append(bool(steps) and steps[j] <= ti < steps[j] + ring)
    return out


def worst(ref, run, mask=None):
    """Largest |run - ref| / range(ref) per strain column."""
    res = {}
    for k in STRAINS:
        a, b = ref[k], run[k]
        if len(a) != len(b):
            raise SystemExit("rows differ: %d vs %d in %s" % (len(a), len(b), k))
        span = max(a) - min(a)
        d = [abs(x - y) for i, (x, y) in enumerate(zip(a, b)) if mask is None or mask[i]]
        res[k] = max(d) / span if span > 0 else 0.0
    return res


def main(argv):
    ring = RING_DEFAULT
    if len(argv) > 1 and argv[1] == "--ring":
        ring = float(argv[2])
        argv = argv[:1] + argv[3:]
    if len(argv) < 3:
        raise SystemExit(__doc__)
    ref_s = read(argv[1] + "/steady.csv")
    ref_h = read(argv[1] + "/history.csv")
    mask = ring_mask(ref_h["time_s"], ref_h["voltage_source_V"], ring)
    ok = True
    print("%-28s %-10s %12s %12s %12s" % ("run", "strain", "steady", "history", "ringing"))
    for d in argv[2:]:
        run_s, run_h = read(d + "/steady.csv"), read(d + "/history.csv")
        if run_h["time_s"] != ref_h["time_s"]:
            raise SystemExit("%s: history times differ from the reference's" % d)
        ws, wh, wr = worst(ref_s, run_s), worst(ref_h, run_h), worst(ref_h, run_h, mask)
        for k in STRAINS:
            bad = ws[k] > STEADY_TOL or wh[k] > HISTORY_TOL
            ok = ok and not bad
            print("%-28s %-10s %12.2e %12.2e %12.2e%s" % (d[-28:], k.replace("_strain", ""), ws[k],
                                                         wh[k], wr[k], "  FAIL" if bad else ""))
    print("budget: steady <= %.0e, history <= %.0e of each column's range" % (STEADY_TOL,
                                                                              HISTORY_TOL))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
