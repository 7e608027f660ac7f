"""Scenario: a YAML scenario (a file, a YAML string or a dict) and the
`--set` / `--unset` overrides on top of it.

Why overrides rather than an edited tree: the library validates a scenario
file and its overrides together (the same code as `hfdea run --set`), so an
error names the line and column in the file or the override's key, and a
Scenario is only ever what the CLI would load."""
import json
import os

from . import _lib
from ._errors import HfdeaError, ScenarioError

# room for where a diagnostic points (hfdea_diagnostics_where)
_FILE_CHARS, _KEY_CHARS = 4096, 256


def _yaml_scalar(value):
    """A Python value as the YAML text of a --set override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_scalar(v) for v in value) + "]"
    if isinstance(value, dict):  # a flow mapping: a sweep's grid, a point
        return "{" + ", ".join(f"{k}: {_yaml_scalar(v)}" for k, v in value.items()) + "}"
    if isinstance(value, str):
        return value
    raise TypeError(f"hfdea: cannot set a scenario key to {value!r} (expected a string such "
                    f"as '150 um', a number, a bool, a list or a dict)")


def _diagnostics(diag):
    """Every error of a diagnostics list as ScenarioErrors."""
    errors = []
    file = _lib.ctypes.create_string_buffer(_FILE_CHARS)
    key = _lib.ctypes.create_string_buffer(_KEY_CHARS)
    line, column = _lib.c_int(0), _lib.c_int(0)
    for i in range(_lib.diagnostics_count(diag)):
        msg = _lib.text(_lib.diagnostics_message(diag, i))
        _lib.diagnostics_where(diag, i, file, _FILE_CHARS, _lib.ctypes.byref(line),
                               _lib.ctypes.byref(column), key, _KEY_CHARS)
        errors.append(ScenarioError(msg, _lib.text(file.value), line.value, column.value,
                                    _lib.text(key.value), code=_lib.ERR_INPUT))
    return errors


def raise_input_error(diag, rc, message=None):
    """Raise the ScenarioError of a failed load or input check (`message`:
    the error trace's message of the thread that failed, when not this one's)."""
    errors = _diagnostics(diag)
    if message is None:
        message = _lib.text(_lib.error_message())
        _lib.error_clear()
    if not errors:
        raise ScenarioError(message or "bad input", code=rc)
    first = errors[0]
    raise ScenarioError("\n".join(e.message for e in errors), first.file, first.line,
                        first.column, first.key, errors, code=rc)


class Scenario:
    """A scenario and its overrides.

    Scenario.load(path), Scenario.from_yaml(text), Scenario.from_dict(d) make
    one; set(key, value) and unset(key) add `--set` / `--unset` overrides
    (applied in order, after the file); validate() loads it as `hfdea
    validate` does and raises ScenarioError for bad input; resolved is the
    resolved scenario as YAML text (every default filled in)."""

    def __init__(self, path=None, text=None, name=None):
        self._path = os.fspath(path) if path is not None else None
        self._text = text
        self._name = name or (self._path if self._path else "<string>")
        self._overrides = []

    @classmethod
    def load(cls, path):
        """A scenario from the YAML file at `path` (data files it names are
        found relative to its folder, as for the CLI)."""
        return cls(path=path)

    @classmethod
    def from_yaml(cls, text, name="<string>"):
        """A scenario from YAML text; `name` stands for its file in messages
        and its folder is where relative data files are looked for."""
        return cls(text=text, name=name)

    @classmethod
    def from_dict(cls, d, name="<dict>"):
        """A scenario from a dict of the YAML file's structure, e.g.
        {"hfdea": 1, "geometry": {"inner_radius": "142 um", ...}, ...}."""
        return cls(text=json.dumps(d), name=name)  # JSON is YAML flow style

    def set(self, key, value):
        """Override `key` (a dotted path, "geometry.inner_radius") with `value`:
        a string with a unit ("150 um"), a number in SI, a bool, a list, a
        dict (a mapping, e.g. a sweep's grid).
        Returns the scenario, so calls chain."""
        self._overrides.append((key, _yaml_scalar(value)))
        return self

    def unset(self, key):
        """Remove `key` (or a whole section) from the file, as `--unset KEY`."""
        self._overrides.append((key, None))
        return self

    def copy(self):
        """An independent copy (the same file or text, the same overrides)."""
        c = Scenario(self._path, self._text, self._name)
        c._overrides = list(self._overrides)
        return c

    @property
    def overrides(self):
        """The overrides so far, as (key, YAML text or None for unset) pairs."""
        return list(self._overrides)

    def _c_overrides(self):
        """The overrides as a ctypes array, and the bytes it points to."""
        n = len(self._overrides)
        ov = (_lib.Override * max(n, 1))()
        keep = []
        for i, (k, v) in enumerate(self._overrides):
            kb, vb = k.encode(), (v.encode() if v is not None else None)
            keep += [kb, vb]
            ov[i].key, ov[i].value = kb, vb
        return ov, n, keep

    def drop_unused(self):
        """Unset every key the scenario's model and study do not use (what
        `hfdea run --drop-unused` does, e.g. after set("study", "static") on
        a transient scenario).  Returns the keys it unset."""
        if self._path is None:
            raise NotImplementedError("hfdea: drop_unused needs a scenario file "
                                      "(Scenario.load)")
        ov, n, _keep = self._c_overrides()
        unused, diag = _lib.diagnostics_create(), _lib.diagnostics_create()
        try:
            rc = _lib.scenario_unused(self._path.encode(), ov, n, unused, diag)
            if rc != _lib.OK:
                raise_input_error(diag, rc)
            keys = [_lib.text(_lib.diagnostics_message(unused, i)).split(" ", 1)[0]
                    for i in range(_lib.diagnostics_count(unused))]
        finally:
            for d in (unused, diag):
                _lib.diagnostics_free(_lib.ctypes.byref(_lib.c_void_p(d)))
        for k in keys:
            self.unset(k)
        return keys

    def _load(self):
        """The loaded C scenario (a c_void_p the caller frees with
        _lib.scenario_free), or ScenarioError."""
        ov, n, _keep = self._c_overrides()
        diag = _lib.diagnostics_create()
        if not diag:
            raise MemoryError("hfdea: diagnostics")
        out = _lib.c_void_p()
        try:
            if self._path is not None:
                rc = _lib.scenario_load(self._path.encode(), ov, n, _lib.ctypes.byref(out), diag)
            else:
                t = self._text.encode()
                rc = _lib.scenario_load_string(t, len(t), self._name.encode(), ov, n,
                                               _lib.ctypes.byref(out), diag)
            if rc == _lib.ERR_IO:
                msg = _lib.text(_lib.error_message()) or f"cannot read {self._name}"
                _lib.error_clear()
                raise ScenarioError(msg, file=self._name, code=rc)
            if rc != _lib.OK:
                raise_input_error(diag, rc)
            return out
        finally:
            _lib.diagnostics_free(_lib.ctypes.byref(_lib.c_void_p(diag)))

    def validate(self):
        """Load the scenario as `hfdea validate` does (the scenario's own
        checks); raise ScenarioError for bad input.  Returns the scenario."""
        s = self._load()
        _lib.scenario_free(_lib.ctypes.byref(s))
        return self

    @property
    def resolved(self):
        """The resolved scenario as YAML text: every default filled in, the
        keys its model and study do not use left out."""
        s = self._load()
        try:
            p = _lib.c_void_p()
            rc = _lib.scenario_yaml(s, _lib.ctypes.byref(p))
            if rc != _lib.OK:
                raise HfdeaError(_lib.text(_lib.error_message()), rc)
            text = _lib.ctypes.string_at(p.value).decode()
            _lib.text_free(p)
            return text
        finally:
            _lib.scenario_free(_lib.ctypes.byref(s))

    def __repr__(self):
        src = self._path if self._path is not None else self._name
        return f"Scenario({src!r}, {len(self._overrides)} overrides)"
