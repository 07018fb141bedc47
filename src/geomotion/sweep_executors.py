"""Where a sweep's points run: serially, on a local process pool, or on a Dask cluster.

:func:`stream_points` evaluates the points of a sweep and yields each finished row as soon as it
is done, so that :func:`geomotion.sweeps.run_sweep` can keep it at once. Whatever the executor,
a failure stops the sweep the same way:

* a point that raises a :class:`~geomotion.errors.GeomotionError`, a worker process that dies
  (killed, out of memory), Dask workers that die, or a Dask scheduler that goes away raise
  :class:`SweepError` with one line saying what happened; the points not yet started are
  cancelled, those already running are still collected (their rows are yielded first);
* Ctrl-C (or SIGTERM, which the command line turns into Ctrl-C) cancels the points not started,
  stops the local worker processes at once (they ignore SIGINT themselves, so a Ctrl-C in the
  terminal reaches only the parent) and propagates;
* a local worker whose parent is killed outright (``kill -9``) exits within a second.

Dask's own log messages (tracebacks when the scheduler goes away) are silenced while a sweep
uses a cluster by its address (the command line's ``--scheduler``); the :class:`SweepError` says
what happened instead. A ``distributed.Client`` passed in keeps its logging.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import sys
import threading
import time
import warnings
from collections.abc import Callable, Generator, Iterable, Iterator, Mapping, Sequence
from concurrent.futures import (
    FIRST_COMPLETED,
    CancelledError,
    Executor,
    Future,
    ProcessPoolExecutor,
    as_completed,
    wait,
)
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from geomotion.errors import GeomotionError, InvalidParameterError

__all__ = [
    "SweepError",
    "check_scheduler_address",
    "evaluate_point",
    "init_local_worker",
    "silence_dask_logs",
    "stream_points",
]

Point = Callable[[dict[str, Any], int], dict[str, Any]]


class SweepError(GeomotionError):
    """A sweep stopped before its end: a point failed, a worker or the scheduler died.

    The rows finished before are kept (in the sweep's table, when it has one); the message says
    how many and how to resume.
    """


def evaluate_point(point: Point, config: Mapping[str, Any], seed: int, key: str) -> dict[str, Any]:
    """One row of a sweep: ``key``, ``seed``, then the outputs of ``point(config, seed)``.

    Parameters
    ----------
    point : callable
        ``point(config, seed) -> dict``.
    config : mapping
        The point's configuration (a copy is passed).
    seed : int
        Its seed.
    key : str
        Its :func:`geomotion.sweeps.point_key`.

    Returns
    -------
    dict
        ``{"key": key, "seed": seed, **point(config, seed)}``.

    Raises
    ------
    InvalidParameterError
        If the point returns no mapping, or one naming ``key`` or ``seed``.
    """
    row = point(dict(config), seed)
    if not isinstance(row, Mapping):
        raise InvalidParameterError(f"a sweep point must return a dict, got {type(row).__name__}")
    if "key" in row or "seed" in row:
        raise InvalidParameterError("a sweep point's row cannot name the sweep's columns key, seed")
    return {"key": key, "seed": seed, **row}


def _evaluate_remote(
    point: Point, config: Mapping[str, Any], seed: int, key: str
) -> tuple[dict[str, Any], list[tuple[type[Warning], str]]]:
    """:func:`evaluate_point` in a worker, with the warnings it raised (to re-raise here)."""
    with warnings.catch_warnings(record=True) as caught:
        row = evaluate_point(point, config, seed, key)
    return row, [(item.category, str(item.message)) for item in caught]


def _describe(config: Mapping[str, Any]) -> str:
    shown = ", ".join(
        f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in config.items()
    )
    return shown if len(shown) <= 160 else shown[:157] + "…"


def _failure(
    exc: BaseException, index: int, configs: Sequence[Mapping[str, Any]], dask: bool
) -> BaseException:
    """What to raise for a point whose future raised ``exc``: a :class:`SweepError`, or ``exc``.

    A point's :class:`GeomotionError`, a dead worker process, dead Dask workers and a lost
    scheduler are one-line :class:`SweepError`; anything else is a bug and is raised as is.
    """
    where = f"point {index + 1} of {len(configs)} ({_describe(configs[index])})"
    name = type(exc).__name__
    if isinstance(exc, GeomotionError):
        return SweepError(f"{where} failed: {exc}")
    if isinstance(exc, BrokenProcessPool):
        return SweepError("a worker process died (killed, or out of memory)")
    if name == "KilledWorker":
        return SweepError(f"Dask workers died while computing {where}")
    if dask and (isinstance(exc, CancelledError | OSError | TimeoutError)):
        return SweepError(f"lost the Dask scheduler ({name})")
    return exc


def init_local_worker(parent: int) -> None:
    """Set up a local worker: Ctrl-C is the parent's; SIGTERM or its parent's death end it.

    Its BLAS runs on one thread (:mod:`geomotion.blas`): the pool already uses the cores.

    A worker whose parent was killed (``kill -9``) exits within a second instead of waiting
    for work forever. Also the report's figure renderer (:mod:`geomotion.report_figures`).

    Parameters
    ----------
    parent : int
        The parent's process id (``os.getpid()`` there).
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler (a fork copies it)
    from geomotion.blas import limit_blas_threads

    limit_blas_threads()  # each worker one BLAS thread (geomotion.blas)

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(_WATCH_SECONDS)
        jit = sys.modules.get("geomotion.planning._jit")
        if jit is not None:
            jit.stop_compilers()  # no compiler outlives the worker
        os._exit(1)

    threading.Thread(target=watch, name="geomotion-parent-watch", daemon=True).start()


_WATCH_SECONDS = 0.5


def _stop_pool(pool: ProcessPoolExecutor) -> None:
    """Stop a local pool now: its workers are terminated, pending points cancelled."""
    terminate = getattr(pool, "terminate_workers", None)  # Python 3.14
    if terminate is not None:
        terminate()
    else:
        for process in list((getattr(pool, "_processes", None) or {}).values()):
            with contextlib.suppress(Exception):
                process.terminate()
    pool.shutdown(wait=True, cancel_futures=True)


def silence_dask_logs() -> Callable[[], None]:
    """Keep Dask's log records (its tracebacks when a scheduler goes away) off the terminal.

    Returns
    -------
    callable
        ``restore()`` puts the previous levels back (the command line never calls it: the
        client's background threads still log while the process exits).
    """
    with contextlib.suppress(ImportError):
        import distributed  # noqa: F401  # its logging is configured on import: do that first
    logger = logging.getLogger("distributed")
    saved = [(logger, logger.level)] + [(h, h.level) for h in logger.handlers]
    logger.setLevel(logging.CRITICAL + 1)
    for handler in logger.handlers:  # records of child loggers with their own level end here
        handler.setLevel(logging.CRITICAL + 1)

    def restore() -> None:
        for item, level in saved:
            item.setLevel(level)

    return restore


@contextlib.contextmanager
def _quiet_dask() -> Iterator[None]:
    restore = silence_dask_logs()
    try:
        yield
    finally:
        restore()


def _distributed() -> Any:
    """The ``distributed`` package, or one clear error naming the extra that installs it."""
    try:
        import distributed
    except ImportError as exc:
        raise GeomotionError(
            "Dask cluster sweeps need the cluster extra: pip install 'geomotion[cluster]'"
        ) from exc
    return distributed


def _dask_executor(target: Any, timeout: float) -> tuple[Executor, Any]:
    Client = _distributed().Client
    if isinstance(target, Client):
        return target.get_executor(), None
    check_scheduler_address(str(target))
    try:
        client = Client(str(target), timeout=f"{timeout}s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise InvalidParameterError(
            f"cannot reach the Dask scheduler at {target!r} within {timeout:g} s"
        ) from exc
    return client.get_executor(), client


def check_scheduler_address(address: str) -> str:
    """Refuse a malformed Dask scheduler address before any connection is tried.

    Parameters
    ----------
    address : str
        ``[protocol://]host:port`` (protocols ``tcp``, ``tls``, ``ws``, ``wss``, ``ucx``; port
        1–65535) or an ``inproc://`` address.

    Returns
    -------
    str
        ``address``.

    Raises
    ------
    InvalidParameterError
        Saying what is wrong with it.
    """
    _distributed()
    from distributed.comm.addressing import parse_address, parse_host_port
    from distributed.comm.registry import backends

    try:
        scheme, location = parse_address(address)
        if scheme not in backends:
            raise ValueError(f"unknown protocol {scheme!r}; use one of {', '.join(backends)}")
        if scheme != "inproc":
            host, port = parse_host_port(location)
            if not host or not 0 < int(port) < 65536:
                raise ValueError("it needs a host and a port from 1 to 65535")
    except (ValueError, TypeError, AssertionError) as exc:
        raise InvalidParameterError(
            f"{address!r} is not a Dask scheduler address such as tcp://host:8786 ({exc})"
        ) from None
    return address


#: a Dask task costs ≈ 15–20 ms of scheduling, more than a jump sweep's point (≈ 6 ms): points
#: go to Dask in chunks of up to this many (at least 16 chunks per sweep, so both the workers
#: and the resumable file keep moving)
DASK_CHUNK_POINTS = 64


def _evaluate_chunk(
    point: Point, items: Sequence[tuple[int, Mapping[str, Any], int, str]]
) -> list[tuple[int, Any, BaseException | None]]:
    """:func:`_evaluate_remote` on several points in one task; stops at the first that raises."""
    out: list[tuple[int, Any, BaseException | None]] = []
    for index, config, seed, key in items:
        try:
            out.append((index, _evaluate_remote(point, config, seed, key), None))
        except Exception as exc:  # the caller turns it into the point's error
            out.append((index, None, exc))
            break
    return out


def _completed(
    futures: Iterable[Future[Any]], cancelling: Callable[[], bool]
) -> Iterator[Future[Any]]:
    """Each future once it is done — finished, failed or cancelled — soonest first.

    ``as_completed`` until ``cancelling()`` turns true; then the rest by polling (every 50 ms),
    a cancelled future counting as done at once: ``as_completed`` waits for a cancelled future
    until its executor acknowledges the cancellation, which Dask's ``ClientExecutor`` never
    does for a task that had just finished (it fails to set the cancelled future's result) —
    the sweep hung.
    """
    pending = set(futures)
    for future in as_completed(pending):
        pending.discard(future)
        yield future
        if cancelling():
            break
    while pending:
        wait(pending, timeout=0.05, return_when=FIRST_COMPLETED)
        for future in [f for f in pending if f.done()]:
            pending.discard(future)
            yield future


def _collect(
    pool: Executor,
    point: Point,
    configs: Sequence[Mapping[str, Any]],
    seeds: Sequence[int],
    keys: Sequence[str],
    todo: Sequence[int],
    dask: bool = False,
) -> Iterator[tuple[int, dict[str, Any]]]:
    futures: dict[Future[Any], Sequence[int]] = {}
    if dask:
        size = max(1, min(DASK_CHUNK_POINTS, len(todo) // 16))
        for k in range(0, len(todo), size):
            chunk = todo[k : k + size]
            items = [(i, configs[i], seeds[i], keys[i]) for i in chunk]
            futures[pool.submit(_evaluate_chunk, point, items)] = chunk
    else:  # one point a task: a worker's exception arrives with its traceback
        for i in todo:
            futures[pool.submit(_evaluate_remote, point, configs[i], seeds[i], keys[i])] = [i]
    failure: tuple[BaseException, BaseException] | None = None
    try:
        for future in _completed(futures, lambda: failure is not None):  # noqa: B023 (late on purpose)
            try:
                results = future.result() if dask else [(futures[future][0], future.result(), None)]
            except Exception as lost:  # the point raised, or its task was lost (a dead worker)
                results = [(futures[future][0], None, lost)]
            for index, outcome, raised in results:
                if raised is not None:
                    if failure is None:
                        failure = (_failure(raised, index, configs, dask), raised)
                        for other in futures:  # stop what has not started; the rest is collected
                            other.cancel()
                    continue
                row, caught = outcome
                for category, message in caught:  # a worker's warnings, as if raised here
                    warnings.warn(message, category, stacklevel=1)
                yield index, row
    finally:
        for other in futures:
            other.cancel()
    if failure is not None:
        error, cause = failure
        if error is cause:
            raise error
        raise error from cause


def stream_points(
    point: Point,
    configs: Sequence[Mapping[str, Any]],
    seeds: Sequence[int],
    keys: Sequence[str],
    todo: Sequence[int],
    *,
    executor: Any,
    workers: int | None,
    connect_timeout: float,
) -> Generator[tuple[int, dict[str, Any]], None, None]:
    """Evaluate the points ``todo``; yield ``(index, row)`` of each as soon as it is finished.

    Parameters
    ----------
    point : callable
        ``point(config, seed) -> dict``, module-level (it is pickled).
    configs, seeds, keys : sequence
        Every point's configuration, seed and key (indexed by ``todo``).
    todo : sequence of int
        The indices to evaluate.
    executor : {'serial', 'process'}, a scheduler address, a ``distributed.Client`` or an Executor
        Where to run them.
    workers : int or None
        Processes of the local pool.
    connect_timeout : float
        Seconds to wait for a Dask scheduler, s.

    Yields
    ------
    (int, dict)
        The index and its :func:`evaluate_point` row, in the order the points finish.

    Raises
    ------
    SweepError
        When a point fails or a worker or the scheduler dies (after yielding the rows of the
        points that were still running).
    """
    if executor == "serial":
        for i in todo:
            try:
                row = evaluate_point(point, configs[i], seeds[i], keys[i])
            except GeomotionError as exc:
                raise _failure(exc, i, configs, False) from exc
            yield i, row
        return
    if executor == "process":
        pool = ProcessPoolExecutor(
            max_workers=workers, initializer=init_local_worker, initargs=(os.getpid(),)
        )
        finished = False
        try:
            yield from _collect(pool, point, configs, seeds, keys, todo)
            finished = True
        finally:
            if finished:
                pool.shutdown(wait=True)
            else:
                _stop_pool(pool)
        return
    if isinstance(executor, Executor):
        yield from _collect(executor, point, configs, seeds, keys, todo)
        return
    quiet = _quiet_dask() if isinstance(executor, str) else contextlib.nullcontext()
    with quiet:  # the user's own Client keeps its logs
        dask, client = _dask_executor(executor, connect_timeout)
        try:
            yield from _collect(dask, point, configs, seeds, keys, todo, dask=True)
        finally:
            if client is not None:
                with contextlib.suppress(Exception):
                    client.close(timeout=min(connect_timeout, 5.0))
