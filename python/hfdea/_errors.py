"""The exceptions of the package.

A scenario the library refuses raises ScenarioError (the CLI's exit 2), a run
that stopped on a physical event or a solver failure raises SimulationStopped
(exit 3) with the partial result, anything else HfdeaError (exit 4: an
internal error or out of memory)."""


class HfdeaError(Exception):
    """An error of the library: `code` (a negative hfdea_status), `message`."""

    def __init__(self, message, code=None):
        super().__init__(message)
        self.message = message
        self.code = code


class ScenarioError(HfdeaError, ValueError):
    """Bad input: the first error's `message`, `file`, `line`, `column` (1-based;
    0 when the message names none) and `key` (the key path, or a data file's
    column); `errors` lists every error as such a ScenarioError."""

    def __init__(self, message, file="", line=0, column=0, key="", errors=None, code=None):
        super().__init__(message, code)
        self.file, self.line, self.column, self.key = file, line, column, key
        self.errors = errors if errors is not None else [self]


class SimulationStopped(HfdeaError):
    """The run stopped early (exit 3): a pull-in, a dielectric breakdown, a
    collapsing wall or a solver failure.  `event` is the event as a dict
    ({"type": ..., "message": ...}), `result` the Result with everything the
    run produced up to then (the levels reached, the history so far)."""

    def __init__(self, message, event, result, code=None):
        super().__init__(message, code)
        self.event = event
        self.result = result
