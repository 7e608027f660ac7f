"""hfdea.run and hfdea.sweep: a scenario's study through the library's
hfdea_run (include/hfdea/run.h), the same engine as `hfdea run`.

Why a worker thread: ctypes releases the GIL during the C call, and the
call runs on a thread of its own while the calling thread waits on it, so
Ctrl-C (KeyboardInterrupt, which Python delivers to the main thread) can set
the run's cancel flag; the library stops at its next check (between output
times, levels, frequencies, sweep points), keeps what it computed, and the
KeyboardInterrupt is raised again with the partial result on its `result`
attribute.  The worker owns nothing Python-side but the flag and the
callback, so runs on several threads of the caller are independent."""
import ctypes
import os
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _lib, _progress
from ._errors import HfdeaError, SimulationStopped
from ._result import Result, Table
from ._scenario import Scenario, raise_input_error

# How often the waiting thread wakes to let Python deliver Ctrl-C (s).
_POLL_SECONDS = 0.1


def _as_scenario(scenario, overrides):
    s = scenario.copy() if isinstance(scenario, Scenario) else Scenario.load(scenario)
    for key, value in (overrides or {}).items():
        if value is None:
            s.unset(key)
        else:
            s.set(key, value)
    return s


class _Call:
    """One hfdea_run call on a worker thread."""

    def __init__(self, scenario_ptr, output_dir, force, progress):
        self.cancel = ctypes.c_int(0)
        self.display = progress
        self.error = None

        def on_progress(_ctx, fraction, what):
            try:
                if self.display and self.display(fraction, _lib.text(what)):
                    return 1  # a callable that returns true stops the run
            except Exception as e:  # a display that fails stops the run, not Python
                self.error = e
                return 1
            return 0

        self.callback = _lib.PROGRESS_FN(on_progress)  # kept alive for the call
        self.opt = _lib.RunOptions(
            output_directory=os.fspath(output_dir).encode() if output_dir is not None else None,
            quiet=1, force=1 if force else 0,
            progress_fn=self.callback if progress else _lib.PROGRESS_FN(),
            cancel=ctypes.pointer(self.cancel))
        self.scenario = scenario_ptr
        self.handle = ctypes.c_void_p()
        self.diag = _lib.diagnostics_create()
        self.rc = None
        self.message = ""
        self.done = threading.Event()

    def __call__(self):
        try:
            self.rc = _lib.run(self.scenario, ctypes.byref(self.opt), ctypes.byref(self.handle),
                               self.diag)
            self.message = _lib.text(_lib.error_message())  # this thread's trace
            _lib.error_clear()
        finally:
            self.done.set()

    def free(self):
        _lib.diagnostics_free(ctypes.byref(ctypes.c_void_p(self.diag)))
        if self.handle:
            _lib.result_free(ctypes.byref(self.handle))


def _wait(call):
    """Run `call` on a worker thread and wait for it; a KeyboardInterrupt
    meanwhile sets its cancel flag and is returned once the run has stopped.
    (An Event, not Thread.join: an interrupted join can leave the thread
    marked as finished while it still runs.)"""
    worker = threading.Thread(target=call, name="hfdea-run", daemon=True)
    worker.start()
    interrupted = None
    while not call.done.is_set():
        try:
            call.done.wait(_POLL_SECONDS)
        except KeyboardInterrupt as e:
            call.cancel.value = 1  # the library stops at its next check
            interrupted = e
    worker.join()
    return interrupted


