"""The chapter-6 studies' jump sweeps, shared between the studies and run on the local cores.

The three studies simulate many of the same jumps: the region map and the flatness map share a
third of their ``(α₁, ρ)`` grid, and the regime panels and flatness curves meet both. Each jump
is simulated once per process and kept here, keyed by its exact configuration; a study's sweep
asks for what it needs and only the jumps not yet kept are simulated, on a local process pool
(one worker per core, each with one BLAS thread; serially for a handful of jumps or one core).

A sweep row (:func:`geomotion.jumping.jump_sweep_point`) is kept as two jumps: the one with
the front leg (``hypothetical=False``) and, for a row with ``hypothetical_`` columns, the
hypothetical unsupported jump without it; a start that lifts the front foot at once is its own
hypothetical jump (``jump_sweep_point`` does the same). The rows are exactly those of
``jump_sweep_point`` (``tests/jumping/test_jump_sweep_cache.py``): the jumps are deterministic
and a worker runs the same code.
"""

from __future__ import annotations

import os
from collections.abc import Hashable, Mapping, Sequence
from typing import Any

from geomotion.errors import GeomotionError
from geomotion.jumping import initial_front_reaction, jump_sweep_point
from geomotion.jumping.sweep import _jumper, _output_names
from geomotion.sweeps import run_sweep

__all__ = ["clear_jump_cache", "jump_cache_size", "shared_sweep", "vault_starts"]

#: Most jumps kept (about 4 kB each); past it the oldest half is dropped before a sweep.
MAX_KEPT = 40_000

#: Fewer missing jumps than this are simulated in this process (a pool costs ~0.1 s to start).
MIN_POOL_POINTS = 24

#: Jobs (a jump and its twin) per pool task: 4 tasks per worker, at most this many jobs each.
CHUNK = 32

_KEPT: dict[Hashable, dict[str, Any]] = {}

Config = Mapping[str, Any]


def _safe_point(config: dict[str, Any], seed: int) -> dict[str, Any]:
    """:func:`jump_sweep_point`, with a failed simulation reported as jump type ``"error"``."""
    try:
        return jump_sweep_point(config, seed)
    except GeomotionError as exc:  # pragma: no cover - not met on the studies' grids
        return {"jump_type": "error", "success": False, "message": str(exc)}


def _key(config: Config) -> Hashable:
    return tuple(sorted(config.items()))


def _front(config: Config) -> dict[str, Any]:
    """The jump with the front leg alone (no hypothetical twin)."""
    return {**config, "hypothetical": False}


def _alone(config: Config) -> dict[str, Any]:
    """The hypothetical unsupported jump of ``config``: the same start without the front leg."""
    return {**config, "front_leg": False, "hypothetical": False}


def _wants_twin(config: Config) -> bool:
    return bool(config.get("hypothetical", True)) and bool(config.get("front_leg", True))


def _own_twin(row: Mapping[str, Any]) -> bool:
    """Whether a front-leg row is its own hypothetical jump (it started unsupported)."""
    reaction = row.get("initial_front_reaction")
    return reaction is not None and not reaction > 0.0


def _workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not on Linux
        return os.cpu_count() or 1


def _job(job: Mapping[str, Any]) -> list[dict[str, Any] | None]:
    """``[front row, alone row]`` of one job; ``alone`` only where the front jump needs it."""
    front = None if job["front"] is None else _safe_point(dict(job["front"]), 0)
    need = job["alone"] is not None and (
        front is None or (front.get("jump_type") != "error" and not _own_twin(front))
    )
    return [front, _safe_point(dict(job["alone"]), 0) if need else None]


def _chunk_point(config: dict[str, Any], seed: int) -> dict[str, Any]:
    """A pool worker's share: the rows of a chunk of jobs (one future per chunk, not per jump)."""
    return {"rows": [_job(job) for job in config["jobs"]]}


