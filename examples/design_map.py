"""A design map: the axial strain of fiber I at 2 kV over the inner radius
and the wall thickness (the exact long tube, milliseconds a point).

For every wall thickness, hfdea.sweep sweeps the inner radius at that
thickness (on two threads); a point beyond the pull-in has no equilibrium at
2 kV and is left blank (the sweep stops there: hfdea.SimulationStopped
carries the points before it).  Usage:
    PYTHONPATH=build/python /usr/bin/python3 examples/design_map.py
"""
import numpy as np

from common import PERCENT, UM, arguments, plt, save, scenario

import hfdea

RADII_UM = np.geomspace(50, 500, 12)
WALLS_UM = np.linspace(40, 150, 12)
VOLTAGE = "2 kV"


def strain_row(base, wall_um):
    """Axial strain at the top level for every inner radius at one wall."""
    s = base.copy().set("geometry.wall_thickness", f"{wall_um:.6g} um")
    grid = {"geometry.inner_radius": [f"{r:.6g} um" for r in RADII_UM]}
    try:
        t = hfdea.sweep(s, grid, hold="geometry.wall_thickness", jobs=2)
    except hfdea.SimulationStopped as e:  # pull-in at some radius
        t = e.result.sweep
    row = np.full(len(RADII_UM), np.nan)
    if t is not None:
        top = t["voltage_V"] == t["voltage_V"].max()
        n = int(top.sum())
        row[:n] = t["axial_strain"][top]
    return row


def main():
    a = arguments(__doc__)
    # the radius and the wall are given, the outer radius follows
    base = scenario("fiber1-measured", quick=True).unset("compare").unset("geometry.outer_radius")
    base.set("protocol.step", VOLTAGE).set("protocol.max", VOLTAGE)
    strain = np.array([strain_row(base, w) for w in WALLS_UM]) * PERCENT
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    cs = ax.contourf(RADII_UM, WALLS_UM, strain, levels=16, cmap="viridis")
    fig.colorbar(cs, label=f"axial strain at {VOLTAGE} (%)")
    ax.plot(142, 93, "w*", ms=12, label="fiber I")
    ax.set_xscale("log")
    ax.set_xlabel("inner radius (um)")
    ax.set_ylabel("wall thickness (um)")
    ax.legend(loc="upper right")
    save(fig, a.out, "design_map.png")
    k = np.unravel_index(np.nanargmax(strain), strain.shape)
    print(f"largest axial strain {strain[k]:.3f} % at inner radius {RADII_UM[k[1]]:.0f} um, "
          f"wall {WALLS_UM[k[0]]:.0f} um; {int(np.isnan(strain).sum())} points beyond pull-in")


if __name__ == "__main__":
    main()
