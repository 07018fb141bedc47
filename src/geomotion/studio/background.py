"""Long work of a studio page in a worker thread, with progress and a stop request.

A Bokeh document may only be changed on the server's event loop, so a :class:`BackgroundJob`
runs the work in a thread and hands every update back to the loop with
``document.add_next_tick_callback`` (thread-safe). Progress reports are thinned to one per
:data:`PROGRESS_INTERVAL` so that a fast optimizer cannot flood the page (the work's result
follows them). :meth:`BackgroundJob.stop` asks the work to end: the next progress report raises
:class:`JobStopped` inside the worker, which the library's optimizers let through.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

__all__ = ["PROGRESS_INTERVAL", "BackgroundJob", "JobStopped"]

#: shortest time between two progress updates sent to the page, s
PROGRESS_INTERVAL = 0.15


class JobStopped(Exception):
    """Raised in the worker by a progress report after :meth:`BackgroundJob.stop`."""


class BackgroundJob:
    """One piece of long work at a time, run off the page's event loop.

    Parameters
    ----------
    schedule : callable
        ``schedule(fn)`` runs ``fn()`` on the page's event loop (a Bokeh document's
        ``add_next_tick_callback``; tests pass a direct call).
    """

    def __init__(self, schedule: Callable[[Callable[[], None]], Any]) -> None:
        self._schedule = schedule
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._active = False  # from start until the work has returned (done may start another)
        self._last = 0.0

    @property
    def busy(self) -> bool:
        """Whether work is running (false again once it has returned, before ``done`` runs)."""
        return self._active

    def start(
        self,
        work: Callable[[Callable[..., None]], Any],
        done: Callable[[Any, BaseException | None], None],
        progress: Callable[..., None] | None = None,
    ) -> bool:
        """Run ``work(report)`` in a thread; ``done(result, error)`` then runs on the loop.

        Parameters
        ----------
        work : callable
            Receives ``report(*args)``: it forwards ``args`` to ``progress`` on the loop
            (thinned) and raises :class:`JobStopped` once :meth:`stop` was called.
        done : callable
            Receives the work's return value and ``None``, or ``None`` and the exception it
            raised (a :class:`JobStopped` when stopped).
        progress : callable, optional
            Receives the reported arguments on the loop.

        Returns
        -------
        bool
            False (and nothing started) while another job runs.
        """
        if self.busy:
            return False
        self._active = True
        self._stop.clear()
        self._last = 0.0

        def report(*args: Any) -> None:
            if self._stop.is_set():
                raise JobStopped("stopped")
            now = time.monotonic()
            if progress is not None and now - self._last >= PROGRESS_INTERVAL:
                self._last = now
                self._schedule(lambda: progress(*args))

        def run() -> None:
            try:
                result = work(report)
            except BaseException as exc:  # handed to the page, never lost in the thread
                error = exc
                self._active = False
                self._schedule(lambda: done(None, error))
                return
            self._active = False
            self._schedule(lambda: done(result, None))

        self._thread = threading.Thread(target=run, name="geomotion-studio-job", daemon=True)
        self._thread.start()
        return True

    def stop(self) -> None:
        """Ask the running work to end at its next progress report."""
        self._stop.set()

    def join(self, timeout: float | None = None) -> None:
        """Wait for the running work (tests).

        Parameters
        ----------
        timeout : float, optional
            Longest wait, s.
        """
        thread = self._thread
        if thread is not None:
            thread.join(timeout)
