"""Ellipse (Tissot) fields of a mechanism's metric and everted metric, and how to draw them."""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import GeomotionError, InvalidParameterError
from geomotion.geometry import EllipseField, ellipse_field
from geomotion.mechanics import Mechanism

__all__ = ["ellipse_forms", "ellipse_grid", "ellipse_scale", "plot_ellipse_field"]


_ELLIPSE_STYLE: dict[str, Any] = {"color": "0.62", "linewidth": 0.7, "zorder": 1}


def ellipse_forms(system: Mechanism, q: ArrayLike, kind: str, space: str) -> FloatArray:
    """Quadratic forms whose unit ellipses are drawn, ``shape=(..., 2, 2)``.

    ``metric``: ``M`` (unit kinetic-energy velocities). ``everted``: ``M W M`` (accelerations
    reachable with unit actuator effort ``τᵀWτ``). In task space both are pulled back through
    the inverse task Jacobian, ``Jx⁻ᵀ G Jx⁻¹`` — the everted one is then ∝ ``J Jᵀ`` (fig. 3.4b).
    """
    pts = np.asarray(q, dtype=float)
    m = system.metric(pts)
    if kind == "metric":
        form = m
    elif kind == "everted":
        form = m @ system.effort_weight(pts) @ m
    else:
        raise InvalidParameterError(f"kind must be 'metric' or 'everted', got {kind!r}")
    if space == "joint":
        return form
    if space != "task":
        raise InvalidParameterError(f"space must be 'joint' or 'task', got {space!r}")
    jac_inv = np.linalg.inv(system.task_jacobian(pts))
    return np.swapaxes(jac_inv, -1, -2) @ form @ jac_inv


def ellipse_grid(
    system: Mechanism,
    kind: str = "metric",
    space: str = "joint",
    grid: int = 9,
    ranges: ArrayLike | None = None,
) -> EllipseField:
    """Ellipse field on a ``grid × grid`` lattice of the joint chart or the task plane.

    Task-space lattice points that are unreachable or singular are left out.
    """
    if system.dim != 2:
        raise InvalidParameterError("ellipse fields are drawn for two-coordinate systems")
    if grid < 2:
        raise InvalidParameterError(f"grid must be at least 2, got {grid}")
    if space == "task" and not (system.has_task_space and system.task_dim == 2):
        raise InvalidParameterError(f"system {system.name!r} has no planar task space")
    window = system.chart_range if space == "joint" else system.task_range
    box = np.asarray(ranges if ranges is not None else window, dtype=float)
    if box is None or box.shape != (4,) or not (box[0] < box[1] and box[2] < box[3]):
        raise InvalidParameterError("--range needs X0,X1,Y0,Y1 with X0 < X1 and Y0 < Y1")
    xs, ys = np.meshgrid(np.linspace(box[0], box[1], grid), np.linspace(box[2], box[3], grid))
    centers = np.stack([xs.ravel(), ys.ravel()], axis=-1)
    if space == "joint":
        q = centers
        keep = np.ones(len(q), dtype=bool)
        for constraint, value in system.constraint_values(q):
            keep &= (value >= constraint.lower) & (value <= constraint.upper)
    else:
        q_list, keep_list = [], []
        for point in centers:
            try:
                q_list.append(system.solve_inverse_kinematics(point))
                keep_list.append(True)
            except GeomotionError:
                q_list.append(np.zeros(system.dim))
                keep_list.append(False)
        q, keep = np.array(q_list), np.array(keep_list)
    if not np.any(keep):
        raise InvalidParameterError("no valid configuration in the requested range")
    return ellipse_field(centers[keep], ellipse_forms(system, q[keep], kind, space))


def ellipse_scale(field: EllipseField, spacing: float, fill: float = 0.45) -> float:
    """Drawing scale that makes the largest semi-major axis ``fill · spacing`` long.

    Parameters
    ----------
    field : EllipseField
    spacing : float
        Grid spacing in plot units.
    fill : float
        Fraction of the spacing taken by the largest semi-major axis (0.5 makes neighbours
        touch).

    Returns
    -------
    float
        Factor for :meth:`EllipseField.outline` (plot units per unit of the ellipse field).
    """
    largest = float(np.max(field.semi_major))
    if not (np.isfinite(largest) and largest > 0):
        raise InvalidParameterError("ellipse field has no finite semi-major axis")
    return fill * spacing / largest


def plot_ellipse_field(
    ax: Axes, field: EllipseField, scale: float = 1.0, points: int = 60, **style: Any
) -> LineCollection:
    """Draw the outlines of an ellipse field in a 2-D chart.

    Parameters
    ----------
    ax : Axes
    field : EllipseField
    scale : float
        Drawing scale (see :func:`ellipse_scale`).
    points : int
        Vertices per outline.
    **style
        LineCollection keywords; a light grey thin line by default.

    Returns
    -------
    LineCollection
    """
    outlines = field.outline(points, scale).reshape(-1, points, 2)
    lc = LineCollection(list(outlines), **{**_ELLIPSE_STYLE, **style})
    ax.add_collection(lc)
    return lc
