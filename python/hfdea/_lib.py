"""The C library under the package: finding libhfdea.so and declaring, for
ctypes, every function of include/hfdea/run.h and scenario.h the package calls.

Why ctypes: the library's interface is plain C (opaque handles, ints,
doubles, strings), so ctypes from the standard library binds it with no
compiler, no Python headers and no package beyond Debian's python3 at install
time; the argument types are declared once here, so a wrong call is a Python
TypeError, not a crash.

Where the library is looked for, first found wins:
  1. $HFDEA_LIBRARY (a path to libhfdea.so.0), for a library elsewhere;
  2. libhfdea.so.0 beside this file (the build tree: build/python/hfdea/);
  3. the path `cmake --install` wrote into _installed.py;
  4. the system's search (ld.so: /usr/local/lib, LD_LIBRARY_PATH).
"""
import ctypes
import os

_SONAME = "libhfdea.so.0"


def _candidates():
    env = os.environ.get("HFDEA_LIBRARY")
    if env:
        yield env
    here = os.path.dirname(os.path.abspath(__file__))
    yield os.path.join(here, _SONAME)
    try:
        from . import _installed  # written by cmake --install
        yield _installed.LIBRARY
    except ImportError:
        pass
    yield _SONAME


def _load():
    errors = []
    for path in _candidates():
        if os.sep in path and not os.path.exists(path):
            errors.append(f"{path}: no such file")
            continue
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            errors.append(str(e))
    raise ImportError("hfdea: cannot load the C library libhfdea.so.0 (build it with the "
                      "README's cmake commands, or set HFDEA_LIBRARY): " + "; ".join(errors))


lib = _load()

c_int, c_long, c_double, c_char_p, c_void_p, c_size_t = (
    ctypes.c_int, ctypes.c_long, ctypes.c_double, ctypes.c_char_p, ctypes.c_void_p,
    ctypes.c_size_t)
P = ctypes.POINTER


class Override(ctypes.Structure):
    """hfdea_override: one --set KEY=VALUE (value NULL: --unset KEY)."""
    _fields_ = [("key", c_char_p), ("value", c_char_p)]


PROGRESS_FN = ctypes.CFUNCTYPE(c_int, c_void_p, c_double, c_char_p)


class RunOptions(ctypes.Structure):
    """hfdea_run_options (include/hfdea/study.h), field for field."""
    _fields_ = [("output_directory", c_char_p), ("quiet", c_int), ("progress", c_int),
                ("resume", c_int), ("force", c_int), ("debug", c_int), ("jobs", c_int),
                ("progress_fn", PROGRESS_FN), ("progress_ctx", c_void_p),
                ("cancel", P(c_int))]


def _declare(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


# scenarios and their diagnostics
diagnostics_create = _declare("hfdea_diagnostics_create", c_void_p)
diagnostics_free = _declare("hfdea_diagnostics_free", None, P(c_void_p))
diagnostics_count = _declare("hfdea_diagnostics_count", c_int, c_void_p)
diagnostics_message = _declare("hfdea_diagnostics_message", c_char_p, c_void_p, c_int)
diagnostics_where = _declare("hfdea_diagnostics_where", c_int, c_void_p, c_int, c_char_p,
                             c_size_t, P(c_int), P(c_int), c_char_p, c_size_t)
scenario_load = _declare("hfdea_scenario_load", c_int, c_char_p, P(Override), c_int,
                         P(c_void_p), c_void_p)
scenario_load_string = _declare("hfdea_scenario_load_string", c_int, c_char_p, c_size_t,
                                c_char_p, P(Override), c_int, P(c_void_p), c_void_p)
scenario_free = _declare("hfdea_scenario_free", None, P(c_void_p))
scenario_unused = _declare("hfdea_scenario_unused", c_int, c_char_p, P(Override), c_int,
                           c_void_p, c_void_p)
scenario_yaml = _declare("hfdea_scenario_yaml", c_int, c_void_p, P(c_void_p))
text_free = _declare("hfdea_text_free", None, c_void_p)
# errors and the version
error_message = _declare("hfdea_error_message", c_char_p)
error_clear = _declare("hfdea_error_clear", None)
status_name = _declare("hfdea_status_name", c_char_p, c_int)
status_exit_code = _declare("hfdea_status_exit_code", c_int, c_int)
version = _declare("hfdea_version", c_char_p)
# runs and results
run = _declare("hfdea_run", c_int, c_void_p, P(RunOptions), P(c_void_p), c_void_p)
result_free = _declare("hfdea_result_free", None, P(c_void_p))
result_status = _declare("hfdea_result_status", c_int, c_void_p)
result_message = _declare("hfdea_result_message", c_char_p, c_void_p)
result_table_count = _declare("hfdea_result_table_count", c_int, c_void_p)
result_table_at = _declare("hfdea_result_table_at", c_void_p, c_void_p, c_int)
result_table_name = _declare("hfdea_result_table_name", c_char_p, c_void_p)
result_table_columns = _declare("hfdea_result_table_columns", c_int, c_void_p)
result_table_rows = _declare("hfdea_result_table_rows", c_long, c_void_p)
result_table_column = _declare("hfdea_result_table_column", c_char_p, c_void_p, c_int)
result_table_unit = _declare("hfdea_result_table_unit", c_char_p, c_void_p, c_int)
result_table_data = _declare("hfdea_result_table_data", P(c_double), c_void_p)
result_table_text = _declare("hfdea_result_table_text", c_char_p, c_void_p, c_int, c_long)
result_summary_json = _declare("hfdea_result_summary_json", c_char_p, c_void_p)
result_event_count = _declare("hfdea_result_event_count", c_int, c_void_p)
result_event_type = _declare("hfdea_result_event_type", c_char_p, c_void_p, c_int)
result_event_message = _declare("hfdea_result_event_message", c_char_p, c_void_p, c_int)
result_scenario_yaml = _declare("hfdea_result_scenario_yaml", c_char_p, c_void_p)
result_run_count = _declare("hfdea_result_run_count", c_int, c_void_p)
result_run_name = _declare("hfdea_result_run_name", c_char_p, c_void_p, c_int)
result_run = _declare("hfdea_result_run", c_void_p, c_void_p, c_int)

# status codes (include/hfdea/status.h)
OK, ERR_INPUT, ERR_IO, ERR_MEMORY, ERR_SOLVER, ERR_PHYSICS, ERR_INTERNAL, ERR_UNSUPPORTED, \
    ERR_CANCELLED = 0, -1, -2, -3, -4, -5, -6, -7, -8


def text(b):
    """A C string as str ('' for NULL)."""
    return b.decode("utf-8", "replace") if b else ""