def run(scenario, set=None, output_dir=None, force=False, progress="auto"):
    """Run a scenario's study and return its Result.

    scenario    a Scenario, or the path of a YAML scenario file
    set         {key: value} overrides on top (value None: unset the key)
    output_dir  None: no files at all, the results in memory only; a path:
                also write there what `hfdea run -o DIR` writes (tables,
                summary.json, plots, VTK, the manifest)
    force       write into a non-empty directory no hfdea run wrote
    progress    "auto" (default): a bar in a notebook, or on stderr when it is
                a terminal; True: a bar always; None/False: none; a callable:
                called as progress(fraction, what) (a true return stops the run)

    Raises ScenarioError for bad input (nothing is written),
    SimulationStopped when the run stopped on an event (its .result holds
    what was computed), KeyboardInterrupt after Ctrl-C stopped the run
    cleanly (its .result likewise), HfdeaError otherwise."""
    s = _as_scenario(scenario, set)
    ptr = s._load()
    display = _progress.make(progress)
    call = _Call(ptr, output_dir, force, display)
    try:
        interrupted = _wait(call)
        if display and hasattr(display, "close"):
            display.close()
        if call.rc in (_lib.ERR_INPUT, _lib.ERR_UNSUPPORTED, _lib.ERR_IO) and not call.handle:
            raise_input_error(call.diag, call.rc, call.message)
        if not call.handle:
            raise HfdeaError(call.message or "hfdea: the run failed", call.rc)
        result = Result(call.handle)
    finally:
        call.free()
        _lib.scenario_free(ctypes.byref(ptr))
    if interrupted is not None:
        interrupted.result = result
        raise interrupted
    if call.error is not None:
        raise call.error
    if call.rc == _lib.OK:
        return result
    if call.rc in (_lib.ERR_PHYSICS, _lib.ERR_SOLVER, _lib.ERR_CANCELLED):
        event = result.events[0] if result.events else {"type": "", "message": call.message}
        raise SimulationStopped(call.message, event, result, call.rc)
    raise HfdeaError(call.message, call.rc)


def _concatenate(tables):
    first = tables[0]
    data = {c: np.concatenate([t[c] for t in tables]) for c in first.columns}
    return Table(first.name, first.columns, [first.units[c] for c in first.columns], data)


def sweep(scenario, grid, hold=None, study="static", set=None, jobs=1, progress="auto"):
    """Sweep one numeric key and return the sweep table (a Table: the swept
    value, then the steady columns of every level of every point).

    grid    {key: values}: one key (a dotted path) and its values (strings
            with units or SI numbers)
    hold    a key kept fixed while the radius is swept (e.g.
            "geometry.wall_thickness"), or None
    study   the study of each point: "static" or "transient"
    jobs    run the points on this many threads (the values split into
            contiguous groups, each its own sweep; the table is the same as
            with jobs=1, row for row)

    A point that stops (pull-in) ends the sweep there, as in the CLI:
    SimulationStopped is raised, its .result.sweep holding the rows of the
    points before it (with any jobs).

    This is the scenario's `study: sweep` (the CLI's engine): a grid of
    several keys waits for the sweep spaces of another issue."""
    if len(grid) != 1:
        raise NotImplementedError("hfdea.sweep: one key at a time (found "
                                  f"{len(grid)}: {', '.join(grid)}); grids of several keys "
                                  "come with the multi-parameter sweeps")
    (key, values), = grid.items()
    values = list(values)
    jobs = max(1, min(int(jobs), len(values)))
    bounds = np.linspace(0, len(values), jobs + 1).round().astype(int)
    groups = [values[a:b] for a, b in zip(bounds[:-1], bounds[1:])]

    def one(vals):
        s = _as_scenario(scenario, set).set("study", "sweep")
        s.set("sweep.parameter", key).set("sweep.values", vals).set("sweep.inner_study", study)
        if hold:
            s.set("sweep.hold", hold)
        return run(s, progress=progress if jobs == 1 else None)

    if jobs == 1:
        return one(values).sweep

    def guarded(vals):
        try:
            return one(vals), None
        except SimulationStopped as e:
            return e.result, e
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        outcomes = list(pool.map(guarded, groups))
    # as the serial sweep: every point up to the first that stopped
    done, points = [], []
    for result, stopped in outcomes:
        if result.sweep is not None:
            done.append(result.sweep)
        points += result.points
        if stopped is not None:
            if done:
                stopped.result.tables["sweep"] = _concatenate(done)
            stopped.result.points = points
            raise stopped
    return _concatenate(done)
