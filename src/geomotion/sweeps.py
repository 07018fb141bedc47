"""Parameter sweeps: pure functions of (configuration, seed) over any executor.

A sweep point is a top-level function ``point(config: dict, seed: int) -> dict`` that returns one
flat row of JSON-safe values. :func:`run_sweep` evaluates it over a list of configurations

* serially (``executor="serial"``; used by the tests),
* on a local process pool (``"process"``, the default, ``workers`` processes), or
* on a Dask distributed cluster (``executor="tcp://host:8786"`` or a ``distributed.Client``),

with a tqdm progress bar, and keeps a tidy CSV table. Seeds are derived per point from one root
seed with :class:`numpy.random.SeedSequence`, so results do not depend on the executor.

A sweep with an ``out`` table loses no finished point (:mod:`geomotion.sweep_table`):

* each point is appended to the table as soon as it finishes (fsync'd in batches), so Ctrl-C,
  SIGTERM, a killed worker, a dead Dask scheduler or a failing point leave every finished row;
  on completion the table is rewritten in grid order, so a resumed sweep's table is the same,
  byte for byte, as an uninterrupted one's;
* a re-run with the same table resumes: the rows already there are checked (structure, point
  keys, the inputs they record, and the point's own ``check_row``) and skipped. A damaged table
  is refused naming the row; a table holding points outside the new grid is refused (its rows
  are never dropped); a grid that contains the table's points extends it;
* one sweep at a time writes a table (a lock file next to it; a dead sweep's lock never blocks);
* the table's path is checked before any point is computed.

``GEOMOTION_SWEEP_DELAY`` (seconds, default 0) pauses after each point is kept: a way to
rehearse an interruption on a sweep that would otherwise finish too fast (the tests use it).
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import os
import re
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import Executor
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.limits import check_size
from geomotion.outputs import check_output_path
from geomotion.sweep_executors import SweepError, check_scheduler_address, stream_points
from geomotion.sweep_table import SweepTable, cell_text, parse_cell, read_rows, table_row_error

__all__ = [
    "DEFAULT_CONNECT_TIMEOUT",
    "MAX_CONNECT_TIMEOUT",
    "MAX_SWEEP_POINTS",
    "SweepError",
    "SweepInterrupted",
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

MAX_CONNECT_TIMEOUT = 86400.0
"""Longest wait for a Dask scheduler, s (a day)."""

MAX_SWEEP_POINTS = 1_000_000
"""Ceiling of :func:`grid` and of a :func:`parse_range` axis (``GEOMOTION_MAX_SWEEP_POINTS``).

A million configurations take about 0.5 GB to hold with their keys and rows before any point
is computed; a sweep's own ceiling (its points times their cost) is usually lower.
"""

_WHY_POINTS = "holding that many configurations and rows takes about 0.5 GB per million"


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C (or SIGTERM) stopped a sweep; the message says what was kept and how to resume."""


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
        If an axis is empty, or the product is above :data:`MAX_SWEEP_POINTS`.
    """
    names = list(axes)
    values = [list(v) for v in axes.values()]
    if any(len(v) == 0 for v in values):
        raise InvalidParameterError("every sweep axis needs at least one value")
    check_size(math.prod(len(v) for v in values), "sweep grid points", "SWEEP_POINTS",
               MAX_SWEEP_POINTS, _WHY_POINTS)  # fmt: skip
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

    Raises
    ------
    InvalidParameterError
        If the file is not a sweep table or is damaged (the message names the row).
    """
    _, rows = read_rows(path)
    return [{k: parse_cell(v) for k, v in cells.items()} for _, cells in rows]


def _is_dask_client(value: Any) -> bool:
    return type(value).__module__.split(".")[0] == "distributed"


def _max_workers() -> int:
    return 4 * (os.cpu_count() or 1)


