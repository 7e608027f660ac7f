"""The paper's Fig. 4 and 5: the strains of fiber I and fiber II against the
voltage, with the measured axial strain at 2 kV.

Static equilibria at every level of scenarios/fiber1-measured.yaml and
fiber2-measured.yaml (the paper's Tables 1 and 2), run in memory with
hfdea.run; the measured points are those of scenarios/data/.  Usage:
    PYTHONPATH=build/python /usr/bin/python3 examples/fig45_strain_voltage.py
"""
import csv
import os

from common import KV, PERCENT, REPO, arguments, plt, save, scenario

import hfdea

STRAINS = [("axial_strain", "axial"), ("inner_radial_strain", "inner radial"),
           ("outer_radial_strain", "outer radial"), ("thickness_strain", "thickness")]


def measured(fiber):
    """The measured (V, axial strain) points of fiber `fiber`."""
    with open(os.path.join(REPO, "scenarios", "data", f"fiber{fiber}-measured.csv")) as f:
        return [(float(r["voltage_V"]), float(r["axial_strain"])) for r in csv.DictReader(f)]


def main():
    a = arguments(__doc__)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, fiber in zip(axes, (1, 2)):
        r = hfdea.run(scenario(f"fiber{fiber}-measured", a.quick))
        st = r.steady
        v = st["voltage_V"] * KV
        for col, label in STRAINS:
            ax.plot(v, st[col] * PERCENT, marker="o", ms=3, label=label)
        for mv, me in measured(fiber):
            ax.plot(mv * KV, me * PERCENT, "k*", ms=10, label="measured (axial)")
        ax.set_title(f"fiber {'I' * fiber} ({r.summary['model']} model)")
        ax.set_xlabel("voltage (kV)")
        ax.grid(alpha=0.3)
        print(f"fiber {'I' * fiber}: axial strain at {st['voltage_V'][-1]:g} V = "
              f"{st['axial_strain'][-1] * PERCENT:.4f} %")
    axes[0].set_ylabel("strain (%)")
    axes[1].legend(loc="upper left", fontsize=8)
    save(fig, a.out, "fig45_strain_voltage.png")


if __name__ == "__main__":
    main()
