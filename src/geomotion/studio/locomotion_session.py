"""The locomotion tab's state: a system, a body frame and a gait drawn through control points.

A drawn gait is the periodic cubic spline through its control points, evenly spaced in phase:
the same :class:`~geomotion.locomotion.gaits.SplineGait` that ``geomotion displacement --gait
csv`` builds from a CSV of the points with the first repeated (:meth:`LocomotionSession.
export_csv`). Every readout comes from the library's front doors, so the page and the command
line give the same numbers for the same gait (tested through that round trip).
"""

from __future__ import annotations

import io
import os
import shlex
import tempfile
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.results import ClosedForm, ResultMixin

__all__ = ["GaitReadout", "LocomotionSession"]

#: samples of a drawn gait checked against the bounds and for self-crossing
_CHECK_SAMPLES = 512
#: fewest control points of a closed curve
_MIN_POINTS = 3
#: models kept in memory (a switch back to a system or frame seen before is instant)
_MODEL_CACHE_SIZE = 16
_models: dict[tuple[Any, ...], Any] = {}
_models_lock = threading.Lock()


def _cached_model(system: str, frame: str | None, params: dict[str, Any], progress: Any) -> Any:
    """``locomotion_model(system, …)``, built once per system, frame, parameters and file date.

    Tabulations are also cached on disk by the library; this keeps the built model (its
    evaluators and minimum-perturbation frame) for the life of the server.
    """
    from geomotion.locomotion.models import locomotion_model

    stamp = os.stat(system).st_mtime_ns if os.path.isfile(system) else None
    key = (system, stamp, frame, tuple(sorted((k, repr(v)) for k, v in params.items())))
    with _models_lock:
        if key in _models:
            return _models[key]
    model = locomotion_model(system, params=params or None, frame=frame, progress=progress)
    with _models_lock:
        if len(_models) >= _MODEL_CACHE_SIZE:
            _models.pop(next(iter(_models)))
        _models[key] = model
    return model


@dataclass(frozen=True)
class GaitReadout(ClosedForm, ResultMixin):
    """The live numbers of a drawn gait (those of ``geomotion displacement`` for it).

    Attributes
    ----------
    exact, stokes : ndarray, shape=(3,)
        Net ``(x, y, θ)`` of one cycle (m, m, rad): SE(2) reconstruction and ``∬D``.
    path_length : float
        Metric length of the gait.
    cost_pointwise, cost_mean_effort, cost_time_optimal : float
        ``C_i``, ``C_ii`` and ``C∞`` of the gait paced at constant phase rate over a unit
        period.
    torque_squared : float
        ``∫‖τ‖² dt`` over that pacing.
    cost_name : str
        ``pathlength`` or ``inertial``: which cost :attr:`efficiency` divides by.
    direction : str
        ``x``, ``y`` (the translation's norm) or ``theta`` (the rotation).
    efficiency : float
        ``|g| / cost`` (eq. 4.16).
    """

    exact: FloatArray
    stokes: FloatArray
    path_length: float
    cost_pointwise: float
    cost_mean_effort: float
    cost_time_optimal: float
    torque_squared: float
    cost_name: str
    direction: str
    efficiency: float

    _how = "geomotion displacement of the drawn gait"

    def summary(self) -> str:
        """The readout as text.

        Returns
        -------
        str
        """
        g, s = self.exact, self.stokes
        return (
            f"exact (x, y, θ) = ({g[0]:.6g}, {g[1]:.6g}, {g[2]:.6g}); Stokes = "
            f"({s[0]:.6g}, {s[1]:.6g}, {s[2]:.6g}); length {self.path_length:.6g}; C_i "
            f"{self.cost_pointwise:.6g}, C_ii {self.cost_mean_effort:.6g}; efficiency "
            f"({self.direction}, {self.cost_name}) {self.efficiency:.6g}"
        )


