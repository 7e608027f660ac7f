"""How hfdea.run behaves beyond the numbers: bad input, a run that stops, a
run interrupted with Ctrl-C, runs on two threads, memory over many runs."""
import _thread
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import hfdea
from conftest import read_csv, same_doubles, scenario

# Ctrl-C comes this long after the long transient starts (s of wall time) ...
INTERRUPT_AFTER = 0.5
# ... and the run must be stopped and its result back within (s).
STOP_WITHIN = 1.0
# Resident memory may grow by at most this much from run 100 to run 1000 of
# a cheap analytic run (kB): a leaked result (its steady table and summary,
# ~10 kB) would add ~9 MB, a leaked scenario (~30 kB) ~27 MB.
RSS_GROWTH_KB = 1024


def test_bad_key_names_its_line(tmp_path):
    text = open(scenario("static")).read().replace(
        "load: {hanging_mass: 0.6 g}", "load: {hanging_mass: 0.6 g}\nloads: {mass: 1 g}")
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    line = text.splitlines().index("loads: {mass: 1 g}") + 1
    with pytest.raises(hfdea.ScenarioError) as e:
        hfdea.run(path)
    err = e.value
    assert (err.file, err.line, err.column, err.key) == (str(path), line, 1, "loads")
    assert f"{path}:{line}:1: loads:" in err.message
    assert isinstance(err, ValueError)  # a bad value, as Python sees it
    with pytest.raises(hfdea.ScenarioError) as e:
        hfdea.Scenario.load(scenario("static")).set("geometry.inner_radius", "142 uu").validate()
    assert e.value.key == "geometry.inner_radius" and e.value.file == "" and "um" in e.value.message


def test_output_dir_refused_writes_nothing(tmp_path):
    (tmp_path / "theirs.txt").write_text("a user's file")
    with pytest.raises(hfdea.ScenarioError) as e:
        hfdea.run(scenario("static"), output_dir=tmp_path)
    assert "not empty" in e.value.message and os.listdir(tmp_path) == ["theirs.txt"]


def test_pull_in_keeps_the_levels_reached():
    with pytest.raises(hfdea.SimulationStopped) as e:
        hfdea.run(scenario("pullin"))
    stopped = e.value
    assert stopped.event["type"] == "electromechanical_instability"
    assert "pull-in" in stopped.message and stopped.code == -5
    r = stopped.result
    # 0 .. 5 kV converge; 6 kV lies beyond the long tube's 5211 V peak
    assert list(r.steady["voltage_V"]) == [0.0, 1000.0, 2000.0, 3000.0, 4000.0, 5000.0]
    assert np.all(np.diff(r.steady["axial_strain"]) > 0)
    assert r.summary["exit_status"] == 3 and r.summary["levels"]["converged"] == 6
    assert r.summary["events"][0]["type"] == stopped.event["type"]


def test_rate_dependent_pull_in_is_the_event():
    """A transient that collapses raises SimulationStopped carrying the
    electromechanical_instability event (its voltage, the stability test)
    and the history up to it."""
    with pytest.raises(hfdea.SimulationStopped) as e:
        hfdea.run(scenario("dynamic-pullin"))
    stopped = e.value
    assert stopped.event["type"] == "electromechanical_instability"
    assert "rate-dependent pull-in at t = " in stopped.event["message"]
    r = stopped.result
    assert r.events == [stopped.event] and r.status == stopped.code == -5
    ev = r.summary["events"][0]
    # the stability test says the wall lost stability: det K_V flipped, or
    # K_V singular against its start (an inertial wall caught in its
    # collapse stops within ~1e-4 of the fold, on either side of it:
    # docs/viscoelasticity.md, section 5a)
    test = ev["stability_test"]
    assert ev["kind"] == "rate-dependent pull-in"
    assert test["determinant_flipped"] or test["sigma_min_ratio"] < 1e-2
    # past the instantaneous fold (596 V); the history keeps the rows of the
    # collapse after it, and the summary says from when they are past it
    assert ev["voltage_V"] > 596 and r.history.rows > 1
    past = r.summary["rows"]["history_past_instability_from_s"]
    if past is None:  # it stopped at the fold: the history ends there
        assert r.history["time_s"][-1] <= ev["time_s"]
    else:  # it ran on: the event is the first row past the fold
        assert past == ev["time_s"] and ev["last_stable_time_s"] < ev["time_s"]
        assert ev["time_s"] in list(r.history["time_s"]) and r.history["time_s"][-1] > past


def test_ctrl_c_stops_a_long_run_cleanly(tmp_path):
    out = tmp_path / "run"
    timer = threading.Timer(INTERRUPT_AFTER, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt) as e:
        hfdea.run(scenario("long-transient"), output_dir=out)
    stopped = time.monotonic()
    timer.join()
    assert stopped - start < INTERRUPT_AFTER + STOP_WITHIN
    r = e.value.result
    assert r.events[0]["type"] == "cancelled" and r.summary["exit_status"] == 3
    t = r.history["time_s"]
    assert 0 < t[-1] < 80.0 and r.history.rows > 1
    # nothing half-written: every file the manifest lists is whole, no temporaries
    manifest = (out / ".hfdea-manifest").read_text().splitlines()
    assert any(line.startswith("finished ") and line.endswith(" exit 3") for line in manifest)
    listed = {line.split(" ", 1)[1] for line in manifest if line.startswith("file ")}
    on_disk = {os.path.relpath(os.path.join(d, f), out) for d, _, fs in os.walk(out)
               for f in fs} - {".hfdea-manifest"}
    assert on_disk == listed and not any(f.endswith(".tmp") for f in on_disk)
    for name in ("history", "steady"):
        cols, names = read_csv(out / f"{name}.csv")
        assert all(same_doubles(r.tables[name][c], cols[c]) for c in names)


