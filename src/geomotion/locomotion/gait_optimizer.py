"""Maximum-displacement and maximum-efficiency gaits from the geometry (§4.6).

The gait is a :class:`~geomotion.locomotion.paced_gait.PacedGait`: ``N`` waypoints evenly spaced
in time, joined by the trigonometric interpolant. :class:`~geomotion.locomotion.gait_problem.
GaitProblem` evaluates its displacement and cost with exact gradients; this module maximises
``|g| / cost`` (efficiency) or ``|g|`` (displacement), eqs. 4.16–4.17, with SciPy's SLSQP
(``method="nlp"``) or with the dissertation's soap-bubble flow (``method="soap-bubble"``,
:mod:`~geomotion.locomotion.soap_bubble`). ``direction`` ``x`` / ``y`` maximises the norm of the
net translation subject to zero net rotation (invariant to the gait's start point and to
rotations of the body frame); ``theta`` maximises the net rotation in the sign of the initial
gait. The gait is kept inside the shape range at every quadrature node, and simple:
star-shaped about its centroid and winding once. The optimum is re-evaluated with the
adaptive integrator (relative tolerance 1e-8).

Extending: any :class:`~geomotion.locomotion.Connection` can be optimised for the path-length
cost; the inertial cost needs a CasADi form of the metric, which a
:class:`~geomotion.mechanics.locomotor.Locomotor` declares with ``casadi_form = True`` and
:meth:`~geomotion.mechanics.locomotor.Locomotor.pfaffian_casadi` (tabulated connections have
one from their grid).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import minimize

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.limits import check_size
from geomotion.locomotion._arguments import checked_connection, checked_span
from geomotion.locomotion._limits import MAX_GAIT_ITERATIONS, check_optimizer_waypoints
from geomotion.locomotion.connection import Connection
from geomotion.locomotion.gait_costs import GaitCosts, gait_costs
from geomotion.locomotion.gait_problem import REPORT_RTOL, GaitProblem, self_intersects
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.locomotion.reconstruction import exact_displacement
from geomotion.locomotion.soap_bubble import soap_bubble_flow
from geomotion.native_output import captured_native_output
from geomotion.results import require_finite
from geomotion.validation import whole_number

__all__ = [
    "GAIT_FRAME",
    "GAIT_COSTS",
    "GAIT_DIRECTIONS",
    "GAIT_METHODS",
    "GAIT_OBJECTIVES",
    "GAIT_WAYPOINTS",
    "GaitResult",
    "optimize_gait",
]

#: what :func:`optimize_gait` can maximise
GAIT_OBJECTIVES = ("displacement", "efficiency")
#: body-velocity components a gait can be optimised for
GAIT_DIRECTIONS = ("x", "y", "theta")
#: gait costs: metric path length, or the mean-effort inertial cost C_ii
GAIT_COSTS = ("pathlength", "inertial")
#: solvers: SLSQP on the constrained problem, or the soap-bubble flow of eq. 4.16
GAIT_METHODS = ("nlp", "soap-bubble")
#: the body frame gaits are optimised in by default (the dissertation's, §4.6)
GAIT_FRAME = "minimum-perturbation"
#: waypoints of the optimizer's starting gait (``geomotion gait``'s default)
GAIT_WAYPOINTS = 16


@dataclass(frozen=True)
class GaitResult:
    """An optimised gait with its exact displacement, costs and solver report (§4.6).

    Attributes
    ----------
    system, frame : str
        Model name and body frame.
    objective, direction, cost_name, method : str
        What was optimised (``displacement``/``efficiency``, ``x``/``y``/``theta``,
        ``pathlength``/``inertial``, ``nlp``/``soap-bubble``).
    gait : PacedGait
        The optimised waypoints ``(N, n)`` over a unit period.
    displacement : ndarray, shape=(3,)
        Net ``(x, y, θ)`` of one cycle (m, m, rad), adaptive reconstruction.
    costs : GaitCosts
        All costs of the optimised gait.
    cost : float
        The optimised cost (metric length, or ``C_ii``).
    efficiency : float
        ``|g| / cost`` (eq. 4.16).
    active_bounds : list of dict
        Shape bounds the gait touches.
    iterations : int
        Solver iterations or flow steps.
    solve_time_s : float
        Wall time, s.
    success : bool
        Whether the solver converged and the gait is simple.
    status : str
        The solver's message (also :attr:`message`).
    self_intersecting : bool
        Whether the gait crosses itself.
    initial_efficiency : float
        Efficiency of the start.
    initial_displacement : ndarray, shape=(3,)
        Net displacement of the start.
    """

    system: str
    frame: str
    objective: str
    direction: str
    cost_name: str
    gait: PacedGait
    displacement: FloatArray
    costs: GaitCosts
    cost: float
    efficiency: float
    active_bounds: list[dict[str, Any]]
    iterations: int
    solve_time_s: float
    success: bool
    status: str
    self_intersecting: bool
    initial_efficiency: float
    initial_displacement: FloatArray
    method: str = "nlp"

    @property
    def message(self) -> str:
        """The solver's status in words (the protocol name of :attr:`status`).

        Returns
        -------
        str
        """
        return self.status

    def summary(self) -> str:
        """The text ``geomotion gait`` prints.

        Returns
        -------
        str
        """
        g = self.displacement
        lines = [
            f"{self.system} ({self.frame}): max {self.objective} in {self.direction}, "
            f"{self.cost_name} cost, {self.method}: "
            f"{self.iterations} iterations in {self.solve_time_s:.2f} s",
            f"  displacement (x, y, θ) = ({g[0]:.6g}, {g[1]:.6g}, {g[2]:.6g})",
            f"  cost {self.cost:.6g}, efficiency {self.efficiency:.6g} "
            f"(initial {self.initial_efficiency:.6g})",
        ]
        if self.active_bounds:
            lines.append(f"  active shape bounds: {self.active_bounds}")
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for ``--json``.

        Returns
        -------
        dict
            Settings, ``displacement``, ``cost``, ``efficiency``, the waypoints and times,
            the solver report and (inertial cost) ``cost_pointwise``/``cost_mean_effort``.
        """
        out = {
            "system": self.system,
            "frame": self.frame,
            "objective": self.objective,
            "direction": self.direction,
            "cost_name": self.cost_name,
            "displacement": [float(v) for v in self.displacement],
            "cost": self.cost,
            "efficiency": self.efficiency,
            "waypoints": self.gait.waypoints.tolist(),
            "times": self.gait.times.tolist(),
            "period": self.gait.period,
            "active_bounds": self.active_bounds,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
            "success": self.success,
            "status": self.status,
            "self_intersecting": self.self_intersecting,
            "initial_efficiency": self.initial_efficiency,
            "initial_displacement": [float(v) for v in self.initial_displacement],
            "path_length": self.costs.path_length,
            "method": self.method,
        }
        if self.cost_name == "inertial":
            out["cost_pointwise"] = self.costs.cost_pointwise
            out["cost_mean_effort"] = self.costs.cost_mean_effort
        return out


