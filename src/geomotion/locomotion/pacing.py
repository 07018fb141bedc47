"""Pacing a fixed gait curve (fig. 4.11): only the timing along the curve is optimised.

The curve ``γ(φ)``, ``φ ∈ [0, 1)``, is fixed; the pacing is the phase rate ``u(φ) = φ̇ > 0`` with
the period ``T = ∮ dφ/u``. Along the curve ``r = γ(φ)``, ``ṙ = γ'u`` and ``r̈ = γ''u² + γ'uu'``,
so the torque of the reduced dynamics is

    τ = φ̈ a(φ) + φ̇² b(φ),   a = Mγ',   b = Mγ'' + Γ̃(γ', γ')

(``Γ̃`` the Christoffel symbols of the first kind), which needs the metric and its first
derivative along the curve only. Costs:

* ``pathlength``: ``∮ |γ'|_M dφ`` does not depend on the pacing; the pacing it implies is constant
  metric speed, ``u ∝ 1/|γ'|_M`` (as for the racetrack of §2.2).
* ``inertial``: minimise ``∫‖τ‖² dt = ∮ (u u'²|a|² + 2u²u' a·b + u³|b|²) dφ`` at fixed ``T``
  (equivalently the mean-effort cost ``C_ii``): ``u`` at ``K`` nodes, linear between them, the
  midpoint rule on each interval, IPOPT with the exact Hessian (CasADi).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from geomotion._typing import FloatArray
from geomotion.blas import small_matrix_kernel
from geomotion.errors import InvalidParameterError, SolverError
from geomotion.geometry import MetricField
from geomotion.geometry.christoffel import quadratic_christoffel
from geomotion.limits import check_size
from geomotion.locomotion._arguments import checked_gait, checked_metric_field
from geomotion.locomotion._limits import MAX_PACING_NODES, check_waypoints
from geomotion.locomotion.defaults import (  # re-exported
    PACING_NODES,
    PACING_PERIOD,
    PACING_WAYPOINTS,
)
from geomotion.locomotion.gait_costs import GaitCosts, gait_costs
from geomotion.locomotion.gaits import Gait
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.native_output import captured_native_output
from geomotion.results import require_finite
from geomotion.validation import bounded_scalar, whole_number

__all__ = [
    "PACING_NODES",
    "PACING_PERIOD",
    "PACING_PERIOD_RANGE",
    "PACING_WAYPOINTS",
    "GaitPacing",
    "pace_gait",
]

#: admissible periods, s: the pacing scales exactly with ``T`` (rates ``∝ 1/T``, ``∫‖τ‖² ∝ T⁻³``),
#: so beyond this range only the floating-point range is exercised (``T = 1e308`` underflowed
#: the rates to zero and IPOPT's bounds to NaN)
PACING_PERIOD_RANGE = (1e-6, 1e6)


@dataclass(frozen=True)
class GaitPacing:
    """An optimal pacing of a fixed gait curve.

    Attributes
    ----------
    phase : ndarray, shape=(K,)
        Node phases ``φ_j = j/K``.
    rate : ndarray, shape=(K,)
        Phase rate ``u_j = φ̇`` at the nodes, 1/s.
    metric_speed : ndarray, shape=(K,)
        ``|ṙ|_M = |γ'|_M u`` at the nodes.
    paced : PacedGait
        The paced gait, waypoints evenly spaced in time.
    costs, uniform_costs : GaitCosts
        Costs of the result and of the same curve at constant phase rate.
    iterations : int
        IPOPT iterations (0 for the closed-form path-length pacing).
    solve_time_s : float
        Wall time of the solve, s.
    success : bool
        Whether the solver converged (the path-length pacing is closed form).
    gait_kind : str
        Kind of the paced curve (``circle``, ``polygon``, …).
    """

    system: str
    cost_name: str
    period: float
    phase: FloatArray
    rate: FloatArray
    metric_speed: FloatArray
    paced: PacedGait
    costs: GaitCosts
    uniform_costs: GaitCosts
    iterations: int
    solve_time_s: float
    success: bool
    gait_kind: str = ""

    @property
    def message(self) -> str:
        """How the pacing was obtained.

        Returns
        -------
        str
        """
        if self.cost_name == "pathlength":
            return "constant metric speed (closed form)"
        return f"IPOPT with the exact Hessian: {'converged' if self.success else 'failed'}"

    def summary(self) -> str:
        """The text ``geomotion pacing`` prints.

        Returns
        -------
        str
        """
        c, u = self.costs, self.uniform_costs
        speed = self.metric_speed
        return "\n".join(
            [
                f"{self.system}: {self.gait_kind} gait paced for the {self.cost_name} cost over "
                f"T = {self.period:g} s",
                f"  ∫‖τ‖² = {c.torque_squared:.6g} (constant phase rate: {u.torque_squared:.6g}), "
                f"C_i = {c.cost_pointwise:.6g}, C_ii = {c.cost_mean_effort:.6g}, "
                f"C∞ = {c.cost_time_optimal:.6g}",
                f"  metric speed {speed.min():.4g} … {speed.max():.4g}",
            ]
        )

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for ``--json``.

        Returns
        -------
        dict
            ``system``, ``cost``, ``period``, ``phase``, ``rate``, ``metric_speed``,
            ``waypoints``, ``times``, ``costs``, ``uniform_costs``, ``torque_squared_ratio``,
            ``iterations``, ``solve_time_s``, ``success``.
        """
        return {
            "system": self.system,
            "cost": self.cost_name,
            "period": self.period,
            "phase": self.phase.tolist(),
            "rate": self.rate.tolist(),
            "metric_speed": self.metric_speed.tolist(),
            "waypoints": self.paced.waypoints.tolist(),
            "times": self.paced.times.tolist(),
            "costs": self.costs.to_dict(),
            "uniform_costs": self.uniform_costs.to_dict(),
            "torque_squared_ratio": self.costs.torque_squared / self.uniform_costs.torque_squared,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
            "success": self.success,
        }


