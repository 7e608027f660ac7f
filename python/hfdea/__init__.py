"""hfdea -- simulations of hollow-fiber dielectric elastomer actuators from
Python: scenarios in, numpy arrays out.

    import hfdea
    s = hfdea.Scenario.load("scenarios/fiber1-staircase.yaml")
    s.set("study", "static").unset("material.viscoelastic")
    r = hfdea.run(s)                     # no files: the results in memory
    r.steady["axial_strain"]             # a numpy array, as in steady.csv
    r.steady.units["voltage_V"]          # "V"

The package is ctypes over the C library libhfdea.so (include/hfdea/run.h):
the same engine, the same numbers as the `hfdea` command.  See README.md,
"Python"."""
from . import _lib
from ._errors import HfdeaError, ScenarioError, SimulationStopped
from ._result import Result, Table
from ._run import run, sweep
from ._scenario import Scenario

__version__ = _lib.text(_lib.version())

__all__ = ["Scenario", "run", "sweep", "Result", "Table", "HfdeaError", "ScenarioError",
           "SimulationStopped", "__version__"]
