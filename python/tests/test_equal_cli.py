"""The in-memory tables of hfdea.run equal the CLI's files to the last digit.

For a static, a transient, a sweep and a frequency-response run, the hfdea
command writes its CSV files; the same scenario through hfdea.run (no
output directory) must give, column for column, the very doubles the files
hold (parsed from their text with float(), which reads %.17g back exactly),
the same text cells, the units the column names end with, and the same
summary but for its wall-clock seconds."""
import json

import pytest

import hfdea
from conftest import read_csv, same_doubles, scenario

# the unit a column's name ends with (the CSV contract), longest first
SUFFIX_UNITS = [("_C_m2", "C/m^2"), ("_m_s", "m/s"), ("_V_m", "V/m"), ("_Hz", "Hz"),
                ("_deg", "deg"), ("_Pa", "Pa"), ("_s", "s"), ("_V", "V"), ("_m", "m"),
                ("_C", "C"), ("_A", "A"), ("_F", "F"), ("_N", "N"), ("_S", "S")]


def unit_of_name(name):
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return "1"


def drop_timings(x):
    """A summary without its wall-clock members (keys ending in seconds)."""
    if isinstance(x, dict):
        return {k: drop_timings(v) for k, v in x.items() if not k.endswith("seconds")}
    if isinstance(x, list):
        return [drop_timings(v) for v in x]
    return x


CASES = [("static", ["steady"]), ("transient", ["history", "steady"]), ("sweep", ["sweep"]),
         ("frequency", ["bode"])]


@pytest.mark.parametrize("name,tables", CASES)
def test_tables_equal_files(name, tables, cli, tmp_path):
    out = tmp_path / "cli"
    p = cli("run", scenario(name), "-o", out, "--quiet")
    assert p.returncode == 0, p.stderr
    r = hfdea.run(scenario(name))
    assert sorted(r.tables) == sorted(tables)
    for t in tables:
        cols, names = read_csv(out / f"{t}.csv")
        table = r.tables[t]
        assert table.columns == names
        assert table.rows == len(cols[names[0]]) > 0
        for c in names:
            if table.units[c] == "":  # bode.csv's method
                assert list(table[c]) == cols[c]
                continue
            assert same_doubles(table[c], cols[c]), f"{t}.{c} differs from the file"
            want = "m" if (name, c) == ("sweep", "geometry.inner_radius") else unit_of_name(c)
            assert table.units[c] == want, f"{t}.{c}"
    summary = out / "summary.json"
    if summary.exists():
        assert drop_timings(r.summary) == drop_timings(json.loads(summary.read_text()))
    else:
        assert r.summary is None  # a sweep has none of its own
    assert r.events == [] and r.status == 0


def test_sweep_points_and_jobs(cli, tmp_path):
    """hfdea.sweep gives the table of the scenario's `study: sweep`, on one
    thread or split over two."""
    r = hfdea.run(scenario("sweep"))
    assert len(r.points) == 3 and r.point_names == ["sweep-001", "sweep-002", "sweep-003"]
    assert sum(p.steady.rows for p in r.points) == r.sweep.rows
    grid = {"geometry.inner_radius": ["100 um", "150 um", "200 um"]}
    base = hfdea.Scenario.load(scenario("static")).set("protocol.step", "1 kV")
    for jobs in (1, 2):
        t = hfdea.sweep(base, grid, hold="geometry.wall_thickness", jobs=jobs)
        assert t.columns == r.sweep.columns
        for c in t.columns:
            assert same_doubles(t[c], r.sweep[c]), f"jobs={jobs}: {c}"


def test_output_dir_writes_the_cli_files(cli, tmp_path):
    """With output_dir the run writes what `hfdea run -o` writes, and keeps
    the same numbers."""
    r = hfdea.run(scenario("transient"), output_dir=tmp_path / "py")
    p = cli("run", scenario("transient"), "-o", tmp_path / "cli", "--quiet")
    assert p.returncode == 0
    for t in ("history", "steady"):
        assert (tmp_path / "py" / f"{t}.csv").read_bytes() == \
            (tmp_path / "cli" / f"{t}.csv").read_bytes()
        cols, names = read_csv(tmp_path / "py" / f"{t}.csv")
        assert all(same_doubles(r.tables[t][c], cols[c]) for c in names)
    assert json.loads((tmp_path / "py" / "summary.json").read_text()) == r.summary
