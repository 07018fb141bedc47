"""The fixed-base tab's state: a mechanism, start/goal/via points, a cost and a duration.

Every number comes from the library's front doors: :meth:`FixedBaseSession.plan` calls
:func:`geomotion.planning.plan` with exactly the keywords ``geomotion plan`` builds from its
options (:meth:`FixedBaseSession.cli_command` is that command line), so the page and the command
line give the same plan for the same points. The points live in the task plane when the
mechanism has one with inverse kinematics (Minitaur, two-link arm, prismatic leg, two-link TOML
chains, point mass), else in the joint chart (sphere, gimbal). A refused edit (an unreachable
point, a duration out of range, …) keeps the last valid plan and exposes the library's message.
"""

from __future__ import annotations

import shlex
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import GeomotionError, InvalidParameterError

__all__ = ["DEFAULT_TASK_POINTS", "FixedBaseSession"]

#: the start and goal a catalogue system begins with (task plane, m), where one is chosen;
#: other systems begin at chart points a quarter of the chart either side of its centre
DEFAULT_TASK_POINTS: dict[str, tuple[tuple[float, float], tuple[float, float]]] = {
    "minitaur": ((0.1, -0.2), (-0.1, -0.22)),
    "two-link-arm": ((1.4, -0.4), (-0.4, 1.4)),
}
#: fractions of the chart's span of the default start and goal either side of its centre
_CHART_OFFSET = (0.25, 0.2)
#: decimals of those default points
_DEFAULT_DECIMALS = 3


def _points_text(point: ArrayLike) -> str:
    """``X,Y`` as the command line takes it (shortest round-trip decimals)."""
    return ",".join(repr(float(v)) for v in np.asarray(point, dtype=float).ravel())


