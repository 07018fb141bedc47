"""The torque-optimal start–stop problem of a URDF robot solved by Drake, as an outside peer.

:func:`drake_start_stop` parses the URDF text into a continuous-time ``MultibodyPlant`` (base
welded to the world, gravity set explicitly), transcribes the rest-to-rest move with Drake's
``DirectCollocation`` (cubic-Hermite state, first-order-hold effort, trapezoidal running cost
``uᵀ W u``) and solves it with Drake's IPOPT. It shares no code with geomotion's planners, so its
optimum, re-scored by :mod:`geomotion.robots.rescoring`, checks theirs.

Actuation: a URDF without ``<transmission>`` elements gives Drake no actuators, so every kept
joint gets a ``JointActuator`` of unbounded effort, added in the caller's joint order; the
collocation control is the plant's actuation input (joint torques, N·m, or forces, N). Any
``<transmission>`` in the text is dropped first (its gear ratios and rotor inertias would change
the problem), as are joint ``<dynamics>`` (damping and friction: the problem is the rigid-body
one) and the visual and collision geometry (not needed without a scene graph). Movable joints
that are not kept become ``fixed`` in the text — a joint fixed at its origin is the joint locked
at 0.

Drake gives IPOPT gradients only (no Lagrangian Hessian): IPOPT runs with its limited-memory
quasi-Newton Hessian approximation.
"""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.native_output import captured_native_output
from geomotion.results import ResultMixin
from geomotion.robots.rescoring import effort_weight_matrix
from geomotion.validation import bounded_scalar, whole_number

__all__ = ["DrakeSolution", "drake_start_stop"]

#: the extra that installs Drake
DRAKE_EXTRA = "peers"
_ONE_DOF = ("revolute", "continuous", "prismatic")
_DROPPED_JOINT_TAGS = ("dynamics", "safety_controller", "calibration", "mimic")


