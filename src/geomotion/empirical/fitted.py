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
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.empirical.fit import EmpiricalFit, fit_from_csv
from geomotion.errors import InvalidParameterError
from geomotion.locomotion.connection import TabulatedConnection

__all__ = ["FIT_FRAME", "FitRun", "FittedBody", "fit_dataset", "fitted_connection"]

#: body frame of a fitted model: the frame its body velocities were measured in
FIT_FRAME = "empirical"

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
) -> TabulatedConnection:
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
    TabulatedConnection
        Named after the file stem; kind ``viscous``.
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
class FitRun:
    """What ``geomotion fit`` reports: the fit, where it was saved, and the figure's path.

    Attributes
    ----------
    fit : EmpiricalFit
        The fitted connection and metric.
    saved : str or None
        File the fit was written to.
    plot : str or None
        Figure path (set by the caller that draws it).
    """

    fit: EmpiricalFit
    saved: str | None = None
    plot: str | None = None

    @property
    def success(self) -> bool:
        """A fit is a closed-form least-squares solve: always True.

        Returns
        -------
        bool
        """
        return True

    @property
    def message(self) -> str:
        """How the fit was obtained.

        Returns
        -------
        str
        """
        return "kernel-weighted local polynomial least squares (§7.1)"

    def to_dict(self) -> dict[str, Any]:
        """The fit's scalars, then ``saved`` and ``plot`` (the ``fit --json`` document).

        Returns
        -------
        dict
        """
        return {**self.fit.scalars(), "saved": self.saved, "plot": self.plot}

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
    grid: int = 15,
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

    if connection_data is None:
        connection_data = shipped_dataset("connection")
        metric_data = metric_data or shipped_dataset("power")
    fit = fit_from_csv(connection_data, metric_data, grid=grid, shape_range=shape_range)
    saved = str(fit.save(out)) if out else None
    return FitRun(fit, saved)
