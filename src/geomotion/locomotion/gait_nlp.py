"""SLSQP on the discrete gait problem of §4.6, with the shape bounds on the continuous curve.

:func:`solve_gait_nlp` maximises ``|g|/cost``, ``|g|`` or the Stokes ``∬D/cost`` of a
:class:`~geomotion.locomotion.gait_problem.GaitProblem` with its exact gradients;
:func:`solve_gait_within_bounds` repeats it with the bounds also imposed where the
trigonometric curve bulged beyond them between the constraint nodes.
:mod:`~geomotion.locomotion.gait_optimizer` calls them and evaluates the answer exactly.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.optimize import minimize

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError
from geomotion.locomotion.gait_problem import GaitProblem
from geomotion.locomotion.paced_gait import PacedGait

__all__ = ["BOUND_TOL", "gait_magnitude", "solve_gait_nlp", "solve_gait_within_bounds"]

#: the body-velocity components, in the order of a displacement ``(x, y, θ)``
_COMPONENTS = ("x", "y", "theta")


def gait_magnitude(g: FloatArray, direction: str) -> float:
    """How far a displacement moves in ``direction``: the translation's norm, or ``|θ|``.

    Parameters
    ----------
    g : ndarray, shape=(3,)
        ``(x, y, θ)`` (m, m, rad).
    direction : {'x', 'y', 'theta'}
        ``x``/``y``: the norm of the translation; ``theta``: the rotation.

    Returns
    -------
    float
    """
    return float(np.hypot(g[0], g[1]) if direction in ("x", "y") else abs(g[2]))


#: how far (relative to the shape range) the continuous gait may leave its bounds unreported
BOUND_TOL = 1e-9
#: SLSQP's objective (and the zero-rotation residual) at a trial point outside the model's
#: domain: far above any attainable value (the objective is a ratio to the start's, ≈ −1), so
#: the line search steps back
_PENALTY = 1e6


def _outside_domain(
    fallback: Callable[[FloatArray], Any],
) -> Callable[[Callable[[FloatArray], Any]], Callable[[FloatArray], Any]]:
    """Evaluate ``fallback`` instead where the model refuses the trial shapes.

    SLSQP's line search may try a step whose curve leaves the connection's domain (a
    locomotor refuses shapes beyond ten times its range; a singular locked inertia); the
    iterates it accepts never do (the penalty rejects such steps, and the start is checked).
    """

    def wrap(function: Callable[[FloatArray], Any]) -> Callable[[FloatArray], Any]:
        def guarded(x: FloatArray) -> Any:
            try:
                return function(x)
            except (InvalidParameterError, SingularConfigurationError):
                return fallback(x)

        return guarded

    return wrap


#: rounds of adding the phases where the curve bulged beyond a bound between nodes
_BOUND_ROUNDS = 3


def solve_gait_within_bounds(
    problem: GaitProblem,
    w0: FloatArray,
    reference: tuple[FloatArray, float],
    choices: tuple[str, str, str, str],
    max_iterations: int,
    report: Callable[[int, float], object] | None = None,
) -> tuple[FloatArray, int, bool, str]:
    """SLSQP, then again with the bounds also where the continuous curve left them.

    The bounds are constraints at the quadrature nodes; between them the trigonometric curve
    of a bound-pressing optimum bulges out. Each round adds the phases of those bulges (an
    exchange method for the semi-infinite constraint), at most three times, until the whole
    curve is inside to :data:`BOUND_TOL` of the range; the result reports what is left
    (:attr:`~geomotion.locomotion.gait_result.GaitResult.bound_excess`).

    Parameters
    ----------
    problem : GaitProblem
        The discrete problem (its bounds).
    w0 : ndarray, shape=(N, n)
        Starting waypoints.
    reference : (ndarray, float)
        The initial gait's displacement and cost (they scale the objective).
    choices : tuple of str
        Objective, direction, cost and method.
    max_iterations : int
        SLSQP iterations per round.
    report : callable, optional
        Called after every iteration with the iterations so far (summed over the rounds) and
        the objective over the initial gait's.

    Returns
    -------
    waypoints : ndarray, shape=(N, n)
    iterations : int
        Summed over the rounds.
    success : bool
    status : str
    """
    objective, direction, cost, _ = choices
    initial_g, cost0 = reference
    lo, hi = problem.bounds
    extra = np.zeros(0)
    w, total = w0, 0
    for _ in range(_BOUND_ROUNDS):
        w, iterations, success, status = solve_gait_nlp(
            problem,
            w,
            initial_g,
            cost0,
            objective,
            direction,
            cost,
            max_iterations,
            extra,
            _offset(report, total),
        )
        total += iterations
        excess, times = problem.bound_excess(w)
        if excess <= BOUND_TOL * (hi - lo) or not success:
            break
        extra = np.concatenate([extra, times])
    return w, total, success, status


def _offset(
    report: Callable[[int, float], object] | None, done: int
) -> Callable[[int, float], object] | None:
    """``report`` with the iterations of earlier rounds added."""
    if report is None:
        return None
    return lambda iteration, value: report(done + iteration, value)


def solve_gait_nlp(
    problem: GaitProblem,
    w0: FloatArray,
    initial_g: FloatArray,
    cost0: float,
    objective: str,
    direction: str,
    cost: str,
    max_iterations: int,
    extra_times: FloatArray | None = None,
    report: Callable[[int, float], object] | None = None,
) -> tuple[FloatArray, int, bool, str]:
    """SLSQP on the discrete problem: simple, inside the bounds, no net rotation for x/y.

    ``initial_g`` and ``cost0`` are the start's displacement and cost (they scale the
    objective); the bounds hold at the quadrature nodes and at ``extra_times``.

    Parameters
    ----------
    problem : GaitProblem
        The discrete problem.
    w0 : ndarray, shape=(N, n)
        Starting waypoints.
    initial_g : ndarray, shape=(3,)
        The initial gait's displacement.
    cost0 : float
        The initial gait's cost.
    objective, direction, cost : str
        As :func:`~geomotion.locomotion.gait_optimizer.optimize_gait`.
    max_iterations : int
        SLSQP iterations.
    extra_times : ndarray, optional
        Further phases at which the bounds hold.
    report : callable, optional
        Called after every iteration with its number and the objective over the initial
        gait's (the SLSQP objective is that ratio, negated).

    Returns
    -------
    waypoints : ndarray, shape=(N, n)
    iterations : int
    success : bool
    status : str
    """
    scale = gait_magnitude(initial_g, direction)
    sign = float(np.sign(initial_g[2])) if direction == "theta" else 1.0
    orientation = float(np.sign(PacedGait(w0, 1.0).as_gait().signed_area()) or 1.0)
    shape = w0.shape

    def moved(w: FloatArray) -> tuple[float, FloatArray]:
        value, grad = problem.moved(w, direction)
        return sign * value, sign * grad

    if objective == "stokes":
        component = _COMPONENTS.index(direction)
        start_value = float(problem.stokes(w0)[0][component])
        if abs(start_value) < 1e-12:
            raise InvalidParameterError(
                f"the initial gait encloses no Stokes {direction} displacement (∬D ≈ 0); "
                "move or enlarge it"
            )
        scale, sign = abs(start_value), float(np.sign(start_value))

        def moved(w: FloatArray) -> tuple[float, FloatArray]:
            value, grad = problem.stokes(w)
            return sign * float(value[component]), sign * grad[component]

    @_outside_domain(lambda x: (_PENALTY, np.zeros_like(x)))
    def fun(x: FloatArray) -> tuple[float, FloatArray]:
        w = x.reshape(shape)
        d, dd = moved(w)
        if objective == "displacement":
            return -d / scale, -dd.ravel() / scale
        c, dc = problem.cost(cost, w)
        eta = d / c
        deta = dd / c - d / c**2 * dc
        norm = scale / cost0
        return -eta / norm, -deta.ravel() / norm

    constraints = _constraints(
        problem, shape, orientation, extra_times, direction != "theta" and objective != "stokes"
    )
    count = [0]

    def callback(intermediate_result: Any) -> None:
        count[0] += 1
        if report is not None:
            report(count[0], -float(intermediate_result.fun))

    sol = minimize(
        fun,
        w0.ravel(),
        jac=True,
        method="SLSQP",
        constraints=constraints,
        options={"maxiter": int(max_iterations), "ftol": 1e-10},
        callback=callback,
    )
    return sol.x.reshape(shape), int(sol.nit), bool(sol.success), str(sol.message)


def _constraints(
    problem: GaitProblem,
    shape: tuple[int, ...],
    orientation: float,
    extra_times: FloatArray | None,
    no_rotation: bool,
) -> list[dict[str, Any]]:
    """SLSQP's constraints: star-shaped, inside the bounds, no net rotation.

    The bounds hold at the quadrature nodes and at ``extra_times``; the zero net rotation only
    with ``no_rotation``.
    """
    lo, hi = problem.bounds
    curve_at = problem.bound_matrix(problem.bound_times(extra_times))  # (K n, N n), constant
    bound_jacobian = np.vstack([curve_at, -curve_at])
    constraints: list[dict[str, Any]] = [
        {
            "type": "ineq",
            "fun": lambda x: problem.star_constraints(x.reshape(shape), orientation)[0],
            "jac": lambda x: problem.star_constraints(x.reshape(shape), orientation)[1].reshape(
                problem.quad, -1
            ),
        },
        {
            "type": "ineq",
            "fun": lambda x: np.concatenate([curve_at @ x - lo, hi - curve_at @ x]),
            "jac": lambda x: bound_jacobian,
        },
    ]
    if no_rotation:
        rotation = _outside_domain(lambda x: np.array([_PENALTY]))(
            lambda x: np.array([problem.displacement(x.reshape(shape))[0][2]])
        )
        rotation_jacobian = _outside_domain(lambda x: np.zeros((1, x.size)))(
            lambda x: problem.displacement(x.reshape(shape))[1][2].reshape(1, -1)
        )
        constraints.append({"type": "eq", "fun": rotation, "jac": rotation_jacobian})
    return constraints
