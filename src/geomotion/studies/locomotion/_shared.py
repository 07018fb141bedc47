"""Work the moving-base studies share, kept per process and run side by side on the local cores.

The report runs its studies one after another in one process, and some of them ask for the same
things: the fields study and the body-frames study displace the same clockwise circles (the
low-Re and high-Re swimmers' r = 1 and the low-Re serpenoid's r = 4, in the com frame); the
optimal-gaits study's NLP against the soap-bubble flow is its Stokes comparison's exact optimum
in the com frame, and its minimum-perturbation frame of the low-Re swimmer is the body-frames
study's. Such a piece of work is a *call* of a module-level function with JSON keyword
arguments (names, numbers, lists); each call is made once per process and its value kept here,
keyed by the function and its arguments exactly.

A study hands :func:`shared_calls` all the calls it is going to need, slowest first; those not
kept yet run on a local process pool (one worker per core, each with one BLAS thread,
:func:`geomotion.sweeps.run_sweep`), and the study then reads every value back with
:func:`shared_call` (which makes a call itself, in this process, when it is not kept: the direct
path). A worker makes the same call, with the same arguments and the same BLAS thread count
(:func:`geomotion.blas.small_matrix_kernel`), as this process would: the values are the same
(``tests/locomotion/test_shared_work.py``). Connections are kept the same way
(:func:`shared_connection`, evaluated once when built so that the workers a pool forks inherit
its generated code), so that a worker or a later study builds each one once.
"""

from __future__ import annotations

import importlib
import json
import os
from collections.abc import Callable, Hashable, Mapping, Sequence
from typing import Any

import numpy as np

from geomotion.blas import small_matrix_kernel

__all__ = [
    "circle_displacement",
    "clear_shared_work",
    "flow_on_circle",
    "optimum_call",
    "optimum_from_circle",
    "shared_call",
    "shared_calls",
    "shared_connection",
    "shared_connections",
    "shared_work_size",
    "shared_workers",
]

#: Fewer missing calls than this run in this process (a pool costs ~0.1 s to start).
MIN_POOL_CALLS = 2

_KEPT: dict[Hashable, Any] = {}

Call = tuple[Callable[..., Any], Mapping[str, Any]]


def _workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not on Linux
        return os.cpu_count() or 1


def shared_workers() -> int:
    """How many worker processes :func:`shared_calls` uses (1: it makes the calls here).

    Returns
    -------
    int
        The local cores (this process's CPU affinity).
    """
    return _workers()


def _config(function: Callable[..., Any], kwargs: Mapping[str, Any]) -> dict[str, Any]:
    """A call as a JSON-safe sweep configuration (its keyword arguments as sorted JSON text)."""
    return {
        "module": function.__module__,
        "name": function.__qualname__,
        "kwargs": json.dumps(dict(kwargs), sort_keys=True),
    }


def _key(config: Mapping[str, Any]) -> Hashable:
    return ("call", config["module"], config["name"], config["kwargs"])


@small_matrix_kernel
def _make(config: Mapping[str, Any]) -> Any:
    """Make the call ``config`` here: the function with its arguments read back from JSON.

    With geomotion's BLAS thread count (one), here as in a pool worker: the same rounding.
    """
    function = getattr(importlib.import_module(config["module"]), config["name"])
    return function(**json.loads(config["kwargs"]))


def _point(config: dict[str, Any], seed: int) -> dict[str, Any]:
    """A pool worker's share: one call's value (the sweep's seed is not used)."""
    return {"value": _make(config)}


def shared_calls(calls: Sequence[Call]) -> list[Any]:
    """The values of ``calls``, making only those not kept yet (side by side where there are cores).

    Parameters
    ----------
    calls : sequence of (callable, mapping)
        Module-level functions and their keyword arguments (JSON values: str, numbers, None,
        lists, dicts); the missing calls are started in this order, so list the slowest first.

    Returns
    -------
    list
        Each call's value, in order (a kept value is the same object every time it is asked for).
    """
    from geomotion.sweeps import run_sweep

    configs = [_config(function, kwargs) for function, kwargs in calls]
    missing: dict[Hashable, dict[str, Any]] = {}
    for config in configs:
        if _key(config) not in _KEPT:
            missing.setdefault(_key(config), config)
    todo = list(missing.values())
    workers = min(_workers(), len(todo))
    if workers < 2 or len(todo) < MIN_POOL_CALLS:
        values = [_make(config) for config in todo]
    else:
        rows = run_sweep(_point, todo, executor="process", workers=workers, progress=False)
        values = [row["value"] for row in rows]
    for config, value in zip(todo, values, strict=True):
        _KEPT[_key(config)] = value
    return [_KEPT[_key(config)] for config in configs]


