"""Pacing a point mass around a fixed racetrack (dissertation §2.2, fig. 2.1).

A point mass of mass ``m`` runs once around a closed racetrack made of two straights of length
``L`` joined by two semicircles of radius ``R``, in a fixed lap time ``T``, with the speed at the
end of the lap equal to the speed at its start. The path is fixed; only the speed profile
``v(s)`` along the arc length ``s`` is optimised, for three costs:

``'pathlength'``
    The length of the path in the kinetic-energy metric, ``∫ sqrt(m) v dt = sqrt(m) · length``.
    It does not depend on the speed profile at all, so the dissertation's answer is the
    constant-speed parametrisation ``v = length / T`` (zero tangential acceleration), which is the
    unique minimiser of the kinetic-energy form ``∫ v² dt`` under the lap-time constraint.
``'linear'`` (fig. 2.1c)
    ``∫ (|F_t| + |F_n|) dt = m ∫ (|a_t| + |κ| v²) dt = m ∫ (|dv/ds| + |κ| v) ds``, with the
    tangential acceleration ``a_t = v dv/ds`` and the normal acceleration ``κ v²``. Its optimum is
    a piecewise-constant speed, fast on the straights and slow in the curves, with speed jumps
    (spikes of the instantaneous cost) at the four straight/curve transitions.
``'squared'`` (fig. 2.1d)
    ``∫ (F_t² + F_n²) dt = m² ∫ (a_t² + (κ v²)²) dt = m² ∫ (v (dv/ds)² + κ² v³) ds``: the spikes
    are gone and the speed changes are spread out along the track.

The mass only scales the costs (``'linear'`` by ``m``, ``'squared'`` by ``m²``,
``'pathlength'`` by ``sqrt(m)``); it never changes the optimal speed profile.

Discretisation
--------------
The closed track is cut into ``N`` intervals by ``N`` nodes ``s_0 = 0 < s_1 < … < s_{N-1}``
(node ``N`` coincides with node 0). Each of the four pieces (straight, curve, straight, curve)
receives a whole number of equal intervals, in proportion to its length, so that nodes fall
exactly on the four transition points and the curvature is constant on every interval. The
decision variables are the node speeds ``v_i > 0``; the speed is linear in ``s`` on each
interval, and every integral uses the midpoint rule on the interval, with the interval mean
``v̄_k = (v_k + v_{k+1}) / 2`` and the slope ``Δv_k / Δs_k``:

* lap time ``Σ Δs_k / v̄_k = T`` (equality constraint);
* ``'linear'``: ``Σ (|Δv_k| + κ_k v̄_k Δs_k)``, made smooth by writing ``Δv_k = p_k - n_k`` with
  slack variables ``p_k, n_k ≥ 0`` and minimising ``Σ (p_k + n_k + κ_k v̄_k Δs_k)``;
* ``'squared'``: ``Σ (v̄_k Δv_k² / Δs_k + κ_k² v̄_k³ Δs_k)``.

The nonlinear programme is built with vectorised CasADi ``SX`` expressions and solved by IPOPT
with the exact Hessian.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Literal

import casadi
import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.limits import check_size
from geomotion.native_output import captured_native_output
from geomotion.planning.track import FIGURE_TRACK, Racetrack
from geomotion.validation import bounded_scalar, finite_scalar, positive_scalar

__all__ = [
    "RACETRACK_COSTS",
    "MIN_NODES",
    "PACING_NODES_LIMIT",
    "MEAN_SPEED_RANGE",
    "DEFAULT_LAP_TIME",
    "DEFAULT_PACING_NODES",
    "FIGURE_TRACK",
    "Cost",
    "PacingResult",
    "RacetrackComparison",
    "Racetrack",
    "pace_racetrack",
    "compare_racetrack_costs",
]

Cost = Literal["pathlength", "linear", "squared"]
"""The name of a pacing cost."""

RACETRACK_COSTS: tuple[str, ...] = ("pathlength", "linear", "squared")
"""The pacing costs :func:`pace_racetrack` accepts, in the order of fig. 2.1 (b)–(d)."""

DEFAULT_LAP_TIME = 10.0
"""Lap time T of fig. 2.1, s."""

DEFAULT_PACING_NODES = 400
"""Grid nodes around the lap."""

MIN_NODES = 12
"""The fewest grid nodes :func:`pace_racetrack` accepts."""

PACING_NODES_LIMIT = 20_000
"""Most grid nodes (``GEOMOTION_MAX_NODES``): 20 000 nodes solve in about 4 s per cost
(0.6 GB); at 100 000 IPOPT runs for minutes."""

MEAN_SPEED_RANGE = (1e-3, 1e4)
"""Allowed mean speed ``length / lap_time``, m/s: the scale-aware bound on the lap time (the
NLP is posed in absolute units, and outside it the speeds leave IPOPT's tolerances)."""


def _as_list(a: FloatArray) -> list[float]:
    return [float(x) for x in np.asarray(a, dtype=float).ravel()]


@dataclass(frozen=True, eq=False)
class PacingResult:
    """An optimal speed profile around a :class:`Racetrack`.

    Node quantities are given at the ``N`` grid nodes ``s_0 = 0 < … < s_{N-1}`` of one lap (node
    ``N`` would coincide with node 0). The discrete model carries its accelerations and costs on
    the intervals between nodes; the node values of ``tangential_acceleration``,
    ``normal_acceleration`` and ``cost_rate`` are the means of the two adjacent intervals' values,
    so a speed jump inside one interval shows up as a spike at its two end nodes.

    Attributes
    ----------
    cost : str
        The cost that was minimised: ``'pathlength'``, ``'linear'`` or ``'squared'``.
    track : Racetrack
        The track.
    lap_time : float
        Prescribed lap time ``T``, s.
    mass : float
        Mass of the point, kg.
    s : numpy.ndarray, shape (N,)
        Arc length of the nodes, m.
    t : numpy.ndarray, shape (N,)
        Time at which each node is reached, s (``t[0] = 0``; the lap closes at ``lap_time``).
    speed : numpy.ndarray, shape (N,)
        Speed at the nodes, m/s.
    tangential_acceleration : numpy.ndarray, shape (N,)
        Tangential acceleration ``a_t = v dv/ds``, m/s².
    normal_acceleration : numpy.ndarray, shape (N,)
        Normal (centripetal) acceleration ``κ v²``, m/s².
    cost_rate : numpy.ndarray, shape (N,)
        Instantaneous rate of the minimised cost per unit time: ``sqrt(m) v`` (m·kg^½/s) for
        ``'pathlength'``, ``m (|a_t| + |κ| v²)`` (N) for ``'linear'``, ``m² (a_t² + κ² v⁴)`` (N²)
        for ``'squared'``.
    total_cost : float
        The minimised cost over one lap (one of the three totals below).
    pathlength_cost : float
        ``∫ sqrt(m) v dt = sqrt(m) · length``, m·kg^½ (the same for every profile).
    linear_cost : float
        ``m ∫ (|a_t| + |κ| v²) dt`` of this profile, N·s.
    squared_cost : float
        ``m² ∫ (a_t² + κ² v⁴) dt`` of this profile, N²·s.
    success : bool
        Whether the solver reported success (always ``True`` for ``'pathlength'``, which is
        solved in closed form).
    message : str
        The solver's return status.
    solve_time_s : float
        Wall-clock time of the solve, s.
    iterations : int
        IPOPT iterations (0 for the closed-form ``'pathlength'`` answer).
    """

    cost: str
    track: Racetrack
    lap_time: float
    mass: float
    s: FloatArray
    t: FloatArray
    speed: FloatArray
    tangential_acceleration: FloatArray
    normal_acceleration: FloatArray
    cost_rate: FloatArray
    total_cost: float
    pathlength_cost: float
    linear_cost: float
    squared_cost: float
    success: bool
    message: str
    solve_time_s: float
    iterations: int = field(default=0)

    @property
    def nodes(self) -> int:
        """Number of grid nodes ``N``."""
        return int(self.s.size)

    def to_dict(self) -> dict[str, Any]:
        """The result as a JSON-safe dictionary of plain Python floats, ints, strings and lists.

        Returns
        -------
        dict
            Every attribute; the track becomes ``{'radius': R, 'straight_length': L}`` and the
            arrays become lists of floats.
        """
        return {
            "cost": str(self.cost),
            "track": {
                "radius": float(self.track.radius),
                "straight_length": float(self.track.straight_length),
            },
            "lap_time": float(self.lap_time),
            "mass": float(self.mass),
            "nodes": self.nodes,
            "s": _as_list(self.s),
            "t": _as_list(self.t),
            "speed": _as_list(self.speed),
            "tangential_acceleration": _as_list(self.tangential_acceleration),
            "normal_acceleration": _as_list(self.normal_acceleration),
            "cost_rate": _as_list(self.cost_rate),
            "total_cost": float(self.total_cost),
            "pathlength_cost": float(self.pathlength_cost),
            "linear_cost": float(self.linear_cost),
            "squared_cost": float(self.squared_cost),
            "success": bool(self.success),
            "message": str(self.message),
            "solve_time_s": float(self.solve_time_s),
            "iterations": int(self.iterations),
        }

    def summary(self) -> str:
        """One line: the cost, its lap total and the speed range.

        Returns
        -------
        str
        """
        return (
            f"{self.cost:<11} total {self.total_cost:.6g}  speed {self.speed.min():.4g}–"
            f"{self.speed.max():.4g} m/s"
        )


def _interval_curvature(track: Racetrack, s: FloatArray, ds: FloatArray) -> FloatArray:
    """Curvature on each interval (constant there, since nodes lie on the transitions)."""
    return track.curvature(s + 0.5 * ds)


def _build_result(
    track: Racetrack,
    lap_time: float,
    cost: str,
    mass: float,
    s: FloatArray,
    ds: FloatArray,
    v: FloatArray,
    *,
    success: bool,
    message: str,
    solve_time_s: float,
    iterations: int,
) -> PacingResult:
    """Evaluate every derived quantity of the node speeds ``v`` on the grid ``(s, ds)``."""
    kappa = _interval_curvature(track, s, ds)
    v_next = np.roll(v, -1)
    vbar = 0.5 * (v + v_next)
    dv = v_next - v
    dt = ds / vbar
    # Interval quantities (exact for the discrete model).
    at_k = vbar * dv / ds
    an_k = kappa * vbar**2
    linear_k = mass * (np.abs(dv) + np.abs(kappa) * vbar * ds)  # per interval, N·s
    squared_k = mass**2 * (vbar * dv**2 / ds + kappa**2 * vbar**3 * ds)  # per interval, N²·s
    rate_k = {
        "pathlength": math.sqrt(mass) * vbar,
        "linear": linear_k / dt,
        "squared": squared_k / dt,
    }[cost]

    def at_nodes(q: FloatArray) -> FloatArray:
        return 0.5 * (q + np.roll(q, 1))

    t = np.concatenate([[0.0], np.cumsum(dt)[:-1]])
    pathlength_cost = math.sqrt(mass) * track.length
    linear_cost = float(np.sum(linear_k))
    squared_cost = float(np.sum(squared_k))
    total = {"pathlength": pathlength_cost, "linear": linear_cost, "squared": squared_cost}[cost]
    arrays = {
        "s": s,
        "t": t,
        "speed": v,
        "tangential_acceleration": at_nodes(at_k),
        "normal_acceleration": at_nodes(an_k),
        "cost_rate": at_nodes(rate_k),
    }
    for a in arrays.values():
        a.setflags(write=False)
    return PacingResult(
        cost=cost,
        track=track,
        lap_time=lap_time,
        mass=mass,
        **arrays,
        total_cost=float(total),
        pathlength_cost=float(pathlength_cost),
        linear_cost=linear_cost,
        squared_cost=squared_cost,
        success=success,
        message=message,
        solve_time_s=solve_time_s,
        iterations=iterations,
    )


_IPOPT_OPTIONS: dict[str, Any] = {
    "print_time": 0,
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "ipopt.hessian_approximation": "exact",
    "ipopt.tol": 1e-10,
    "ipopt.constr_viol_tol": 1e-12,
    "ipopt.max_iter": 3000,
}


def _solve_speed_nlp(
    track: Racetrack,
    lap_time: float,
    cost: str,
    s: FloatArray,
    ds: FloatArray,
    v_init: FloatArray | None = None,
) -> tuple[FloatArray, bool, str, float, int]:
    """Solve the discrete pacing NLP with IPOPT for unit mass.

    ``cost`` is ``'linear'``, ``'squared'`` or ``'energy'`` (``∫ v² dt = Σ v̄_k Δs_k``, whose
    minimiser is the constant speed: the consistency check of the ``'pathlength'`` answer).

    Returns the node speeds (N,), the success flag, IPOPT's return status, the wall-clock solve
    time in s and the iteration count.
    """
    n = s.size
    kappa = _interval_curvature(track, s, ds)
    v_const = track.length / lap_time
    v0 = np.full(n, v_const) if v_init is None else np.asarray(v_init, dtype=float)
    v = casadi.SX.sym("v", n)
    v_next = casadi.vertcat(v[1:], v[0])
    vbar = 0.5 * (v + v_next)
    dv = v_next - v
    lap = casadi.sum1(casadi.DM(ds) / vbar) - lap_time
    v_lb = np.full(n, 1e-6 * v_const)
    if cost == "linear":
        p = casadi.SX.sym("p", n)
        m = casadi.SX.sym("n", n)
        x = casadi.vertcat(v, p, m)
        objective = casadi.sum1(p + m) + casadi.dot(casadi.DM(kappa * ds), vbar)
        g = casadi.vertcat(dv - p + m, lap)
        x0 = np.concatenate([v0, np.maximum(np.diff(v0, append=v0[0]), 0.0)])
        x0 = np.concatenate([x0, np.maximum(-np.diff(v0, append=v0[0]), 0.0)])
        lbx = np.concatenate([v_lb, np.zeros(2 * n)])
        ubg = np.zeros(n + 1)
    elif cost == "squared":
        x = v
        objective = casadi.sum1(vbar * dv**2 / casadi.DM(ds)) + casadi.dot(
            casadi.DM(kappa**2 * ds), vbar**3
        )
        g = lap
        x0, lbx, ubg = v0, v_lb, np.zeros(1)
    elif cost == "energy":
        x = v
        objective = casadi.dot(casadi.DM(ds), vbar)
        g = lap
        x0, lbx, ubg = v0, v_lb, np.zeros(1)
    else:  # pragma: no cover - guarded by pace_racetrack
        raise InvalidParameterError(f"cost must be 'linear', 'squared' or 'energy', got {cost!r}")
    with captured_native_output():
        solver = casadi.nlpsol(
            "racetrack", "ipopt", {"x": x, "f": objective, "g": g}, _IPOPT_OPTIONS
        )
        start = time.perf_counter()
        sol = solver(x0=x0, lbx=lbx, ubx=np.inf, lbg=ubg, ubg=ubg)
        elapsed = time.perf_counter() - start
    stats: dict[str, Any] = solver.stats()
    status = str(stats.get("return_status", "unknown"))
    success = bool(stats.get("success", False))
    iterations = int(stats.get("iter_count", 0))
    speed = np.asarray(sol["x"], dtype=float).ravel()[:n].copy()
    return speed, success, status, elapsed, iterations


def pace_racetrack(
    track: Racetrack | None = None,
    lap_time: float = DEFAULT_LAP_TIME,
    cost: str = "squared",
    nodes: int = DEFAULT_PACING_NODES,
    mass: float = 1.0,
) -> PacingResult:
    """Optimal speed profile of a point mass running one lap of a racetrack in a fixed time.

    Parameters
    ----------
    track : Racetrack, optional
        The track; default ``Racetrack()`` (R = 1 m, L = 2 m).
    lap_time : float, default 10.0
        Lap time ``T``, s; must be > 0 with a mean speed ``length / T`` in
        :data:`MEAN_SPEED_RANGE`.
    cost : {'pathlength', 'linear', 'squared'}, default 'squared'
        The cost to minimise (see the module docstring). ``'pathlength'`` is profile-independent;
        its answer is the constant speed ``length / T``, the minimiser of ``∫ v² dt`` (the
        kinetic-energy form) under the lap-time constraint, returned in closed form.
        ``'linear'`` minimises ``m ∫ (|a_t| + |κ| v²) dt`` and ``'squared'`` minimises
        ``m² ∫ (a_t² + κ² v⁴) dt``, both with IPOPT.
    nodes : int, default 400
        Number of grid nodes ``N`` around the closed lap (= number of intervals); ≥
        :data:`MIN_NODES`, ≤ :data:`PACING_NODES_LIMIT` (``GEOMOTION_MAX_NODES``). Nodes lie
        on the four transitions; an even ``N`` keeps the grid symmetric under the half-lap
        shift.
    mass : float, default 1.0
        Mass of the point, kg; in ``[1e-6, 1e6]``. It scales the costs but not the optimal profile.

    Returns
    -------
    PacingResult
        Node arrays of shape (N,) and the lap totals of all three costs.

    Raises
    ------
    InvalidParameterError
        If ``lap_time`` or ``mass`` is not finite and > 0, ``cost`` is unknown, or ``nodes`` is
        not an integer ≥ :data:`MIN_NODES`.
    SolverError
        If IPOPT does not report success; the message gives its return status.

    Examples
    --------
    >>> res = pace_racetrack(Racetrack(1.0, 2.0), lap_time=10.0, cost="pathlength")
    >>> round(float(res.speed[0]), 6)
    1.028319
    """
    if track is None:
        track = Racetrack()
    if not isinstance(track, Racetrack):
        raise InvalidParameterError(f"track must be a Racetrack, got {type(track).__name__}")
    lap_time = _checked_lap_time(track, lap_time)
    mass = positive_scalar(finite_scalar(mass, "mass"), "mass", "kg")
    mass = bounded_scalar(mass, "mass", 1e-6, 1e6, "kg")
    if not isinstance(cost, str) or cost not in RACETRACK_COSTS:
        choices = ", ".join(RACETRACK_COSTS)
        raise InvalidParameterError(f"cost must be one of {choices}; got {cost!r}")
    if isinstance(nodes, bool) or not isinstance(nodes, int | np.integer):
        raise InvalidParameterError(f"nodes must be an integer, got {nodes!r}")
    if nodes < MIN_NODES:
        raise InvalidParameterError(f"nodes must be ≥ {MIN_NODES}, got {nodes}")
    why = "the NLP has 3 variables per node and IPOPT's work grows faster than linearly"
    check_size(int(nodes), "nodes", "NODES", PACING_NODES_LIMIT, why)
    s, ds = track.grid(int(nodes))
    if cost == "pathlength":
        start = time.perf_counter()
        v = np.full(s.size, track.length / lap_time)
        elapsed = time.perf_counter() - start
        success, status, iterations = True, "closed form: constant speed length / lap_time", 0
    else:
        v, success, status, elapsed, iterations = _solve_speed_nlp(track, lap_time, cost, s, ds)
        if not success:
            raise SolverError(
                f"IPOPT failed on the {cost!r} racetrack pacing problem: {status} "
                f"(after {iterations} iterations)"
            )
    result = _build_result(
        track,
        lap_time,
        cost,
        mass,
        s,
        ds,
        v,
        success=success,
        message=status,
        solve_time_s=elapsed,
        iterations=iterations,
    )
    from geomotion.planning._arguments import require_finite_result

    return require_finite_result(result, f"the {cost} pacing")


def _checked_lap_time(track: Racetrack, lap_time: object) -> float:
    """``lap_time`` > 0 whose mean speed ``length / lap_time`` is in :data:`MEAN_SPEED_RANGE`."""
    seconds = positive_scalar(finite_scalar(lap_time, "lap_time"), "lap_time", "s")
    low, high = MEAN_SPEED_RANGE
    speed = track.length / seconds
    if not low <= speed <= high:
        raise InvalidParameterError(
            f"`lap_time` = {seconds:g} s gives a mean speed of {speed:.3g} m/s on this "
            f"{track.length:.4g} m track; it must be between {low:g} and {high:g} m/s "
            f"(lap_time between {track.length / high:.3g} and {track.length / low:.3g} s)"
        )
    return seconds


@dataclass(frozen=True, eq=False)
class RacetrackComparison:
    """Optimal speed profiles of one track and lap time under several costs (fig. 2.1).

    Attributes
    ----------
    track : Racetrack
        The track.
    lap_time : float
        Lap time T, s.
    results : tuple of PacingResult
        One profile per cost, in the order asked for.
    """

    track: Racetrack
    lap_time: float
    results: tuple[PacingResult, ...]

    @property
    def success(self) -> bool:
        """Whether every profile was solved."""
        return all(r.success for r in self.results)

    @property
    def message(self) -> str:
        """Each cost's solver status."""
        return "; ".join(f"{r.cost}: {r.message}" for r in self.results)

    def result(self, cost: str) -> PacingResult:
        """The profile of one cost.

        Parameters
        ----------
        cost : str
            One of the costs compared.

        Returns
        -------
        PacingResult
        """
        for r in self.results:
            if r.cost == cost:
                return r
        raise InvalidParameterError(f"cost {cost!r} was not compared")

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``geomotion racetrack --json``.

        Returns
        -------
        dict
            ``radius`` (m), ``straight_length`` (m), ``lap_time`` (s), then ``results``, one
            :meth:`PacingResult.to_dict` per cost.
        """
        return {
            "radius": self.track.radius,
            "straight_length": self.track.straight_length,
            "lap_time": self.lap_time,
            "results": [r.to_dict() for r in self.results],
        }

    def summary(self) -> str:
        """One line per cost (:meth:`PacingResult.summary`).

        Returns
        -------
        str
        """
        return "\n".join(r.summary() for r in self.results)


def compare_racetrack_costs(
    track: Racetrack = FIGURE_TRACK,
    lap_time: float = DEFAULT_LAP_TIME,
    costs: tuple[str, ...] | list[str] = RACETRACK_COSTS,
    nodes: int = DEFAULT_PACING_NODES,
) -> RacetrackComparison:
    """Pace one lap of ``track`` under each of ``costs`` (fig. 2.1 b–d).

    Parameters
    ----------
    track : Racetrack
        The track; default the long track of fig. 2.1 (R = 1 m, L = 10 m).
    lap_time : float
        Lap time T, s.
    costs : sequence of str
        Costs of :data:`RACETRACK_COSTS`, in the order wanted; empty means all three.
    nodes : int
        Grid nodes around the lap.

    Returns
    -------
    RacetrackComparison
    """
    if isinstance(costs, str | bytes) or not isinstance(costs, tuple | list):
        raise InvalidParameterError(
            f"`costs` must be a tuple or list of cost names, got {type(costs).__name__}"
        )
    chosen = tuple(costs) or RACETRACK_COSTS
    results = tuple(pace_racetrack(track, lap_time, c, nodes=nodes) for c in chosen)
    return RacetrackComparison(track, float(lap_time), results)
