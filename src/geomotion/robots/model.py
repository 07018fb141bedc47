"""A fixed-base robot from a URDF: the metric, gravity and kinematics through adam (CasADi).

The rigid-body dynamics come from ``adam-robotics`` (its CasADi back end): the composite-rigid-
body algorithm gives ``M(q)``, the recursive Newton–Euler algorithm the bias ``C(q, q̇) q̇`` and
the gravity torque ``g(q)``, the kinematic tree the end-effector pose — all as CasADi SX
functions, so the planner's NLP gets exact first and second derivatives by automatic
differentiation and the NumPy side evaluates the same functions, mapped over samples. adam
models a floating base; the base is held fixed (identity pose, zero twist) and the joint block is
taken, which is the fixed-base dynamics. Pinocchio checks all of it in the tests.

Conventions made explicit: gravity is ``(0, 0, −gravity)`` in the URDF's root frame with
``gravity = 9.81`` m/s² unless given (adam's own default is 9.80665); the joint order is the
order of ``joints`` (by default the movable joints from root to tip, as the tree has them).
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.geometry import as_points
from geomotion.mechanics.fixed_base import FixedBaseSystem
from geomotion.robots._casadi import Batched, adam_model
from geomotion.robots.urdf import UrdfDescription, UrdfJoint
from geomotion.serialization import limits_or_none

__all__ = ["JointLimit", "Robot", "STANDARD_GRAVITY_ROBOTS"]

STANDARD_GRAVITY_ROBOTS = 9.81  # m/s², as Pinocchio and Drake use (adam: 9.80665)


@dataclass(frozen=True)
class JointLimit:
    """A joint's position limit as a path constraint ``lower ≤ q_i ≤ upper``.

    Attributes
    ----------
    name : str
    index : int
        The coordinate it bounds.
    lower, upper : float
        rad or m.
    """

    name: str
    index: int
    lower: float
    upper: float


def _row_major(matrix: Any) -> Any:
    """The entries of a CasADi matrix as one column, row by row (NumPy's order)."""
    return ca.vec(matrix.T)


class Robot(FixedBaseSystem):
    """A fixed-base robot arm or leg from a URDF (joint torques as inputs).

    Built by :func:`~geomotion.robots.load_robot`; the arguments below are the resolved
    choices.

    Parameters
    ----------
    description : UrdfDescription
        The URDF.
    name : str
        Display name (catalogue name or file name).
    joints : sequence of str
        The joints the plan moves, in coordinate order.
    tip, root : str
        End-effector link and fixed base link.
    locked : mapping of str to float
        Values of the other movable joints, rad or m (0 where not given).
    gravity : float
        Gravitational acceleration, m/s², along −z of the root frame; 0 for the inertial-only
        geometry of the dissertation.
    effort_weighted : bool
        Weight each joint torque by its URDF effort limit, ``W = diag(1/τ_max²)``: the
        actuator input is then ``u = τ/τ_max`` (a fraction of the limit, ``B = diag(τ_max)``).
    home : sequence of float, optional
        The reference posture of inverse kinematics, rad or m (default: the middle of each
        joint's limits, 0 for an unlimited joint).
    """

    ik_solver: Any = None  # the inverse-kinematics NLP, built on first use

    def __init__(
        self,
        description: UrdfDescription,
        *,
        name: str,
        joints: Sequence[str],
        tip: str,
        root: str,
        locked: Mapping[str, float],
        gravity: float = STANDARD_GRAVITY_ROBOTS,
        effort_weighted: bool = False,
        home: Sequence[float] | None = None,
    ) -> None:
        self.urdf = description
        self.name = name
        self.description = f"{description.name} from {description.source}: {len(joints)} joints"
        self.joints: tuple[UrdfJoint, ...] = tuple(description.joints[j] for j in joints)
        self.joint_names = tuple(joints)
        self.tip, self.root = tip, root
        self.locked = {k: float(v) for k, v in locked.items()}
        self.gravity = float(gravity)
        self.effort_weighted = bool(effort_weighted)
        self.coordinate_names = self.joint_names
        self.coordinate_units = tuple("m" if j.kind == "prismatic" else "rad" for j in self.joints)
        self.params = {"gravity": self.gravity}
        self.inverse_kinematics = self._tip_inverse_kinematics
        self.task_label = tip
        self.effort_label = "effort / limit" if effort_weighted else "joint torque"
        self.effort_units = tuple(
            "1" if effort_weighted else ("N" if j.kind == "prismatic" else "N·m")
            for j in self.joints
        )
        self.chart_range = None
        self.task_range = None
        self.reduced_urdf = description.reduced_text(self.joint_names, self.locked)
        self.limits = tuple(
            JointLimit(f"{j.name} position limit", i, j.lower, j.upper)
            for i, j in enumerate(self.joints)
            if math.isfinite(j.lower) or math.isfinite(j.upper)
        )
        if effort_weighted and not np.all(np.isfinite(self.effort_limit)):
            missing = [j.name for j in self.joints if not math.isfinite(j.effort)]
            raise InvalidParameterError(
                f"`effort_weighted` needs an effort limit on every joint; {name} has none on "
                f"{', '.join(missing)}"
            )
        self.home = self._home(home)
        self._build()

    def _home(self, home: Sequence[float] | None) -> FloatArray:
        lower, upper = self.position_limits
        if home is None:
            bounded = np.isfinite(lower) & np.isfinite(upper)
            middle = 0.5 * (np.where(bounded, lower, 0.0) + np.where(bounded, upper, 0.0))
            return np.clip(middle, lower, upper)
        values = np.asarray(home, dtype=float)
        if values.shape != (self.dim,) or np.any(values < lower) or np.any(values > upper):
            raise InvalidParameterError(
                f"`home` of {self.name} must be {self.dim} joint positions inside the limits"
            )
        return values

    def _tip_inverse_kinematics(self, point: FloatArray) -> FloatArray:
        from geomotion.robots.kinematics import solve_tip_position

        return solve_tip_position(self, point)

    # --- the dynamics ---------------------------------------------------------------------
    def _build(self) -> None:
        n = self.dim
        kd = adam_model(self.reduced_urdf, self.joint_names, self.gravity)
        base = ca.DM.eye(4)
        q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
        mass = ca.SX(kd.mass_matrix(base, q))[6:, 6:]
        mass = 0.5 * (mass + mass.T)
        coriolis = ca.SX(kd.coriolis_term(base, q, ca.DM.zeros(6), qd))[6:]
        gravity = ca.SX(kd.gravity_term(base, q))[6:]
        pose = ca.SX(kd.forward_kinematics(self.tip, base, q))
        position = pose[:3, 3]
        dmass = ca.jacobian(_row_major(mass), q)  # (n², n): row i·n + j, column k
        self._mass_fn = ca.Function("robot_M", [q], [mass])
        self._tau_fn = ca.Function("robot_tau", [q, qd, qdd], [mass @ qdd + coriolis])
        self._bias_fn = ca.Function("robot_bias", [q, qd], [coriolis])
        self._gravity_fn = ca.Function("robot_g", [q], [gravity])
        self._position_fn = ca.Function("robot_x", [q], [position])
        self._rotation_fn = ca.Function("robot_R", [q], [_row_major(pose[:3, :3])])
        self._metric = Batched(ca.Function("M_rows", [q], [_row_major(mass)]), (n, n))
        self._dmetric = Batched(ca.Function("dM_rows", [q], [_row_major(dmass)]), (n, n, n))
        self._tau = Batched(self._tau_fn, (n,))
        self._gravity = Batched(self._gravity_fn, (n,))
        self._position = Batched(self._position_fn, (3,))
        self._rotation = Batched(self._rotation_fn, (3, 3))
        chain = [ca.DM.zeros(3)] + [
            ca.SX(kd.forward_kinematics(j.child, base, q))[:3, 3] for j in self.joints
        ]
        chain.append(position)
        self._chain = Batched(ca.Function("chain", [q], [ca.vertcat(*chain)]), (len(chain), 3))
        jac = ca.jacobian(position, q)
        self._jacobian = Batched(ca.Function("Jx_rows", [q], [_row_major(jac)]), (3, n))
        self._check_masses()

    def _check_masses(self) -> None:
        """Refuse a chain in which some joint moves no mass (``M`` singular everywhere)."""
        lo = np.array([j.lower if math.isfinite(j.lower) else -1.0 for j in self.joints])
        hi = np.array([j.upper if math.isfinite(j.upper) else 1.0 for j in self.joints])
        rng = np.random.default_rng(0)
        samples = lo + (hi - lo) * rng.random((8, self.dim))
        diagonal = np.diagonal(self._metric(samples), axis1=-2, axis2=-1)
        scale = max(1e-300, float(np.abs(diagonal).max()))
        for i, joint in enumerate(self.joints):
            if np.all(diagonal[:, i] <= 1e-12 * scale):
                raise SpecificationError(
                    f"{self.urdf.source}: joint {joint.name!r} moves no mass or inertia (the "
                    f"links after it have none), so M(q) is singular: lock it or give its "
                    f"links <inertial>"
                )

    # --- the interface ----------------------------------------------------------------
    @property
    def dim(self) -> int:
        """Number of joint coordinates ``n``."""
        return len(self.joints)

    @property
    def task_dim(self) -> int:
        """3: the tip link's origin in the root frame."""
        return 3

    @property
    def has_gravity(self) -> bool:
        """Whether gravity acts (``gravity != 0``)."""
        return self.gravity != 0.0

    @property
    def velocity_limit(self) -> FloatArray:
        """The URDF's joint velocity limits, ``shape=(n,)``, rad/s or m/s (``inf``: none)."""
        return np.array([j.velocity for j in self.joints], dtype=float)

    @cached_property
    def effort_limit(self) -> FloatArray:
        """The URDF's joint effort limits, ``shape=(n,)``, N·m or N (``inf``: none)."""
        return np.array([j.effort for j in self.joints], dtype=float)

    @property
    def input_limit(self) -> FloatArray:
        """``|u_i|`` bounds: the URDF effort limits, or 1 when effort-weighted (``u = τ/τ_max``)."""
        return np.ones(self.dim) if self.effort_weighted else self.effort_limit

    @cached_property
    def position_limits(self) -> tuple[FloatArray, FloatArray]:
        """The URDF's joint position limits ``(lower, upper)``, each ``shape=(n,)``."""
        return (
            np.array([j.lower for j in self.joints], dtype=float),
            np.array([j.upper for j in self.joints], dtype=float),
        )

    def metric(self, q: ArrayLike) -> FloatArray:
        """Mass matrix ``M(q)`` (CRBA), ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions, rad or m.

        Returns
        -------
        ndarray, shape=(..., n, n)
            kg·m² (revolute) or kg (prismatic) entries.
        """
        return self._metric(as_points(q, self.dim))

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """Exact ``∂M_ij/∂q_k`` (automatic differentiation), ``shape=(..., n, n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        ndarray, shape=(..., n, n, n)
        """
        return self._dmetric(as_points(q, self.dim))

    def generalized_force(self, q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike) -> FloatArray:
        """Inertial inverse dynamics ``τ = M q̈ + C q̇`` (CRBA and RNEA), ``shape=(..., n)``.

        Parameters
        ----------
        q, qdot, qddot : array_like, shape=(..., n)
            Joint positions, velocities and accelerations.

        Returns
        -------
        ndarray, shape=(..., n)
            N·m or N, gravity not included (:meth:`gravity_torque`).
        """
        pts = as_points(q, self.dim)
        v = np.broadcast_to(as_points(qdot, self.dim, "qdot"), pts.shape)
        a = np.broadcast_to(as_points(qddot, self.dim, "qddot"), pts.shape)
        return self._tau(pts, v, a)

    def gravity_torque(self, q: ArrayLike) -> FloatArray:
        """Gravity torque ``g(q)`` (RNEA at rest), ``shape=(..., n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        ndarray, shape=(..., n)
            N·m or N; zeros with ``gravity = 0``.
        """
        return self._gravity(as_points(q, self.dim))

    def forward_kinematics(self, q: ArrayLike) -> FloatArray:
        """Position of the tip link's origin in the root frame, ``shape=(..., 3)``, m.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        ndarray, shape=(..., 3)
        """
        return self._position(as_points(q, self.dim))

    def tip_rotation(self, q: ArrayLike) -> FloatArray:
        """Orientation of the tip link in the root frame, ``shape=(..., 3, 3)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        ndarray, shape=(..., 3, 3)
            Rotation matrices (columns: the tip's axes in root coordinates).
        """
        return self._rotation(as_points(q, self.dim))

    def task_jacobian(self, q: ArrayLike) -> FloatArray:
        """``∂x/∂q`` of the tip position, ``shape=(..., 3, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        ndarray, shape=(..., 3, n)
        """
        return self._jacobian(as_points(q, self.dim))

    def linkage_points(self, q: ArrayLike) -> list[FloatArray]:
        """The arm drawn as one polyline: root, each joint's child link origin, tip.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        list of one ndarray, shape=(..., n + 2, 3)
            m, in the root frame.
        """
        return [self._chain(as_points(q, self.dim))]

    @property
    def prefers_compiled(self) -> bool:
        """True: a robot's node Hessian is large, compiled code solves 5–10× faster."""
        return True

    @property
    def barrier_strategy(self) -> str:
        """``monotone``: with thousands of speed-limit rows it solves 1.5× faster (measured)."""
        return "monotone"

    def model_key(self) -> str:
        """SHA-256 of the reduced URDF, joints, tip, gravity, weighting and library versions.

        Returns
        -------
        str
        """
        from importlib import metadata

        parts = [
            self.reduced_urdf,
            ",".join(self.joint_names),
            self.tip,
            repr(self.gravity),
            str(self.effort_weighted),
            metadata.version("adam-robotics"),
            ca.CasadiMeta.version(),
        ]
        return hashlib.sha256("\0".join(parts).encode()).hexdigest()

    @property
    def joint_bounds(self) -> tuple[FloatArray, FloatArray]:
        """The URDF's position limits (knot bounds first, node constraints where needed)."""
        return self.position_limits

    @property
    def path_constraints(self) -> tuple[JointLimit, ...]:
        """The finite joint position limits."""
        return self.limits

    @property
    def direct_joint_torques(self) -> bool:
        """True unless effort-weighted (``B = diag(τ_max)``)."""
        return not self.effort_weighted

    def elevation_of(self, q: ArrayLike) -> FloatArray | None:
        """Height ``z`` of the tip in the root frame, ``shape=(...)``, m.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        ndarray, shape=(...)
        """
        return self.forward_kinematics(q)[..., 2]

    def actuator(self, q: ArrayLike) -> FloatArray:
        """``B`` with ``τ = Bᵀ u``: the identity, or ``diag(τ_max)`` when effort-weighted.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        ndarray, shape=(..., n, n)
        """
        pts = as_points(q, self.dim)
        b = np.diag(self.effort_limit) if self.effort_weighted else np.eye(self.dim)
        return np.broadcast_to(b, pts.shape[:-1] + (self.dim, self.dim))

    def constraint_values(self, q: ArrayLike) -> list[tuple[JointLimit, FloatArray]]:
        """Each finite position limit with the joint's values, ``shape=(...)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Joint positions.

        Returns
        -------
        list of (JointLimit, ndarray)
        """
        pts = as_points(q, self.dim)
        return [(limit, pts[..., limit.index]) for limit in self.limits]

    # --- CasADi ---------------------------------------------------------------------------
    def casadi_metric(self, q: Any) -> Any:
        """``M(q)`` for a symbolic ``q`` (the CRBA, inlined).

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)

        Returns
        -------
        casadi expression, shape=(n, n)
        """
        return self._mass_fn(q)

    def casadi_generalized_force(self, q: Any, qd: Any, qdd: Any) -> Any:
        """``τ = M q̈ + C q̇`` (CRBA and RNEA), gravity not included.

        Parameters
        ----------
        q, qd, qdd : casadi.SX or MX, shape=(n, 1)

        Returns
        -------
        casadi expression, shape=(n, 1)
        """
        return self._tau_fn(q, qd, qdd)

    def casadi_bias(self, q: Any, qd: Any) -> Any:
        """``C(q, q̇) q̇`` (RNEA at zero acceleration, no gravity).

        Parameters
        ----------
        q, qd : casadi.SX or MX, shape=(n, 1)

        Returns
        -------
        casadi expression, shape=(n, 1)
        """
        return self._bias_fn(q, qd)

    def casadi_gravity_torque(self, q: Any) -> Any | None:
        """``g(q)``, or None with ``gravity = 0``.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)

        Returns
        -------
        casadi expression, shape=(n, 1), or None
        """
        return self._gravity_fn(q) if self.has_gravity else None

    def casadi_actuator(self, q: Any) -> Any:
        """``B`` as a constant DM (identity or ``diag(τ_max)``).

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)

        Returns
        -------
        casadi.DM, shape=(n, n)
        """
        if self.effort_weighted:
            return ca.DM(np.diag(self.effort_limit))
        return ca.DM.eye(self.dim)

    def casadi_task(self, q: Any) -> Any:
        """The tip position ``x(q)``.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)

        Returns
        -------
        casadi expression, shape=(3, 1)
        """
        return self._position_fn(q)

    def casadi_constraints(self, q: Any) -> list[tuple[Any, float, float]]:
        """The position limits as ``(q_i, lower, upper)`` (linear path constraints).

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)

        Returns
        -------
        list of (expression, float, float)
        """
        return [(q[limit.index], limit.lower, limit.upper) for limit in self.limits]

    def summary(self) -> dict[str, Any]:
        """JSON-safe description: joints, frames, gravity, limits, source.

        Returns
        -------
        dict
        """
        lower, upper = self.position_limits
        return {
            "name": self.name,
            "description": self.description,
            "coordinates": list(self.coordinate_names),
            "units": list(self.coordinate_units),
            "parameters": {"gravity": self.gravity},
            "task_space": True,
            "urdf": self.urdf.source,
            "root": self.root,
            "tip": self.tip,
            "locked": dict(self.locked),
            "gravity": self.gravity,
            "effort_weighted": self.effort_weighted,
            "position_lower": limits_or_none(lower),
            "position_upper": limits_or_none(upper),
            "velocity_limit": limits_or_none(self.velocity_limit),
            "effort_limit": limits_or_none(self.effort_limit),
        }
