"""Calibrate the relative permittivity so that the simulated axial strain at
2 kV matches a measured one (fiber I by default: 4.1 %, the paper's).

A small calibration on top of hfdea.run: the secant method on
f(eps) = strain(2 kV; eps) - measured, each evaluation a static run in
memory, until |f| < 1e-9 (the strain is nearly proportional to eps: a few
steps).  It is an example of driving the library from Python; hfdea's own
calibration study (`study: calibrate`, scenarios/fiber1-calibrate.yaml:
bounded Levenberg-Marquardt, several parameters and data files, confidence
intervals) does this properly, and on the exact long tube (--quick) both
find 7.01923 (hfdea.run("scenarios/fiber1-calibrate.yaml", set={"model":
"analytic", ...}).summary["calibration"]).  Usage:
    PYTHONPATH=build/python /usr/bin/python3 examples/calibrate_permittivity.py
"""
import csv
import os

from common import PERCENT, REPO, arguments, plt, save, scenario

import hfdea

TOLERANCE = 1e-9   # |simulated - measured| strain at the end (fraction)
MAX_STEPS = 30


def extra(p):
    p.add_argument("--fiber", type=int, choices=(1, 2), default=1)
    p.add_argument("--target", type=float, default=None,
                   help="the axial strain to match (fraction; default: the measured one)")
    p.add_argument("--start", type=float, nargs=2, default=(2.8, 4.0),
                   help="two starting permittivities of the secant")


def strain_at_top(base, eps):
    """The axial strain at the top level with relative permittivity eps."""
    r = hfdea.run(base.copy().set("material.relative_permittivity", eps))
    return r.steady["axial_strain"][-1], r.steady["voltage_V"][-1]


def calibrate(base, target, start):
    """The permittivity whose top-level axial strain is target (secant)."""
    (x0, x1) = start
    f0, f1 = strain_at_top(base, x0)[0] - target, strain_at_top(base, x1)[0] - target
    history = [(x0, f0), (x1, f1)]
    for _ in range(MAX_STEPS):
        if abs(f1) < TOLERANCE:
            return x1, history
        x0, x1 = x1, x1 - f1 * (x1 - x0) / (f1 - f0)
        f0, f1 = f1, strain_at_top(base, x1)[0] - target
        history.append((x1, f1))
    raise RuntimeError(f"no convergence in {MAX_STEPS} secant steps: {history}")


def main():
    a = arguments(__doc__, extra)
    base = scenario(f"fiber{a.fiber}-measured", a.quick).unset("compare")
    target = a.target
    if target is None:
        with open(os.path.join(REPO, "scenarios", "data", f"fiber{a.fiber}-measured.csv")) as f:
            target = float(next(csv.DictReader(f))["axial_strain"])
    eps, history = calibrate(base, target, a.start)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot([x for x, _ in history], [(f + target) * PERCENT for _, f in history], "o-")
    ax.axhline(target * PERCENT, color="k", ls="--", label="target")
    ax.set_xlabel("relative permittivity")
    ax.set_ylabel("axial strain at the top level (%)")
    ax.legend()
    save(fig, a.out, "calibrate_permittivity.png")
    print(f"relative_permittivity = {eps:.12g} after {len(history)} runs "
          f"(axial strain {target * PERCENT:.4f} %)")


if __name__ == "__main__":
    main()
