"""How a command ends: the exit codes, and the one line that each kind of failure prints
(hybrid.cli; --debug shows the traceback instead)."""
from __future__ import annotations

from hybrid.input.limits import InputError

EXIT_CODES = {0: "done", 1: "a run or a computation failed (the message says which; results so far are kept)",
              2: "bad input: a flag, a case or tank file, a database, an output path",
              3: "done, but a run's motion is beyond what linear theory allows (marked implausible)",
              130: "interrupted (Ctrl-C); finished runs are kept, a rerun does only the rest"}


def one_line(e):
    """The message on one line, with the notes a command added to it (where its results are)."""
    text = "; ".join([str(e)] + list(getattr(e, "__notes__", ())))
    return " ".join(text.split()) or type(e).__name__


def failure(e):
    """(exit code, one line) for an exception that ends a command (EXIT_CODES)."""
    from vof2d import TankError

    from .sweep import SchedulerError, SweepError

    if isinstance(e, InputError):
        return 2, one_line(e)
    if isinstance(e, SweepError):
        return 1, one_line(e.summary())
    if isinstance(e, SchedulerError):
        return 1, one_line(e)
    if isinstance(e, TankError):
        return 1, one_line(e)
    if isinstance(e, MemoryError):
        return 1, "out of memory: give fewer cells, fewer tanks or a shorter run"
    if isinstance(e, OSError) and e.filename:
        return 1, f"{e.filename}: {e.strerror or e}"
    return 1, f"{type(e).__name__}: {one_line(e)} (hybrid --debug shows where)"