def _check_options(executor: Any, workers: Any, connect_timeout: Any, out: Any) -> Path | None:
    """Refuse bad executor options and an output that could not be written, before any work."""
    if isinstance(executor, str):
        if not executor.strip():
            raise InvalidParameterError("`executor` (a Dask scheduler address) is empty")
        if executor not in ("serial", "process"):
            check_scheduler_address(executor)
    elif not isinstance(executor, Executor) and not _is_dask_client(executor):
        raise InvalidParameterError(
            "`executor` must be 'serial', 'process', a Dask scheduler address, a "
            f"distributed.Client or a concurrent.futures.Executor (got {type(executor).__name__})"
        )
    if workers is not None:
        if isinstance(workers, bool) or not isinstance(workers, int | np.integer) or workers < 1:
            raise InvalidParameterError(f"`workers` must be a positive integer, got {workers!r}")
        why = "4 per CPU: each worker process takes up to 60 MB, and more add no speed"
        check_size(int(workers), "workers", "WORKERS", _max_workers(), why)
    timeout = connect_timeout
    number = isinstance(timeout, int | float | np.integer | np.floating)
    if isinstance(timeout, bool) or not number or not 0 < timeout <= MAX_CONNECT_TIMEOUT:
        raise InvalidParameterError(
            f"`connect_timeout` must be a number of seconds in (0, {MAX_CONNECT_TIMEOUT:g}], "
            f"got {connect_timeout!r}"
        )
    if out is None:
        return None
    if not isinstance(out, str | os.PathLike):
        raise InvalidParameterError(f"`out` must be a file path, got {type(out).__name__}")
    return check_output_path(out, "out")


def _delay() -> float:
    text = os.environ.get("GEOMOTION_SWEEP_DELAY", "").strip()
    if not text:
        return 0.0
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 0.0 <= value <= 3600.0:
        raise InvalidParameterError(
            f"GEOMOTION_SWEEP_DELAY must be a number of seconds in [0, 3600], got {text!r}"
        )
    return value


def _check_distinct(keys: Sequence[str]) -> None:
    seen: dict[str, int] = {}
    for i, key in enumerate(keys):
        if key in seen:
            raise InvalidParameterError(
                f"configurations {seen[key] + 1} and {i + 1} are the same point; a sweep kept in "
                "a table needs distinct points"
            )
        seen[key] = i


_KEY = re.compile(r"[0-9a-f]{16}")


def _input_mismatch(cells: Mapping[str, str], config: Mapping[str, Any]) -> str | None:
    """Why a resumed row's recorded inputs are not its configuration's (None if they are)."""
    for name, wanted in config.items():
        if name not in cells:
            continue
        got = parse_cell(cells[name])
        if isinstance(wanted, bool | str):
            same = cells[name] == cell_text(wanted)
        elif isinstance(wanted, int | float | np.integer | np.floating):
            same = (
                isinstance(got, int | float)
                and not isinstance(got, bool)
                and math.isclose(got, float(wanted), rel_tol=1e-9, abs_tol=1e-300)
            )
        else:
            continue
        if not same:
            return f"{name} = {cells[name]!r} is not the value of its key's point ({wanted!r})"
    return None


def _resumed(
    path: Path,
    rows: Sequence[tuple[int, dict[str, str]]],
    configs: Sequence[Mapping[str, Any]],
    keys: Sequence[str],
    check_row: Callable[[dict[str, Any]], None] | None,
) -> dict[str, tuple[dict[str, str], dict[str, Any]]]:
    """The rows of a table that this sweep can reuse, by key, after checking every row."""
    index = {key: i for i, key in enumerate(keys)}
    done: dict[str, tuple[dict[str, str], dict[str, Any]]] = {}
    first: dict[str, int] = {}
    foreign: list[int] = []
    for number, cells in rows:
        key, seed = cells["key"], parse_cell(cells["seed"])
        if not _KEY.fullmatch(key):
            raise table_row_error(path, number, f"key {key!r} is not a point key (16 hex digits)")
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**32:
            bad = f"seed {cells['seed']!r} is not an integer in [0, 2^32)"
            raise table_row_error(path, number, bad)
        if key in first:
            raise table_row_error(path, number, f"repeats the point of row {first[key]}")
        first[key] = number
        if key not in index:
            foreign.append(number)
            continue
        row = {name: parse_cell(text) for name, text in cells.items()}
        problem = _input_mismatch(cells, configs[index[key]])
        if problem is None and check_row is not None:
            try:
                check_row(row)
            except InvalidParameterError as exc:
                problem = str(exc)
        if problem is not None:
            raise table_row_error(path, number, problem)
        done[key] = (cells, row)
    if foreign:
        raise InvalidParameterError(
            f"{path} holds {len(foreign)} point(s) that are not in this sweep (the first at row "
            f"{foreign[0]}): it was written for another grid or other parameters; refusing rather "
            "than dropping its rows (write to another file, or sweep a grid that contains them)"
        )
    return done


