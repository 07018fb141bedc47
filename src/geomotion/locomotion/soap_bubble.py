"""The soap-bubble gradient flow of eqs. 4.16–4.17: the dissertation's gait optimizer.

Steepest ascent of the efficiency ``η = g / C`` (or of ``g`` alone) over the waypoints of a
:class:`~geomotion.locomotion.paced_gait.PacedGait`, on the discrete problem of
:class:`~geomotion.locomotion.gait_problem.GaitProblem` (exact gradients). The gradient splits
into a *pressure* ``∇g`` and a *stiffness* ``(g/C)∇C`` (:class:`SoapBubbleTerms`) that balance
at an optimum.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.locomotion.connection import Connection
from geomotion.locomotion.gait_problem import GaitProblem
from geomotion.locomotion.paced_gait import PacedGait
from geomotion.serialization import jsonable

__all__ = ["FlowResult", "SoapBubbleTerms", "soap_bubble_flow", "soap_bubble_terms"]


@dataclass(frozen=True)
class SoapBubbleTerms:
    """The two forces of eq. 4.17 on the waypoints, ``(N, n)`` each.

    ``pressure = ∇g`` pushes the gait out over the sign-definite region of the curvature (the
    boundary integral of D, eqs. 4.18–4.21); ``stiffness = (g/C)∇C`` holds it back (bending and
    tension from the cost, eqs. 4.22–4.37). ``∇(g/C) = (pressure − stiffness)/C``, so at an
    optimum they balance (eq. 4.17 with its normalisation corrected: after factoring out 1/C the
    second term is (g/C)∇C, not (g/C²)∇C).
    """

    displacement: float
    cost: float
    pressure: FloatArray
    stiffness: FloatArray

    @property
    def flow(self) -> FloatArray:
        """``∇(g/C) = (pressure − stiffness)/C`` (eq. 4.16)."""
        return (self.pressure - self.stiffness) / self.cost


def soap_bubble_terms(
    problem: GaitProblem, w: FloatArray, direction: str = "x", cost: str = "pathlength"
) -> SoapBubbleTerms:
    """Pressure and stiffness of eq. 4.17 at the waypoints (exact gradients).

    Parameters
    ----------
    problem : GaitProblem
        The discrete problem.
    w : ndarray, shape=(N, n)
        Waypoints.
    direction : {'x', 'y', 'theta'}
        Which motion the gait is for.
    cost : {'pathlength', 'inertial'}
        Which cost.

    Returns
    -------
    SoapBubbleTerms
    """
    moved, grad = problem.moved(w, direction)
    value, dcost = problem.cost(cost, w)
    return SoapBubbleTerms(moved, value, grad, moved / value * dcost)


@dataclass(frozen=True)
class FlowResult:
    """Where :func:`soap_bubble_flow` stopped.

    Attributes
    ----------
    gait : PacedGait
        The flowed waypoints ``(N, n)`` over a unit period.
    value : float
        The flowed objective (efficiency or displacement, less the rotation penalty).
    iterations : int
        Flow steps taken.
    converged : bool
        Whether the flow settled (also :attr:`success`).
    """

    gait: PacedGait
    value: float
    iterations: int
    converged: bool

    @property
    def success(self) -> bool:
        """Whether the flow reached equilibrium (the protocol name of :attr:`converged`).

        Returns
        -------
        bool
        """
        return self.converged

    @property
    def message(self) -> str:
        """How the flow ended.

        Returns
        -------
        str
        """
        if self.converged:
            return "the flow reached equilibrium"
        return f"the flow did not settle in {self.iterations} steps"

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers.

        Returns
        -------
        dict
            ``waypoints``, ``value``, ``iterations``, ``converged``, ``success``, ``message``.
        """
        return {
            "waypoints": jsonable(self.gait.waypoints),
            "value": self.value,
            "iterations": self.iterations,
            "converged": self.converged,
            "success": self.success,
            "message": self.message,
        }

    def summary(self) -> str:
        """Objective, steps and how the flow ended.

        Returns
        -------
        str
        """
        return f"soap-bubble flow: objective {self.value:.6g} after {self.iterations} steps; " + (
            self.message
        )


