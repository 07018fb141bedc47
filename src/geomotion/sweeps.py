"""Parameter sweeps: pure functions of (configuration, seed) over any executor.

A sweep point is a top-level function ``point(config: dict, seed: int) -> dict`` that returns one
flat row of JSON-safe values. :func:`run_sweep` evaluates it over a list of configurations

* serially (``executor="serial"``; used by the tests),
* on a local process pool (``"process"``, the default, ``workers`` processes), or
* on a Dask distributed cluster (``executor="tcp://host:8786"`` or a ``distributed.Client``),

with a tqdm progress bar, and writes a tidy CSV table. Sweeps are resumable: a re-run with the
same ``out`` file skips the configurations already in it. Seeds are derived per point from one
root seed with :class:`numpy.random.SeedSequence`, so results do not depend on the executor.
"""

from __future__ import annotations

import csv
import hashlib
import json
import logging
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from geomotion._typing import FloatArray
from geomotion.errors import GeomotionError, InvalidParameterError

__all__ = [
    "DEFAULT_CONNECT_TIMEOUT",
    "SweepPoint",
    "grid",
    "parse_range",
    "point_key",
    "point_seeds",
    "read_table",
    "run_sweep",
]

log = logging.getLogger(__name__)

SweepPoint = Callable[[dict[str, Any], int], dict[str, Any]]
"""A sweep point: ``point(config, seed) -> row``, a module-level (picklable) pure function."""

DEFAULT_CONNECT_TIMEOUT = 10.0
"""Seconds :func:`run_sweep` waits for a Dask scheduler."""


def grid(**axes: Iterable[Any]) -> list[dict[str, Any]]:
    """The Cartesian product of named axes as a list of configurations (last axis fastest).

    Parameters
    ----------
    **axes : iterable
        One keyword per axis, its values in order (at least one each).

    Returns
    -------
    list of dict
        ``prod(len(axis))`` configurations, each mapping every axis name to one value.

    Raises
    ------
    InvalidParameterError
        If an axis is empty.
    """
    names = list(axes)
    values = [list(v) for v in axes.values()]
    if any(len(v) == 0 for v in values):
        raise InvalidParameterError("every sweep axis needs at least one value")
    mesh = np.meshgrid(*[np.arange(len(v)) for v in values], indexing="ij")
    index = np.stack([m.ravel() for m in mesh], axis=-1) if names else np.zeros((1, 0), int)
    return [
        {n: values[i][k] for i, (n, k) in enumerate(zip(names, row, strict=True))} for row in index
    ]


def point_key(config: Mapping[str, Any]) -> str:
    """A stable identity of a configuration (for resuming).

    Parameters
    ----------
    config : mapping
        A sweep configuration (JSON-serialisable values).

    Returns
    -------
    str
        16 hexadecimal digits of the SHA-1 of its key-sorted JSON.
    """
    text = json.dumps({k: config[k] for k in sorted(config)}, sort_keys=True, default=float)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


def point_seeds(count: int, seed: int) -> list[int]:
    """Independent per-point seeds derived from one root ``seed``.

    Parameters
    ----------
    count : int
        Number of points.
    seed : int
        Root seed of :class:`numpy.random.SeedSequence`.

    Returns
    -------
    list of int, length count
        The first 32-bit word of each spawned child's state.
    """
    children = np.random.SeedSequence(seed).spawn(count)
    return [int(c.generate_state(1)[0]) for c in children]


def _cell(value: Any) -> Any:
    if isinstance(value, bool) or value is None:
        return value
    if isinstance(value, int | float | np.integer | np.floating):
        return float(value) if isinstance(value, float | np.floating) else int(value)
    if isinstance(value, str):
        return value
    return json.dumps(value, default=float)


def _parse(text: str) -> Any:
    if text in ("True", "False"):
        return text == "True"
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def read_table(path: str | Path) -> list[dict[str, Any]]:
    """Rows of a sweep CSV, numbers and booleans parsed back from text.

    Parameters
    ----------
    path : str or Path
        A table written by :func:`run_sweep`.

    Returns
    -------
    list of dict
        One row per line; ``int``, ``float``, ``bool`` and ``None`` (empty cell) restored.
    """
    with Path(path).open(newline="", encoding="utf-8") as handle:
        return [{k: _parse(v) for k, v in row.items()} for row in csv.DictReader(handle)]


def _write_table(path: Path, rows: Sequence[Mapping[str, Any]]) -> None:
    columns: list[str] = []
    for row in rows:
        for key in row:
            if key not in columns:
                columns.append(key)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with tmp.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: _cell(v) for k, v in row.items()})
    tmp.replace(path)


def _evaluate(point: SweepPoint, config: dict[str, Any], seed: int) -> dict[str, Any]:
    row = point(dict(config), seed)
    return {"key": point_key(config), "seed": seed, **row}


