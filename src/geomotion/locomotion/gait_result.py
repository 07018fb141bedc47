"""The result of the gait optimizer (§4.6): the returned gait with its exact numbers.

:func:`~geomotion.locomotion.gait_optimizer.optimize_gait` returns a :class:`GaitResult`; every
number in it is that of the returned gait, evaluated by the function ``geomotion displacement``
uses, with the refinement history that says how far the finite waypoint count may be off.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from geomotion._typing import FloatArray
from geomotion.locomotion.gait_costs import GaitCosts
from geomotion.locomotion.paced_gait import PacedGait

__all__ = ["GaitProgress", "GaitResult"]

#: the body-velocity components, in the order of a displacement ``(x, y, θ)``
_COMPONENTS = ("x", "y", "theta")


@dataclass(frozen=True)
class GaitProgress:
    """Where a running gait optimisation is: sent to ``optimize_gait``'s ``progress`` callback.

    Attributes
    ----------
    waypoints : int
        Waypoints of the refinement level being solved.
    level : int
        Which level (0 first; each doubles the waypoints).
    iteration : int
        Solver iterations so far at this level (SLSQP iterations or flow steps).
    relative_objective : float
        The solver's objective at its current iterate over that of the initial gait
        (dimensionless; the discrete problem's value, not yet the exact re-evaluation).
    """

    waypoints: int
    level: int
    iteration: int
    relative_objective: float

    def summary(self) -> str:
        """One line for a progress display.

        Returns
        -------
        str
        """
        return (
            f"level {self.level} ({self.waypoints} waypoints), iteration {self.iteration}: "
            f"objective {self.relative_objective:.6g} × the start's"
        )


@dataclass(frozen=True)
class GaitResult:
    """An optimised gait with its exact displacement, costs and solver report (§4.6).

    Attributes
    ----------
    system, frame : str
        Model name and body frame.
    objective, direction, cost_name, method : str
        What was optimised (``displacement``/``efficiency``, ``x``/``y``/``theta``,
        ``pathlength``/``inertial``, ``nlp``/``soap-bubble``).
    gait : PacedGait
        The optimised waypoints ``(N, n)`` over a unit period.
    displacement : ndarray, shape=(3,)
        Net ``(x, y, θ)`` of one cycle (m, m, rad), adaptive reconstruction.
    costs : GaitCosts
        All costs of the optimised gait.
    cost : float
        The optimised cost (metric length, or ``C_ii``).
    efficiency : float
        ``|g| / cost`` (eq. 4.16).
    active_bounds : list of dict
        Shape bounds the gait touches.
    iterations : int
        Solver iterations or flow steps.
    solve_time_s : float
        Wall time, s.
    success : bool
        Whether the solver converged and the gait is simple.
    status : str
        The solver's message (also :attr:`message`).
    self_intersecting : bool
        Whether the gait crosses itself.
    initial_efficiency : float
        Efficiency of the start.
    initial_displacement : ndarray, shape=(3,)
        Net displacement of the start.
    method : str
        The solver.
    refinement : list of dict
        One entry per solve: ``waypoints``, the exact ``objective`` of its optimum (``|g|`` or
        ``|g|/cost``) and ``success``; each solve starts from the previous optimum resampled
        at twice the waypoints.
    discretisation_error : float or None
        Relative change of the objective over the last doubling that led to the returned gait
        (an estimate of its error from the finite waypoint count); None after a single solve.
    tol : float
        The refinement tolerance asked for.
    accuracy : dict
        The stated errors of the model's approximations
        (:func:`~geomotion.locomotion.connection.approximation_errors`): a derived frame's
        estimated pose error, a table's interpolation error. The numbers are exact for the
        frame and interpolant returned.
    bound_excess : float
        How far the continuous gait leaves the shape bounds between the optimizer's constraint
        nodes (rad, dense sampling refined at its peaks; 0 when inside at every phase to 1e-9
        of the range).
    stokes_displacement : ndarray, shape=(3,), optional
        With ``objective="stokes"``: the Stokes estimate ``∬D`` over the returned gait
        (eq. 4.18; m, m, rad), beside its exact :attr:`displacement`.
    """

    system: str
    frame: str
    objective: str
    direction: str
    cost_name: str
    gait: PacedGait
    displacement: FloatArray
    costs: GaitCosts
    cost: float
    efficiency: float
    active_bounds: list[dict[str, Any]]
    iterations: int
    solve_time_s: float
    success: bool
    status: str
    self_intersecting: bool
    initial_efficiency: float
    initial_displacement: FloatArray
    method: str = "nlp"
    refinement: list[dict[str, Any]] = field(default_factory=list)
    discretisation_error: float | None = None
    tol: float = 0.0
    accuracy: dict[str, float] = field(default_factory=dict)
    stokes_displacement: FloatArray | None = None
    bound_excess: float = 0.0

    @property
    def refined(self) -> bool:
        """Whether the last waypoint doubling changed the objective by less than :attr:`tol`.

        Returns
        -------
        bool
        """
        return self.discretisation_error is not None and self.discretisation_error < self.tol

    @property
    def message(self) -> str:
        """The solver's status in words (the protocol name of :attr:`status`).

        Returns
        -------
        str
        """
        return self.status

    def summary(self) -> str:
        """The text ``geomotion gait`` prints.

        Returns
        -------
        str
        """
        g = self.displacement
        lines = [
            f"{self.system} ({self.frame}): max {self.objective} in {self.direction}, "
            f"{self.cost_name} cost, {self.method}: "
            f"{self.iterations} iterations in {self.solve_time_s:.2f} s",
            f"  displacement (x, y, θ) = ({g[0]:.6g}, {g[1]:.6g}, {g[2]:.6g})",
            f"  cost {self.cost:.6g}, efficiency {self.efficiency:.6g} "
            f"(initial {self.initial_efficiency:.6g})",
        ]
        if self.stokes_displacement is not None:
            s = self.stokes_displacement
            k = _COMPONENTS.index(self.direction)
            lines.append(
                f"  Stokes ∬D (x, y, θ) = ({s[0]:.6g}, {s[1]:.6g}, {s[2]:.6g}): "
                f"{self.direction} off the exact one by {abs(s[k] - g[k]):.3g}"
            )
        counts = "→".join(str(item["waypoints"]) for item in self.refinement)
        if self.discretisation_error is None:
            lines.append(f"  {self.gait.count} waypoints (not refined)")
        else:
            verdict = f"converged to tol {self.tol:g}"
            if not self.refined:
                verdict = f"NOT converged to tol {self.tol:g}: allow more waypoints"
            lines.append(
                f"  waypoints {counts}: last doubling changed the {self.objective} by "
                f"{self.discretisation_error:.2g} ({verdict})"
            )
        if self.bound_excess > 0:
            lines.append(
                f"  the gait leaves the shape bounds by {self.bound_excess:.2g} between nodes"
            )
        if self.active_bounds:
            sides = ", ".join(
                f"r{b['shape']} {b['side']} = {b['bound']:g}" for b in self.active_bounds
            )
            lines.append(f"  the optimum presses on the shape bounds ({sides})")
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for ``--json``.

        Returns
        -------
        dict
            Settings, ``displacement``, ``cost``, ``efficiency``, the waypoints and times,
            the solver report and (inertial cost) ``cost_pointwise``/``cost_mean_effort``/
            ``cost_time_optimal`` (``C∞ = T·√max‖τ‖``) and ``peak_torque``.
        """
        out = {
            "system": self.system,
            "frame": self.frame,
            "objective": self.objective,
            "direction": self.direction,
            "cost_name": self.cost_name,
            "displacement": [float(v) for v in self.displacement],
            "cost": self.cost,
            "efficiency": self.efficiency,
            "waypoints": self.gait.waypoints.tolist(),
            "times": self.gait.times.tolist(),
            "period": self.gait.period,
            "active_bounds": self.active_bounds,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
            "success": self.success,
            "status": self.status,
            "self_intersecting": self.self_intersecting,
            "initial_efficiency": self.initial_efficiency,
            "initial_displacement": [float(v) for v in self.initial_displacement],
            "path_length": self.costs.path_length,
            "method": self.method,
            "waypoint_count": self.gait.count,
            "refinement": self.refinement,
            "discretisation_error": self.discretisation_error,
            "refinement_tol": self.tol,
            "refined": self.refined,
            "bound_active": bool(self.active_bounds),
        }
        out["bound_excess"] = self.bound_excess
        out.update(self.accuracy)
        if self.stokes_displacement is not None:
            out["stokes_displacement"] = [float(v) for v in self.stokes_displacement]
            k = _COMPONENTS.index(self.direction)
            out["stokes_efficiency"] = abs(float(self.stokes_displacement[k])) / self.cost
        if self.cost_name == "inertial":
            out["cost_pointwise"] = self.costs.cost_pointwise
            out["cost_mean_effort"] = self.costs.cost_mean_effort
            out["cost_time_optimal"] = self.costs.cost_time_optimal
            out["peak_torque"] = self.costs.peak_torque
        return out
