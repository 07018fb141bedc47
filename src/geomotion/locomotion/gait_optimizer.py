"""Maximum-displacement and maximum-efficiency gaits from the geometry (§4.6).

The gait is a :class:`~geomotion.locomotion.paced_gait.PacedGait`: ``N`` waypoints evenly spaced
in time, joined by the trigonometric interpolant. :class:`~geomotion.locomotion.gait_problem.
GaitProblem` evaluates its displacement and cost with exact gradients; this module maximises
``|g| / cost`` (efficiency), ``|g|`` (displacement) or the Stokes ``∬D / cost``, eqs.
4.16–4.19, with SciPy's SLSQP (``method="nlp"``, :mod:`~geomotion.locomotion.gait_nlp`) or with
the dissertation's soap-bubble flow (``method="soap-bubble"``,
:mod:`~geomotion.locomotion.soap_bubble`). ``direction`` ``x`` / ``y`` maximises the norm of the
net translation subject to zero net rotation (invariant to the gait's start point and to
rotations of the body frame); ``theta`` maximises the net rotation in the sign of the initial
gait. The gait is kept inside the shape range along the whole curve, and simple:
star-shaped about its centroid and winding once. The waypoints are doubled from each optimum
until the objective changes by less than ``tol``. Every reported number is that of the
returned gait by :func:`~geomotion.locomotion.reconstruction.net_displacement` (the function
``displacement`` reports; adaptive Magnus, relative tolerance 1e-10).

Extending: any :class:`~geomotion.locomotion.Connection` can be optimised for the path-length
cost; the inertial cost needs a CasADi form of the metric, which a
:class:`~geomotion.mechanics.locomotor.Locomotor` declares with ``casadi_form = True`` and
:meth:`~geomotion.mechanics.locomotor.Locomotor.pfaffian_casadi` (tabulated connections have
one from their grid).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.blas import small_matrix_kernel
from geomotion.errors import GeomotionError, InvalidParameterError, SolverError
from geomotion.limits import check_size
from geomotion.locomotion._arguments import checked_connection, checked_span
from geomotion.locomotion._limits import (
    MAX_GAIT_ITERATIONS,
    check_optimizer_waypoints,
)
from geomotion.locomotion.connection import Connection, approximation_errors
from geomotion.locomotion.defaults import (  # re-exported
    GAIT_MAX_WAYPOINTS,
    GAIT_TOL,
    GAIT_WAYPOINTS,
)
from geomotion.locomotion.gait_costs import GaitCosts, gait_costs
from geomotion.locomotion.gait_nlp import BOUND_TOL, gait_magnitude, solve_gait_within_bounds
from geomotion.locomotion.gait_problem import GaitProblem, self_intersects
from geomotion.locomotion.gait_result import GaitProgress, GaitResult
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.locomotion.reconstruction import net_displacement, stokes_displacement
from geomotion.locomotion.soap_bubble import soap_bubble_flow
from geomotion.native_output import captured_native_output
from geomotion.results import require_finite
from geomotion.validation import bounded_scalar, whole_number

__all__ = [
    "GAIT_FRAME",
    "GAIT_MAX_WAYPOINTS",
    "GAIT_COSTS",
    "GAIT_DIRECTIONS",
    "GAIT_METHODS",
    "GAIT_OBJECTIVES",
    "GAIT_TOL",
    "GAIT_WAYPOINTS",
    "check_gait_curve",
    "optimize_gait",
]

#: what :func:`optimize_gait` can maximise: ``|g|``, ``|g|/cost``, or the dissertation's
#: Stokes estimate ``∬D`` of the displacement over the cost (eqs. 4.16–4.19)
GAIT_OBJECTIVES = ("displacement", "efficiency", "stokes")
#: body-velocity components a gait can be optimised for
GAIT_DIRECTIONS = ("x", "y", "theta")
#: gait costs: metric path length, or the mean-effort inertial cost C_ii
GAIT_COSTS = ("pathlength", "inertial")
#: solvers: SLSQP on the constrained problem, or the soap-bubble flow of eq. 4.16
GAIT_METHODS = ("nlp", "soap-bubble")
#: the body frame gaits are optimised in by default (the dissertation's, §4.6)
GAIT_FRAME = "minimum-perturbation"


_CHOICES = {
    "objective": GAIT_OBJECTIVES,
    "direction": GAIT_DIRECTIONS,
    "cost": GAIT_COSTS,
    "method": GAIT_METHODS,
}


def _refinement(tol: Any, max_waypoints: Any, count: int) -> tuple[float, int]:
    """``(tol, max_waypoints)`` checked: ``0 ≤ tol < 1`` and ``count ≤ max_waypoints ≤`` limit."""
    tol = bounded_scalar(tol, "tol", 0.0, 1.0, open_high=True)
    if max_waypoints is None:
        return tol, max(GAIT_MAX_WAYPOINTS, count)
    most = whole_number(max_waypoints, "max_waypoints", minimum=count)
    check_optimizer_waypoints(most, "`max_waypoints`")
    return tol, most


def _check_choices(**chosen: str) -> None:
    """Refuse an objective, direction, cost or method that :func:`optimize_gait` lacks."""
    for name, value in chosen.items():
        if value not in _CHOICES[name]:
            raise InvalidParameterError(f"{name} must be one of {', '.join(_CHOICES[name])}")


def _checked_start(initial: Any) -> PacedGait:
    """The optimiser's start: a :class:`PacedGait`; a :class:`Gait` is sampled at 16 waypoints."""
    from geomotion.locomotion.gaits import Gait

    if isinstance(initial, PacedGait):
        return initial
    if isinstance(initial, Gait):
        return PacedGait.from_gait(initial, GAIT_WAYPOINTS)
    raise InvalidParameterError(
        f"`initial` must be a PacedGait (e.g. circle_start(-1, 16, shape_range=(-2, 2))) or a "
        f"Gait, got {type(initial).__name__}"
    )


