"""What compiled solvers (IPOPT, CasADi, SUNDIALS) print, kept off the user's terminal.

Native code writes straight to file descriptors 1 and 2, past Python's ``sys.stdout``; warnings
printed there would reach the terminal ahead of geomotion's own one-line error. Wrap a solver
call in :func:`captured_native_output`: the text is collected and, when the solver log is
requested (``geomotion --verbose …`` or ``GEOMOTION_SOLVER_LOG=1``), passed on to stderr after
the call.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
from collections.abc import Iterator

__all__ = ["SOLVER_LOG_VARIABLE", "captured_native_output", "solver_log_requested"]

#: environment variable that shows the solvers' own output on stderr
SOLVER_LOG_VARIABLE = "GEOMOTION_SOLVER_LOG"


def solver_log_requested() -> bool:
    """Whether the user asked to see the solvers' own output.

    Returns
    -------
    bool
        True when ``GEOMOTION_SOLVER_LOG`` is set to anything but ``""`` or ``"0"``.
    """
    return os.environ.get(SOLVER_LOG_VARIABLE, "") not in ("", "0")


@contextlib.contextmanager
def captured_native_output() -> Iterator[list[str]]:
    """Redirect file descriptors 1 and 2 to a temporary file for the duration of the block.

    Yields
    ------
    list of str
        Empty during the block; afterwards it holds the captured text (one item). With
        :func:`solver_log_requested` the text is also written to stderr.
    """
    captured: list[str] = []
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    try:
        saved = [os.dup(1), os.dup(2)]
    except OSError:  # no real descriptors (an embedded interpreter): nothing to capture
        yield captured
        return
    with tempfile.TemporaryFile(mode="w+b") as sink:
        os.dup2(sink.fileno(), 1)
        os.dup2(sink.fileno(), 2)
        try:
            yield captured
        finally:
            for stream in (sys.stdout, sys.stderr):
                with contextlib.suppress(Exception):
                    stream.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            sink.seek(0)
            text = sink.read().decode("utf-8", errors="replace")
            captured.append(text)
            if text and solver_log_requested():
                sys.stderr.write(text)
