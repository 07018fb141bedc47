"""Whether a plan's optimum is attained, or the plan presses on a singular mass matrix.

A mechanism's configuration space is the open set where the mass matrix ``M`` is positive
definite. Its path constraints (the Minitaur's half-spread limits ``ψ_min ≤ ψ ≤ ψ_max``, the
sphere's pole margin) keep plans inside it. When a limit is lifted onto the singular set itself
(the Minitaur with ``psi_max = π``: the fold, where the knees coincide and ``M`` has rank 1), the
cost can keep falling as the path approaches the singularity: the optimiser then presses on
the bound, and the infimum of the cost is the limit of admissible plans, not a plan. The
returned trajectory is that limit's approximation on the transcription grid (for the Minitaur a
cusp in ψ(t) that reaches the fold between knots), so it is reported as not attained.

Rule
----
The path (knots and 801 samples) *presses* on a constraint bound when its extreme value is within
``1e-3·max(1, |bound|)`` of the bound or beyond it (the tolerance of the path validation). The
bound is *singular* when ``λ_min(M)/λ_max(M) ≤ 1e-14`` (singular to rounding) at the
pressing configuration moved onto the bound (Newton steps along the constraint's gradient). The
catalogue's margins (``pole_margin``, ``psi_min`` ≥ 1e-6 rad) give ratios of 1e-12 or more, so
they are limits, and a plan on them is attained; a limit within about 2e-7 rad of the Minitaur's
fold counts as the fold.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from geomotion._typing import FloatArray
from geomotion.mechanics import FixedBaseSystem
from geomotion.trajectory import AnyTrajectory

if TYPE_CHECKING:  # a mechanism's constraint (sympy), not loaded for a robot's plan
    from geomotion.mechanics import PathConstraint

__all__ = ["SINGULAR_METRIC_RATIO", "singular_contact"]

SINGULAR_METRIC_RATIO = 1e-14
"""``λ_min(M)/λ_max(M)`` at or below which the mass matrix is singular to rounding."""
_PRESS_TOLERANCE = 1e-3


def _constraint_value(
    system: FixedBaseSystem, constraint: PathConstraint, q: FloatArray
) -> FloatArray:
    for candidate, value in system.constraint_values(q):
        if candidate is constraint:
            return np.asarray(value, dtype=float)
    raise KeyError(constraint.name)  # pragma: no cover - the constraint is the system's own


def _onto_bound(
    system: FixedBaseSystem, constraint: PathConstraint, q: FloatArray, bound: float
) -> FloatArray:
    """``q`` moved onto ``g(q) = bound`` by Newton steps along a finite-difference ∇g."""
    point = np.array(q, dtype=float)
    step = 1e-7 * max(1.0, float(np.max(np.abs(point))))
    for _ in range(8):
        value = float(_constraint_value(system, constraint, point[None])[0])
        probes = point[None, :] + step * np.eye(point.size)
        grad = (_constraint_value(system, constraint, probes) - value) / step
        norm2 = float(grad @ grad)
        if not np.isfinite(norm2) or norm2 == 0.0 or abs(bound - value) < 1e-15:
            break
        point = point + (bound - value) * grad / norm2
    return point


def _metric_ratio(system: FixedBaseSystem, q: FloatArray) -> float:
    with np.errstate(all="ignore"):
        eig = np.linalg.eigvalsh(system.metric(q[None])[0])
    top = float(np.max(np.abs(eig)))
    return float(eig[0] / top) if top > 0 and np.all(np.isfinite(eig)) else 0.0


def singular_contact(system: FixedBaseSystem, traj: AnyTrajectory) -> str | None:
    """Why the plan ``traj`` is not attained (module docstring), or None when it is.

    Parameters
    ----------
    system : FixedBaseSystem
        The planned mechanism, with its path constraints.
    traj : Trajectory or PiecewiseTrajectory
        The optimised trajectory, ``q`` of ``shape=(K, n)`` at its knots.

    Returns
    -------
    str or None
        One sentence naming the constraint, its bound, the time of contact (s) and the
        metric's eigenvalue ratio there; None when no constraint bound the path presses on is
        singular.
    """
    t = np.union1d(traj.sample(801), traj.t)
    q = traj.evaluate(t)[0]
    for constraint, values in system.constraint_values(q):
        values = np.asarray(values, dtype=float)
        for bound, index in ((constraint.upper, int(np.argmax(values))),
                             (constraint.lower, int(np.argmin(values)))):  # fmt: skip
            if not np.isfinite(bound):
                continue
            gap = abs(float(values[index]) - bound)
            inside = values[index] < bound if bound == constraint.upper else values[index] > bound
            if inside and gap > _PRESS_TOLERANCE * max(1.0, abs(bound)):
                continue
            ratio = _metric_ratio(system, _onto_bound(system, constraint, q[index], bound))
            if ratio <= SINGULAR_METRIC_RATIO:
                return (
                    f"the plan presses on '{constraint.name}' at its bound {bound:.6g} "
                    f"(t ≈ {t[index]:.4g} s), where the mass matrix of {system.name} is "
                    f"singular (λ_min/λ_max = {ratio:.1e}): the infimum of the cost lies at "
                    "that singularity and is not attained; the costs are those of this "
                    "limiting path (keep the limit off the singularity)"
                )
    return None
