"""A saved empirical fit as a locomotion system: a body to draw and a connection to use.

A fit written by :meth:`~geomotion.empirical.EmpiricalFit.save` is a system like any
catalogue locomotor: :func:`fitted_connection` loads it as a
:class:`~geomotion.locomotion.TabulatedConnection` (in its measured frame, or in
minimum-perturbation coordinates derived from it), and :class:`FittedBody` stands in for the
locomotor where a body is needed (figures, the ``--json`` parameters): a fitted model has no
geometry, so its outline is a short bar.

:func:`fit_dataset` is the ``geomotion fit`` front door: fit CSV samples (the shipped SYNTHETIC
dataset by default), optionally save the fit, and report it as a :class:`FitRun`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.empirical.fit import fit_from_csv
from geomotion.empirical.model import EmpiricalFit
from geomotion.errors import InvalidParameterError
from geomotion.locomotion._arguments import checked_path
from geomotion.locomotion.connection import TabulatedConnection
from geomotion.locomotion.shifted_connection import ShiftedConnection
from geomotion.results import ClosedForm

__all__ = [
    "FIT_FRAME",
    "FIT_GRID",
    "FitFigureData",
    "FitRun",
    "FittedBody",
    "fit_dataset",
    "fit_figure_data",
    "fitted_connection",
]

#: body frame of a fitted model: the frame its body velocities were measured in
FIT_FRAME = "empirical"
#: fit grid points per shape axis (``geomotion fit``'s default)
FIT_GRID = 15

#: half-length of the bar drawn for a fitted body, in plot units of the body frame
_BAR = 0.05


class FittedBody:
    """What figures and ``--json`` need of a body for a fitted (empirical) model.

    Parameters
    ----------
    name : str
        The model's name (the file stem).
    shape_labels : sequence of str
        Labels of the shape variables.
    """

    #: a fitted model's metric is the power metric of eq. 7.2
    metric_name = "power"

    def __init__(self, name: str, shape_labels: Sequence[str] = ("α1", "α2")) -> None:
        self.name = name
        self.shape_labels = tuple(shape_labels)

    @property
    def shape_dim(self) -> int:
        """Number of shape variables.

        Returns
        -------
        int
        """
        return len(self.shape_labels)

    def outlines(self, r: ArrayLike) -> list[FloatArray]:
        """A short horizontal bar: a fitted model has no body geometry.

        Parameters
        ----------
        r : array_like, shape=(n,)
            Shape (unused).

        Returns
        -------
        list of ndarray, shape=(2, 2)
            One polyline, plot units.
        """
        return [np.array([[-_BAR, 0.0], [_BAR, 0.0]])]

    def parameters(self) -> dict[str, Any]:
        """The model's parameters for ``--json``.

        Returns
        -------
        dict
            ``{"medium": "empirical"}``.
        """
        return {"medium": FIT_FRAME}


def fitted_connection(
    path: str | Path,
    *,
    frame: str | None = None,
    shape_range: tuple[float, float] | None = None,
    grid: int | None = None,
) -> TabulatedConnection | ShiftedConnection:
    """Load a saved fit as a connection.

    Parameters
    ----------
    path : str or Path
        A ``.npz`` or ``.json`` file written by :meth:`EmpiricalFit.save`.
    frame : str, optional
        ``None`` or ``"empirical"`` (the measured frame), or ``"minimum-perturbation"``.
    shape_range : (float, float), optional
        Box of the minimum-perturbation frame (default: the fit's grid), rad.
    grid : int, optional
        Points per axis of that box (default 41).

    Returns
    -------
    TabulatedConnection or ShiftedConnection
        Named after the file stem; kind ``viscous`` (a :class:`ShiftedConnection` of the fitted
        table in minimum-perturbation coordinates).
    """
    from geomotion.locomotion.build import (
        FRAME_GRID,
        MINIMUM_PERTURBATION,
        minimum_perturbation_connection,
    )

    if frame not in (None, FIT_FRAME, MINIMUM_PERTURBATION):
        raise InvalidParameterError(
            f"a fitted model is in its measured frame; only {MINIMUM_PERTURBATION!r} can be "
            f"derived, not {frame!r}"
        )
    fit = EmpiricalFit.load(path)
    conn = fit.connection_field(name=Path(path).stem)
    if frame == MINIMUM_PERTURBATION:
        return minimum_perturbation_connection(
            conn, shape_range or conn.shape_range, grid or FRAME_GRID
        )
    return conn


@dataclass(frozen=True)
class FitRun(ClosedForm):
    """What ``geomotion fit`` reports: the fit, where it was saved, and the figure's path.

    Attributes
    ----------
    fit : EmpiricalFit
        The fitted connection and metric.
    saved : str or None
        File the fit was written to.
    plot : str or None
        Figure path (set by the caller that draws it).
    save_error : str or None
        Why the fit could not be written to ``out`` (then ``saved`` is None); the fit itself
        is complete.
    """

    fit: EmpiricalFit
    saved: str | None = None
    plot: str | None = None
    save_error: str | None = None

    _how: ClassVar[str] = "kernel-weighted local polynomial least squares (§7.1)"

    def to_dict(self) -> dict[str, Any]:
        """The fit's scalars, then ``saved`` and ``plot`` (the ``fit --json`` document).

        Returns
        -------
        dict
            With ``save_error`` last when the fit could not be written.
        """
        out = {**self.fit.scalars(), "saved": self.saved, "plot": self.plot}
        if self.save_error is not None:
            out["save_error"] = self.save_error
        return out

    def summary(self) -> str:
        """The text ``geomotion fit`` prints.

        Returns
        -------
        str
        """
        scalars = self.fit.scalars()
        grid = "×".join(str(g) for g in scalars["grid"])
        lines = [
            f"fitted {scalars.get('connection_samples')} connection and "
            f"{scalars.get('power_samples')} power samples on a {grid} grid"
            + (" (SYNTHETIC data)" if self.fit.synthetic else "")
        ]
        if self.saved:
            lines.append(
                f"fit saved to {self.saved}: use it as a system, e.g. geomotion field {self.saved}"
            )
        return "\n".join(lines)


def fit_dataset(
    connection_data: str | Path | None = None,
    metric_data: str | Path | None = None,
    *,
    grid: int = FIT_GRID,
    shape_range: tuple[float, float] | None = None,
    out: str | Path | None = None,
) -> FitRun:
    """Fit CSV test motions (ch. 7), by default the shipped SYNTHETIC dataset, and save the fit.

    Parameters
    ----------
    connection_data : str or Path, optional
        Connection samples CSV (:mod:`geomotion.empirical.synthetic`); default: the shipped
        dataset, whose power samples then serve as ``metric_data`` unless one is given.
    metric_data : str or Path, optional
        Power samples CSV; without it the metric is the identity.
    grid : int
        Fit grid points per axis.
    shape_range : (float, float), optional
        Fit box (default: the samples' extent), rad.
    out : str or Path, optional
        Save the fit there (``.npz`` or ``.json``).

    Returns
    -------
    FitRun
    """
    from geomotion.empirical.synthetic import shipped_dataset
    from geomotion.outputs import check_output_path

    connection_data = checked_path(connection_data, "connection_data")
    metric_data = checked_path(metric_data, "metric_data")
    target = checked_path(out, "out")
    if target is not None:  # before the work: a path that cannot be written is refused now
        from geomotion.locomotion.models import FIT_SUFFIXES

        check_output_path(target, "out", suffixes=FIT_SUFFIXES)
    if connection_data is None:
        connection_data = shipped_dataset("connection")
        metric_data = metric_data or shipped_dataset("power")
    fit = fit_from_csv(connection_data, metric_data, grid=grid, shape_range=shape_range)
    if target is None:
        return FitRun(fit, None)
    try:
        saved = str(fit.save(target))
    except OSError as exc:  # the fit is kept: the caller reports it and the failure
        return FitRun(fit, None, save_error=f"{exc.strerror or exc}: {exc.filename or target}")
    return FitRun(fit, saved)


@dataclass(frozen=True)
class FitFigureData:
    """What the figures of a fit draw (figs. 7.1–7.2), computed once.

    Attributes
    ----------
    field : ShapeField
        The fitted connection's ``ccf`` field (grid values give ``A`` and the metric), in
        minimum-perturbation coordinates or in the measured frame.
    chart : CartographicMap
        The fitted metric's cartographic reparameterisation (fig. 7.2B).
    synthetic : bool
        Whether the data were SYNTHETIC.
    """

    field: Any
    chart: Any
    synthetic: bool

    @property
    def success(self) -> bool:
        """Whether the cartographic relaxation converged.

        Returns
        -------
        bool
        """
        return bool(self.chart.success)

    @property
    def message(self) -> str:
        """How the data were obtained.

        Returns
        -------
        str
        """
        return (
            f"{self.field.frame} frame; cartographic map {'' if self.success else 'not '}converged"
        )

    def to_dict(self) -> dict[str, Any]:
        """The field and the chart as plain data.

        Returns
        -------
        dict
        """
        return {"field": self.field.to_dict(), "chart": self.chart.to_dict()}

    def summary(self) -> str:
        """The distortion before and after the cartographic map.

        Returns
        -------
        str
        """
        return (
            f"{self.field.system} ({self.field.frame}): metric distortion "
            f"{self.chart.distortion_before:.3f} → {self.chart.distortion_after:.3f}"
        )


#: grid points per axis of the minimum-perturbation frame drawn for a fit
FIGURE_FRAME_GRID = 31


def fit_figure_data(fit: EmpiricalFit, *, minimum_perturbation: bool = True) -> FitFigureData:
    """The fields the fit's figures draw (figs. 7.1–7.2).

    Parameters
    ----------
    fit : EmpiricalFit
        The fitted connection and metric.
    minimum_perturbation : bool
        Draw the connection in minimum-perturbation coordinates (as fig. 7.1), found on a
        31 × 31 grid over the fit's box; else in the measured frame on the fit's grid.

    Returns
    -------
    FitFigureData
    """
    from geomotion.empirical.cartographic import cartographic_map
    from geomotion.locomotion.build import minimum_perturbation_connection
    from geomotion.locomotion.fields import shape_field
    from geomotion.locomotion.models import LocomotionModel

    conn: Any = fit.connection_field()
    grid = int(conn.axes[0].size)
    if minimum_perturbation:
        conn = minimum_perturbation_connection(conn, conn.shape_range, FIGURE_FRAME_GRID)
        grid = FIGURE_FRAME_GRID
    model = LocomotionModel(FittedBody(conn.name, conn.shape_labels), conn)
    field = shape_field(model, "ccf", "x", grid=grid)
    return FitFigureData(field, cartographic_map(fit.axes, fit.metric), fit.synthetic)