class FixedBaseSession:
    """A fixed-base mechanism and the plan between draggable start, via and goal points.

    Parameters
    ----------
    system : str
        A catalogue mechanism or the path of a TOML chain (:func:`geomotion.systems.get_system`).
    params : dict, optional
        System parameters (``--param NAME=VALUE``, SI).
    space : {'task', 'joint'}, optional
        Where the points live; default the task plane when the mechanism has one with inverse
        kinematics, else the joint chart.
    cost : str
        One of :data:`~geomotion.planning.PLAN_COSTS`.
    duration : float
        Total time T, s.
    knots : int
        Time knots of the transcription.

    Raises
    ------
    InvalidParameterError
        A mechanism with other than two coordinates, a task space it lacks, or a default plan
        the library refuses.
    """

    def __init__(
        self,
        system: str = "minitaur",
        *,
        params: dict[str, float] | None = None,
        space: str | None = None,
        cost: str | None = None,
        duration: float | None = None,
        knots: int | None = None,
    ) -> None:
        from geomotion.locomotion._arguments import checked_choice
        from geomotion.planning.ellipses import ELLIPSE_SPACES
        from geomotion.planning.result import DEFAULT_DURATION, DEFAULT_KNOTS, DEFAULT_PLAN_COST
        from geomotion.systems import get_system

        self.system, self.params = system, dict(params or {})
        self.mechanism = get_system(system, self.params or None)
        if self.mechanism.dim != 2:
            raise InvalidParameterError(
                f"the studio plans two-coordinate mechanisms; {self.mechanism.name!r} has "
                f"{self.mechanism.dim} (use geomotion plan --start-q/--goal-q)"
            )
        planar = self.mechanism.has_task_space and self.mechanism.task_dim == 2
        task_ready = planar and self.mechanism.inverse_kinematics is not None
        self.space = checked_choice(
            space or ("task" if task_ready else "joint"), "space", ELLIPSE_SPACES
        )
        if self.space == "task" and not task_ready:
            raise InvalidParameterError(
                f"system {self.mechanism.name!r} has no planar task space with inverse "
                "kinematics: place its points in joint space"
            )
        self.cost = cost or DEFAULT_PLAN_COST
        self.duration = float(DEFAULT_DURATION if duration is None else duration)
        self.knots = DEFAULT_KNOTS if knots is None else knots
        self.start, self.goal = self._default_points()
        self.via: list[FloatArray] = []
        self.message = ""
        self.result = self.plan()

    def _default_points(self) -> tuple[FloatArray, FloatArray]:
        """The start and goal a session begins with (in its space)."""
        name = self.mechanism.name
        if self.space == "task" and name in DEFAULT_TASK_POINTS and not self.params:
            a, b = DEFAULT_TASK_POINTS[name]
            return np.array(a, dtype=float), np.array(b, dtype=float)
        box = np.asarray(self.mechanism.chart_range or (-1.0, 1.0, -1.0, 1.0), dtype=float)
        centre = np.array([box[0] + box[1], box[2] + box[3]]) / 2
        offset = np.array(_CHART_OFFSET) * np.array([box[1] - box[0], box[3] - box[2]])
        q = np.round(np.array([centre - offset, centre + offset]), _DEFAULT_DECIMALS)
        x = self.mechanism.forward_kinematics(q) if self.space == "task" else q
        x = np.round(x, _DEFAULT_DECIMALS)  # short numbers on the command line
        return x[0], x[1]

    # --- the plan ------------------------------------------------------------------------

    def keywords(self) -> dict[str, Any]:
        """The keywords of :func:`geomotion.planning.plan` for the session's points.

        Returns
        -------
        dict
            Those ``geomotion plan`` builds (``cli.fixed_base._plan_keywords``) from the
            options of :meth:`cli_command`.
        """
        task = self.space == "task"
        via = [np.array(v, dtype=float) for v in self.via]
        return {
            "start": self.start if task else None,
            "goal": self.goal if task else None,
            "start_q": None if task else self.start,
            "goal_q": None if task else self.goal,
            "via": via if task else [],
            "via_q": [] if task else via,
            "via_times": None,
            "duration": self.duration,
            "cost": self.cost,
            "knots": self.knots,
            "lower": None,
            "upper": None,
            "jit": None,
        }

    def plan(self, cost: str | None = None) -> Any:
        """Solve the plan of the session's points (the session itself is left unchanged).

        Parameters
        ----------
        cost : str, optional
            Another cost of :data:`~geomotion.planning.PLAN_COSTS` (default the session's).

        Returns
        -------
        PlanResult
        """
        from geomotion.planning import plan

        keywords = self.keywords()
        if cost is not None:
            keywords["cost"] = cost
        return plan(self.mechanism, **keywords)

    def edit(
        self,
        *,
        start: ArrayLike | None = None,
        goal: ArrayLike | None = None,
        via: Sequence[ArrayLike] | None = None,
        cost: str | None = None,
        duration: float | None = None,
        knots: int | None = None,
    ) -> bool:
        """Change points, cost, duration or knots and re-solve; a refused edit changes nothing.

        Parameters
        ----------
        start, goal : array_like, shape=(2,), optional
            New endpoints (m in the task plane, or the coordinates' units in the joint chart).
        via : sequence of array_like, shape=(2,), optional
            The new via points, in order (an empty sequence removes them all).
        cost : str, optional
            One of :data:`~geomotion.planning.PLAN_COSTS`.
        duration : float, optional
            Total time T, s.
        knots : int, optional
            Time knots.

        Returns
        -------
        bool
            Whether the edit was taken; else :attr:`message` holds the library's message and
            the points, settings and :attr:`result` are those of the last valid plan.
        """
        kept = (self.start, self.goal, self.via, self.cost, self.duration, self.knots)
        try:
            if start is not None:
                self.start = np.array(start, dtype=float).reshape(-1)
            if goal is not None:
                self.goal = np.array(goal, dtype=float).reshape(-1)
            if via is not None:
                self.via = [np.array(v, dtype=float).reshape(-1) for v in via]
            self.cost = self.cost if cost is None else cost
            self.duration = self.duration if duration is None else duration
            self.knots = self.knots if knots is None else knots
            result = self.plan()
        except (GeomotionError, ValueError, TypeError) as exc:
            self.start, self.goal, self.via, self.cost, self.duration, self.knots = kept
            self.message = str(exc)
            return False
        self.result = result
        self.message = "" if result.success else result.message
        return True

    def add_via(self) -> bool:
        """Add a via point where the current plan is at the middle of its last segment.

        Returns
        -------
        bool
            Whether the edit was taken (see :meth:`edit`).
        """
        times = self.result.passage_times
        middle = 0.5 * (float(times[-2]) + float(times[-1]))
        q = self.result.trajectory.evaluate(np.array([middle]))[0][0]
        point = self.mechanism.forward_kinematics(q) if self.space == "task" else q
        return self.edit(via=[*self.via, point])

    def remove_via(self) -> bool:
        """Remove the last via point (none left: nothing changes).

        Returns
        -------
        bool
            Whether the edit was taken.
        """
        return self.edit(via=self.via[:-1])

    def compare(self) -> dict[str, Any]:
        """The plan of every cost of :data:`~geomotion.planning.PLAN_COSTS` for these points.

        Returns
        -------
        dict
            Cost name → :class:`~geomotion.planning.PlanResult` (the session's own plan for its
            cost), or the library's message (str) where that cost's plan is refused.
        """
        from geomotion.planning import PLAN_COSTS

        out: dict[str, Any] = {}
        for cost in PLAN_COSTS:
            if cost == self.cost:
                out[cost] = self.result
                continue
            try:
                out[cost] = self.plan(cost)
            except GeomotionError as exc:
                out[cost] = str(exc)
        return out

    # --- what the page draws -------------------------------------------------------------

    def waypoints(self) -> FloatArray:
        """Start, via points and goal in the session's space, ``shape=(S+1, 2)``.

        Returns
        -------
        ndarray
        """
        return np.array([self.start, *self.via, self.goal], dtype=float)

    def samples(self, count: int = 201) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Times, configurations and actuator efforts of the plan at ``count`` times.

        Parameters
        ----------
        count : int
            Samples, start and end included.

        Returns
        -------
        t : ndarray, shape=(count,)
            Times, s.
        q : ndarray, shape=(count, 2)
            Configurations.
        u : ndarray, shape=(count, 2)
            Actuator efforts (inverse dynamics, :meth:`FixedBaseSystem.actuator_effort`), in the
            system's effort units.
        """
        t, q, qd, qdd = self.result.dense(count)
        return t, q, self.mechanism.actuator_effort(q, qd, qdd)

    def chart_points(self, q: ArrayLike) -> FloatArray:
        """Configurations as points of the session's space (task positions, or themselves).

        Parameters
        ----------
        q : array_like, shape=(..., 2)
            Configurations.

        Returns
        -------
        ndarray, shape=(..., 2)
        """
        q = np.asarray(q, dtype=float)
        return self.mechanism.forward_kinematics(q) if self.space == "task" else q

    def linkage(self, q: ArrayLike) -> list[FloatArray]:
        """The mechanism's drawn links at configurations ``q`` (task plane only).

        Parameters
        ----------
        q : array_like, shape=(..., 2)
            Configurations.

        Returns
        -------
        list of ndarray, each shape=(..., k, 2)
            Polylines (:func:`~geomotion.mechanics.linkage.linkage_points`), m; none in the
            joint chart.
        """
        from geomotion.mechanics.linkage import linkage_points

        return linkage_points(self.mechanism, q) if self.space == "task" else []

    def ellipses(self, kind: str = "everted", grid: int = 9) -> Any:
        """The metric or everted ellipse field over the system's window of the session's space.

        Parameters
        ----------
        kind : {'metric', 'everted'}
            Unit-energy velocities or unit-effort accelerations.
        grid : int
            Lattice points per axis.

        Returns
        -------
        EllipseGrid
            :func:`geomotion.planning.ellipse_grid` (``geomotion ellipses``).
        """
        from geomotion.planning import ellipse_grid

        return ellipse_grid(self.mechanism, kind, self.space, grid)

    def cli_command(self) -> str:
        """The ``geomotion plan`` command that solves the session's plan.

        Returns
        -------
        str
        """
        task = self.space == "task"
        words = ["geomotion", "plan", self.system]
        words += ["--start" if task else "--start-q", _points_text(self.start)]
        words += ["--goal" if task else "--goal-q", _points_text(self.goal)]
        for v in self.via:
            words += ["--via" if task else "--via-q", _points_text(v)]
        words += ["--duration", repr(float(self.duration)), "--cost", self.cost]
        words += ["--knots", str(self.knots)]
        for name, value in self.params.items():
            words += ["--param", f"{name}={value!r}"]
        return shlex.join([*words, "--json"])