def _along(metric: MetricField, gait: Gait, phase: FloatArray) -> tuple[FloatArray, ...]:
    """``|γ'|_M``, ``|a|²``, ``a·b``, ``|b|²`` at the phases (module docstring)."""
    point, velocity, second = gait.point(phase), gait.velocity(phase), gait.acceleration(phase)
    m = metric.metric(point)
    a = np.einsum("pij,pj->pi", m, velocity)
    b = np.einsum("pij,pj->pi", m, second) + quadratic_christoffel(
        metric.metric_derivative(point), velocity
    )
    speed = np.sqrt(np.einsum("pi,pi->p", velocity, a))
    return (
        speed,
        np.einsum("pi,pi->p", a, a),
        np.einsum("pi,pi->p", a, b),
        np.einsum("pi,pi->p", b, b),
    )


def _resample(phase: FloatArray, rate: FloatArray, period: float, count: int) -> FloatArray:
    """Phases at ``count`` equal time steps of the pacing ``u`` (linear in φ per interval)."""
    nodes = np.append(phase, 1.0)
    u = np.append(rate, rate[0])
    dphi = np.diff(nodes)
    mean = 0.5 * (u[:-1] + u[1:])
    t = np.concatenate([[0.0], np.cumsum(dphi / mean)])
    t *= period / t[-1]
    return np.interp(np.arange(count) * period / count, t, nodes)