def _active_bounds(curve: FloatArray, lo: float, hi: float) -> list[dict[str, Any]]:
    """The shape bounds a gait ``(Q, n)`` touches (within 1e-6 of the range)."""
    tol = 1e-6 * (hi - lo)
    return [
        {"shape": var + 1, "side": side, "bound": float(bound)}
        for var in range(curve.shape[1])
        for side, bound in (("lower", lo), ("upper", hi))
        if np.any(np.abs(curve[:, var] - bound) < tol)
    ]


@small_matrix_kernel
def optimize_gait(
    connection: Connection,
    initial: PacedGait,
    *,
    objective: str = "efficiency",
    direction: str = "x",
    cost: str = "pathlength",
    shape_range: tuple[float, float] | None = None,
    max_iterations: int | None = None,
    method: str = "nlp",
    tol: float = GAIT_TOL,
    max_waypoints: int | None = None,
    progress: Callable[[GaitProgress], object] | None = None,
) -> GaitResult:
    """Maximum-displacement or maximum-efficiency gait from ``initial`` (§4.6, eqs. 4.16–4.17).

    ``method="nlp"`` solves the constrained problem with SLSQP; ``"soap-bubble"`` runs the
    dissertation's gradient flow (eq. 4.16, :func:`soap_bubble_flow`) on the same objective
    (bounds by projection, zero net rotation by a penalty; unsuccessful if it did not settle).

    Parameters
    ----------
    connection : Connection
        Two shape variables (module docstring for the inertial cost's requirement).
    initial : PacedGait
        The start, waypoints ``(N, 2)`` (rad); simple, inside the shape range, moving.
    objective : {'efficiency', 'displacement', 'stokes'}
        Maximise ``|g| / cost`` or ``|g|`` (exact), or the dissertation's ``∬D / cost``
        (eqs. 4.16–4.19: the Stokes estimate of the ``direction`` component, no rotation
        constraint); every reported displacement is the exact one of the returned gait.
    direction : {'x', 'y', 'theta'}
        ``x``/``y``: norm of the net translation with zero net rotation; ``theta``: rotation.
    cost : {'pathlength', 'inertial'}
        Metric path length, or the mean-effort cost ``C_ii``.
    shape_range : (float, float), optional
        Bounds of every shape variable (default: the connection's).
    max_iterations : int, optional
        Default 500 SLSQP iterations or 3000 flow steps.
    method : {'nlp', 'soap-bubble'}
        The solver.
    tol : float, optional
        Refinement tolerance: the waypoints are doubled (each solve starting from the previous
        optimum) until the exact objective changes by less than ``tol`` relative (default
        1e-4; 0 refines up to ``max_waypoints``).
    max_waypoints : int, optional
        Most waypoints the refinement may use (default 32; ceiling 64,
        ``GEOMOTION_MAX_GAIT_WAYPOINTS``); ``initial.count`` switches refinement off. The
        result says whether ``tol`` was met (:attr:`GaitResult.refined`).
    progress : callable, optional
        Called with a :class:`~geomotion.locomotion.gait_result.GaitProgress` after every
        solver iteration (in the calling thread; an exception it raises stops the
        optimisation and propagates).

    Returns
    -------
    GaitResult
        Every number is that of the returned gait, evaluated exactly
        (:func:`~geomotion.locomotion.reconstruction.net_displacement`, the function
        ``displacement`` reports). Raises :class:`SolverError` when the solver returns
        non-finite waypoints.
    """
    _check_choices(objective=objective, direction=direction, cost=cost, method=method)
    if objective == "stokes" and method != "nlp":
        raise InvalidParameterError(
            "objective 'stokes' is solved with method 'nlp' (the soap-bubble flow optimises "
            "the exact displacement)"
        )
    connection = checked_connection(connection)
    initial = _checked_start(initial)
    if shape_range is not None:
        shape_range = checked_span(shape_range, "shape_range")
    check_optimizer_waypoints(initial.count)
    if max_iterations is None:
        max_iterations = 500 if method == "nlp" else 3000
    if progress is not None and not callable(progress):
        raise InvalidParameterError(f"`progress` must be callable, got {type(progress).__name__}")
    max_iterations = whole_number(max_iterations, "max_iterations", minimum=None)
    if max_iterations < 1:
        raise InvalidParameterError(f"max_iterations must be at least 1, got {max_iterations}")
    check_size(
        int(max_iterations),
        "max_iterations",
        "GAIT_ITERATIONS",
        MAX_GAIT_ITERATIONS,
        "an iteration takes up to a second",
    )
    if initial.dim != connection.dim:
        raise InvalidParameterError(
            f"initial gait has {initial.dim} shape variables, {connection.name} has "
            f"{connection.dim}"
        )
    # everything numerical runs with the native output captured: CasADi's warnings (the
    # compiled models, the inertial cost) never reach the terminal
    with captured_native_output():
        return _optimize(
            connection,
            initial,
            (objective, direction, cost, method),
            shape_range,
            int(max_iterations),
            _refinement(tol, max_waypoints, initial.count),
            progress,
        )


