"""Costs and efficiency of paced gaits (§4.3.3–4.5).

For a shape trajectory ``r(t)`` over one period ``T`` and the reduced metric ``M`` of a
connection (a :class:`~geomotion.geometry.MetricField`):

* path length ``L = ∫ √(ṙᵀMṙ) dt`` — the cost of a drag-dominated gait under the power metric
  (§4.3.3), independent of the pacing;
* torque squared ``∫‖τ‖² dt`` with ``τ = M r̈ + C(r, ṙ)ṙ`` (the reduced shape dynamics; equal to
  ``[a_t, κv²] JJᵀ [a_t, κv²]ᵀ`` through the geometry core's decomposition);
* covariant acceleration ``∫ AᵀMA dt`` (IC_F, ``A = r̈ + Γ(ṙ, ṙ)``), for comparison;
* the two time-scale-invariant inertial costs: the pointwise ``C_i = ∫(‖τ‖²)^¼ dt`` (eq. 4.14)
  and the mean-effort ``C_ii = T^¾ (∫₀ᵀ‖τ‖² dt)^¼`` (the time to run the gait at unit mean-square
  torque). Optimise with ``C_ii``: ``C_i`` is concave in ‖τ‖ and its infimum over pacings is zero
  (coast along geodesics, kick at the corners; see Errata);
* the time-optimal cost under a torque limit ``C∞ = T·√(max‖τ‖)``: running the gait ``s`` times
  slower scales ``τ`` by ``1/s²`` (``τ`` is quadratic in the rates), so with ``‖τ‖ ≤ 1`` it
  takes ``T√(max‖τ‖)``. ``max‖τ‖`` is refined between the nodes by golden-section search
  (:func:`~geomotion.geometry.peak.refined_maximum`) when the gait can be evaluated anywhere
  (:func:`gait_costs`); from samples alone it is the node maximum.

Units: all three are s·(torque unit)^½, read as seconds at a unit limit (1 N·m, or 1 in the
metric's units). Hölder ordering ``C_i ≤ C_ii ≤ C∞`` with ``f = ‖τ‖^½``: ``∫f·1 ≤ (∫f⁴)^¼(∫1)^¾
= T^¾(∫‖τ‖²)^¼`` and ``∫f⁴ ≤ T max f⁴``; equality exactly when ``‖τ‖`` is constant. The
quadrature sums (positive weights summing to ``T``) obey the same inequalities.

Efficiency is ``η = |g| / cost`` (§4.3.3).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from geomotion._typing import FloatArray
from geomotion.geometry import MetricField, inverse_dynamics
from geomotion.geometry.peak import refined_maximum
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.results import ClosedForm, ResultMixin, format_summary

__all__ = ["GaitCosts", "gait_costs", "gait_trajectory_costs"]


@dataclass(frozen=True)
class GaitCosts(ClosedForm, ResultMixin):
    """Costs of one gait cycle (module docstring); SI units of the metric."""

    period: float
    path_length: float
    torque_squared: float
    covariant_acceleration: float
    cost_pointwise: float
    cost_mean_effort: float
    cost_time_optimal: float
    peak_torque: float

    def optimised(self, cost: str) -> float:
        """The cost the gait optimizer uses.

        Parameters
        ----------
        cost : {'pathlength', 'inertial'}
            Which cost.

        Returns
        -------
        float
            The path length, or the mean-effort cost ``C_ii`` for ``inertial``.
        """
        return self.path_length if cost == "pathlength" else self.cost_mean_effort

    @property
    def message(self) -> str:
        """How the costs were obtained.

        Returns
        -------
        str
        """
        return "quadrature of the reduced shape dynamics along the gait"

    def summary(self) -> str:
        """The costs, one per line.

        Returns
        -------
        str
        """
        return format_summary("GaitCosts", self.to_dict())


def gait_trajectory_costs(
    metric: MetricField,
    weights: FloatArray,
    r: FloatArray,
    rdot: FloatArray,
    rddot: FloatArray,
    period: float,
    torque_at: Callable[[FloatArray], FloatArray] | None = None,
) -> GaitCosts:
    """Gait costs from samples at quadrature nodes (module docstring).

    Parameters
    ----------
    metric : MetricField
        The reduced metric ``M(r)`` with its derivative (eq. 4.7).
    weights : ndarray, shape=(T,)
        Quadrature weights, s, summing to the period.
    r, rdot, rddot : ndarray, each shape=(T, n)
        Shapes (rad), velocities (rad/s), accelerations (rad/s²) at the nodes.
    period : float
        The period ``T``, s.
    torque_at : callable, optional
        ``t ↦ ‖τ(t)‖`` for times ``shape=(m,)`` (s), periodic: refines ``max‖τ‖`` between the
        nodes, which must then be the equally spaced times ``jT/count``. Without it ``C∞`` uses
        the largest node value.

    Returns
    -------
    GaitCosts
        Path length, ``∫‖τ‖²``, ``∫AᵀMA``, ``C_i`` (eq. 4.14), ``C_ii``, ``C∞`` and ``max‖τ‖``.
    """
    m = metric.metric(r)
    tau = inverse_dynamics(metric, r, rdot, rddot)
    tau2 = np.einsum("ti,ti->t", tau, tau)
    speed2 = np.einsum("ti,tij,tj->t", rdot, m, rdot)
    cov = np.einsum("ti,ti->t", tau, np.linalg.solve(m, tau[..., None])[..., 0])
    torque_squared = float(weights @ tau2)
    peak = float(np.sqrt(np.max(np.maximum(tau2, 0.0))))
    if torque_at is not None:
        grid = np.arange(tau2.size) * period / tau2.size
        nodes = np.sqrt(np.maximum(tau2, 0.0))
        peak = max(peak, refined_maximum(torque_at, grid, period=period, values=nodes)[0])
    return GaitCosts(
        period=float(period),
        path_length=float(weights @ np.sqrt(np.maximum(speed2, 0.0))),
        torque_squared=torque_squared,
        covariant_acceleration=float(weights @ cov),
        cost_pointwise=float(weights @ np.maximum(tau2, 0.0) ** 0.25),
        cost_mean_effort=float(period**0.75 * torque_squared**0.25),
        cost_time_optimal=float(period * np.sqrt(peak)),
        peak_torque=peak,
    )


def gait_costs(metric: MetricField, gait: PacedGait, samples: int | None = None) -> GaitCosts:
    """Costs of a paced gait (periodic trapezoid rule, spectrally accurate for it).

    Parameters
    ----------
    metric : MetricField
        The reduced metric (a connection is one).
    gait : PacedGait
        Waypoints ``(N, n)`` over one period.
    samples : int, optional
        Quadrature nodes (default ``max(256, 8N)``).

    Returns
    -------
    GaitCosts
    """
    count = samples or max(256, 8 * gait.count)
    t = np.arange(count) * gait.period / count
    r, rd, rdd = gait.evaluate(t)

    def torque_at(times: FloatArray) -> FloatArray:
        shape, rate, acceleration = gait.evaluate(np.mod(times, gait.period))
        tau = inverse_dynamics(metric, shape, rate, acceleration)
        return np.asarray(np.linalg.norm(tau, axis=-1))

    return gait_trajectory_costs(
        metric, np.full(count, gait.period / count), r, rd, rdd, gait.period, torque_at
    )