class LocomotionSession:
    """A locomotor, a body frame, a direction and cost, and a gait through control points.

    Parameters
    ----------
    system : str
        A catalogue locomotor, a ``.toml`` chain or a saved fit (``.npz``).
    frame : str, optional
        Body frame (default: the system's own; ``"minimum-perturbation"`` too).
    direction : {'x', 'y', 'theta'}
        What the efficiency measures.
    cost : {'pathlength', 'inertial'}
        The efficiency's cost: metric length or the mean-effort ``C_ii``.
    params : dict, optional
        System parameters (``--param``).
    waypoints : int
        Waypoints of the constant-rate pacing the costs use (``displacement --waypoints``).
    progress : callable, optional
        ``progress(what, done, total)`` while the model is built (a tabulation, the
        minimum-perturbation frame); models are kept in memory once built.
    """

    def __init__(
        self,
        system: str,
        *,
        frame: str | None = None,
        direction: str = "x",
        cost: str = "pathlength",
        params: dict[str, Any] | None = None,
        waypoints: int | None = None,
        progress: Any = None,
    ) -> None:
        from geomotion.locomotion._arguments import checked_choice
        from geomotion.locomotion.gait_optimizer import GAIT_COSTS, GAIT_DIRECTIONS
        from geomotion.locomotion.reconstruction import COST_WAYPOINTS

        checked_choice(direction, "direction", GAIT_DIRECTIONS)
        checked_choice(cost, "cost", GAIT_COSTS)
        self.system, self.frame, self.params = system, frame, dict(params or {})
        self.direction, self.cost = direction, cost
        self.waypoints = COST_WAYPOINTS if waypoints is None else waypoints
        if not isinstance(system, str):
            raise InvalidParameterError(
                f"`system` must be a system name or file, got {type(system).__name__}"
            )
        self.model = _cached_model(system, frame, self.params, progress or False)
        if self.model.connection.dim != 2:
            raise InvalidParameterError("the studio draws gaits of two shape variables")
        lo, hi = self.model.connection.shape_range
        self.points = _ellipse_points((0.5 * (lo + hi),) * 2, (0.3 * (hi - lo),) * 2, 0.0, 8)

    # --- the gait ------------------------------------------------------------------------

    @property
    def connection(self) -> Any:
        """The system's connection in the session's frame."""
        return self.model.connection

    def gait(self) -> Any:
        """The drawn gait: the periodic cubic spline through the control points.

        Returns
        -------
        SplineGait
        """
        from geomotion.locomotion.gaits import SplineGait

        return SplineGait(self.points, require_closed=False)

    def set_points(self, points: ArrayLike) -> None:
        """Replace the control points (checked: inside the bounds, not crossing itself).

        Parameters
        ----------
        points : array_like, shape=(k, 2)
            Control points in order along the gait (rad, or rad/m), k ≥ 3, not closed.
        """
        from geomotion.validation import as_float_array

        pts = as_float_array(points, "points")
        if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < _MIN_POINTS:
            raise InvalidParameterError(
                f"`points` must be k ≥ {_MIN_POINTS} rows of 2 shape values, got {pts.shape}"
            )
        self._check(pts)
        self.points = pts

    def move_point(self, index: int, point: ArrayLike) -> None:
        """Drag control point ``index`` to ``point``.

        Parameters
        ----------
        index : int
            Which control point.
        point : array_like, shape=(2,)
            Its new position.
        """
        pts = self.points.copy()
        pts[self._index(index)] = np.asarray(point, dtype=float)
        self.set_points(pts)

    def add_point(self, after: int) -> None:
        """Insert a control point on the curve halfway (in phase) after point ``after``.

        Parameters
        ----------
        after : int
            The control point it follows.
        """
        k = self._index(after)
        count = self.points.shape[0]
        middle = self.gait().point(np.array([(k + 0.5) / count]))[0]
        self.set_points(np.insert(self.points, k + 1, middle, axis=0))

    def remove_point(self, index: int) -> None:
        """Delete control point ``index`` (at least three remain).

        Parameters
        ----------
        index : int
            Which control point.
        """
        if self.points.shape[0] <= _MIN_POINTS:
            raise InvalidParameterError(f"a gait needs at least {_MIN_POINTS} control points")
        self.set_points(np.delete(self.points, self._index(index), axis=0))

    def preset(
        self, centre: ArrayLike, semi_axes: ArrayLike, angle: float = 0.0, count: int = 8
    ) -> None:
        """Start from an ellipse (a circle when the semi-axes are equal) of ``count`` points.

        Parameters
        ----------
        centre, semi_axes : array_like, shape=(2,)
            Centre and semi-axes (rad); a negative first semi-axis runs clockwise.
        angle : float
            Rotation of the first axis, rad.
        count : int
            Control points.
        """
        self.set_points(_ellipse_points(centre, semi_axes, angle, count))

    def load_csv(self, path: str) -> None:
        """Control points from a gait CSV (``displacement --gait csv``'s format).

        Parameters
        ----------
        path : str
            The file; its last row repeats the first.
        """
        from geomotion.locomotion.gait_files import gait_from_csv

        self.set_points(gait_from_csv(path).samples)

    def load_csv_text(self, text: str | bytes) -> None:
        """Control points from the text of a gait CSV (an uploaded file).

        Parameters
        ----------
        text : str or bytes
            The file's contents, read exactly as :meth:`load_csv` reads a file.
        """
        data = text.encode() if isinstance(text, str) else bytes(text)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "gait.csv")
            with open(path, "wb") as handle:
                handle.write(data)
            self.load_csv(path)

    def _index(self, index: int) -> int:
        count = self.points.shape[0]
        if isinstance(index, bool) or not isinstance(index, int | np.integer):
            raise InvalidParameterError(f"control point index must be an integer, got {index!r}")
        if not -count <= int(index) < count:
            raise InvalidParameterError(f"control point {index} does not exist ({count} points)")
        return int(index) % count

    def _check(self, points: FloatArray) -> None:
        from geomotion.locomotion.gait_optimizer import check_gait_curve
        from geomotion.locomotion.gaits import SplineGait

        curve = SplineGait(points, require_closed=False).point(
            np.arange(_CHECK_SAMPLES) / _CHECK_SAMPLES
        )
        check_gait_curve(self.connection, curve)

    # --- readouts ------------------------------------------------------------------------

    def readout(self) -> GaitReadout:
        """Exact and Stokes displacement, length, costs and efficiency of the drawn gait.

        Returns
        -------
        GaitReadout
            The numbers of :func:`~geomotion.locomotion.reconstruction.displacement` with
            ``waypoints`` (those ``geomotion displacement`` prints for the exported CSV).
        """
        from geomotion.locomotion.reconstruction import displacement

        result = displacement(self.connection, self.gait(), waypoints=self.waypoints)
        costs = dict(result.costs or {})
        g = result.exact
        moved = abs(float(g[2])) if self.direction == "theta" else float(np.hypot(g[0], g[1]))
        divisor = result.path_length if self.cost == "pathlength" else costs["cost_mean_effort"]
        return GaitReadout(
            exact=g,
            stokes=result.stokes,
            path_length=result.path_length,
            cost_pointwise=costs["cost_pointwise"],
            cost_mean_effort=costs["cost_mean_effort"],
            cost_time_optimal=costs["cost_time_optimal"],
            torque_squared=costs["torque_squared"],
            cost_name=self.cost,
            direction=self.direction,
            efficiency=moved / divisor,
        )

    def field(self, grid: int = 41) -> Any:
        """The constraint curvature of the session's direction on a grid (the heat map).

        Parameters
        ----------
        grid : int
            Points per axis.

        Returns
        -------
        ShapeField
        """
        from geomotion.locomotion.fields import shape_field

        return shape_field(self.model, "ccf", self.direction, grid=grid)

    def optimise(
        self, *, method: str = "nlp", objective: str = "efficiency", **options: Any
    ) -> Any:
        """Optimise from the drawn gait (``geomotion gait``), leaving the drawing unchanged.

        Parameters
        ----------
        method, objective : str
            As :func:`~geomotion.locomotion.gait_optimizer.optimize_gait`.
        **options
            Further options of :func:`~geomotion.locomotion.gait_optimizer.optimize_gait`
            (``max_iterations``, ``tol``, ``max_waypoints``).

        Returns
        -------
        GaitResult
        """
        from geomotion.locomotion.gait_optimizer import GAIT_WAYPOINTS, optimize_gait
        from geomotion.locomotion.paced_gait import PacedGait

        start = PacedGait.from_gait(self.gait(), GAIT_WAYPOINTS)
        return optimize_gait(
            self.connection,
            start,
            objective=objective,
            direction=self.direction,
            cost=self.cost,
            method=method,
            **options,
        )

    # --- export --------------------------------------------------------------------------

    def export_csv(self) -> str:
        """The control points as a gait CSV (header, points, the first repeated).

        Returns
        -------
        str
            Readable by ``geomotion displacement --gait csv``, which rebuilds the same spline.
        """
        out = io.StringIO()
        out.write("r1,r2\n")
        for row in np.vstack([self.points, self.points[:1]]):
            out.write(f"{float(row[0])!r},{float(row[1])!r}\n")
        return out.getvalue()

    def export_json(self) -> dict[str, Any]:
        """The session's system, frame, control points and readout.

        Returns
        -------
        dict
        """
        return {
            "system": self.system,
            "frame": self.connection.frame,
            "direction": self.direction,
            "cost": self.cost,
            "points": self.points.tolist(),
            "readout": self.readout().to_dict(),
        }

    def cli_command(self, csv_path: str = "gait.csv") -> str:
        """The ``geomotion displacement`` command that prints this readout from the CSV.

        Parameters
        ----------
        csv_path : str
            Where the CSV of :meth:`export_csv` is saved.

        Returns
        -------
        str
        """
        words = ["geomotion", "displacement", self.system]
        if self.frame:
            words += ["--frame", self.frame]
        for name, value in self.params.items():
            words += ["--param", f"{name}={value}"]
        words += ["--gait", "csv", "--csv", csv_path, "--waypoints", str(self.waypoints), "--json"]
        return shlex.join(words)


def _ellipse_points(
    centre: ArrayLike, semi_axes: ArrayLike, angle: float, count: int
) -> FloatArray:
    """``count`` points evenly in phase on an ellipse (clockwise for a negative first axis).

    A negative first axis mirrors the ellipse through its centre along that axis: the points
    start on the opposite side and run clockwise (the ellipse turned by π, run backwards).
    """
    from geomotion.locomotion.gaits import EllipseGait

    a, b = (float(v) for v in np.asarray(semi_axes, dtype=float))
    mirrored = a < 0
    ellipse = EllipseGait(centre, (abs(a), abs(b)), angle + (np.pi if mirrored else 0.0), mirrored)
    return np.asarray(ellipse.point(np.arange(count) / count), dtype=float)