def soap_bubble_flow(
    connection: Connection,
    initial: PacedGait,
    *,
    objective: str = "efficiency",
    direction: str = "x",
    cost: str = "pathlength",
    max_iterations: int = 3000,
    tolerance: float = 1e-7,
    rotation_penalty: float = 100.0,
    shape_range: tuple[float, float] | None = None,
    report: Callable[[int, float], object] | None = None,
) -> FlowResult:
    """Integrate the soap-bubble gradient flow ``ẇ = ∇η`` (eq. 4.16) to its equilibrium.

    Steepest ascent on ``η − μθ²`` (translations; ``θ`` itself for turning) with Barzilai–Borwein
    steps and Armijo backtracking, waypoints held inside the shape range. ``objective=
    "displacement"`` flows on the pressure alone (``ẇ = ∇g``, the gait grows out to the zero
    contour of the curvature or to the shape bounds). This is the dissertation's optimizer;
    :func:`~geomotion.locomotion.gait_optimizer.optimize_gait` solves the same discrete problem
    as a constrained NLP.

    Parameters
    ----------
    connection : Connection
        Two shape variables.
    initial : PacedGait
        Start waypoints ``(N, 2)``.
    objective : {'efficiency', 'displacement'}
        What the flow ascends.
    direction : {'x', 'y', 'theta'}
        Which motion.
    cost : {'pathlength', 'inertial'}
        Which cost.
    max_iterations : int
        Flow steps at most.
    tolerance : float
        Stop when no waypoint moves more than ``tolerance`` (relative to the largest).
    rotation_penalty : float
        ``μ`` of the zero-rotation penalty ``μθ²`` (translations), 1/rad².
    shape_range : (float, float), optional
        Bounds of every shape variable.
    report : callable, optional
        Called after every step with the step count and the flowed objective over its
        initial value.

    Returns
    -------
    FlowResult
        ``value`` is the flowed objective (less the rotation penalty).
    """
    problem = GaitProblem(connection, initial.count, shape_range=shape_range)
    lo, hi = problem.bounds
    sign = 1.0
    if direction == "theta":
        sign = float(np.sign(problem.displacement(initial.waypoints)[0][2]) or 1.0)

    def value(w: FloatArray) -> tuple[float, FloatArray]:
        terms = soap_bubble_terms(problem, w, direction, cost)
        if objective == "displacement":
            eta, grad = sign * terms.displacement, sign * terms.pressure
        else:
            eta, grad = sign * terms.displacement / terms.cost, sign * terms.flow
        if direction != "theta":
            g, dg = problem.displacement(w)
            eta -= rotation_penalty * g[2] ** 2
            grad = grad - 2 * rotation_penalty * g[2] * dg[2]
        return eta, grad

    w = np.clip(initial.waypoints, lo, hi)
    f, grad = value(w)
    f0 = abs(f) or 1.0
    step = 1e-2 / max(float(np.max(np.abs(grad))), 1e-12)
    iterations = 0
    converged = False
    while iterations < max_iterations:
        iterations += 1
        while True:
            trial = np.clip(w + step * grad, lo, hi)
            f_trial, grad_trial = value(trial)
            if f_trial >= f + 1e-4 * np.sum(grad * (trial - w)) or step < 1e-14:
                break
            step *= 0.5
        s, y = trial - w, grad_trial - grad
        converged = np.max(np.abs(s)) < tolerance * max(1.0, float(np.max(np.abs(w))))
        w, f, grad = trial, f_trial, grad_trial
        if report is not None:
            report(iterations, f / f0)
        if converged:
            break
        curvature = -float(np.sum(s * y))
        step = float(np.sum(s * s)) / curvature if curvature > 0 else 2 * step
    return FlowResult(PacedGait(w, 1.0), float(f), iterations, bool(converged))