def _optimize(
    connection: Connection,
    initial: PacedGait,
    choices: tuple[str, str, str, str],
    shape_range: tuple[float, float] | None,
    max_iterations: int,
    refinement: tuple[float, int],
    progress: Callable[[GaitProgress], object] | None = None,
) -> GaitResult:
    """The optimisation proper, on checked arguments (see :func:`optimize_gait`).

    Solves at ``initial.count`` waypoints, then again at twice as many from the optimum (the
    same curve resampled) until the exact objective changes by less than ``tol`` relative or
    the next count would exceed ``max_waypoints``.
    """
    objective, direction, cost, method = choices
    tol, max_waypoints = refinement
    bounds = shape_range or connection.shape_range
    _check_start(connection, initial, bounds)
    initial_g = net_displacement(connection, initial.as_gait())
    scale = gait_magnitude(initial_g, direction)
    if scale < 1e-9:
        raise InvalidParameterError(
            f"the initial gait produces no net {direction} motion; efficiency is undefined "
            "(move or enlarge it)"
        )
    cost0, _ = GaitProblem(connection, initial.count, shape_range=shape_range).cost(
        cost, initial.waypoints
    )
    levels: list[_Level] = []
    start = initial
    while True:
        try:
            level = _solve_level(
                connection,
                start,
                choices,
                shape_range,
                max_iterations,
                (initial_g, cost0),
                _level_reporter(progress, start.count, len(levels)),
            )
        except GeomotionError as exc:
            if not levels:
                raise
            # a refinement whose iterates leave the model's domain: keep the last optimum
            return _result(
                connection,
                choices,
                levels[-1],
                levels,
                (initial_g, cost0),
                bounds,
                tol,
                note=f"refining to {start.count} waypoints failed: {exc}",
            )
        if not level.success and levels:
            previous = levels[-1]
            levels.append(level)
            return _result(
                connection,
                choices,
                previous,
                levels,
                (initial_g, cost0),
                bounds,
                tol,
                note=f"refining to {level.gait.count} waypoints failed: {level.status}",
            )
        levels.append(level)
        converged = len(levels) > 1 and _change(levels) < tol
        if not level.success or converged or 2 * level.gait.count > max_waypoints:
            return _result(connection, choices, level, levels, (initial_g, cost0), bounds, tol)
        start = PacedGait.from_gait(level.gait.as_gait(), 2 * level.gait.count)


