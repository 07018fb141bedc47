"""Report studies run in a worker process from the report's start, beside the others.

A study marked :attr:`~geomotion.studies.section.Study.alongside` is long and mostly keeps one
core busy with work that is not Python: the URDF arms' section compiles its node Hessians with
gcc (some 80 s from cold caches) and solves the Drake peer. The report starts such studies in
one worker process before anything else and runs the other studies meanwhile, so the second
core is used; a finished section (its figures pickle) takes its chapter's place in the report.

The worker ignores Ctrl-C (:func:`~geomotion.sweep_executors.init_local_worker`): on an
interrupt a study it has finished is kept and one it has not is stopped. Stopping raises
``SystemExit`` in the study (its SIGTERM handler), so that what it runs cleans up as on any
error: a compiler it waits for is killed and its temporary folder removed, rather than left
compiling after the report has gone. Where no worker can be started, or the worker dies, the
study runs in the main process instead, when collected.
"""

from __future__ import annotations

import contextlib
import os
import signal
import time
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from geomotion.studies.section import Section, Study

__all__ = ["AlongsideStudies", "run_study"]


def _stop_here(signum: int, frame: object) -> None:
    raise SystemExit(128 + signum)


def _init_worker(parent: int) -> None:
    """Set up a local worker that SIGTERM stops by ``SystemExit``, unwinding its study.

    Parameters
    ----------
    parent : int
        The report process's id (:func:`~geomotion.sweep_executors.init_local_worker`).
    """
    from geomotion.sweep_executors import init_local_worker

    init_local_worker(parent)
    signal.signal(signal.SIGTERM, _stop_here)


def run_study(study: Study, quick: bool) -> tuple[Section, float]:
    """Run ``study``; its section and how long it took.

    Parameters
    ----------
    study : Study
    quick : bool
        Lower resolutions.

    Returns
    -------
    (Section, float)
        The section and the wall time of the run [s].
    """
    start = time.perf_counter()
    section = study.run(quick=quick)
    return section, time.perf_counter() - start


class AlongsideStudies:
    """The report's ``alongside`` studies, started in one worker process at construction.

    Parameters
    ----------
    studies : list of Study
        The studies to run beside the main process, in the order they are started.
    quick : bool
        Lower resolutions.
    background : bool
        Use a worker process (else each study runs when it is collected).
    """

    def __init__(self, studies: list[Study], quick: bool, background: bool = True) -> None:
        self.quick = quick
        self._pool: ProcessPoolExecutor | None = None
        futures: list[Future[tuple[Section, float]] | None] = [None] * len(studies)
        if background and studies:
            try:
                self._pool = ProcessPoolExecutor(
                    max_workers=1, initializer=_init_worker, initargs=(os.getpid(),)
                )
                futures = [self._pool.submit(run_study, study, quick) for study in studies]
            except (OSError, ValueError, BrokenProcessPool):
                self.close()  # (each study then runs here when collected)
        self._waiting = list(zip(studies, futures, strict=True))

    @property
    def pending(self) -> int:
        """How many studies are not collected yet."""
        return len(self._waiting)

    def collect(self, wait: bool = False) -> list[tuple[Study, Section, float]]:
        """The studies finished since the last call, with their sections and times.

        Parameters
        ----------
        wait : bool
            Wait for (or run here) every study not collected yet.

        Returns
        -------
        list of (Study, Section, float)
        """
        finished, waiting = [], []
        for study, future in self._waiting:
            if not (wait or (future is not None and future.done())):
                waiting.append((study, future))
                continue
            result = None
            if future is not None:
                with contextlib.suppress(BrokenProcessPool):  # the worker died: run it here
                    result = future.result()
            if result is None:
                result = run_study(study, self.quick)
            finished.append((study, *result))
        self._waiting = waiting
        return finished

    def close(self) -> None:
        """Stop the worker; a study it has not finished is abandoned."""
        if self._pool is None:
            return
        from geomotion.sweep_executors import _stop_pool

        with contextlib.suppress(Exception):
            _stop_pool(self._pool)
        self._pool = None

    def __enter__(self) -> AlongsideStudies:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
