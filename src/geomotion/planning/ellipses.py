"""Ellipse (Tissot) fields of a mechanism's metric and everted metric (figs. 2.2a, 3.1, 3.4b).

*Metric ellipses* in a joint chart are the unit-energy velocities ``{δq : δqᵀ M δq = 1}``.
*Everted (torque) ellipses* are the accelerations reachable with unit actuator effort
``‖u‖² = τᵀ W τ``: in the joint chart ``{A : Aᵀ (M W M) A = 1}``; in a planar task space
``x = FK(q)`` with Jacobian ``Jx`` they are ``{a : aᵀ (Jx⁻ᵀ M W M Jx⁻¹) a = 1}`` (for a point mass
at the end effector ∝ the dissertation's ``J Jᵀ`` ellipses); on a sphere, in orthonormal
(east, north) surface coordinates with ``S = diag(R cos lat, R)``, ``S⁻ᵀ M W M S⁻¹``. Major axes
are the cheap directions.

The figures draw the fields computed here (:mod:`geomotion.plots.fixed_base.ellipses`); nothing
here draws.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import GeomotionError, InvalidParameterError
from geomotion.geometry import EllipseField, ellipse_field
from geomotion.limits import check_size
from geomotion.mechanics import FixedBaseSystem
from geomotion.planning._arguments import COORDINATE_LIMIT, require_finite_result
from geomotion.results import ClosedForm
from geomotion.systems import as_mechanism
from geomotion.validation import as_float_array, whole_number

if TYPE_CHECKING:
    from geomotion.planning.optimal import PlanResult

__all__ = [
    "ELLIPSE_KINDS",
    "ELLIPSE_SPACES",
    "DEFAULT_ELLIPSE_GRID",
    "ELLIPSE_GRID_LIMIT",
    "TASK_GRID_LIMIT",
    "EllipseGrid",
    "ellipse_forms",
    "ellipse_grid",
    "chart_metric_ellipses",
    "task_everted_ellipses",
    "surface_everted_forms",
    "embedded_points",
    "task_lattice_configurations",
    "plan_ellipses",
    "plan_space",
    "chart_axis_labels",
]

ELLIPSE_KINDS = ("metric", "everted")
"""``metric``: unit-energy velocities; ``everted``: unit-effort accelerations."""
ELLIPSE_SPACES = ("joint", "task")
"""Charts an ellipse field is computed in: the joint chart or the end-effector plane."""
DEFAULT_ELLIPSE_GRID = 9
"""Lattice points per axis of :func:`ellipse_grid`."""
ELLIPSE_GRID_LIMIT = 1000
"""Most lattice points per axis in the joint chart (``GEOMOTION_MAX_GRID``): 10⁶ points take
about 11 s and 0.6 GB (the two-link arm's everted forms); 5000 per axis would need 25 times
that."""
TASK_GRID_LIMIT = 200
"""Most lattice points per axis in the task plane (``GEOMOTION_MAX_TASK_GRID``): each point
is solved by inverse kinematics (about 0.2 ms), so 200 × 200 take about 8 s."""


def ellipse_forms(system: FixedBaseSystem, q: ArrayLike, kind: str, space: str) -> FloatArray:
    """Quadratic forms whose unit ellipses are drawn.

    ``metric``: ``M`` (unit kinetic-energy velocities). ``everted``: ``M W M`` (accelerations
    reachable with unit actuator effort ``τᵀWτ``, eq. (3.12)). In task space both are pulled back
    through the inverse task Jacobian, ``Jx⁻ᵀ G Jx⁻¹`` — the everted one is then ∝ ``J Jᵀ``
    (fig. 3.4b).

    Parameters
    ----------
    system : FixedBaseSystem
        FixedBaseSystem providing ``M(q)``, ``W(q)`` and (for ``space="task"``) ``Jx(q)``.
    q : array_like, shape=(..., n)
        Configurations (rad or m per coordinate).
    kind : {"metric", "everted"}
        Which form.
    space : {"joint", "task"}
        Chart the form acts in.

    Returns
    -------
    ndarray, shape=(..., n, n)
        SPD forms; joint space in the coordinates' units, task space in m.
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
    out: FloatArray = np.swapaxes(jac_inv, -1, -2) @ form @ jac_inv
    return out


def chart_metric_ellipses(system: FixedBaseSystem, q: ArrayLike) -> EllipseField:
    """Metric (unit kinetic-energy velocity) ellipses ``δqᵀ M δq = 1`` at joint points ``q``.

    Parameters
    ----------
    system : FixedBaseSystem
        A two-coordinate mechanism.
    q : array_like, shape=(..., 2)
        Chart points, which are also the ellipse centres.

    Returns
    -------
    EllipseField
        Semi-axes in the coordinates' units per unit of ``√(δqᵀMδq)``.
    """
    pts = np.asarray(q, dtype=float)
    return ellipse_field(pts, ellipse_forms(system, pts, "metric", "joint"))


def task_everted_ellipses(system: FixedBaseSystem, q: ArrayLike) -> EllipseField:
    """Task-space torque ellipses ``aᵀ (Jx⁻ᵀ M W M Jx⁻¹) a = 1`` at configurations ``q``.

    Parameters
    ----------
    system : FixedBaseSystem
        A two-coordinate mechanism with a planar task space.
    q : array_like, shape=(m, 2)
        Configurations; the ellipses are centred at ``FK(q)``.

    Returns
    -------
    EllipseField
        Semi-axes in m/s² per unit effort (the end-effector accelerations reachable with
        ``‖u‖ = 1``).
    """
    pts = np.asarray(q, dtype=float)
    return ellipse_field(
        system.forward_kinematics(pts), ellipse_forms(system, pts, "everted", "task")
    )


def embedded_points(system: FixedBaseSystem, q: ArrayLike) -> FloatArray:
    """3-D positions of chart points of a system with an embedding (sphere, gimbal).

    Parameters
    ----------
    system : FixedBaseSystem
        A system whose ``embed`` is defined.
    q : array_like, shape=(..., n)
        Configurations.

    Returns
    -------
    ndarray, shape=(..., 3)
        Positions, m.

    Raises
    ------
    InvalidParameterError
        The system has no embedding.
    """
    xyz = system.embed(q)
    if xyz is None:
        raise InvalidParameterError(f"system {system.name!r} has no embedding in 3-D")
    return xyz


def surface_everted_forms(system: FixedBaseSystem, q: ArrayLike) -> FloatArray:
    """Everted forms ``S⁻ᵀ M W M S⁻¹`` of a sphere-like system in (east, north) coordinates.

    ``S = diag(R cos lat, R)`` maps ``(q̇_lon, q̇_lat)`` to the (east, north) velocity of the mass on
    the sphere of radius ``R = ‖embed(q)‖``; the unit ellipse of the returned form is the set of
    surface accelerations (m/s²) reachable with unit actuator effort (fig. 3.1b).

    Parameters
    ----------
    system : FixedBaseSystem
        A system with coordinates (longitude, latitude) and an embedding (sphere, gimbal).
    q : array_like, shape=(..., 2)
        (longitude, latitude), rad.

    Returns
    -------
    ndarray, shape=(..., 2, 2)
        Forms in (east, north) surface coordinates, m.
    """
    pts = np.asarray(q, dtype=float)
    radius = np.linalg.norm(embedded_points(system, pts), axis=-1)
    s_inv = np.zeros(pts.shape[:-1] + (2, 2))
    s_inv[..., 0, 0] = 1.0 / (radius * np.cos(pts[..., 1]))
    s_inv[..., 1, 1] = 1.0 / radius
    form = ellipse_forms(system, pts, "everted", "joint")
    out: FloatArray = np.swapaxes(s_inv, -1, -2) @ form @ s_inv
    return out


def _inverse_kinematics_where_reachable(
    system: FixedBaseSystem, points: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Configurations of task points, ``shape=(m, n)``, and which were reachable."""
    q_list, keep_list = [], []
    for point in points:
        try:
            q_list.append(system.solve_inverse_kinematics(point))
            keep_list.append(True)
        except GeomotionError:
            q_list.append(np.zeros(system.dim))
            keep_list.append(False)
    return np.array(q_list), np.array(keep_list, dtype=bool)


def task_lattice_configurations(
    system: FixedBaseSystem, xs: ArrayLike, ys: ArrayLike
) -> tuple[FloatArray, float]:
    """Reachable configurations of a task-space lattice and the lattice spacing.

    Parameters
    ----------
    system : FixedBaseSystem
        A mechanism with a planar task space and inverse kinematics.
    xs, ys : array_like, shape=(k,)
        Lattice abscissae and ordinates, m (rows of ``ys``, each scanned along ``xs``).

    Returns
    -------
    q : ndarray, shape=(m, n)
        Configurations of the reachable lattice points (unreachable ones left out).
    spacing : float
        The smaller lattice step, m.
    """
    x_arr, y_arr = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    xg, yg = np.meshgrid(x_arr, y_arr)
    q, keep = _inverse_kinematics_where_reachable(
        system, np.stack([xg.ravel(), yg.ravel()], axis=-1)
    )
    spacing = float(min(np.min(np.diff(x_arr)), np.min(np.diff(y_arr))))
    return q[keep], spacing


@dataclass(frozen=True)
class EllipseGrid(ClosedForm):
    """An ellipse field of a mechanism on a lattice (the ``ellipses`` command).

    Attributes
    ----------
    system : str
        Name of the mechanism.
    kind : {"metric", "everted"}
    space : {"joint", "task"}
    field : EllipseField
        The ellipses, ``shape=(m,)`` after unreachable lattice points are left out.
    axis_labels : (str, str)
        Labels of the chart's axes with units.
    spacing : float
        Lattice step along the first axis, in the chart's units.
    """

    system: str
    kind: str
    space: str
    field: EllipseField
    axis_labels: tuple[str, str]
    spacing: float

    @property
    def message(self) -> str:
        """How the field was obtained."""
        return f"{self.kind} forms evaluated at {self.field.semi_major.size} lattice points"

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``geomotion ellipses --json``.

        Returns
        -------
        dict
            ``system``, ``kind``, ``space``, then ``centers`` (``shape=(m, 2)``),
            ``semi_major``, ``semi_minor`` and ``angle`` (rad), each ``shape=(m,)``.
        """
        f = self.field
        return {
            "system": self.system,
            "kind": self.kind,
            "space": self.space,
            "centers": f.centers.reshape(-1, 2).tolist(),
            "semi_major": f.semi_major.ravel().tolist(),
            "semi_minor": f.semi_minor.ravel().tolist(),
            "angle": f.angle.ravel().tolist(),
        }

    def summary(self) -> str:
        """One line: the count of ellipses and the range of their axis ratios.

        Returns
        -------
        str
        """
        ratio = self.field.semi_minor / self.field.semi_major
        return (
            f"{self.system}: {self.field.semi_major.size} {self.kind} ellipses in "
            f"{self.space} space; axis ratio {np.min(ratio):.3g}–{np.max(ratio):.3g}"
        )


def chart_axis_labels(system: FixedBaseSystem, space: str) -> tuple[str, str]:
    """Axis labels, with units, of a two-coordinate system's joint chart or task plane.

    Parameters
    ----------
    system : FixedBaseSystem
        The system (its coordinate names and units, or its task label).
    space : {"joint", "task"}
        Which chart.

    Returns
    -------
    (str, str)
        Labels of the first and second axis.
    """
    if space == "task":
        return (f"{system.task_label} x (m)", f"{system.task_label} y (m)")
    names, units = system.coordinate_names, system.coordinate_units
    return (f"{names[0]} ({units[0]})", f"{names[1]} ({units[1]})")


def _lattice_box(system: FixedBaseSystem, space: str, ranges: ArrayLike | None) -> FloatArray:
    window = system.chart_range if space == "joint" else system.task_range
    source = ranges if ranges is not None else window
    box = None if source is None else as_float_array(source, "ranges")
    if box is None or box.shape != (4,) or not (box[0] < box[1] and box[2] < box[3]):
        raise InvalidParameterError("--range needs X0,X1,Y0,Y1 with X0 < X1 and Y0 < Y1")
    if np.any(np.abs(box) > COORDINATE_LIMIT):
        raise InvalidParameterError(
            f"--range (`ranges`) must lie within ±{COORDINATE_LIMIT:g} (the chart's units)"
        )
    return box


def ellipse_grid(
    system: FixedBaseSystem,
    kind: str = "metric",
    space: str = "joint",
    grid: int = DEFAULT_ELLIPSE_GRID,
    ranges: ArrayLike | None = None,
) -> EllipseGrid:
    """Ellipse field on a ``grid × grid`` lattice of the joint chart or the task plane.

    Joint-chart points outside the path constraints and task-space lattice points that are
    unreachable or singular are left out.

    Parameters
    ----------
    system : FixedBaseSystem or str
        A two-coordinate mechanism (with a planar task space for ``space="task"``), or its name.
    kind : {"metric", "everted"}
        See :func:`ellipse_forms`.
    space : {"joint", "task"}
        Chart of the lattice and of the ellipses.
    grid : int
        Lattice points per axis, at least 2 (at most :data:`ELLIPSE_GRID_LIMIT` in the joint
        chart and :data:`TASK_GRID_LIMIT` in the task plane).
    ranges : array_like, shape=(4,), optional
        ``(x0, x1, y0, y1)`` of the lattice in the chart's units; default the system's
        ``chart_range`` or ``task_range``.

    Returns
    -------
    EllipseGrid
        The field and its labels.
    """
    system = as_mechanism(system)
    if system.dim != 2:
        raise InvalidParameterError("ellipse fields are drawn for two-coordinate systems")
    for word, what, choices in ((kind, "kind", ELLIPSE_KINDS), (space, "space", ELLIPSE_SPACES)):
        if not isinstance(word, str) or word not in choices:
            raise InvalidParameterError(
                f"`{what}` must be one of {', '.join(choices)}, got {word!r:.40}"
            )
    grid = whole_number(grid, "grid", 2)
    if space == "joint":
        check_size(grid, "grid", "GRID", ELLIPSE_GRID_LIMIT, "grid² configurations in memory")
    else:
        why = "one inverse-kinematics solve per lattice point"
        check_size(grid, "grid", "TASK_GRID", TASK_GRID_LIMIT, why)
    if space == "task" and not (system.has_task_space and system.task_dim == 2):
        raise InvalidParameterError(f"system {system.name!r} has no planar task space")
    box = _lattice_box(system, space, ranges)
    xs, ys = np.meshgrid(np.linspace(box[0], box[1], grid), np.linspace(box[2], box[3], grid))
    centers = np.stack([xs.ravel(), ys.ravel()], axis=-1)
    if space == "joint":
        q = centers
        keep = np.ones(len(q), dtype=bool)
        for constraint, value in system.constraint_values(q):
            keep &= (value >= constraint.lower) & (value <= constraint.upper)
    else:
        q, keep = _inverse_kinematics_where_reachable(system, centers)
    if not np.any(keep):
        raise InvalidParameterError("no valid configuration in the requested range")
    field = ellipse_field(centers[keep], ellipse_forms(system, q[keep], kind, space))
    labels = chart_axis_labels(system, space)
    result = EllipseGrid(system.name, kind, space, field, labels, (box[1] - box[0]) / (grid - 1))
    return require_finite_result(result, f"the {kind} ellipses of {system.name}")


def plan_space(result: PlanResult) -> str:
    """The chart a plan is drawn in: ``"task"`` for a planar task space, else ``"joint"``.

    Parameters
    ----------
    result : PlanResult
        A plan.

    Returns
    -------
    str
    """
    system = result.system
    return "task" if system.has_task_space and system.task_dim == 2 else "joint"


def plan_ellipses(result: PlanResult, grid: int = DEFAULT_ELLIPSE_GRID) -> EllipseGrid | None:
    """Everted (unit-effort) ellipses on a lattice around a plan's path (``plan --plot``).

    The lattice covers the path's bounding box padded by a quarter of its larger side, in the
    chart of :func:`plan_space`.

    Parameters
    ----------
    result : PlanResult
        A plan of a two-coordinate system.
    grid : int
        Lattice points per axis.

    Returns
    -------
    EllipseGrid or None
        None for systems with other than two coordinates, or when no lattice point is valid.
    """
    system = result.system
    if system.dim != 2:
        return None
    space = plan_space(result)
    _t, q, _qd, _qdd = result.dense(401)
    path = system.forward_kinematics(q) if space == "task" else q
    lo, hi = path.min(axis=0), path.max(axis=0)
    pad = 0.25 * max(float(np.max(hi - lo)), 1e-3)
    box = np.array([lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad])
    try:
        return ellipse_grid(system, "everted", space, grid, box)
    except GeomotionError:
        return None
