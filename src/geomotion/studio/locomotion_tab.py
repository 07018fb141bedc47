"""The locomotion tab of the studio page: a Bokeh figure and widgets bound to a session.

:class:`LocomotionTab` holds no physics: it turns what the page sends (dragged control points,
a chosen system or frame, a click on "optimise") into calls of
:class:`~geomotion.studio.locomotion_session.LocomotionSession` and turns the answers into the
data of the figure and the readout. A refused edit shows the library's message in the page and
puts the points back where they were.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from geomotion.errors import GeomotionError
from geomotion.studio.glyphs import ellipse_glyphs
from geomotion.studio.locomotion_session import LocomotionSession

__all__ = [
    "CURVE_SAMPLES",
    "ELLIPSE_GRID",
    "GAIT_PRESETS",
    "MOTION_CYCLES",
    "LocomotionTab",
    "readout_markdown",
]

#: points drawn along a gait curve
CURVE_SAMPLES = 257
#: grid of the constraint-curvature heat map, per axis
HEAT_MAP_GRID = 61
#: ellipses per axis of the metric layer
ELLIPSE_GRID = 9
#: cycles of the body's motion the animation shows
MOTION_CYCLES = 3
#: gait presets: semi-axes as fractions of the shape box's half-width, and the tilt (rad);
#: each is drawn through 8 control points about the box's centre, counter-clockwise
GAIT_PRESETS: dict[str, tuple[float, float, float]] = {
    "circle": (0.6, 0.6, 0.0),
    "ellipse": (0.8, 0.4, 0.0),
    "diagonal ellipse": (0.8, 0.35, 0.25 * 3.141592653589793),
}


def readout_markdown(session: LocomotionSession) -> str:
    """The readout of the drawn gait as a Markdown table (the library's numbers).

    Parameters
    ----------
    session : LocomotionSession
        The tab's session.

    Returns
    -------
    str
    """
    r = session.readout()
    g, s = r.exact, r.stokes
    rows = [
        ("exact displacement (x, y, θ)", f"{g[0]:.6g} m, {g[1]:.6g} m, {g[2]:.6g} rad"),
        ("Stokes ∬D (x, y, θ)", f"{s[0]:.6g} m, {s[1]:.6g} m, {s[2]:.6g} rad"),
        ("metric path length", f"{r.path_length:.6g}"),
        (
            "C_i, C_ii, C∞ (unit period)",
            f"{r.cost_pointwise:.6g}, {r.cost_mean_effort:.6g}, {r.cost_time_optimal:.6g}",
        ),
        (f"efficiency ({r.direction}, {r.cost_name})", f"{r.efficiency:.6g}"),
    ]
    return "| quantity | value |\n|---|---|\n" + "\n".join(f"| {a} | {b} |" for a, b in rows)


class LocomotionTab:
    """The state of the page's locomotion tab, independent of the web framework.

    Parameters
    ----------
    system : str
        The system shown first.
    frame : str, optional
        Its body frame.
    """

    def __init__(self, system: str = "low-re-swimmer", frame: str | None = None) -> None:
        self.session = LocomotionSession(system, frame=frame)
        self.message = ""
        self.optimum: Any = None

    def choose(
        self,
        *,
        system: str | None = None,
        frame: str | None = None,
        direction: str | None = None,
        cost: str | None = None,
        progress: Any = None,
    ) -> bool:
        """Switch system, frame, direction or cost, keeping the drawn points where they fit.

        Parameters
        ----------
        system, frame, direction, cost : str, optional
            The new choice (``frame="own"`` is the system's own frame).
        progress : callable, optional
            ``progress(what, done, total)`` while a new model is built.

        Returns
        -------
        bool
            Whether the switch was made (else :attr:`message` says why and nothing changed).
        """
        old = self.session
        try:
            session = LocomotionSession(
                system or old.system,
                frame=(None if frame == "own" else frame) if frame is not None else old.frame,
                direction=direction or old.direction,
                cost=cost or old.cost,
                progress=progress,
            )
            if system is None or system == old.system:
                session.set_points(old.points)
        except GeomotionError as exc:
            self.message = str(exc)
            return False
        self.session, self.message, self.optimum = session, "", None
        return True

    def preset(self, name: str) -> bool:
        """Start from a preset gait (:data:`GAIT_PRESETS`) centred in the shape box.

        Parameters
        ----------
        name : str
            A key of :data:`GAIT_PRESETS`.

        Returns
        -------
        bool
            Whether it was taken.
        """
        if name not in GAIT_PRESETS:
            self.message = f"preset must be one of {', '.join(GAIT_PRESETS)}, got {name!r}"
            return False
        a, b, tilt = GAIT_PRESETS[name]
        lo, hi = self.session.connection.shape_range
        half = 0.5 * (hi - lo)
        return self._edit(
            lambda: self.session.preset((lo + half, lo + half), (a * half, b * half), tilt)
        )

    def load_csv(self, text: str | bytes) -> bool:
        """Control points from an uploaded gait CSV (``displacement --gait csv``'s format).

        Parameters
        ----------
        text : str or bytes
            The file's contents.

        Returns
        -------
        bool
            Whether it was taken (else :attr:`message` has the library's reason).
        """
        return self._edit(lambda: self.session.load_csv_text(text))

    def _edit(self, change: Any) -> bool:
        """Apply ``change()`` to the session; a refusal keeps the gait and sets the message."""
        try:
            change()
        except (GeomotionError, ValueError) as exc:
            self.message = str(exc)
            return False
        self.message = ""
        return True

    def drag(self, xs: Any, ys: Any) -> bool:
        """The points as the page now has them; refused edits keep the session's points.

        Parameters
        ----------
        xs, ys : sequence of float
            Control-point coordinates in order.

        Returns
        -------
        bool
            Whether the edit was taken (else :attr:`message` says why).
        """
        return self._edit(
            lambda: self.session.set_points(
                np.column_stack([np.asarray(xs, float), np.asarray(ys, float)])
            )
        )

    def optimise(
        self, method: str = "nlp", objective: str = "efficiency", progress: Any = None
    ) -> None:
        """Optimise from the drawing; the optimum is kept beside it.

        Parameters
        ----------
        method : {'nlp', 'soap-bubble'}
            The solver.
        objective : {'efficiency', 'displacement', 'stokes'}
            What it maximises (``geomotion gait --objective``).
        progress : callable, optional
            Receives a :class:`~geomotion.locomotion.gait_result.GaitProgress` per iteration;
            an exception it raises stops the run and propagates.
        """
        try:
            self.optimum = self.session.optimise(
                method=method, objective=objective, progress=progress
            )
            self.message = "" if self.optimum.success else self.optimum.status
        except GeomotionError as exc:
            self.optimum, self.message = None, str(exc)

    def motion(self, which: str = "drawn gait") -> Any:
        """The body executing the drawn gait (or the optimum) in the world, three cycles.

        Parameters
        ----------
        which : {'drawn gait', 'optimum'}
            Which gait.

        Returns
        -------
        BodyMotion
            :func:`~geomotion.locomotion.motion.body_motion` of it; raises when there is no
            optimum yet.
        """
        from geomotion.errors import InvalidParameterError
        from geomotion.locomotion.motion import body_motion

        if which == "optimum":
            if self.optimum is None:
                raise InvalidParameterError("there is no optimum yet: press optimise first")
            gait = self.optimum.gait.as_gait()
        elif which == "drawn gait":
            gait = self.session.gait()
        else:
            raise InvalidParameterError(f"animate 'drawn gait' or 'optimum', got {which!r}")
        return body_motion(self.session.model, gait, cycles=MOTION_CYCLES)

    def curve(self) -> dict[str, list[float]]:
        """The drawn gait, sampled, for the figure.

        Returns
        -------
        dict
            ``x`` and ``y`` (closed).
        """
        pts = self.session.gait().point(np.linspace(0.0, 1.0, CURVE_SAMPLES))
        return {"x": pts[:, 0].tolist(), "y": pts[:, 1].tolist()}

    def optimum_curve(self) -> dict[str, list[float]]:
        """The optimum, sampled (empty before "optimise").

        Returns
        -------
        dict
        """
        if self.optimum is None:
            return {"x": [], "y": []}
        pts = self.optimum.gait.as_gait().point(np.linspace(0.0, 1.0, CURVE_SAMPLES))
        return {"x": pts[:, 0].tolist(), "y": pts[:, 1].tolist()}

    def points(self) -> dict[str, list[float]]:
        """The control points for the figure's draggable glyph.

        Returns
        -------
        dict
        """
        return {"x": self.session.points[:, 0].tolist(), "y": self.session.points[:, 1].tolist()}

    def bounds(self) -> dict[str, list[float]]:
        """The shape bounds as a closed outline for the figure.

        Returns
        -------
        dict
            ``x`` and ``y`` of the box's corners, the first repeated.
        """
        lo, hi = self.session.connection.shape_range
        return {"x": [lo, hi, hi, lo, lo], "y": [lo, lo, hi, hi, lo]}

    def heat_map(self) -> dict[str, Any]:
        """The constraint curvature of the chosen direction over the shape box.

        Returns
        -------
        dict
            ``image`` (a grid, y rows), ``x``, ``y``, ``dw``, ``dh`` and the symmetric colour
            range ``limit``.
        """
        field = self.session.field(HEAT_MAP_GRID)
        lo, hi = self.session.connection.shape_range
        values = np.asarray(field.values, dtype=float)
        limit = float(np.max(np.abs(values))) or 1.0
        return {
            "image": [values.T],
            "x": [lo],
            "y": [lo],
            "dw": [hi - lo],
            "dh": [hi - lo],
            "limit": limit,
        }

    def ellipses(self) -> dict[str, list[float]]:
        """The metric's ellipses {δr : δrᵀMδr = 1} on a lattice, scaled to fit its cells.

        Returns
        -------
        dict
            ``x``, ``y`` (centres), ``width``, ``height`` (full axes, plot units) and
            ``angle`` (rad) of each ellipse, as Bokeh's ellipse glyph takes them.
        """
        from geomotion.geometry.ellipses import ellipse_field
        from geomotion.locomotion.connection import shape_grid

        conn = self.session.connection
        lo, hi = conn.shape_range
        inset = 0.5 * (hi - lo) / ELLIPSE_GRID
        _, mesh = shape_grid([(lo + inset, hi - inset)] * 2, ELLIPSE_GRID)
        centres = mesh.reshape(-1, 2)
        return ellipse_glyphs(ellipse_field(centres, conn.metric(centres)), 2.0 * inset)