def test_cli_ctrl_c_ends_the_run_as_an_event(tmp_path):
    """`hfdea run` stops at the first SIGINT and writes its summary (exit 3)."""
    exe = os.environ.get("HFDEA_CLI")
    if not exe:
        pytest.skip("HFDEA_CLI is not set (ctest sets it)")
    out = tmp_path / "cli"
    p = subprocess.Popen([exe, "run", scenario("long-transient"), "-o", str(out), "--quiet"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    history = out / "history.csv"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and not (history.exists() and history.stat().st_size > 4096):
        time.sleep(0.01)
    p.send_signal(signal.SIGINT)
    sent = time.monotonic()
    _, err = p.communicate(timeout=30)
    assert time.monotonic() - sent < STOP_WITHIN
    assert p.returncode == 3 and "cancelled by the caller at t = " in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["events"][0]["type"] == "cancelled" and summary["exit_status"] == 3
    assert (out / ".hfdea-manifest").read_text().rstrip().endswith(" exit 3") or \
        " exit 3\n" in (out / ".hfdea-manifest").read_text()
    cols, _ = read_csv(history)
    assert summary["rows"]["history"] == len(cols["time_s"])


def test_two_threads_give_the_serial_tables():
    names = ["transient", "frequency"]
    serial = [hfdea.run(scenario(n)) for n in names]
    results = [None, None]

    def work(i):
        results[i] = hfdea.run(scenario(names[i]))
    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for a, b in zip(serial, results):
        assert sorted(a.tables) == sorted(b.tables)
        for t in a.tables:
            for c in a.tables[t].columns:
                if a.tables[t].units[c] != "":
                    assert same_doubles(a.tables[t][c], b.tables[t][c]), f"{t}.{c}"


def rss_kb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


def test_no_leak_over_1000_runs():
    s = hfdea.Scenario.load(scenario("static"))
    for _ in range(100):
        hfdea.run(s)
    after_100 = rss_kb()
    for _ in range(900):
        hfdea.run(s)
    growth = rss_kb() - after_100
    assert growth <= RSS_GROWTH_KB, f"RSS grew {growth} kB from run 100 to run 1000"


def test_scenario_sources_and_results():
    text = open(scenario("static")).read()
    a = hfdea.run(hfdea.Scenario.from_yaml(text, name=scenario("static")))
    d = {"hfdea": 1, "name": "api-static",
         "geometry": {"inner_radius": "142 um", "outer_radius": "235 um", "length": "20 mm"},
         "material": {"hyperelastic": {"model": "mooney-rivlin", "C10": "64.5 kPa",
                                       "C01": "17.3 kPa"}, "relative_permittivity": 2.8},
         "load": {"hanging_mass": "0.6 g"},
         "protocol": {"type": "staircase", "step": "500 V", "max": "2 kV"},
         "study": "static", "model": "analytic", "output": {"plots": False}}
    b = hfdea.run(hfdea.Scenario.from_dict(d))
    assert all(same_doubles(a.steady[c], b.steady[c]) for c in a.steady.columns)
    # set() with numbers in SI and strings with units: the same scenario
    c = hfdea.run(scenario("static"), set={"geometry.inner_radius": 1.5e-4})
    s = hfdea.Scenario.load(scenario("static")).set("geometry.inner_radius", "150 um")
    assert same_doubles(c.steady["axial_strain"], hfdea.run(s).steady["axial_strain"])
    assert "inner_radius: 0.00015" in s.resolved
    assert "name: \"api-static\"" in a.scenario
    assert a.steady.units["inner_charge_density_C_m2"] == "C/m^2"
    with pytest.raises(KeyError):
        a.steady["no_such_column"]


def test_to_pandas_needs_pandas():
    r = hfdea.run(scenario("static"))
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            r.to_pandas("steady")
    else:
        df = r.to_pandas("steady")
        assert list(df.columns) == r.steady.columns


@pytest.mark.parametrize("model", ["axisymmetric", "long-fiber"])
def test_transient_reactions_carry_the_branches(model):
    """The main job's clamp carries the weight and the wall: late in each
    dwell (the ringing gone, the weight creeping) the clamp force is
    (m + wall) g less the drag on the weight, in both FEM models.  Without
    the Maxwell branches' overstress in the reactions it read 1.2e-3 low at
    2 kV (4e-4 at 1 kV)."""
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "..", "..", "scenarios", "fiber1-staircase.yaml")
    sc = hfdea.Scenario.load(path).set("protocol.max", "1 kV").set("output.plots", "false")
    if model == "long-fiber":
        sc = sc.set("model", "long-fiber").unset("mesh.axial_elements").unset("ends") \
            .unset("output.fields")
    r = hfdea.run(sc)
    s = r.summary["scenario"]
    g = s["load"]["gravity"]
    geo, mat = s["geometry"], s["material"]
    wall = mat["density"] * np.pi * (geo["outer_radius"] ** 2 - geo["inner_radius"] ** 2) \
        * geo["length"]
    weight = (s["load"]["hanging_mass"] + wall) * g
    t = np.asarray(r.history["time_s"])
    late = (t % s["protocol"]["dwell"]) > 0.8 * s["protocol"]["dwell"]
    drag = s["load"]["mass_damping"] * np.asarray(r.history["mass_velocity_m_s"])
    clamp = np.asarray(r.history["clamp_force_N"])
    err = np.max(np.abs(clamp[late] - (weight - drag[late]))) / weight
    assert late.sum() > 100 and err < 1e-6, err