def _run(jobs: list[dict[str, Any]]) -> list[list[dict[str, Any] | None]]:
    """The rows of ``jobs``: serially for a few or on one core, else on a local process pool."""
    workers = _workers()
    if workers < 2 or len(jobs) < MIN_POOL_POINTS:
        return [_job(job) for job in jobs]
    size = max(1, min(CHUNK, -(-len(jobs) // (4 * workers))))
    chunks = [{"jobs": jobs[i : i + size]} for i in range(0, len(jobs), size)]
    done = run_sweep(_chunk_point, chunks, executor="process", workers=workers, progress=False)
    return [rows for row in done for rows in row["rows"]]


def _jobs(configs: Sequence[Config]) -> list[dict[str, Any]]:
    """One job per front-leg jump of ``configs`` whose row or twin is not kept yet."""
    jobs: dict[Hashable, dict[str, Any]] = {}
    for config in configs:
        front, alone = _front(config), _alone(config) if _wants_twin(config) else None
        kept = _KEPT.get(_key(front))
        if kept is not None and (_own_twin(kept) or kept["jump_type"] == "error"):
            alone = None  # its own twin, or no row to add one to
        if alone is not None and _key(alone) in _KEPT:
            alone = None
        if kept is not None and alone is None:
            continue
        job = jobs.setdefault(_key(front), {"front": None if kept else front, "alone": None})
        job["alone"] = job["alone"] or alone
    return list(jobs.values())


def _simulate(configs: Sequence[Config]) -> None:
    """Simulate the jumps of ``configs`` not kept yet (with their twins) and keep them."""
    jobs = _jobs(configs)
    for job, rows in zip(jobs, _run(jobs), strict=True):
        for config, row in zip((job["front"], job["alone"]), rows, strict=True):
            if row is not None:
                _KEPT[_key(config)] = row


def _row(config: Config) -> dict[str, Any]:
    """The :func:`jump_sweep_point` row of ``config`` from the kept jumps."""
    row = dict(_KEPT[_key(_front(config))])
    if not _wants_twin(config) or row.get("jump_type") == "error":
        return row
    twin = row if _own_twin(row) else _KEPT[_key(_alone(config))]
    if twin.get("jump_type") == "error":  # pragma: no cover - not met on the studies' grids
        return dict(twin)
    row.update({f"hypothetical_{name}": twin[name] for name in _output_names()})
    return row


def shared_sweep(configs: Sequence[Config]) -> list[dict[str, Any]]:
    """:func:`jump_sweep_point` rows of ``configs``, simulating only the jumps not kept yet.

    Parameters
    ----------
    configs : sequence of mapping
        ``jump_sweep_point`` configurations.

    Returns
    -------
    list of dict
        One row per configuration, in order, without the sweep's ``key`` and ``seed`` (a failed
        simulation is a row of jump type ``"error"``).
    """
    if len(_KEPT) > MAX_KEPT:  # never during a sweep: its rows are read back at the end
        for key in list(_KEPT)[: len(_KEPT) // 2]:
            del _KEPT[key]
    _simulate(configs)
    return [_row(c) for c in configs]


def vault_starts(configs: Sequence[Config]) -> list[bool]:
    """Whether each jump of ``configs`` starts with a vault, without simulating it.

    A jump is of type ``"vaulting"`` only if it starts with a vault, which is exactly when the
    initial-reaction test (corrected eq. 6.2) of its jumper is positive: the test that
    :func:`geomotion.jumping.simulate_jump` itself applies, to the same jumper.

    Parameters
    ----------
    configs : sequence of mapping
        ``jump_sweep_point`` configurations (with the front leg).

    Returns
    -------
    list of bool
        ``initial_front_reaction > 0`` of each jumper (from the kept row where there is one).
    """
    starts = []
    for config in configs:
        kept = _KEPT.get(_key(_front(config)))
        if kept is not None and "initial_front_reaction" in kept:
            starts.append(bool(kept["initial_front_reaction"] > 0.0))
        else:
            starts.append(initial_front_reaction(_jumper(config)) > 0.0)
    return starts


def clear_jump_cache() -> None:
    """Forget every kept jump (the next sweeps simulate again)."""
    _KEPT.clear()


def jump_cache_size() -> int:
    """How many jumps are kept.

    Returns
    -------
    int
    """
    return len(_KEPT)
