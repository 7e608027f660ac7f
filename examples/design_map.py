"""A design map (the paper's Fig. 8 as a map): the axial strain at 2 kV and
the pull-in voltage of fiber I's wall (93 um) over the inner radius and the
prestretch, on the exact long tube (milliseconds a point).

scenarios/fiber-design-map.yaml is that sweep; hfdea.sweep runs it on a
finer grid through the library's points engine, in two worker processes
(jobs=2: the same table as one process, to the last digit), and returns its
points table: one row per point, with its status (ok, or pullin when the
point's pull-in comes before 8 kV) and its design quantities.  A point that
pulls in below 2 kV has no strain at 2 kV: its cell is blank.  Usage:
    PYTHONPATH=build/python /usr/bin/python3 examples/design_map.py
"""
import numpy as np

from common import KV, PERCENT, UM, arguments, plt, save, scenario

import hfdea

RADII_UM = np.geomspace(25, 600, 14)
PRESTRETCHES = np.linspace(1.05, 1.4, 8)
STRAIN = "axial_strain_at_2000V"   # points.csv: the quantity at sweep.report_at
PULLIN = "pullin_voltage_V"
PULLIN_LEVELS_KV = [4.8, 5.0, 5.2, 5.4]  # the contours of the pull-in voltage drawn


def main():
    a = arguments(__doc__)
    grid = {"geometry.inner_radius": [f"{r:.6g} um" for r in RADII_UM],
            "load.prestretch": [float(p) for p in PRESTRETCHES]}
    t = hfdea.sweep(scenario("fiber-design-map", a.quick), grid=grid, jobs=2)
    # the grid's first key varies slowest: rows are radii, columns prestretches
    shape = (len(RADII_UM), len(PRESTRETCHES))
    strain = t[STRAIN].reshape(shape).T * PERCENT
    pullin = t[PULLIN].reshape(shape).T * KV
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    cs = ax.contourf(RADII_UM, PRESTRETCHES, strain, levels=16, cmap="viridis")
    fig.colorbar(cs, label="axial strain at 2 kV (%)")
    lines = ax.contour(RADII_UM, PRESTRETCHES, pullin, levels=PULLIN_LEVELS_KV, colors="w")
    ax.clabel(lines, fmt="pull-in %g kV", fontsize=7)
    ax.plot(142, 1.2, "r*", ms=12, label="fiber I, 20 % prestretch")
    ax.set_xscale("log")
    ax.set_xlabel("inner radius (um)")
    ax.set_ylabel("prestretch")
    ax.legend(loc="lower right", fontsize=8)
    save(fig, a.out, "design_map.png")
    k = np.nanargmax(t[STRAIN])
    statuses = {s: int((t["status"] == s).sum()) for s in ("ok", "pullin", "breakdown", "failed")}
    print(f"largest axial strain at 2 kV {t[STRAIN][k] * PERCENT:.3f} % at inner radius "
          f"{t['geometry.inner_radius_m'][k] * UM:.0f} um, prestretch "
          f"{t['load.prestretch'][k]:.3g}; points: {statuses}")


if __name__ == "__main__":
    main()