def shared_call(function: Callable[..., Any], **kwargs: Any) -> Any:
    """The value of ``function(**kwargs)``, made here unless it is kept (:func:`shared_calls`).

    Parameters
    ----------
    function : callable
        A module-level function.
    **kwargs
        Its keyword arguments (JSON values); it receives them as read back from JSON (tuples as
        lists), exactly as a pool worker does.

    Returns
    -------
    Any
        Its value.
    """
    return shared_calls([(function, kwargs)])[0]


def _connection_key(
    system: str,
    items: tuple[tuple[str, Any], ...] = (),
    frame: str | None = None,
    span: tuple[float, float] | None = None,
    grid: int | None = None,
) -> Hashable:
    """A connection's key: its frame named (``None`` is the catalogue's own)."""
    from geomotion.systems.locomotors import LOCOMOTORS

    own = LOCOMOTORS[system].frame if system in LOCOMOTORS else None
    return ("connection", system, items, frame or own, span, grid)


def shared_connection(
    system: str,
    *,
    params: Mapping[str, Any] | None = None,
    frame: str | None = None,
    shape_range: Sequence[float] | None = None,
    grid: int | None = None,
) -> Any:
    """The connection of a catalogue locomotor, built once per process.

    Parameters
    ----------
    system : str
        Catalogue name.
    params : mapping, optional
        Parameters changed from the catalogue's
        (:func:`~geomotion.systems.locomotors.get_locomotor`).
    frame : str, optional
        The locomotor's body frame, or ``"minimum-perturbation"`` (derived from its own frame).
    shape_range : (float, float), optional
        Passed to :func:`~geomotion.locomotion.build.build_connection`.
    grid : int, optional
        Passed to :func:`~geomotion.locomotion.build.build_connection`.

    Returns
    -------
    Connection
        ``build_connection(get_locomotor(system, params, frame), shape_range=…, grid=…)``, or in
        ``frame="minimum-perturbation"`` that of the locomotor in its own frame.
    """
    from geomotion.locomotion import MINIMUM_PERTURBATION, build_connection
    from geomotion.systems.locomotors import get_locomotor

    span = None if shape_range is None else (float(shape_range[0]), float(shape_range[1]))
    items = tuple(sorted((params or {}).items()))
    key = _connection_key(system, items, frame, span, grid)
    if key not in _KEPT:
        derived = frame == MINIMUM_PERTURBATION
        locomotor = get_locomotor(system, dict(items) or None, None if derived else frame)
        conn = build_connection(
            locomotor,
            frame=MINIMUM_PERTURBATION if derived else None,
            shape_range=span,
            grid=grid,
        )
        # evaluated once here, so that its generated code is loaded before a pool forks
        conn.values(np.full((1, conn.dim), 0.5 * sum(conn.shape_range)))
        _KEPT[key] = conn
    return _KEPT[key]


def _built(system: str, **options: Any) -> Any:
    """A pool worker's connection (sent back whole: :func:`shared_connections`)."""
    return shared_connection(system, **options)


def shared_connections(systems: Sequence[str], calls: Sequence[Call] = ()) -> list[Any]:
    """Build the tabulated connections of ``systems`` not kept yet and make ``calls``, side by side.

    A tabulation (the coupled fluid's boundary elements) takes seconds when the disk cache is
    cold, so the tabulations start first and ``calls`` (which should not need them) share the
    pool with them; the closed-form connections are built at once where they are asked for.

    Parameters
    ----------
    systems : sequence of str
        Catalogue names (each in its own frame, default parameters).
    calls : sequence of (callable, mapping)
        Further calls for the same pool (:func:`shared_calls`).

    Returns
    -------
    list
        The values of ``calls``.
    """
    from geomotion.systems.locomotors import get_locomotor

    todo = [
        s
        for s in dict.fromkeys(systems)
        if get_locomotor(s).tabulated and _connection_key(s) not in _KEPT
    ]
    values = shared_calls([*((_built, {"system": s}) for s in todo), *calls])
    for system, conn in zip(todo, values, strict=False):
        _KEPT[_connection_key(system)] = conn
    return values[len(todo) :]


def circle_displacement(
    system: str,
    centre: Sequence[float],
    radius: float,
    frame: str | None = None,
    grid: int | None = None,
) -> Any:
    """Exact and Stokes displacement of a clockwise circle (a shareable call).

    Parameters
    ----------
    system : str
        Catalogue name.
    centre : (float, float)
        Centre of the circle, shape units.
    radius : float
        Its radius.
    frame, grid : optional
        :func:`shared_connection`'s.

    Returns
    -------
    DisplacementResult
        :func:`~geomotion.locomotion.reconstruction.displacement` of the circle.
    """
    from geomotion.locomotion import CircleGait, displacement

    conn = shared_connection(system, frame=frame, grid=grid)
    return displacement(conn, CircleGait(list(centre), radius, clockwise=True))


