"""The progress display of hfdea.run: one line updated in place, in a
Jupyter notebook through IPython's display (no widget package needed),
elsewhere on stderr when it is a terminal.  The library calls it at most
every 0.2 s of wall time (include/hfdea/study.h: hfdea_progress_fn)."""
import sys

BAR_WIDTH = 30


def _in_notebook():
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and shell.__class__.__name__ == "ZMQInteractiveShell"


def _line(fraction, what):
    filled = int(BAR_WIDTH * min(max(fraction, 0.0), 1.0))
    return f"[{'#' * filled}{'.' * (BAR_WIDTH - filled)}] {100 * fraction:3.0f} %  {what}"


class TextProgress:
    """A bar on a stream, rewritten with '\\r'."""

    def __init__(self, stream=None):
        self.stream = stream or sys.stderr
        self.shown = 0

    def __call__(self, fraction, what):
        text = _line(fraction, what)
        self.stream.write("\r" + text + " " * max(0, self.shown - len(text)))
        self.stream.flush()
        self.shown = max(self.shown, len(text))

    def close(self):
        if self.shown:
            self.stream.write("\r" + " " * self.shown + "\r")
            self.stream.flush()


class NotebookProgress:
    """A line of a notebook cell's output, updated in place."""

    def __init__(self):
        from IPython.display import display
        self.handle = display("", display_id=True)

    def __call__(self, fraction, what):
        self.handle.update(_line(fraction, what))

    def close(self):
        self.handle.update("")


def make(progress):
    """The display for run(progress=...): None/False none, True or "auto" the
    notebook's or a terminal's (auto: none when neither), a callable is
    called as progress(fraction, what)."""
    if progress is None or progress is False:
        return None
    if callable(progress):
        return progress
    if _in_notebook():
        return NotebookProgress()
    if progress is True or (progress == "auto" and sys.stderr.isatty()):
        return TextProgress()
    return None
