"""The fixed-base tab of the studio page: figure data and readouts of a session, no framework.

:class:`FixedBaseTab` holds no physics: it turns what the page sends (the dragged start, via and
goal points, a chosen system, cost or duration, "add via") into calls of
:class:`~geomotion.studio.fixed_base_session.FixedBaseSession` and turns the answers — the plan,
the plan of every other cost, the ellipse field, the drawn links — into the columns of the
page's Bokeh sources and its Markdown readouts. A refused edit shows the library's message and
keeps the last valid plan (and the points where they were).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from geomotion.errors import GeomotionError
from geomotion.studio.fixed_base_session import FixedBaseSession
from geomotion.studio.glyphs import ellipse_glyphs

__all__ = [
    "ANIMATION_FRAMES",
    "LINK_INSTANTS",
    "FixedBaseTab",
    "comparison_markdown",
    "plan_markdown",
]

#: frames of the animation of the links over the plan's duration
ANIMATION_FRAMES = 61
#: instants at which the links are drawn over the path
LINK_INSTANTS = 5
#: samples of the drawn path and of the effort profiles
PATH_SAMPLES = 201
#: colours of the start, via and goal markers
POINT_COLOURS = {"start": "#2ca02c", "via": "#9467bd", "goal": "#d62728"}


def _effort_unit(session: FixedBaseSession) -> str:
    """The unit of ``∫‖u‖² dt``: the squared effort unit times seconds (where the units agree)."""
    units = set(session.mechanism.effort_units or ["N·m"])
    return f"({units.pop()})²·s" if len(units) == 1 else "effort²·s"


def plan_markdown(session: FixedBaseSession) -> str:
    """The plan's readout (the numbers of ``geomotion plan`` for it) as a Markdown table.

    Parameters
    ----------
    session : FixedBaseSession
        The tab's session.

    Returns
    -------
    str
    """
    r = session.result
    c = r.costs
    rows = [
        (f"∫‖u‖² dt ({_effort_unit(session)})", f"{c.torque_squared:.6g}"),
        ("IC_F (inertial cost)", f"{c.inertial_cost:.6g}"),
        ("metric path length", f"{c.path_length:.6g}"),
        ("peak ‖u‖", f"{c.peak_torque:.6g}"),
        ("passage times (s)", ", ".join(f"{t:.4g}" for t in r.passage_times)),
        ("solver", f"{r.iterations} iterations, {r.solve_time_s:.3f} s"),
    ]
    head = f"**{r.system.name}: {r.cost} plan, T = {r.duration:g} s, {r.knots} knots**\n\n"
    return head + "| quantity | value |\n|---|---|\n" + "\n".join(f"| {a} | {b} |" for a, b in rows)


def comparison_markdown(session: FixedBaseSession, plans: dict[str, Any]) -> str:
    """Every cost's plan of the same points side by side (the chosen cost in bold).

    Parameters
    ----------
    session : FixedBaseSession
        The tab's session.
    plans : dict
        :meth:`FixedBaseSession.compare`.

    Returns
    -------
    str
        A Markdown table: ∫‖u‖² dt, IC_F, path length and ∫‖q̈‖² dt of each cost's plan.
    """
    lines = [
        f"| plan's cost | ∫‖u‖² dt ({_effort_unit(session)}) | IC_F | path length | ∫‖q̈‖² dt |",
        "|---|---|---|---|---|",
    ]
    for cost, result in plans.items():
        name = f"**{cost}**" if cost == session.cost else cost
        if isinstance(result, str):
            lines.append(f"| {name} | {result} | | | |")
            continue
        c = result.costs
        lines.append(
            f"| {name} | {c.torque_squared:.6g} | {c.inertial_cost:.6g} | "
            f"{c.path_length:.6g} | {c.joint_spline_energy:.6g} |"
        )
    return "\n".join(lines)


class FixedBaseTab:
    """The state of the page's fixed-base tab, independent of the web framework.

    Parameters
    ----------
    system : str
        The mechanism shown first.
    """

    def __init__(self, system: str = "minitaur") -> None:
        self.session = FixedBaseSession(system)
        self.message = ""
        self.plans = self.session.compare()

    def _took(self, taken: bool, compare: bool = True) -> bool:
        """After an edit: the message, and the other costs' plans when it was taken."""
        self.message = self.session.message
        if taken and compare:
            self.compare()
        elif taken:  # until compare(): the session's own plan only
            self.plans = {self.session.cost: self.session.result}
        return taken

    def compare(self) -> dict[str, Any]:
        """Plan every cost for the current points (the side-by-side table's numbers).

        Returns
        -------
        dict
            :meth:`FixedBaseSession.compare`, kept in :attr:`plans`.
        """
        self.plans = self.session.compare()
        return self.plans

    def choose(
        self,
        *,
        system: str | None = None,
        cost: str | None = None,
        duration: float | None = None,
    ) -> bool:
        """Switch system (fresh points), cost or duration.

        Parameters
        ----------
        system : str, optional
            A catalogue mechanism or a TOML chain's path.
        cost : str, optional
            One of :data:`~geomotion.planning.PLAN_COSTS`.
        duration : float, optional
            Total time T, s.

        Returns
        -------
        bool
            Whether the choice was taken (else :attr:`message` says why).
        """
        if system is not None and system != self.session.system:
            old = self.session
            try:
                session = FixedBaseSession(system, cost=old.cost, duration=old.duration)
            except GeomotionError as exc:
                self.message = str(exc)
                return False
            self.session = session
            return self._took(True)
        return self._took(self.session.edit(cost=cost, duration=duration))

    def drag(self, xs: Any, ys: Any, compare: bool = True) -> bool:
        """The points as the page now has them: start first, goal last, via points between.

        Parameters
        ----------
        xs, ys : sequence of float
            Coordinates of the markers in order (a deleted via marker is a removed via point).
        compare : bool
            Also plan the other costs now (else call :meth:`compare` when convenient).

        Returns
        -------
        bool
            Whether the edit was taken (else :attr:`message` says why and the points are kept).
        """
        try:
            pts = np.column_stack([np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)])
        except (TypeError, ValueError) as exc:
            self.message = f"the points must be numbers ({exc})"
            return False
        if len(pts) < 2:
            self.message = "a plan needs its start and goal: they cannot be deleted"
            return False
        taken = self.session.edit(start=pts[0], goal=pts[-1], via=list(pts[1:-1]))
        return self._took(taken, compare)

    def add_via(self) -> bool:
        """Add a via point on the plan's last segment.

        Returns
        -------
        bool
        """
        return self._took(self.session.add_via())

    def remove_via(self) -> bool:
        """Remove the last via point.

        Returns
        -------
        bool
        """
        return self._took(self.session.remove_via())

    # --- figure data ---------------------------------------------------------------------

    def points(self) -> dict[str, list[Any]]:
        """The draggable markers: start, via points and goal.

        Returns
        -------
        dict
            ``x``, ``y``, ``role`` (``start``, ``via 1``, …, ``goal``) and ``color``.
        """
        pts = self.session.waypoints()
        roles = ["start", *(f"via {i}" for i in range(1, len(pts) - 1)), "goal"]
        colours = [POINT_COLOURS[r.split()[0]] for r in roles]
        return {
            "x": pts[:, 0].tolist(),
            "y": pts[:, 1].tolist(),
            "role": roles,
            "color": colours,
        }

    def path(self) -> dict[str, list[float]]:
        """The planned path (task positions or configurations), sampled.

        Returns
        -------
        dict
            ``x``, ``y``.
        """
        _t, q, _u = self.session.samples(PATH_SAMPLES)
        path = self.session.chart_points(q)
        return {"x": path[:, 0].tolist(), "y": path[:, 1].tolist()}

    def links(self, times: Any) -> dict[str, list[Any]]:
        """The mechanism's links at given times of the plan, as a multi-line source.

        Parameters
        ----------
        times : array_like, shape=(m,)
            Times, s, within ``[0, T]``.

        Returns
        -------
        dict
            ``xs``, ``ys`` (one polyline per link and time), ``alpha`` (later instants
            darker) and ``t`` (s); empty columns in the joint chart.
        """
        t = np.asarray(times, dtype=float)
        q = self.session.result.trajectory.evaluate(t)[0]
        lines = self.session.linkage(q)
        out: dict[str, list[Any]] = {"xs": [], "ys": [], "alpha": [], "t": []}
        for k, when in enumerate(t):
            for line in lines:
                out["xs"].append(line[k, :, 0].tolist())
                out["ys"].append(line[k, :, 1].tolist())
                out["alpha"].append(0.25 + 0.75 * (k + 1) / len(t))
                out["t"].append(float(when))
        return out

    def instants(self) -> dict[str, list[Any]]:
        """The links at :data:`LINK_INSTANTS` evenly spaced instants.

        Returns
        -------
        dict
            As :meth:`links`.
        """
        return self.links(np.linspace(0.0, self.session.result.duration, LINK_INSTANTS))

    def frames(self) -> list[dict[str, Any]]:
        """The animation: the links and the moving point at :data:`ANIMATION_FRAMES` times.

        Returns
        -------
        list of dict
            Per frame, ``links`` (as :meth:`links`), ``tip`` (``x``, ``y`` of the planned point)
            and ``t`` (s).
        """
        times = np.linspace(0.0, self.session.result.duration, ANIMATION_FRAMES)
        q = self.session.result.trajectory.evaluate(times)[0]
        tips = self.session.chart_points(q)
        return [
            {
                "links": self.links(np.array([when])),
                "tip": {"x": [float(tips[k, 0])], "y": [float(tips[k, 1])]},
                "t": float(when),
            }
            for k, when in enumerate(times)
        ]

    def efforts(self) -> dict[str, list[float]]:
        """The actuator efforts of the plan over time.

        Returns
        -------
        dict
            ``t`` (s), ``u1``, ``u2`` (the system's effort units) and ``u_sq`` (‖u‖²).
        """
        t, _q, u = self.session.samples(PATH_SAMPLES)
        return {
            "t": t.tolist(),
            "u1": u[:, 0].tolist(),
            "u2": u[:, 1].tolist(),
            "u_sq": np.sum(u**2, axis=1).tolist(),
        }

    def effort_labels(self) -> list[str]:
        """Legend entries of the efforts: the system's effort name, index and unit.

        Returns
        -------
        list of str
        """
        m = self.session.mechanism
        units = m.effort_units or ["N·m"] * m.dim
        return [f"{m.effort_label} {i + 1} ({units[i]})" for i in range(m.dim)]

    def ellipses(self, kind: str = "everted") -> dict[str, list[float]]:
        """The ellipse field, the largest filling ``glyphs.ELLIPSE_FILL`` of a lattice cell.

        Parameters
        ----------
        kind : {'metric', 'everted'}
            Which field (:meth:`FixedBaseSession.ellipses`).

        Returns
        -------
        dict
            ``x``, ``y`` (centres), ``width``, ``height`` (full axes, plot units) and ``angle``
            (rad), as Bokeh's ellipse glyph takes them.
        """
        grid = self.session.ellipses(kind)
        return ellipse_glyphs(grid.field, grid.spacing)

    def window(self) -> tuple[float, float, float, float]:
        """The figure's ranges: the system's window, the path and the links, padded.

        Returns
        -------
        (x0, x1, y0, y1)
        """
        m = self.session.mechanism
        box = m.task_range if self.session.space == "task" else m.chart_range
        xs, ys = list(self.path()["x"]), list(self.path()["y"])
        if box is not None:
            xs += [box[0], box[1]]
            ys += [box[2], box[3]]
        links = self.instants()
        for line_x, line_y in zip(links["xs"], links["ys"], strict=True):
            xs += line_x
            ys += line_y
        x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
        pad = 0.06 * max(x1 - x0, y1 - y0)
        return (x0 - pad, x1 + pad, y0 - pad, y1 + pad)

    def axis_labels(self) -> tuple[str, str]:
        """Labels, with units, of the figure's axes.

        Returns
        -------
        (str, str)
        """
        from geomotion.planning.ellipses import chart_axis_labels

        return chart_axis_labels(self.session.mechanism, self.session.space)