@small_matrix_kernel
def pace_gait(
    metric: MetricField,
    gait: Gait,
    *,
    cost: str = "inertial",
    period: float = PACING_PERIOD,
    nodes: int = PACING_NODES,
    waypoints: int = PACING_WAYPOINTS,
    name: str = "",
) -> GaitPacing:
    """The optimal pacing of ``gait``'s fixed curve for ``cost`` over ``period`` (fig. 4.11).

    Parameters
    ----------
    metric : MetricField
        The reduced metric (a connection is one).
    gait : Gait
        The fixed curve ``γ(φ)``, ``φ ∈ [0, 1)``.
    cost : {'inertial', 'pathlength'}
        ``inertial``: minimum ``∫‖τ‖²`` at fixed period (IPOPT, exact Hessian); ``pathlength``:
        constant metric speed (closed form).
    period : float
        The period ``T``, s.
    nodes : int
        Pacing nodes ``K`` (≥ 8).
    waypoints : int
        Waypoints of the returned paced gait (≥ 3).
    name : str
        System name for the result.

    Returns
    -------
    GaitPacing
        Raises :class:`SolverError` when IPOPT fails.
    """
    metric, gait = checked_metric_field(metric), checked_gait(gait)
    if gait.dim != metric.dim:
        raise InvalidParameterError(
            f"gait has {gait.dim} shape variables but the metric has {metric.dim}"
        )
    if cost not in ("pathlength", "inertial"):
        raise InvalidParameterError(f"cost must be pathlength or inertial, got {cost!r}")
    low, high = PACING_PERIOD_RANGE
    if not low <= bounded_scalar(period, "period") <= high:
        raise InvalidParameterError(f"period must be in [{low:g}, {high:g}] s, got {period:g}")
    nodes = whole_number(nodes, "nodes", minimum=None)
    waypoints = whole_number(waypoints, "waypoints", minimum=None)
    if nodes < 8 or waypoints < 3:
        raise InvalidParameterError("pacing needs ≥ 8 nodes and ≥ 3 waypoints")
    check_size(
        nodes, "nodes", "PACING_NODES", MAX_PACING_NODES, "IPOPT's problem grows with the nodes"
    )
    check_waypoints(waypoints)
    if not isinstance(name, str):
        raise InvalidParameterError(f"`name` must be a string, got {type(name).__name__}")
    with captured_native_output():  # CasADi (compiled models) and IPOPT print natively
        return _pace(metric, gait, cost, float(period), int(nodes), int(waypoints), name)


def _pace(
    metric: MetricField,
    gait: Gait,
    cost: str,
    period: float,
    nodes: int,
    waypoints: int,
    name: str,
) -> GaitPacing:
    """The pacing proper, on checked arguments (see :func:`pace_gait`)."""
    phase = np.arange(nodes) / nodes
    mid = phase + 0.5 / nodes
    speed_nodes = _along(metric, gait, phase)[0]
    if np.any(speed_nodes <= 1e-12):
        raise InvalidParameterError("the gait curve stops (zero speed); it cannot be paced")
    # constant metric speed: the path-length pacing, and the inertial problem's start
    length = float(np.mean(speed_nodes))
    constant = length / (period * speed_nodes)
    iterations, solve_time, success = 0, 0.0, True
    rate = constant
    if cost == "inertial":
        _, aa, ab, bb = _along(metric, gait, mid)
        u = ca.SX.sym("u", nodes)
        u_next = ca.vertcat(u[1:], u[:1])
        dphi = 1.0 / nodes
        ubar = 0.5 * (u + u_next)
        du = (u_next - u) / dphi
        integrand = ubar * du**2 * aa + 2 * ubar**2 * du * ab + ubar**3 * bb
        scale = float(np.sum(constant**3 * bb) * dphi) or 1.0
        objective = ca.sum1(integrand) * dphi / scale
        lap = ca.sum1(dphi / ubar)
        solver = ca.nlpsol(
            "pacing",
            "ipopt",
            {"x": u, "f": objective, "g": lap},
            {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-10},
        )
        t0 = time.perf_counter()
        try:
            sol = solver(x0=constant, lbx=1e-6 * constant.min(), lbg=period, ubg=period)
        except RuntimeError as exc:  # CasADi refuses an ill-posed problem
            raise SolverError(f"pacing failed: {' '.join(str(exc).split())[:300]}") from None
        solve_time = time.perf_counter() - t0
        stats = solver.stats()
        iterations = int(stats.get("iter_count", 0))
        success = bool(stats.get("success", False))
        rate = np.asarray(sol["x"]).ravel()
        if not success or not np.all(np.isfinite(rate)):
            raise SolverError(f"pacing did not converge ({stats.get('return_status')})")
    samples = _resample(phase, rate, period, waypoints)
    paced = PacedGait(gait.point(samples), period)
    uniform = PacedGait(gait.point(np.arange(waypoints) / waypoints), period)
    result = GaitPacing(
        system=name,
        cost_name=cost,
        period=period,
        phase=phase,
        rate=rate,
        metric_speed=rate * speed_nodes,
        paced=paced,
        costs=gait_costs(metric, paced),
        uniform_costs=gait_costs(metric, uniform),
        iterations=iterations,
        solve_time_s=solve_time,
        success=success,
        gait_kind=gait.kind,
    )
    return require_finite(result, "the pacing")
