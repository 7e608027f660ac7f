"""The paper's Fig. 8: the strains at 2 kV against the inner radius, at
constant wall thickness and 20 % prestretch.

scenarios/fiber-inner-diameter.yaml is a sweep (study: sweep): hfdea.run
returns its sweep table, one row per level of every inner radius; the rows
of the top level are the figure.  Usage:
    PYTHONPATH=build/python /usr/bin/python3 examples/fig8_inner_radius.py
"""
import numpy as np

from common import PERCENT, UM, arguments, plt, save, scenario

import hfdea

STRAINS = [("axial_strain", "axial"), ("inner_radial_strain", "inner radial"),
           ("outer_radial_strain", "outer radial"), ("thickness_strain", "thickness")]


def main():
    a = arguments(__doc__)
    r = hfdea.run(scenario("fiber-inner-diameter", a.quick))
    t = r.sweep
    top = t["voltage_V"] == t["voltage_V"].max()
    radius = t["geometry.inner_radius_m"][top] * UM
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for col, label in STRAINS:
        ax.plot(radius, t[col][top] * PERCENT, marker="o", label=label)
    ax.set_xscale("log")
    ax.set_xlabel("inner radius (um)")
    ax.set_ylabel(f"strain at {t['voltage_V'].max() / 1e3:g} kV (%)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    save(fig, a.out, "fig8_inner_radius.png")
    for rad, e in zip(radius, t["axial_strain"][top]):
        print(f"inner radius {rad:7.1f} um: axial strain {e * PERCENT:.4f} %")
    assert np.all(np.isfinite(t["axial_strain"][top]))


if __name__ == "__main__":
    main()