def _level_reporter(
    progress: Callable[[GaitProgress], object] | None, waypoints: int, level: int
) -> Callable[[int, float], object] | None:
    """The solver's ``(iteration, value)`` report as a :class:`GaitProgress` of one level."""
    if progress is None:
        return None
    return lambda iteration, value: progress(GaitProgress(waypoints, level, iteration, value))


@dataclass(frozen=True)
class _Level:
    """One solve of the refinement: its gait, exact numbers and solver report."""

    gait: PacedGait
    displacement: FloatArray
    stokes: FloatArray | None
    costs: GaitCosts
    value: float
    iterations: int
    solve_time: float
    success: bool
    status: str
    curve: FloatArray  # the gait at the problem's quadrature nodes
    crossing: bool
    excess: float  # how far the continuous gait leaves the bounds (0 within BOUND_TOL)


def _check_start(connection: Connection, initial: PacedGait, bounds: tuple[float, float]) -> None:
    """Refuse a start outside the shape bounds or one that crosses itself."""
    curve = GaitProblem(connection, initial.count, shape_range=bounds).curve(initial.waypoints)
    check_gait_curve(connection, curve, bounds, "the initial gait")


def check_gait_curve(
    connection: Connection,
    curve: FloatArray,
    bounds: tuple[float, float] | None = None,
    what: str = "the gait",
) -> None:
    """Refuse a closed gait that leaves the shape bounds or crosses itself.

    Parameters
    ----------
    connection : Connection
        The system (its name and default shape range).
    curve : ndarray, shape=(Q, 2)
        Points along the closed gait (rad, or rad/m), the closing edge implied.
    bounds : (float, float), optional
        Bounds of every shape variable (default: the connection's).
    what : str
        How the message names the gait.

    Raises
    ------
    InvalidParameterError
        With the message the optimizer gives.
    """
    lo, hi = bounds or connection.shape_range
    if np.any(curve < lo - 1e-12) or np.any(curve > hi + 1e-12):
        raise InvalidParameterError(
            f"{what} leaves the valid shape range [{lo:g}, {hi:g}] of {connection.name}"
        )
    if self_intersects(curve):
        raise InvalidParameterError(f"{what} crosses itself; start from a simple curve")


def _objective_value(
    objective: str, g: FloatArray, stokes: FloatArray | None, direction: str, cost: float
) -> float:
    """The objective of a returned gait: ``|g|``, ``|g| / cost`` or ``|∬D_direction| / cost``."""
    if objective == "stokes" and stokes is not None:
        return abs(float(stokes[GAIT_DIRECTIONS.index(direction)])) / cost
    moved = gait_magnitude(g, direction)
    return moved if objective == "displacement" else moved / cost


