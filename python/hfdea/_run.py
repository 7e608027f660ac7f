"""hfdea.run and hfdea.sweep: a scenario's study through the library's
hfdea_run (include/hfdea/run.h), the same engine as `hfdea run`.

Why a worker thread: ctypes releases the GIL during the C call, and the
call runs on a thread of its own while the calling thread waits on it, so
Ctrl-C (KeyboardInterrupt, which Python delivers to the main thread) can set
the run's cancel flag; the library stops at its next check (between output
times, levels, frequencies, sweep points), keeps what it computed, and the
KeyboardInterrupt is raised again with the partial result on its `result`
attribute.  The worker owns nothing Python-side but the flag and the
callback, so runs on several threads of the caller are independent.

jobs > 1 runs a sweep's (calibration's, optimization's) points in forked
worker processes, the library's points engine (src/study/points.h), not in
Python threads: a point is a whole study, and the workers hand back each
point's outcome as bytes, so the tables are those of a serial run to the
last digit; the workers run only the library's C code and never call back
into Python (the progress display is fed by the process that gathers)."""
import ctypes
import os
import threading

from . import _lib, _progress
from ._errors import HfdeaError, SimulationStopped
from ._result import Result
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

    def __init__(self, scenario_ptr, output_dir, force, progress, jobs):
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
            quiet=1, force=1 if force else 0, jobs=max(1, int(jobs)),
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


def run(scenario, set=None, output_dir=None, force=False, progress="auto", jobs=1):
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
    jobs        a sweep's, calibration's or optimization's points in this
                many worker processes (forked, as `hfdea run --jobs N`): the
                same tables to the last digit; 1 (default): one after the
                other here, and result.runs holds each point's own results

    Raises ScenarioError for bad input (nothing is written),
    SimulationStopped when the run stopped on an event (its .result holds
    what was computed), KeyboardInterrupt after Ctrl-C stopped the run
    cleanly (its .result likewise), HfdeaError otherwise."""
    s = _as_scenario(scenario, set)
    ptr = s._load()
    display = _progress.make(progress)
    call = _Call(ptr, output_dir, force, display, jobs)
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


# The forms of a sweep's space (the scenario's sweep: block); one is set.
_SWEEP_FORMS = ("parameter", "values", "grid", "points", "sample")


def sweep(scenario, grid=None, points=None, sample=None, hold=None, study=None,
          report_at=None, set=None, jobs=1, output_dir=None, force=False, progress="auto"):
    """Run a design sweep (the scenario's `study: sweep`, the CLI's points
    engine) over one of three spaces and return its points table: one row
    per point, its swept values, status (ok, pullin, breakdown, failed) and
    design quantities (pull-in voltage, strains, capacitance, field, energy
    density at the top level and at each report_at voltage).

    grid       {key: values}: every combination (the first key slowest),
               e.g. {"geometry.inner_radius": ["50 um", "100 um"],
                     "load.prestretch": [1.1, 1.2]}
    points     [{key: value, ...}, ...]: an explicit list of points
    sample     {"n": 20, "seed": 0, key: {"min": ..., "max": ..., "log": bool}}:
               a Latin hypercube
    hold       another radius or the wall kept fixed while one is swept
               ("geometry.wall_thickness")
    study      each point's study: "static" (default) or "transient"
    report_at  voltages at which every point's quantities are reported
    set        {key: value} overrides on top of the scenario
    jobs       worker processes (1: one after the other here); the same
               table to the last digit either way
    output_dir, force, progress: as for run()

    The whole Result (the levels table `sweep`, summary.json, each point's
    own results with jobs=1) is on the returned table's `result`.  A sweep
    in which no point reached a level raises SimulationStopped."""
    forms = {k: v for k, v in (("grid", grid), ("points", points), ("sample", sample))
             if v is not None}
    if len(forms) != 1:
        raise TypeError("hfdea.sweep: give exactly one of grid=, points=, sample= (found "
                        f"{', '.join(forms) or 'none'})")
    s = _as_scenario(scenario, set).set("study", "sweep")
    for form in _SWEEP_FORMS:  # the file's own space gives way to this one
        s.unset(f"sweep.{form}")
    (form, space), = forms.items()
    s.set(f"sweep.{form}", space)
    if hold is not None:
        s.set("sweep.hold", hold)
    if study is not None:
        s.set("sweep.inner_study", study)
    if report_at is not None:
        s.set("sweep.report_at", list(report_at))
    result = run(s, output_dir=output_dir, force=force, progress=progress, jobs=jobs)
    table = result.points
    table.result = result
    return table
