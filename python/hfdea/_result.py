"""Result and Table: a run's results as numpy arrays.

A Result copies everything out of the C result handle when it is made (the
tables into numpy arrays, the summary parsed from its JSON text) and frees
the handle, so a Result is plain Python data: it can be kept, pickled and
used from any thread.  The arrays are exactly the doubles the CSV files
hold (the library keeps them so), so r.steady["axial_strain"] equals the
column of steady.csv of the same run to the last digit."""
import json
from collections.abc import Mapping

import numpy as np

from . import _lib


class Table(Mapping):
    """One table (history, steady, bode, points, ...): a read-only mapping from
    column name to a numpy array (float64, or str for a text column).

    `columns` are the names in file order, `units` maps each to its SI unit
    ("s", "V", "m/s", "C/m^2"; "1" dimensionless, "" text, "mixed" for a
    column of residuals.csv holding several quantities), `rows` is the
    row count, `name` the table's name ("steady")."""

    def __init__(self, name, columns, units, data):
        self.name = name
        self.columns = list(columns)
        self.units = dict(zip(columns, units))
        self._data = data

    def __getitem__(self, column):
        try:
            return self._data[column]
        except KeyError:
            raise KeyError(f"{self.name} has no column {column!r} (it has: "
                           f"{', '.join(self.columns)})") from None

    def __iter__(self):
        return iter(self.columns)

    def __len__(self):
        return len(self.columns)

    @property
    def rows(self):
        """The number of rows."""
        return len(self._data[self.columns[0]]) if self.columns else 0

    def to_pandas(self):
        """The table as a pandas DataFrame (needs pandas)."""
        try:
            import pandas
        except ImportError:
            raise ImportError("hfdea: Table.to_pandas needs pandas (apt-get install "
                              "python3-pandas); the columns are numpy arrays already: "
                              "table[name]") from None
        return pandas.DataFrame({c: self._data[c] for c in self.columns})

    def __repr__(self):
        return f"<hfdea.Table {self.name}: {self.rows} rows x {len(self.columns)} columns>"


def _table(t):
    name = _lib.text(_lib.result_table_name(t))
    nc, nr = _lib.result_table_columns(t), _lib.result_table_rows(t)
    columns = [_lib.text(_lib.result_table_column(t, c)) for c in range(nc)]
    units = [_lib.text(_lib.result_table_unit(t, c)) for c in range(nc)]
    ptr = _lib.result_table_data(t)
    block = (np.ctypeslib.as_array(ptr, shape=(nr, nc)).copy() if nr and ptr
             else np.zeros((nr, nc)))
    data = {}
    for c, col in enumerate(columns):
        if nr and _lib.result_table_text(t, c, 0) is not None:
            data[col] = np.array([_lib.text(_lib.result_table_text(t, c, i)) for i in range(nr)])
        else:
            data[col] = np.ascontiguousarray(block[:, c])
    return Table(name, columns, units, data)


class Result:
    """What a run produced.

    tables   dict of Table by name; history, steady, bode, points, sweep,
             residuals, path are those tables (None when the run made none)
    summary  summary.json as a dict
    events   the event the run stopped on, as a list of {"type", "message"}
             dicts (empty when it ran to the end)
    scenario the resolved scenario it ran, as YAML text
    runs     the runs inside this one, each a Result with its own tables and
             summary: a sweep's points ("sweep-001", ...; run_names), a
             calibration's or optimization's last run in each folder; empty
             otherwise, and for points run in worker processes (jobs > 1)
    status   0, or the negative status it ended with; message says why
    """

    def __init__(self, handle, top=True):
        self.status = _lib.result_status(handle) if top else 0
        self.message = _lib.text(_lib.result_message(handle))
        self.tables = {}
        for i in range(_lib.result_table_count(handle)):
            t = _table(_lib.result_table_at(handle, i))
            self.tables[t.name] = t
        js = _lib.result_summary_json(handle)
        self.summary = json.loads(js.decode()) if js else None
        self.events = [{"type": _lib.text(_lib.result_event_type(handle, i)),
                        "message": _lib.text(_lib.result_event_message(handle, i))}
                       for i in range(_lib.result_event_count(handle))]
        self.scenario = _lib.text(_lib.result_scenario_yaml(handle)) if top else None
        self.runs = [Result(_lib.result_run(handle, i), top=False)
                     for i in range(_lib.result_run_count(handle))]
        self.run_names = [_lib.text(_lib.result_run_name(handle, i))
                          for i in range(_lib.result_run_count(handle))]

    history = property(lambda self: self.tables.get("history"), doc="history.csv's table")
    steady = property(lambda self: self.tables.get("steady"), doc="steady.csv's table")
    bode = property(lambda self: self.tables.get("bode"), doc="bode.csv's table")
    points = property(lambda self: self.tables.get("points"),
                      doc="points.csv's table: a sweep's row per point")
    sweep = property(lambda self: self.tables.get("sweep"), doc="sweep.csv's table")
    residuals = property(lambda self: self.tables.get("residuals"),
                         doc="residuals.csv's table (a calibration)")
    path = property(lambda self: self.tables.get("path"),
                    doc="path.csv's table (an optimization)")

    def to_pandas(self, table):
        """Table `table` ("history", "steady", ...) as a pandas DataFrame."""
        if table not in self.tables:
            raise KeyError(f"the run made no table {table!r} (it made: "
                           f"{', '.join(self.tables) or 'none'})")
        return self.tables[table].to_pandas()

    def __repr__(self):
        tabs = ", ".join(f"{n} {t.rows} rows" for n, t in self.tables.items())
        state = "ok" if self.status == 0 else _lib.text(_lib.status_name(self.status))
        return f"<hfdea.Result {state}: {tabs or 'no tables'}>"
