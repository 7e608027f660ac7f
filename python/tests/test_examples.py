"""The examples of examples/ run (headless, --quick: the exact long tube) and
draw their figures under the build tree; the calibration recovers a
permittivity from the strain it gives, the Fig. 8 example the sweep's own
numbers."""
import os
import re
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")  # optional: python3-matplotlib

import hfdea
from conftest import SOURCE

EXAMPLES = os.path.join(SOURCE, "examples")
# the secant stops at |strain - target| < 1e-9, near 1e-7 relative in eps
CALIBRATION_REL_TOL = 1e-6


def run_example(name, out, *args):
    package = os.path.dirname(os.path.dirname(os.path.abspath(hfdea.__file__)))
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1", PYTHONPATH=package)
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), "--quick", "--out",
                        str(out), *map(str, args)], capture_output=True, text=True, env=env,
                       cwd=str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


@pytest.mark.parametrize("name,figure", [
    ("fig45_strain_voltage.py", "fig45_strain_voltage.png"),
    ("fig8_inner_radius.py", "fig8_inner_radius.png"),
    ("design_map.py", "design_map.png"),
    ("calibrate_permittivity.py", "calibrate_permittivity.png")])
def test_example_draws_its_figure(name, figure, tmp_path):
    run_example(name, tmp_path)
    png = tmp_path / figure
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_calibration_recovers_the_permittivity(tmp_path):
    eps = 3.7
    s = hfdea.Scenario.load(os.path.join(SOURCE, "scenarios", "fiber1-measured.yaml"))
    s.set("model", "analytic").drop_unused()
    target = hfdea.run(s.unset("compare").set("material.relative_permittivity", eps)) \
        .steady["axial_strain"][-1]
    out = run_example("calibrate_permittivity.py", tmp_path, "--target", repr(target))
    found = float(re.search(r"relative_permittivity = (\S+)", out).group(1))
    assert abs(found - eps) <= CALIBRATION_REL_TOL * eps


def test_fig8_prints_the_sweep(tmp_path):
    out = run_example("fig8_inner_radius.py", tmp_path)
    s = hfdea.Scenario.load(os.path.join(SOURCE, "scenarios", "fiber-inner-diameter.yaml"))
    s.set("model", "analytic").drop_unused()
    t = hfdea.run(s).sweep
    top = t["voltage_V"] == t["voltage_V"].max()
    printed = [float(x) for x in re.findall(r"axial strain (\S+) %", out)]
    assert printed == [round(100 * e, 4) for e in t["axial_strain"][top]]
