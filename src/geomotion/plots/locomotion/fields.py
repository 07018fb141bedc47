"""Figures of shape-space fields (figs. 4.4, 4.11, 7.1, A.4; ``geomotion field``).

:func:`shape_field_figure` and :func:`locomotor_field_figure` draw a computed
:class:`~geomotion.locomotion.fields.ShapeField` (from
:func:`~geomotion.locomotion.fields.shape_field`). The former conveniences :func:`field_figure`
and :func:`locomotor_figure`, which evaluated the connection inside the figure, are deprecated:
they warn and will go.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from geomotion.errors import InvalidParameterError
from geomotion.locomotion.connection import Connection
from geomotion.locomotion.fields import ShapeField, shape_field
from geomotion.locomotion.models import LocomotionModel
from geomotion.plots.locomotion.primitives import (
    _METRIC_TITLE,
    _SYMBOL,
    COMPONENTS,
    FIELD_KINDS,
    _ccf_label,
    _check_two,
    _d,
    _label_shape_axes,
    _title,
    plot_ccf,
    plot_connection_field,
    plot_metric_ellipses,
    plot_shapes,
    shape_unit,
)

__all__ = ["field_figure", "locomotor_field_figure", "locomotor_figure", "shape_field_figure"]


def _metric_panel(ax: Axes, body: Any, field: ShapeField) -> None:
    """Tissot ellipses of the metric on the field's lattice with the body drawn at each."""
    if field.lattice is None or field.lattice_metric is None:
        raise InvalidParameterError("the metric panel needs a metric field of two shape variables")
    spacing = field.lattice_spacing
    plot_metric_ellipses(ax, field.lattice, field.lattice_metric, spacing=spacing, fill=0.45)
    plot_shapes(ax, body, field.lattice, size=0.62 * spacing)
    ax.set_xlim(*field.shape_range)
    ax.set_ylim(*field.shape_range)
    ax.set_aspect("equal")


def _suptitle(fig: Figure, field: ShapeField) -> None:
    fig.suptitle(f"{field.system} ({field.medium_kind}), body frame: {field.frame}", fontsize=11)