def optimum_from_circle(
    system: str,
    centre: Sequence[float],
    radius: float,
    *,
    params: Mapping[str, Any] | None = None,
    frame: str | None = None,
    grid: int | None = None,
    shape_range: Sequence[float] | None = None,
    waypoints: int = 16,
    **options: Any,
) -> dict[str, Any]:
    """An optimal gait from a clockwise circle (a shareable call).

    Parameters
    ----------
    system : str
        Catalogue name.
    centre : (float, float)
        Centre of the starting circle.
    radius : float
        Its radius.
    params, frame, grid : optional
        :func:`shared_connection`'s.
    shape_range : (float, float), optional
        The connection's box (:func:`shared_connection`) and the optimiser's bounds.
    waypoints : int
        Waypoints of the start.
    **options
        ``objective``, ``direction``, ``cost``, ``max_waypoints`` of
        :func:`~geomotion.locomotion.gait_optimizer.optimize_gait`.

    Returns
    -------
    dict
        ``result`` (the :class:`~geomotion.locomotion.gait_result.GaitResult`) and ``wall_s``
        (seconds the optimisation took).
    """
    import time

    from geomotion.locomotion import CircleGait, PacedGait
    from geomotion.locomotion.gait_optimizer import optimize_gait

    conn = shared_connection(system, params=params, frame=frame, shape_range=shape_range, grid=grid)
    start = PacedGait.from_gait(CircleGait(list(centre), radius, clockwise=True), waypoints)
    if shape_range is not None:
        options["shape_range"] = (float(shape_range[0]), float(shape_range[1]))
    t0 = time.perf_counter()
    result = optimize_gait(conn, start, **options)
    return {"result": result, "wall_s": time.perf_counter() - t0}


def optimum_call(
    system: str,
    centre: Sequence[float],
    radius: float,
    *,
    objective: str = "efficiency",
    direction: str = "x",
    cost: str = "pathlength",
    max_waypoints: int | None = None,
    **connection: Any,
) -> Call:
    """The :func:`optimum_from_circle` call of an optimisation, in one spelling.

    Every option is named (the optimiser's defaults too, the catalogue's own frame by name), so
    that two studies asking for the same optimisation ask for the same call.

    Parameters
    ----------
    system : str
        Catalogue name.
    centre : (float, float)
        Centre of the starting circle.
    radius : float
        Its radius.
    objective, direction, cost : str
        :func:`~geomotion.locomotion.gait_optimizer.optimize_gait`'s.
    max_waypoints : int, optional
        Its refinement cap.
    **connection
        ``params``, ``frame``, ``grid``, ``shape_range`` (:func:`optimum_from_circle`); unset
        ones are left out.

    Returns
    -------
    (callable, dict)
        The call, for :func:`shared_calls`.
    """
    from geomotion.systems.locomotors import LOCOMOTORS

    kwargs = {k: v for k, v in connection.items() if v is not None}
    kwargs.setdefault("frame", LOCOMOTORS[system].frame)
    kwargs.update(
        system=system,
        centre=[float(c) for c in centre],
        radius=float(radius),
        objective=objective,
        direction=direction,
        cost=cost,
        max_waypoints=max_waypoints,
    )
    return (optimum_from_circle, kwargs)


def flow_on_circle(system: str, centre: Sequence[float], radius: float) -> dict[str, Any]:
    """The soap-bubble flow (eq. 4.16) from a clockwise circle of 16 waypoints (shareable).

    Parameters
    ----------
    system : str
        Catalogue name (its own frame).
    centre : (float, float)
        Centre of the starting circle.
    radius : float
        Its radius.

    Returns
    -------
    dict
        ``result`` (:func:`~geomotion.locomotion.soap_bubble.soap_bubble_flow`'s) and
        ``wall_s``.
    """
    import time

    from geomotion.locomotion import CircleGait, PacedGait
    from geomotion.locomotion.soap_bubble import soap_bubble_flow

    start = PacedGait.from_gait(CircleGait(list(centre), radius, clockwise=True), 16)
    conn = shared_connection(system)
    t0 = time.perf_counter()
    result = soap_bubble_flow(conn, start)
    return {"result": result, "wall_s": time.perf_counter() - t0}


def clear_shared_work() -> None:
    """Forget every kept value and connection (the next calls compute again)."""
    _KEPT.clear()


def shared_work_size() -> int:
    """How many values and connections are kept.

    Returns
    -------
    int
    """
    return len(_KEPT)
