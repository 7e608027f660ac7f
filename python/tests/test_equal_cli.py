"""The in-memory tables of hfdea.run equal the CLI's files to the last digit.

For a static, a transient, a sweep, a frequency-response, a calibrate and
an optimize run, the hfdea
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
SUFFIX_UNITS = [("_C_m2", "C/m^2"), ("_m_s", "m/s"), ("_V_m", "V/m"), ("_J_m3", "J/m^3"),
                ("_Hz", "Hz"), ("_deg", "deg"), ("_Pa", "Pa"), ("_s", "s"), ("_V", "V"),
                ("_m", "m"), ("_C", "C"), ("_A", "A"), ("_F", "F"), ("_N", "N"), ("_S", "S")]
# the tables whose column names do not carry their units, the units
NAMED_UNITS = {
    "residuals": {"data": "1", "quantity": "", "voltage_V": "V", "measured": "1",
                  "simulated": "1", "deviation": "1", "sigma": "1", "residual": "1"},
    "path": {"evaluations": "1", "axial_strain": "1", "violation": "1",
             "geometry.inner_radius_m": "m"}}
# the unit of a swept key (a name with a dot, its unit after it)
KEY_UNITS = {"geometry.inner_radius_m": "m"}


def unit_of_name(name):
    """points.csv says where along a point's levels a value was taken after
    the unit (capacitance_F_top, max_field_V_m_at_2000V): not part of it."""
    name = name.split("_at_")[0]
    if name.endswith("_top"):
        name = name[:-len("_top")]
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return "1"


def drop_timings(x):
    """A summary without its wall-clock members (keys naming seconds:
    wall_seconds, point_seconds_max)."""
    if isinstance(x, dict):
        return {k: drop_timings(v) for k, v in x.items() if "seconds" not in k}
    if isinstance(x, list):
        return [drop_timings(v) for v in x]
    return x


CASES = [("static", ["steady"]), ("transient", ["history", "steady"]),
         ("sweep", ["points", "sweep"]), ("frequency", ["bode"]),
         ("calibrate", ["residuals"]), ("optimize", ["path"])]


def expected_unit(table, column):
    if table in NAMED_UNITS:
        return NAMED_UNITS[table][column]
    if (table, column) in (("points", "status"), ("bode", "method")):  # text columns
        return ""
    return KEY_UNITS.get(column) or unit_of_name(column)


@pytest.mark.parametrize("name,tables", CASES)
def test_tables_equal_files(name, tables, cli, tmp_path):
    out = tmp_path / "cli"
    # one process, as hfdea.run's default (a sweep's summary names its jobs)
    p = cli("run", scenario(name), "-o", out, "--quiet", "--jobs", "1")
    assert p.returncode == 0, p.stderr
    r = hfdea.run(scenario(name))
    assert sorted(r.tables) == sorted(tables)
    for t in tables:
        cols, names = read_csv(out / f"{t}.csv")
        table = r.tables[t]
        assert table.columns == names
        assert table.rows == len(cols[names[0]]) > 0
        for c in names:
            assert table.units[c] == expected_unit(t, c), f"{t}.{c}"
            if table.units[c] == "":  # bode.csv's method, points.csv's status, ...
                assert list(table[c]) == cols[c]
                continue
            assert same_doubles(table[c], cols[c]), f"{t}.{c} differs from the file"
    summary = json.loads((out / "summary.json").read_text())
    # the file records the directory it was written to (-o); the run in
    # memory, which wrote none, its scenario's own
    assert summary["scenario"]["output"]["directory"] == str(out)
    for s in (summary, r.summary):
        del s["scenario"]["output"]["directory"]
    assert drop_timings(r.summary) == drop_timings(summary)
    assert r.events == [] and r.status == 0


def test_sweep_points_and_jobs(cli, tmp_path):
    """hfdea.sweep over a grid gives the points table of `hfdea run` with the
    same sweep to the last digit, run here or in two worker processes; run
    here, each point's own results are kept."""
    grid = {"geometry.inner_radius": ["100 um", "150 um", "200 um"],
            "load.hanging_mass": ["0.4 g", "0.8 g"]}
    base = hfdea.Scenario.load(scenario("static"))
    same = base.copy().set("study", "sweep").set("sweep.grid", grid)
    same.set("sweep.hold", "geometry.wall_thickness").set("sweep.report_at", ["1 kV"])
    args = []
    for key, value in same.overrides:
        args += ["--set", f"{key}={value}"]
    p = cli("run", scenario("static"), *args, "-o", tmp_path / "cli", "--quiet", "--jobs", "2")
    assert p.returncode == 0, p.stderr
    cols, names = read_csv(tmp_path / "cli" / "points.csv")
    tables = {}
    for jobs in (1, 2):
        t = hfdea.sweep(base, grid=grid, hold="geometry.wall_thickness", report_at=["1 kV"],
                        jobs=jobs)
        assert t.columns == names and t.rows == 6
        for c in names:
            assert (list(t[c]) == cols[c]) if t.units[c] == "" else \
                same_doubles(t[c], cols[c]), f"jobs={jobs}: {c}"
        tables[jobs] = t
    assert list(tables[1]["status"]) == ["ok"] * 6
    r = tables[1].result
    assert len(r.runs) == 6 and r.run_names[0] == "sweep-001" and tables[2].result.runs == []
    assert sum(p.steady.rows for p in r.runs) == r.sweep.rows
    with pytest.raises(TypeError):
        hfdea.sweep(base, grid=grid, points=[{"geometry.inner_radius": "100 um"}])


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
