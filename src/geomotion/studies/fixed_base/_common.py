"""Small measures shared by the fixed-base studies (curve lengths, path curvature)."""

from __future__ import annotations

import numpy as np

from geomotion._typing import FloatArray
from geomotion.planning.result import PlanResult

__all__ = ["trapezoid", "polyline_length", "task_curvature", "percent"]


def trapezoid(y: FloatArray, x: FloatArray) -> float:
    """Trapezoid rule ``∫ y dx`` of samples ``shape=(m,)``.

    Parameters
    ----------
    y : ndarray, shape=(m,)
        Samples.
    x : ndarray, shape=(m,)
        Abscissae.

    Returns
    -------
    float
        ``∫ y dx``.
    """
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def polyline_length(x: FloatArray) -> float:
    """Length of the polyline through points ``shape=(m, d)``, in their units.

    Parameters
    ----------
    x : ndarray, shape=(m, d)
        Points.

    Returns
    -------
    float
        Length, in the points' units.
    """
    return float(np.sum(np.linalg.norm(np.diff(x, axis=0), axis=1)))


def task_curvature(p: PlanResult, t: float) -> float | None:
    """Signed curvature of a planar end-effector path at time ``t``, 1/m (None at rest).

    Parameters
    ----------
    p : PlanResult
        A plan of a system with a planar task space.
    t : float
        Time, s.

    Returns
    -------
    float or None
        Signed curvature, 1/m; None where the end effector is at rest.
    """
    q_t, qd_t, _qdd = p.trajectory.evaluate(np.array([t]))
    if float(np.linalg.norm(p.system.task_jacobian(q_t)[0] @ qd_t[0])) < 1e-9:
        return None
    h = 1e-5 * p.duration
    times = np.array([t - h, t, t + h])
    x = p.system.forward_kinematics(p.trajectory.evaluate(times)[0])
    v = (x[2] - x[0]) / (2 * h)
    a = (x[2] - 2 * x[1] + x[0]) / h**2
    speed = float(np.linalg.norm(v))
    return float((v[0] * a[1] - v[1] * a[0]) / speed**3)


def percent(fraction: float | str) -> float:
    """A fraction as a percentage (claims store fractions; prose prints percentages).

    Parameters
    ----------
    fraction : float or str
        A fraction (a claim's value).

    Returns
    -------
    float
        ``100 · fraction``.
    """
    return 100.0 * float(fraction)
