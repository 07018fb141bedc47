"""From a system name (or a saved empirical fit) to the body and connection the methods use.

:func:`locomotion_model` is what every locomotion command starts from: a catalogue locomotor,
a user chain in a ``.toml`` file, or a fit saved by ``geomotion fit`` (``.npz``/``.json``),
in its own body frame or in minimum-perturbation coordinates derived from it.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.locomotion.build import MINIMUM_PERTURBATION, build_connection
from geomotion.locomotion.connection import Connection

__all__ = ["LocomotorBody", "LocomotionModel", "locomotion_model"]

#: suffixes of files written by :meth:`geomotion.empirical.EmpiricalFit.save`
FIT_SUFFIXES = (".npz", ".json")


@runtime_checkable
class LocomotorBody(Protocol):
    """What figures and reports need of a body: a name, its metric's name, outlines, parameters.

    Every :class:`~geomotion.mechanics.locomotor.Locomotor` is one, and so is
    :class:`~geomotion.empirical.fitted.FittedBody`.
    """

    name: str

    @property
    def metric_name(self) -> str:
        """``"inertia"`` or ``"power"``."""
        ...

    def outlines(self, r: ArrayLike) -> list[FloatArray]:
        """The body at one shape, in the body frame.

        Parameters
        ----------
        r : array_like, shape=(n,)
            One shape.

        Returns
        -------
        list of ndarray, each shape=(k, 2)
            Polylines, m.
        """
        ...

    def parameters(self) -> dict[str, Any]:
        """The model's parameters.

        Returns
        -------
        dict
            JSON-safe values, SI.
        """
        ...


@dataclass(frozen=True)
class LocomotionModel:
    """A body and its connection.

    Attributes
    ----------
    body : LocomotorBody
        The locomotor (or the stand-in of a fitted model).
    connection : Connection
        Its local connection and reduced metric, in the chosen body frame.
    """

    body: Any
    connection: Connection


def locomotion_model(
    system: str,
    *,
    params: Mapping[str, Any] | None = None,
    frame: str | None = None,
    shape_range: tuple[float, float] | None = None,
    grid: int | None = None,
    progress: Any = False,
) -> LocomotionModel:
    """The body and connection of a named locomotor, a ``.toml`` chain or a saved fit.

    Parameters
    ----------
    system : str
        Catalogue name (``geomotion systems``), a ``.toml`` file, or a ``.npz``/``.json`` fit.
    params : mapping, optional
        Model parameters ``NAME → value`` (SI); for a ``.toml`` chain, numbers of the file
        (``density``, ``panels``, ``links.K.length``, …; :mod:`geomotion.systems.overrides`),
        exactly as if the file were edited; a fitted model has none.
    frame : str, optional
        Body frame (``com``, ``middle``, ``link:K``, …) or ``"minimum-perturbation"``;
        default: the system's own.
    shape_range : (float, float), optional
        Box used for tabulated fields and the minimum-perturbation frame (rad or rad/m).
    grid : int, optional
        Points per axis of that box.
    progress : bool or callable
        Show a progress bar while tabulating, or call ``progress(what, done, total)`` as the
        tabulation and the minimum-perturbation frame advance
        (:func:`~geomotion.locomotion.build.build_connection`).

    Returns
    -------
    LocomotionModel
    """
    if isinstance(system, os.PathLike):
        system = os.fspath(system)
    if not isinstance(system, str):
        raise InvalidParameterError(
            f"`system` must be a system name, a .toml file or a saved fit, got "
            f"{type(system).__name__}"
        )
    if shape_range is not None:
        from geomotion.locomotion._arguments import checked_span

        shape_range = checked_span(shape_range, "shape_range")
    if system.endswith(FIT_SUFFIXES):
        from geomotion.empirical.fitted import FittedBody, fitted_connection

        if params:
            raise InvalidParameterError("a fitted model has no parameters to set")
        conn = fitted_connection(system, frame=frame, shape_range=shape_range, grid=grid)
        return LocomotionModel(FittedBody(conn.name, conn.shape_labels), conn)
    from geomotion.systems.locomotors import get_locomotor

    derived = frame == MINIMUM_PERTURBATION
    locomotor = get_locomotor(system, params or {}, None if derived else frame)
    connection = build_connection(
        locomotor,
        frame=MINIMUM_PERTURBATION if derived else None,
        shape_range=shape_range,
        grid=grid,
        progress=progress,
    )
    return LocomotionModel(locomotor, connection)