@dataclass(frozen=True)
class DrakeSolution(ResultMixin):
    """Drake's optimum of the start–stop problem, in the caller's joint order.

    Attributes
    ----------
    joint_names : tuple of str
        The ``n`` joints, in the order of every array's last axis.
    t : ndarray, shape=(K,)
        Knot times, s.
    q, qdot, u : ndarray, shape=(K, n)
        Joint positions (rad or m), velocities (rad/s or m/s) and efforts (N·m or N) at the
        knots.
    reported_cost : float
        Drake's objective: trapezoidal ``Σ h/2 (uᵢᵀWuᵢ + uᵢ₊₁ᵀWuᵢ₊₁)``, N²·m²·s.
    solve_time_s : float
        Wall time of the ``Solve`` call alone, s.
    build_time_s : float
        Wall time of parsing, plant and program construction, s.
    iterations : int
        IPOPT's iteration count, read from its output file (-1 if it could not be read).
    success : bool
    message : str
        IPOPT's status.
    state_spline : object
        Drake's ``PiecewisePolynomial`` of the state in Drake's order (not in ``to_dict``).
    q_index, v_index : tuple of int
        Where caller joint ``i`` sits in Drake's position and velocity vectors.
    """

    joint_names: tuple[str, ...]
    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    u: FloatArray
    reported_cost: float
    solve_time_s: float
    build_time_s: float
    iterations: int
    success: bool
    message: str
    state_spline: Any = field(repr=False, compare=False)
    q_index: tuple[int, ...] = field(repr=False, compare=False)
    v_index: tuple[int, ...] = field(repr=False, compare=False)

    _dict_exclude = ("state_spline", "q_index", "v_index")

    def trajectory(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Drake's own state spline (cubic Hermite) and its derivative at times ``t``.

        Parameters
        ----------
        t : array_like, shape=(K,) or scalar
            Times in ``[0, T]``, s.

        Returns
        -------
        q, qd, qdd : ndarray, shape=(K, n)
            Position and velocity parts of the state spline, and the time derivative of the
            velocity part (rad, rad/s, rad/s²; a scalar ``t`` gives ``K = 1``).
        """
        times = np.atleast_1d(np.asarray(t, dtype=float))
        if times.ndim != 1 or not np.all(np.isfinite(times)):
            raise InvalidParameterError(
                f"t: expected finite times of shape (K,), got {times.shape}"
            )
        nq = int(self.state_spline.rows()) // 2
        x = np.asarray(self.state_spline.vector_values(times))
        xdot = np.asarray(self.state_spline.derivative(1).vector_values(times))
        q_at = np.asarray(self.q_index, dtype=int)
        v_at = nq + np.asarray(self.v_index, dtype=int)
        return x[q_at].T.copy(), x[v_at].T.copy(), xdot[v_at].T.copy()

    def summary(self) -> str:
        """One line: Drake's cost, iterations and solve time.

        Returns
        -------
        str
        """
        return (
            f"Drake DirectCollocation: cost = {self.reported_cost:.6g} "
            f"({self.iterations} iterations, {self.solve_time_s:.3f} s, {self.message})"
        )


def _import_pydrake() -> SimpleNamespace:
    """The pydrake classes used here, or one clear error naming the extra that installs them."""
    try:
        from pydrake.multibody.parsing import Parser
        from pydrake.multibody.plant import MultibodyPlant
        from pydrake.planning import DirectCollocation
        from pydrake.solvers import IpoptSolver, SolverOptions
        from pydrake.trajectories import PiecewisePolynomial
    except ImportError as exc:
        raise InvalidParameterError(
            "drake_start_stop needs Drake (pydrake), which is not installed: "
            f"pip install geomotion[{DRAKE_EXTRA}]"
        ) from exc
    return SimpleNamespace(
        Parser=Parser,
        MultibodyPlant=MultibodyPlant,
        DirectCollocation=DirectCollocation,
        IpoptSolver=IpoptSolver,
        SolverOptions=SolverOptions,
        PiecewisePolynomial=PiecewisePolynomial,
    )


def _prepared_urdf(urdf_text: str, names: Sequence[str]) -> tuple[str, str]:
    """The URDF text Drake parses, and the name of its root link.

    Kept joints must be one-dof movable joints; every other movable joint becomes ``fixed``.
    Transmissions, joint dynamics, mimic tags and geometry are removed (see the module notes).
    """
    try:
        robot = ET.fromstring(str(urdf_text))
    except ET.ParseError as exc:
        raise InvalidParameterError(f"urdf_text: not well-formed XML ({exc})") from exc
    if robot.tag != "robot":
        raise InvalidParameterError(f"urdf_text: the root element is <{robot.tag}>, not <robot>")
    joints = {j.get("name"): j for j in robot.findall("joint")}
    movable = [name for name, j in joints.items() if j.get("type") != "fixed"]
    if len(set(names)) != len(names):
        raise InvalidParameterError(f"joint_names: {list(names)} repeats a name")
    for name in names:
        if name not in movable:
            raise InvalidParameterError(
                f"joint_names: {name!r} is not a movable joint of the URDF ({movable})"
            )
        if joints[name].get("type") not in _ONE_DOF:
            raise InvalidParameterError(
                f"joint_names: {name!r} is a {joints[name].get('type')} joint; only "
                f"{', '.join(_ONE_DOF)} joints can be planned"
            )
    for joint_name, joint in joints.items():
        if joint_name not in names and joint.get("type") != "fixed":
            joint.set("type", "fixed")
            for tag in ("limit", "axis"):
                for child in joint.findall(tag):
                    joint.remove(child)
        for tag in _DROPPED_JOINT_TAGS:
            for child in joint.findall(tag):
                joint.remove(child)
    for transmission in robot.findall("transmission"):
        robot.remove(transmission)
    for link in robot.findall("link"):
        for tag in ("visual", "collision"):
            for child in link.findall(tag):
                link.remove(child)
    children = {c.get("link") for j in joints.values() for c in j.findall("child")}
    roots = [link.get("name") for link in robot.findall("link") if link.get("name") not in children]
    if len(roots) != 1:
        raise InvalidParameterError(f"urdf_text: expected one root link, found {roots}")
    return ET.tostring(robot, encoding="unicode"), str(roots[0])


def _build_plant(
    pd: SimpleNamespace, text: str, root: str, names: Sequence[str], gravity: float
) -> tuple[Any, list[int], list[int], list[int]]:
    """Finalized plant with the root welded, gravity set and one actuator per kept joint.

    Returns the plant and, for each caller joint ``i``, its position index, velocity index and
    actuation-input index in Drake's vectors.
    """
    plant = pd.MultibodyPlant(time_step=0.0)
    try:
        pd.Parser(plant).AddModelsFromString(text, "urdf")
    except Exception as exc:  # Drake raises RuntimeError with its parser diagnostics
        raise InvalidParameterError(f"urdf_text: Drake cannot parse it ({exc})") from exc
    if root != "world":
        plant.WeldFrames(plant.world_frame(), plant.GetBodyByName(root).body_frame())
    plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, -gravity])
    actuators = [plant.AddJointActuator(f"geomotion_{n}", plant.GetJointByName(n)) for n in names]
    plant.Finalize()
    if plant.num_positions() != len(names) or plant.num_velocities() != len(names):
        raise InvalidParameterError(
            f"joint_names: Drake's plant has {plant.num_positions()} positions, not {len(names)}"
        )
    joints = [plant.GetJointByName(n) for n in names]
    iq = [int(j.position_start()) for j in joints]
    iv = [int(j.velocity_start()) for j in joints]
    ia = [int(a.input_start()) for a in actuators]
    b = np.asarray(plant.MakeActuationMatrix())  # (nv, nu): column ia[i] drives velocity iv[i]
    if not np.array_equal(b[iv][:, ia], np.eye(len(names))):
        raise InvalidParameterError("joint_names: Drake's actuation matrix is not the identity")
    return plant, iq, iv, ia


def _vector(value: ArrayLike, name: str, n: int) -> FloatArray:
    """A finite float vector of shape ``(n,)``."""
    arr = np.asarray(value, dtype=float)
    if arr.shape != (n,) or not np.all(np.isfinite(arr)):
        raise InvalidParameterError(f"{name}: expected finite values of shape ({n},), got {arr}")
    return arr


@contextlib.contextmanager
def _ipopt_log() -> Iterator[str]:
    """A temporary file name for IPOPT's ``output_file`` (removed afterwards)."""
    handle, path = tempfile.mkstemp(prefix="geomotion-ipopt-", suffix=".txt")
    os.close(handle)
    try:
        yield path
    finally:
        with contextlib.suppress(OSError):
            os.remove(path)


def _iterations(path: str) -> int:
    """IPOPT's ``Number of Iterations`` from its output file, or -1."""
    try:
        with open(path, encoding="utf-8", errors="replace") as log:
            found = re.findall(r"Number of Iterations\.*:\s*(\d+)", log.read())
    except OSError:
        return -1
    return int(found[-1]) if found else -1


def _checked_problem(
    names: Sequence[str],
    q_start: ArrayLike,
    q_goal: ArrayLike,
    duration: float,
    knots: int,
    velocity_limits: ArrayLike | None,
    effort_weight: ArrayLike | None,
    gravity: float,
) -> SimpleNamespace:
    """The validated arguments of :func:`drake_start_stop`, as arrays in the caller's order."""
    if isinstance(names, str) or len(names) == 0:
        raise InvalidParameterError("joint_names: give a non-empty sequence of joint names")
    n = len(names)
    vmax = None
    if velocity_limits is not None:
        try:
            vmax = np.broadcast_to(np.asarray(velocity_limits, dtype=float), (n,)).copy()
        except (TypeError, ValueError) as exc:
            raise InvalidParameterError(
                f"velocity_limits: expected a scalar or shape ({n},), got {velocity_limits!r}"
            ) from exc
        if not np.all(vmax > 0.0) or not np.all(np.isfinite(vmax)):
            raise InvalidParameterError(
                f"velocity_limits: expected positive finite rad/s (or m/s), got {vmax}"
            )
    return SimpleNamespace(
        names=[str(name) for name in names],
        q_start=_vector(q_start, "q_start", n),
        q_goal=_vector(q_goal, "q_goal", n),
        duration=bounded_scalar(duration, "duration", 1e-6, 1e6, "s"),
        knots=whole_number(knots, "knots", 3),
        vmax=vmax,
        weight=effort_weight_matrix(effort_weight, n, "effort_weight"),
        gravity=bounded_scalar(gravity, "gravity", 0.0, 1e3, "m/s²"),
    )


def _collocation(
    pd: SimpleNamespace, plant: Any, maps: tuple[list[int], ...], p: SimpleNamespace, limits: bool
) -> Any:
    """``DirectCollocation`` of the rest-to-rest move with bounds, cost and initial guess."""
    iq, iv, ia = maps
    nq = plant.num_positions()
    h = p.duration / (p.knots - 1)
    dircol = pd.DirectCollocation(
        plant,
        plant.CreateDefaultContext(),
        p.knots,
        h,
        h,
        input_port_index=plant.get_actuation_input_port().get_index(),
    )
    prog = dircol.prog()
    x_start, x_goal = np.zeros(2 * nq), np.zeros(2 * nq)
    x_start[iq], x_goal[iq] = p.q_start, p.q_goal
    prog.AddBoundingBoxConstraint(x_start, x_start, dircol.initial_state())
    prog.AddBoundingBoxConstraint(x_goal, x_goal, dircol.final_state())
    low, high = np.full(2 * nq, -np.inf), np.full(2 * nq, np.inf)
    if limits:
        low[:nq], high[:nq] = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
        for which, q in (("q_start", p.q_start), ("q_goal", p.q_goal)):
            if np.any(q < low[iq]) or np.any(q > high[iq]):
                raise InvalidParameterError(
                    f"{which}: {q} is outside the URDF's joint limits [{low[iq]}, {high[iq]}]"
                )
    if p.vmax is not None:
        low[nq + np.asarray(iv)], high[nq + np.asarray(iv)] = -p.vmax, p.vmax
    if np.isfinite(low).any() or np.isfinite(high).any():
        for k in range(p.knots):
            prog.AddBoundingBoxConstraint(low, high, dircol.state(k))
    u = dircol.input()[ia]  # the caller's joint order
    n = len(ia)
    # uᵀ W u term by term (numpy's matmul of floats with symbolic objects warns)
    cost = sum(
        float(p.weight[i, j]) * u[i] * u[j] for i in range(n) for j in range(n) if p.weight[i, j]
    )
    dircol.AddRunningCost(cost)
    guess = pd.PiecewisePolynomial.FirstOrderHold(
        [0.0, p.duration], np.column_stack([x_start, x_goal])
    )
    dircol.SetInitialTrajectory(pd.PiecewisePolynomial(), guess)
    return dircol


def drake_start_stop(
    urdf_text: str,
    joint_names: Sequence[str],
    q_start: ArrayLike,
    q_goal: ArrayLike,
    duration: float,
    knots: int = 50,
    velocity_limits: ArrayLike | None = None,
    effort_weight: ArrayLike | None = None,
    gravity: float = 9.81,
    position_limits: bool = True,
) -> DrakeSolution:
    """Minimum ``∫ uᵀ W u dt`` rest-to-rest move of a fixed-base URDF robot, solved by Drake.

    Drake's ``DirectCollocation`` on a continuous-time ``MultibodyPlant``: ``knots`` samples at
    the fixed step ``duration / (knots - 1)``, state ``(q, v)`` with ``q`` given and ``v = 0`` at
    both ends, joint torques as controls, solved by Drake's IPOPT from the straight line in
    joint space (see the module notes for the actuation and what is removed from the URDF).

    Parameters
    ----------
    urdf_text : str
        The URDF document (XML text, not a path).
    joint_names : sequence of str
        The ``n`` planned joints (one-dof), in the order of every array; every other movable
        joint is locked at 0.
    q_start, q_goal : array_like, shape=(n,)
        End configurations, rad (revolute) or m (prismatic).
    duration : float
        Move time T, s.
    knots : int
        Collocation samples K, ≥ 3.
    velocity_limits : array_like, shape=(n,) or scalar, optional
        ``|q̇ᵢ| ≤ limitᵢ`` at every knot, rad/s (not read from the URDF); None for none.
    effort_weight : array_like, shape=(n,) or (n, n), optional
        ``W`` (diagonal or symmetric positive semi-definite); identity by default.
    gravity : float
        Magnitude of gravity along ``-z``, m/s².
    position_limits : bool
        Bound ``q`` at every knot by the URDF's joint limits.

    Returns
    -------
    DrakeSolution
        Knot states and efforts (``shape=(K, n)``), Drake's cost, timing and IPOPT's status.

    Raises
    ------
    InvalidParameterError
        Bad arguments, a joint the URDF lacks, ends outside the joint limits, or pydrake
        missing (``pip install geomotion[peers]``).
    """
    pd = _import_pydrake()
    p = _checked_problem(
        joint_names, q_start, q_goal, duration, knots, velocity_limits, effort_weight, gravity
    )
    text, root = _prepared_urdf(urdf_text, p.names)
    with captured_native_output(), _ipopt_log() as log:
        began = time.perf_counter()
        plant, *maps = _build_plant(pd, text, root, p.names, p.gravity)
        dircol = _collocation(pd, plant, tuple(maps), p, bool(position_limits))
        options = pd.SolverOptions()
        options.SetOption(pd.IpoptSolver.id(), "output_file", log)
        options.SetOption(pd.IpoptSolver.id(), "file_print_level", 5)
        solver = pd.IpoptSolver()
        built = time.perf_counter()
        result = solver.Solve(dircol.prog(), None, options)
        solved = time.perf_counter()
        iterations = _iterations(log)
    return _solution(dircol, result, p.names, maps, built - began, solved - built, iterations)


def _solution(
    dircol: Any,
    result: Any,
    names: Sequence[str],
    maps: Sequence[list[int]],
    build_s: float,
    solve_s: float,
    iterations: int,
) -> DrakeSolution:
    """Knot samples and the state spline of a solved program, in the caller's order."""
    iq, iv, ia = (np.asarray(m, dtype=int) for m in maps)
    nq = iq.size
    x = np.asarray(dircol.GetStateSamples(result))
    u = np.asarray(dircol.GetInputSamples(result))
    return DrakeSolution(
        joint_names=tuple(names),
        t=np.asarray(dircol.GetSampleTimes(result), dtype=float),
        q=x[iq].T.copy(),
        qdot=x[nq + iv].T.copy(),
        u=u[ia].T.copy(),
        reported_cost=float(result.get_optimal_cost()),
        solve_time_s=float(solve_s),
        build_time_s=float(build_s),
        iterations=int(iterations),
        success=bool(result.is_success()),
        message=str(result.get_solver_details().ConvertStatusToString()),
        state_spline=dircol.ReconstructStateTrajectory(result),
        q_index=tuple(int(i) for i in iq),
        v_index=tuple(int(i) for i in iv),
    )