def locomotor_field_figure(
    body: Any,
    field: ShapeField,
    *,
    gait_points: ArrayLike | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Constraint curvature and metric of a two-shape locomotor (figs. 4.4, 4.11, A.4).

    Panels: (a)–(c) the constraint curvature functions ``D_x``, ``D_y``, ``D_θ`` (eqs. 4.4–4.5,
    A.2), each with its colour bar; (d) the Tissot ellipses of the reduced metric (eq. 4.7,
    the inertia or power metric) with the robot's body drawn at the same shapes.

    Parameters
    ----------
    body : Locomotor or FittedBody
        For the body outlines, the metric's name and the shape units.
    field : ShapeField
        A ``metric`` field of two shape variables (its grid values give the curvature, its
        lattice the ellipses).
    gait_points : array_like, shape=(k, 2), optional
        A gait drawn over the curvature maps.
    fig : Figure, optional
        Draw into this (empty) figure; default a new 10 × 8.5 in one.

    Returns
    -------
    Figure
    """
    fig = fig or Figure(figsize=(10.0, 8.5), layout="compressed")
    unit = shape_unit(body)
    panels = fig.subplots(2, 2).ravel()
    titles = {
        "x": "x constraint curvature",
        "y": "y constraint curvature",
        "theta": "θ constraint curvature",
    }
    curvature = field.curvature[..., 0]
    for ax, letter, (name, row) in zip(panels[:3], "abc", COMPONENTS.items(), strict=True):
        plot_ccf(
            ax,
            field.axes,
            curvature[..., row],
            label=_ccf_label(name, unit),
            gait_points=gait_points,
        )
        _title(ax, letter, f"{titles[name]} {_d(name)}")
    ax = panels[3]
    _metric_panel(ax, body, field)
    _title(ax, "d", _METRIC_TITLE.get(field.metric_name, f"{field.metric_name} metric"))
    for ax in panels:
        _label_shape_axes(ax, field.shape_labels, unit)
    _suptitle(fig, field)
    return fig


def _deprecated(name: str, instead: str) -> None:
    warnings.warn(
        f"{name} evaluates the connection inside a figure and is deprecated: compute "
        f"field = geomotion.locomotion.shape_field(...) and draw {instead}",
        DeprecationWarning,
        stacklevel=3,
    )


def locomotor_figure(
    locomotor: Any,
    connection: Connection,
    *,
    grid: int = 41,
    gait_points: ArrayLike | None = None,
    shapes: int = 5,
) -> Figure:
    """Deprecated: evaluate ``connection`` on a grid and draw :func:`locomotor_field_figure`.

    Parameters
    ----------
    locomotor : Locomotor
        For the body outlines, the metric's name and the shape units.
    connection : Connection
        Its connection, evaluated on a ``grid × grid`` grid over ``connection.shape_range``.
    grid : int
        Grid points per axis of the curvature maps.
    gait_points : array_like, shape=(k, 2), optional
        A gait drawn over the curvature maps (see :meth:`Gait.point`).
    shapes : int
        Ellipses and bodies per axis in panel (d) (3 to 7).

    Returns
    -------
    Figure
    """
    _deprecated("locomotor_figure", "locomotor_field_figure(locomotor, field)")
    _check_two(connection)
    if not 3 <= shapes <= 7:
        raise InvalidParameterError(f"shapes must be between 3 and 7, got {shapes}")
    field = shape_field(
        LocomotionModel(locomotor, connection), "metric", "x", grid=grid, lattice=shapes
    )
    return locomotor_field_figure(locomotor, field, gait_points=gait_points)


def shape_field_figure(body: Any, field: ShapeField, *, ax: Axes | None = None) -> Figure:
    """One shape-space field (``geomotion field SYSTEM --plot``).

    Parameters
    ----------
    body : Locomotor or FittedBody
        For the bodies drawn over a metric field and the shape units.
    field : ShapeField
        ``ccf``: the constraint curvature ``D_c``; ``connection``: arrows of ``−A^c`` (the
        shape motion that produces positive ``ξ_c``) over a faint map of ``D_c``; ``metric``:
        Tissot ellipses of the reduced metric with the body drawn at the same shapes.
    ax : Axes, optional
        Draw here; default a new 6.2 × 5.4 in figure.

    Returns
    -------
    Figure
        ``ax``'s figure.
    """
    if len(field.axes) != 2:
        raise InvalidParameterError(
            f"shape-space figures need two shape variables; {field.system} has {len(field.axes)}"
        )
    if ax is None:
        ax = Figure(figsize=(6.2, 5.4), layout="compressed").add_subplot()
    fig = ax.get_figure()
    assert isinstance(fig, Figure)
    unit = shape_unit(body)
    component = field.component
    row = COMPONENTS[component]
    sym = _SYMBOL[component]
    if field.kind == "metric":
        _metric_panel(ax, body, field)
        metric_title = _METRIC_TITLE.get(field.metric_name, "metric")
        _title(ax, None, f"{metric_title}: unit-cost shape velocities")
    else:
        curvature = field.curvature[..., 0]
        label = _ccf_label(component, unit)
        if field.kind == "ccf":
            plot_ccf(ax, field.axes, curvature[..., row], label=label)
            _title(ax, None, f"constraint curvature {_d(component)}")
        else:
            plot_ccf(ax, field.axes, curvature[..., row], label=label, alpha=0.45)
            plot_connection_field(ax, field.axes, -field.grid_values.connection[..., row, :])
            arrows = f"$-A^{{{sym}}}$ (ṙ giving $\\xi_{{{sym}}} > 0$)"
            _title(ax, None, f"connection {arrows} over {_d(component)}")
    _label_shape_axes(ax, field.shape_labels, unit)
    _suptitle(fig, field)
    return fig


def field_figure(
    locomotor: Any,
    connection: Connection,
    kind: str,
    component: str = "theta",
    *,
    grid: int = 41,
    shape_range: tuple[float, float] | None = None,
) -> Figure:
    """Deprecated: evaluate ``connection`` on a grid and draw :func:`shape_field_figure`.

    Parameters
    ----------
    locomotor : Locomotor
        For the bodies and the shape units.
    connection : Connection
        Evaluated on ``grid × grid`` points.
    kind : {'ccf', 'connection', 'metric'}
        What to draw (:func:`shape_field_figure`).
    component : {'x', 'y', 'theta'}
        Body-velocity component ``c`` (ignored for ``metric``, but checked).
    grid : int
        Grid points per axis (the metric is drawn on a 7 × 7 lattice, 5 × 5 below 21).
    shape_range : (float, float), optional
        Range of both shape variables (default ``connection.shape_range``).

    Returns
    -------
    Figure
    """
    _deprecated("field_figure", "shape_field_figure(locomotor, field)")
    if kind not in FIELD_KINDS:
        raise InvalidParameterError(f"kind must be one of {', '.join(FIELD_KINDS)}, got {kind!r}")
    if component not in COMPONENTS:
        raise InvalidParameterError(
            f"component must be one of {', '.join(COMPONENTS)}, got {component!r}"
        )
    _check_two(connection)
    span = connection.shape_range if shape_range is None else shape_range
    if len(span) != 2:
        raise InvalidParameterError(f"shape_range needs two numbers lo, hi; got {span}")
    lo, hi = float(span[0]), float(span[1])
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise InvalidParameterError(f"shape_range must have lo < hi, got {lo}, {hi}")
    model = LocomotionModel(locomotor, connection)
    field = shape_field(model, kind, component, grid=grid, shape_range=(lo, hi))
    return shape_field_figure(locomotor, field)