def _change(levels: list[_Level]) -> float:
    """Relative change of the exact objective between the last two refinement levels."""
    a, b = levels[-2].value, levels[-1].value
    return abs(b - a) / max(abs(b), 1e-300)


def _solve_level(
    connection: Connection,
    start: PacedGait,
    choices: tuple[str, str, str, str],
    shape_range: tuple[float, float] | None,
    max_iterations: int,
    reference: tuple[FloatArray, float],
    report: Callable[[int, float], object] | None = None,
) -> _Level:
    """Optimise at ``start.count`` waypoints and evaluate the optimum exactly."""
    objective, direction, cost, method = choices
    problem = GaitProblem(connection, start.count, shape_range=shape_range)
    initial_g, cost0 = reference
    t0 = time.perf_counter()
    if method == "nlp":
        waypoints, iterations, success, status = solve_gait_within_bounds(
            problem, start.waypoints, (initial_g, cost0), choices, max_iterations, report
        )
    else:
        flowed = soap_bubble_flow(
            connection,
            start,
            objective=objective,
            direction=direction,
            cost=cost,
            max_iterations=max_iterations,
            shape_range=shape_range,
            report=report,
        )
        waypoints, iterations = flowed.gait.waypoints, flowed.iterations
        success, status = flowed.converged, flowed.message
    solve_time = time.perf_counter() - t0
    if not np.all(np.isfinite(waypoints)):
        raise SolverError(f"gait optimisation failed: {status}")
    final = PacedGait(waypoints, 1.0)
    exact = net_displacement(connection, final.as_gait())
    costs = gait_costs(connection, final)
    curve = problem.curve(final.waypoints)
    crossing = self_intersects(curve)
    if crossing and success:
        success, status = False, "the optimised gait crosses itself"
    lo, hi = problem.bounds
    excess = problem.bound_excess(final.waypoints)[0]
    stokes = stokes_displacement(connection, final.as_gait()) if objective == "stokes" else None
    value = _objective_value(objective, exact, stokes, direction, float(costs.optimised(cost)))
    return _Level(
        final,
        exact,
        stokes,
        costs,
        value,
        int(iterations),
        solve_time,
        bool(success),
        status,
        curve,
        crossing,
        excess if excess > BOUND_TOL * (hi - lo) else 0.0,
    )


def _result(
    connection: Connection,
    choices: tuple[str, str, str, str],
    level: _Level,
    levels: list[_Level],
    reference: tuple[FloatArray, float],
    bounds: tuple[float, float],
    tol: float,
    note: str = "",
) -> GaitResult:
    """The :class:`GaitResult` of ``level``, with the refinement history ``levels``."""
    objective, direction, cost, method = choices
    initial_g, cost0 = reference
    index = next(k for k, item in enumerate(levels) if item is level)
    error = _change(levels[: index + 1]) if index > 0 else None
    status = level.status + (f"; {note}" if note else "")
    value = float(level.costs.optimised(cost))
    result = GaitResult(
        system=connection.name,
        frame=connection.frame,
        objective=objective,
        direction=direction,
        cost_name=cost,
        gait=level.gait,
        displacement=level.displacement,
        costs=level.costs,
        cost=value,
        efficiency=gait_magnitude(level.displacement, direction) / value,
        active_bounds=_active_bounds(level.curve, *bounds),
        iterations=sum(item.iterations for item in levels),
        solve_time_s=sum(item.solve_time for item in levels),
        success=level.success,
        status=status,
        self_intersecting=level.crossing,
        initial_efficiency=gait_magnitude(initial_g, direction) / cost0,
        initial_displacement=initial_g,
        method=method,
        refinement=[
            {"waypoints": item.gait.count, "objective": item.value, "success": item.success}
            for item in levels
        ],
        discretisation_error=error,
        tol=tol,
        accuracy=approximation_errors(connection),
        bound_excess=level.excess,
        stokes_displacement=level.stokes,
    )
    return require_finite(result, "the gait optimiser")