def _kept(kept: int, total: int, path: Path | None) -> str:
    if path is None:
        return f"{kept} of {total} points were finished but are not kept (no output table)"
    return f"{kept} of {total} points are in {path}: run the same sweep again to resume"


def _compute(
    point: SweepPoint,
    items: Sequence[Mapping[str, Any]],
    seeds: Sequence[int],
    keys: Sequence[str],
    todo: Sequence[int],
    table: SweepTable | None,
    before: int,
    options: Mapping[str, Any],
) -> dict[int, tuple[dict[str, str] | None, dict[str, Any]]]:
    """Evaluate ``todo``; keep each finished row in ``table`` at once; index -> (cells, row)."""
    results: dict[int, tuple[dict[str, str] | None, dict[str, Any]]] = {}
    if not todo:
        return results
    delay = _delay()
    path = None if table is None else table.path
    bar = tqdm(total=len(todo), desc=options["desc"], unit="pt", disable=not options["progress"])
    stream = stream_points(point, items, seeds, keys, todo, executor=options["executor"],
                           workers=options["workers"],
                           connect_timeout=options["connect_timeout"])  # fmt: skip
    try:
        for i, row in stream:
            try:
                cells = None if table is None else table.append(row)
            except OSError as exc:
                raise SweepError(f"cannot write to {path}: {exc.strerror or exc}") from exc
            results[i] = (cells, row)
            bar.update()
            if delay:
                time.sleep(delay)
    except KeyboardInterrupt:
        raise SweepInterrupted(
            f"interrupted: {_kept(before + len(results), len(items), path)}"
        ) from None
    except SweepError as exc:
        raise SweepError(f"{exc}; {_kept(before + len(results), len(items), path)}") from exc
    finally:
        stream.close()
        bar.close()
    return results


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
    check_row: Callable[[dict[str, Any]], None] | None = None,
    on_resume: Callable[[int, int], None] | None = None,
) -> list[dict[str, Any]]:
    """Evaluate ``point`` at every configuration; return the rows in configuration order.

    Parameters
    ----------
    point : callable
        ``point(config, seed) -> dict``; a module-level function (it is pickled).
    configs : sequence of mapping
        The configurations (distinct when ``out`` is given).
    seed : int
        Root seed; point ``i`` gets the ``i``-th child of ``SeedSequence(seed)``.
    executor : {'serial', 'process'}, a scheduler address, a ``distributed.Client`` or an Executor
        Where the points run.
    workers : int, optional
        Processes of the local pool (default: the CPU count; at most 4 per CPU,
        ``GEOMOTION_MAX_WORKERS``).
    out : path, optional
        CSV table kept while the sweep runs (see the module docstring): checked before any
        work, appended as points finish, rewritten in grid order at the end; the rows already
        in it are checked and reused. Rows are identified by their configuration; a reused row
        keeps the seed it was computed with (its ``seed`` column), so a sweep whose points use
        their seed resumes with the same grid and root seed.
    progress : bool
        Show a tqdm progress bar.
    desc : str
        Progress-bar label.
    connect_timeout : float
        Seconds to wait for a Dask scheduler before giving up with a clear error, in
        ``(0, 86400]``.
    check_row : callable, optional
        ``check_row(row)`` raises :class:`~geomotion.errors.InvalidParameterError` when a row
        read back from ``out`` is not one ``point`` could have written (values parsed).
    on_resume : callable, optional
        ``on_resume(done, total)`` is called when ``out`` already holds ``done`` of the
        ``total`` points (default: a log message).

    Returns
    -------
    list of dict
        One row per configuration: ``key``, ``seed`` and the point's outputs.

    Raises
    ------
    InvalidParameterError
        On a bad option, an output that cannot be written, a damaged table or one holding
        points outside this sweep (before any point is computed).
    SweepError
        When a point fails, or a worker or the scheduler dies; the message says how many
        points are kept.
    SweepInterrupted
        On Ctrl-C (a :class:`KeyboardInterrupt`); the message says how many points are kept.
    """
    path = _check_options(executor, workers, connect_timeout, out)
    if not callable(point):
        raise InvalidParameterError(f"`point` must be a function, got {type(point).__name__}")
    if isinstance(configs, str | bytes | Mapping) or not isinstance(configs, Iterable):
        raise InvalidParameterError("`configs` must be a sequence of mappings")
    given = list(configs)
    items = [dict(c) for c in given if isinstance(c, Mapping)]
    if len(items) != len(given):
        raise InvalidParameterError("`configs` must be a sequence of mappings")
    if not items:
        raise InvalidParameterError("a sweep needs at least one configuration")
    keys = [point_key(c) for c in items]
    seeds = point_seeds(len(items), seed)
    options = {"executor": executor, "workers": workers, "connect_timeout": connect_timeout,
               "progress": progress, "desc": desc}  # fmt: skip
    if path is None:
        fresh = _compute(point, items, seeds, keys, range(len(items)), None, 0, options)
        return [fresh[i][1] for i in range(len(items))]
    _check_distinct(keys)
    with SweepTable(path) as table:
        done = _resumed(path, table.load(), items, keys, check_row)
        if done:
            (on_resume or _log_resume)(len(done), len(items))
        todo = [i for i, key in enumerate(keys) if key not in done]
        fresh = _compute(point, items, seeds, keys, todo, table, len(done), options)
        cells = [fresh[i][0] if i in fresh else done[keys[i]][0] for i in range(len(items))]
        table.finish([c for c in cells if c is not None])
    return [fresh[i][1] if i in fresh else done[keys[i]][1] for i in range(len(items))]