def _dask_executor(target: Any, timeout: float) -> tuple[Executor, Any]:
    try:
        from distributed import Client
    except ImportError as exc:  # pragma: no cover - dask is a dependency
        raise GeomotionError("Dask sweeps need the 'distributed' package") from exc
    if isinstance(target, Client):
        return target.get_executor(), None
    try:
        client = Client(str(target), timeout=f"{timeout}s")
    except (OSError, TimeoutError) as exc:
        raise InvalidParameterError(
            f"cannot reach the Dask scheduler at {target!r} within {timeout:g} s"
        ) from exc
    return client.get_executor(), client


def run_sweep(
    point: SweepPoint,
    configs: Sequence[Mapping[str, Any]],
    *,
    seed: int = 0,
    executor: str | Executor | Any = "process",
    workers: int | None = None,
    out: str | Path | None = None,
    progress: bool = True,
    desc: str = "sweep",
    connect_timeout: float = DEFAULT_CONNECT_TIMEOUT,
) -> list[dict[str, Any]]:
    """Evaluate ``point`` at every configuration; return the rows in configuration order.

    Parameters
    ----------
    point : callable
        ``point(config, seed) -> dict``; a module-level function (it is pickled).
    configs : sequence of mapping
    seed : int
        Root seed; point ``i`` gets the ``i``-th child of ``SeedSequence(seed)``.
    executor : {'serial', 'process'}, a scheduler address, a ``distributed.Client`` or an Executor
    workers : int, optional
        Processes of the local pool (default: the CPU count).
    out : path, optional
        CSV file of the tidy table; existing rows with the same configuration key are reused.
    progress : bool
        Show a tqdm progress bar.
    desc : str
        Progress-bar label.
    connect_timeout : float
        Seconds to wait for a Dask scheduler before giving up with a clear error.

    Returns
    -------
    list of dict
        One row per configuration: ``key``, ``seed`` and the point's outputs.
    """
    items = [dict(c) for c in configs]
    if not items:
        raise InvalidParameterError("a sweep needs at least one configuration")
    seeds = point_seeds(len(items), seed)
    keys = [point_key(c) for c in items]
    done: dict[str, dict[str, Any]] = {}
    path = None if out is None else Path(out)
    if path is not None and path.exists():
        for row in read_table(path):
            done[str(row["key"])] = row
        log.info("resuming: %d finished points in %s", len(done), path)
    todo = [i for i, k in enumerate(keys) if k not in done]
    results: dict[int, dict[str, Any]] = {}
    bar = tqdm(total=len(todo), desc=desc, unit="pt", disable=not progress or not todo)
    client = None
    try:
        if executor == "serial":
            for i in todo:
                results[i] = _evaluate(point, items[i], seeds[i])
                bar.update()
        else:
            if executor == "process":
                pool: Executor = ProcessPoolExecutor(max_workers=workers)
            elif isinstance(executor, Executor):
                pool = executor
            else:
                pool, client = _dask_executor(executor, connect_timeout)
            try:
                futures = {pool.submit(_evaluate, point, items[i], seeds[i]): i for i in todo}
                for future in as_completed(futures):
                    results[futures[future]] = future.result()
                    bar.update()
            finally:
                if executor == "process":
                    pool.shutdown()
    finally:
        bar.close()
        if client is not None:
            client.close()
    rows = [results[i] if i in results else done[keys[i]] for i in range(len(items))]
    if path is not None:
        _write_table(path, rows)
    return rows


def parse_range(text: str, what: str, *, log: bool = False) -> FloatArray:
    """``START:STOP:N`` (inclusive, N points) or a single number as an array.

    Parameters
    ----------
    text : str
        ``START:STOP:N`` or one number.
    what : str
        The option's name, for error messages (``"--stiffness"``).
    log : bool
        Space the ``N`` points geometrically (needs ``START > 0`` when ``N > 1``).

    Returns
    -------
    ndarray, shape=(N,)
        The values, in the units of ``text``.

    Raises
    ------
    InvalidParameterError
        On malformed text, or a log-spaced range with ``START <= 0``.
    """
    values = _linear_range(text, what)
    if log and values.size > 1:
        if values[0] <= 0:
            raise InvalidParameterError(f"a log-spaced {what} needs START > 0")
        values = np.geomspace(values[0], values[-1], values.size)
    return values


def _linear_range(text: str, what: str) -> FloatArray:
    parts = text.split(":")
    try:
        if len(parts) == 1:
            return np.array([float(parts[0])])
        if len(parts) == 3:
            start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
            if count < 1 or not (math.isfinite(start) and math.isfinite(stop)):
                raise ValueError
            return np.linspace(start, stop, count)
    except ValueError:
        pass
    raise InvalidParameterError(f"{what} must be START:STOP:N or a number, got {text!r}")
