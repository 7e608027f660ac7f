"""Fixtures of the package's tests: where the hfdea command, the API's test
scenarios and a work folder under the build tree are (ctest passes them in
the environment: python/tests/CMakeLists.txt), and the CSV files of a CLI
run read as Python floats."""
import csv
import math
import os
import subprocess

import numpy as np
import pytest

SOURCE = os.environ.get("HFDEA_SOURCE_DIR",
                        os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
SCENARIOS = os.path.join(SOURCE, "tests", "api", "scenarios")


def scenario(name):
    """The path of tests/api/scenarios/<name>.yaml."""
    return os.path.join(SCENARIOS, name + ".yaml")


@pytest.fixture
def cli():
    """Run the hfdea command: cli("run", path, "-o", dir) -> CompletedProcess."""
    exe = os.environ.get("HFDEA_CLI")
    if not exe:
        pytest.skip("HFDEA_CLI is not set (ctest sets it)")

    def call(*args):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    return call


def read_csv(path):
    """A CSV file of hfdea as ({column: list of cells}, column order); the
    numbers parsed with float(), which reads %.17g back to the same double,
    an empty cell (points.csv: no value) as NaN, as the library reads it."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    cols = {n: [] for n in names}
    for row in rows[1:]:
        for n, cell in zip(names, row):
            cell = cell.strip()  # the 4 KiB padding after a row's last number
            if cell == "":
                cols[n].append(float("nan"))
                continue
            try:
                cols[n].append(float(cell))
            except ValueError:
                cols[n].append(cell)
    return cols, names


def same_doubles(a, b):
    """Every element the same double (NaN equal to NaN)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and all(
        (math.isnan(x) and math.isnan(y)) or (x == y and math.copysign(1, x) == math.copysign(1, y))
        for x, y in zip(a, b))