def _log_resume(done: int, total: int) -> None:
    log.info("resuming: %d of %d done", done, total)


def parse_range(text: str, what: str, *, log: bool = False) -> FloatArray:
    """``START:STOP:N`` (inclusive, N points) or a single number as an array.

    Parameters
    ----------
    text : str
        ``START:STOP:N`` or one number (finite; ``N`` at most :data:`MAX_SWEEP_POINTS`).
    what : str
        The option's name, for error messages (``"--stiffness"``).
    log : bool
        Space the ``N`` points geometrically (needs ``START > 0`` and ``STOP > 0`` when
        ``N > 1``).

    Returns
    -------
    ndarray, shape=(N,)
        The values, in the units of ``text``.

    Raises
    ------
    InvalidParameterError
        On malformed text, non-finite ends, ``N < 1``, ``N`` above the ceiling, ``N > 1``
        equal ends, or a log-spaced range with an end ``<= 0``.
    """
    values = _linear_range(text, what)
    if log and values.size > 1:
        if values[0] <= 0 or values[-1] <= 0:
            raise InvalidParameterError(f"a log-spaced {what} needs START > 0 and STOP > 0")
        values = np.geomspace(values[0], values[-1], values.size)
    return values


def _linear_range(text: str, what: str) -> FloatArray:
    parts = str(text).split(":")
    usage = f"{what} must be START:STOP:N or one number, got {text!r}"
    try:
        numbers = [float(p) for p in parts] if len(parts) in (1, 3) else []
        count = int(parts[2]) if len(parts) == 3 else 1
    except ValueError:
        raise InvalidParameterError(usage) from None
    if not numbers:
        raise InvalidParameterError(usage)
    if not all(math.isfinite(v) for v in numbers[:2]):
        raise InvalidParameterError(f"{what}: START and STOP must be finite numbers, got {text!r}")
    if len(parts) == 1:
        return np.array(numbers)
    start, stop = numbers[0], numbers[1]
    if count < 1:
        raise InvalidParameterError(f"{what}: N must be at least 1, got {text!r}")
    check_size(count, f"{what} N", "SWEEP_POINTS", MAX_SWEEP_POINTS, _WHY_POINTS)
    if count > 1 and start == stop:
        raise InvalidParameterError(
            f"{what}: START equals STOP, so the {count} points would be the same; give one "
            "number, or two different ends"
        )
    values = np.linspace(start, stop, count)
    if not np.all(np.isfinite(values)):
        raise InvalidParameterError(f"{what}: the span of {text!r} is too large to divide")
    return values