_CHOICES = {
    "objective": GAIT_OBJECTIVES,
    "direction": GAIT_DIRECTIONS,
    "cost": GAIT_COSTS,
    "method": GAIT_METHODS,
}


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


def _magnitude(g: FloatArray, direction: str) -> float:
    return float(np.hypot(g[0], g[1]) if direction in ("x", "y") else abs(g[2]))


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
    objective : {'efficiency', 'displacement'}
        Maximise ``|g| / cost`` or ``|g|``.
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

    Returns
    -------
    GaitResult
        Raises :class:`SolverError` when the solver returns non-finite waypoints.
    """
    _check_choices(objective=objective, direction=direction, cost=cost, method=method)
    connection = checked_connection(connection)
    initial = _checked_start(initial)
    if shape_range is not None:
        shape_range = checked_span(shape_range, "shape_range")
    check_optimizer_waypoints(initial.count)
    if max_iterations is None:
        max_iterations = 500 if method == "nlp" else 3000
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
        )


def _optimize(
    connection: Connection,
    initial: PacedGait,
    choices: tuple[str, str, str, str],
    shape_range: tuple[float, float] | None,
    max_iterations: int,
) -> GaitResult:
    """The optimisation proper, on checked arguments (see :func:`optimize_gait`)."""
    objective, direction, cost, method = choices
    problem = GaitProblem(connection, initial.count, shape_range=shape_range)
    lo, hi = problem.bounds
    w0 = initial.waypoints
    start_curve = problem.curve(w0)
    if np.any(start_curve < lo - 1e-12) or np.any(start_curve > hi + 1e-12):
        raise InvalidParameterError(
            f"the initial gait leaves the valid shape range [{lo:g}, {hi:g}] of {connection.name}"
        )
    if self_intersects(start_curve):
        raise InvalidParameterError("the initial gait crosses itself; start from a simple curve")
    initial_g = exact_displacement(connection, initial.as_gait(), rtol=REPORT_RTOL)
    scale = _magnitude(initial_g, direction)
    if scale < 1e-9:
        raise InvalidParameterError(
            f"the initial gait produces no net {direction} motion; efficiency is undefined "
            "(move or enlarge it)"
        )
    cost0, _ = problem.cost(cost, w0)
    t0 = time.perf_counter()
    if method == "nlp":
        waypoints, iterations, success, status = _solve_nlp(
            problem, w0, initial_g, cost0, objective, direction, cost, max_iterations
        )
    else:
        flowed = soap_bubble_flow(
            connection,
            initial,
            objective=objective,
            direction=direction,
            cost=cost,
            max_iterations=max_iterations,
            shape_range=shape_range,
        )
        waypoints, iterations = flowed.gait.waypoints, flowed.iterations
        success = flowed.converged
        status = flowed.message
    solve_time = time.perf_counter() - t0
    if not np.all(np.isfinite(waypoints)):
        raise SolverError(f"gait optimisation failed: {status}")
    final = PacedGait(waypoints, 1.0)
    exact = exact_displacement(connection, final.as_gait(), rtol=REPORT_RTOL)
    costs = gait_costs(connection, final)
    value = costs.optimised(cost)
    curve = problem.curve(final.waypoints)
    crossing = self_intersects(curve)
    if crossing and success:
        success, status = False, "the optimised gait crosses itself"
    active = _active_bounds(curve, lo, hi)
    result = GaitResult(
        system=connection.name,
        frame=connection.frame,
        objective=objective,
        direction=direction,
        cost_name=cost,
        gait=final,
        displacement=exact,
        costs=costs,
        cost=float(value),
        efficiency=_magnitude(exact, direction) / float(value),
        active_bounds=active,
        iterations=int(iterations),
        solve_time_s=solve_time,
        success=bool(success),
        status=status,
        self_intersecting=crossing,
        initial_efficiency=scale / cost0,
        initial_displacement=initial_g,
        method=method,
    )
    return require_finite(result, "the gait optimiser")


def _solve_nlp(
    problem: GaitProblem,
    w0: FloatArray,
    initial_g: FloatArray,
    cost0: float,
    objective: str,
    direction: str,
    cost: str,
    max_iterations: int,
) -> tuple[FloatArray, int, bool, str]:
    """SLSQP on the discrete problem: simple, inside the bounds, no net rotation for x/y.

    ``initial_g`` and ``cost0`` are the start's displacement and cost (they scale the objective).
    """
    lo, hi = problem.bounds
    scale = _magnitude(initial_g, direction)
    sign = float(np.sign(initial_g[2])) if direction == "theta" else 1.0
    orientation = float(np.sign(PacedGait(w0, 1.0).as_gait().signed_area()) or 1.0)
    shape = w0.shape

    def moved(w: FloatArray) -> tuple[float, FloatArray]:
        value, grad = problem.moved(w, direction)
        return sign * value, sign * grad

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

    bound_jacobian = np.vstack([problem.curve_jacobian, -problem.curve_jacobian])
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
            "fun": lambda x: np.concatenate(
                [
                    (problem.curve(x.reshape(shape)) - lo).ravel(),
                    (hi - problem.curve(x.reshape(shape))).ravel(),
                ]
            ),
            "jac": lambda x: bound_jacobian,
        },
    ]
    if direction != "theta":
        constraints.append(
            {
                "type": "eq",
                "fun": lambda x: np.array([problem.displacement(x.reshape(shape))[0][2]]),
                "jac": lambda x: problem.displacement(x.reshape(shape))[1][2].reshape(1, -1),
            }
        )
    sol = minimize(
        fun,
        w0.ravel(),
        jac=True,
        method="SLSQP",
        constraints=constraints,
        options={"maxiter": int(max_iterations), "ftol": 1e-10},
    )
    return sol.x.reshape(shape), int(sol.nit), bool(sol.success), str(sol.message)
