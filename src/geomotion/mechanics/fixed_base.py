"""What every fixed-base system offers the planners: the interface and the shared algorithms.

A fixed-base system has joint coordinates ``q`` (n of them), a mass matrix ``M(q)`` (the metric
of ch. 2) with its exact derivative, optionally an end effector ``x(q)``, an actuator map ``B(q)``
(``τ = Bᵀ u``), path constraints ``lo ≤ g(q) ≤ hi`` and a gravity torque ``g(q)``. Two kinds
implement it: :class:`~geomotion.mechanics.Mechanism` (sympy expressions, the dissertation's
mechanisms and TOML chains) and :class:`~geomotion.robots.Robot` (a URDF through a rigid-body
dynamics library). Every planner, cost and plot takes a :class:`FixedBaseSystem`.

Gravity is kept apart from the inertial force: the geometry (metric, Christoffel symbols,
IC_F, the everted metric) is inertial, eq. (2.1) ``τ = M q̈ + C q̇``; the effort an actuator
delivers is ``Bᵀ u = M q̈ + C q̇ + g(q)``, and ``g = 0`` for the dissertation's systems.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError
from geomotion.geometry import as_points, check_spd
from geomotion.geometry.christoffel import inverse_dynamics

__all__ = ["FixedBaseSystem"]


class FixedBaseSystem(ABC):
    """A fixed-base system with the mass matrix as metric (the planners' interface).

    Attributes
    ----------
    name, description : str
    coordinate_names, coordinate_units : sequence of str
    params : mapping of str to float
        Parameter values (for display and JSON).
    inverse_kinematics : callable or None
        ``x (d,) -> q (n,)``.
    task_label, effort_label : str
        Names for plots ("toe", "motor torque").
    effort_units : sequence of str or None
    chart_range, task_range : tuple of 4 floats or None
        Default plotting windows of the joint chart and the task plane.
    """

    name: str
    description: str
    coordinate_names: Sequence[str]
    coordinate_units: Sequence[str]
    params: Mapping[str, float]
    inverse_kinematics: Callable[[FloatArray], FloatArray] | None
    task_label: str
    effort_label: str
    effort_units: Sequence[str] | None
    chart_range: tuple[float, float, float, float] | None
    task_range: tuple[float, float, float, float] | None

    # --- what each kind provides ------------------------------------------------------
    @property
    @abstractmethod
    def dim(self) -> int:
        """Number of joint coordinates ``n``."""

    @abstractmethod
    def metric(self, q: ArrayLike) -> FloatArray:
        """Mass matrix ``M(q)``, ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n, n)
        """

    @abstractmethod
    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """Exact ``∂M_ij/∂q_k``, ``shape=(..., n, n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n, n, n)
        """

    @property
    @abstractmethod
    def task_dim(self) -> int:
        """Dimension of the task space (0 if none)."""

    @abstractmethod
    def forward_kinematics(self, q: ArrayLike) -> FloatArray:
        """End-effector position ``x(q)``, ``shape=(..., d)``, m.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., d)
        """

    @abstractmethod
    def task_jacobian(self, q: ArrayLike) -> FloatArray:
        """``∂x/∂q``, ``shape=(..., d, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., d, n)
        """

    @abstractmethod
    def actuator(self, q: ArrayLike) -> FloatArray:
        """Actuator matrix ``B(q)`` with ``τ = Bᵀ u``, ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n, n)
        """

    @abstractmethod
    def constraint_values(self, q: ArrayLike) -> list[tuple[Any, FloatArray]]:
        """Each path constraint (with ``name``, ``lower``, ``upper``) and its ``g(q)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        list of (constraint, ndarray of shape=(...))
        """

    @abstractmethod
    def casadi_metric(self, q: Any) -> Any:
        """CasADi expression of ``M(q)``.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        casadi expression, shape=(n, n)
        """

    @abstractmethod
    def casadi_actuator(self, q: Any) -> Any:
        """CasADi ``B(q)`` (a DM identity for direct joint actuation).

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        casadi expression or DM, shape=(n, n)
        """

    @abstractmethod
    def casadi_task(self, q: Any) -> Any:
        """CasADi expression of the task map ``x(q)``.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        casadi expression, shape=(d, 1)
        """

    @abstractmethod
    def casadi_constraints(self, q: Any) -> list[tuple[Any, float, float]]:
        """Path constraints as ``(g(q), lower, upper)`` CasADi triples.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        list of (expression, float, float)
        """

    @abstractmethod
    def summary(self) -> dict[str, Any]:
        """JSON-safe description: name, description, coordinates, parameters.

        Returns
        -------
        dict
        """

    @property
    @abstractmethod
    def path_constraints(self) -> Sequence[Any]:
        """The path constraints (each with ``name``, ``lower``, ``upper``)."""

    @property
    @abstractmethod
    def direct_joint_torques(self) -> bool:
        """Whether the inputs are the generalised forces themselves (``B = I``)."""

    # --- optional features (defaults: none) -------------------------------------------
    @property
    def has_task_space(self) -> bool:
        """Whether the system has an end-effector map."""
        return self.task_dim > 0

    def elevation_of(self, q: ArrayLike) -> FloatArray | None:
        """Height of the end effector, ``shape=(...)``, m (None if undefined).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(...), or None
        """
        return None

    def embed(self, q: ArrayLike) -> FloatArray | None:
        """Position in 3-D for plots, ``shape=(..., 3)`` (None without an embedding).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., 3), or None
        """
        return None

    def linkage_points(self, q: ArrayLike) -> list[FloatArray]:
        """The drawn links at ``q``: polylines ``(..., k, d)`` of points, m (none here).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        list of ndarray, each shape=(..., k, d)
        """
        return []

    def casadi_bias(self, q: Any, qd: Any) -> Any:
        """``C(q, q̇) q̇`` as a CasADi expression (Lagrange's equations on ``M``).

        Parameters
        ----------
        q, qd : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration and velocity.

        Returns
        -------
        casadi expression, shape=(n, 1)
            The velocity-dependent inertial force, gravity not included.
        """
        m = self.casadi_metric(q)
        mq = m @ qd
        return ca.jacobian(mq, q) @ qd - 0.5 * ca.gradient(ca.dot(qd, mq), q)

    @property
    def prefers_compiled(self) -> bool:
        """Whether planning compiles the node functions by default (large models; no here)."""
        return False

    @property
    def barrier_strategy(self) -> str:
        """IPOPT's ``mu_strategy`` for this system's plans (``adaptive`` here)."""
        return "adaptive"

    def model_key(self) -> str | None:
        """A stable identity of the physics, keying compiled functions on disk (None: none).

        Returns
        -------
        str or None
            Systems whose symbolic derivatives are slow to build (URDF robots) return one, so
            a later process loads the compiled planner functions without building them.
        """
        return None

    @property
    def joint_bounds(self) -> tuple[FloatArray, FloatArray] | None:
        """Box bounds on the coordinates that are also path constraints (None: none).

        The planner bounds the knot values by them and adds them at the quadrature nodes only
        if the solution crosses one between knots (a URDF's joint limits).
        """
        return None

    @property
    def velocity_limit(self) -> FloatArray:
        """Joint velocity limits, ``shape=(n,)``, rad/s or m/s (``inf``: none; none here)."""
        return np.full(self.dim, np.inf)

    @property
    def input_limit(self) -> FloatArray:
        """Bounds on ``|u_i|``, ``shape=(n,)`` (``inf``: none; none here)."""
        return np.full(self.dim, np.inf)

    @property
    def has_gravity(self) -> bool:
        """Whether the actuators also carry a gravity torque ``g(q)``."""
        return False

    def gravity_torque(self, q: ArrayLike) -> FloatArray:
        """Generalised gravity force ``g(q) = ∂V/∂q``, ``shape=(..., n)`` (zero here).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n)
            N·m or N per coordinate.
        """
        return np.zeros(as_points(q, self.dim).shape)

    def casadi_gravity_torque(self, q: Any) -> Any | None:
        """CasADi ``g(q)``, or None for a system without gravity.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        casadi expression, shape=(n, 1), or None
        """
        return None

    # --- shared algorithms ------------------------------------------------------------
    def effort_weight(self, q: ArrayLike) -> FloatArray:
        """``W = (BᵀB)⁻¹`` with actuator effort ``‖u‖² = τᵀ W τ``, ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n, n)
            ``W(q)`` of the everted metric ``J W Jᵀ`` (eqs. 3.6, 3.12).
        """
        b = self.actuator(q)
        return np.asarray(np.linalg.inv(np.swapaxes(b, -1, -2) @ b), dtype=float)

    def generalized_force(self, q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike) -> FloatArray:
        """Inertial inverse dynamics ``τ = M q̈ + C(q, q̇) q̇`` (eq. 2.1), ``shape=(..., n)``.

        Parameters
        ----------
        q, qdot, qddot : array_like, shape=(..., n)
            Configurations, velocities and accelerations.

        Returns
        -------
        ndarray, shape=(..., n)
            Generalised forces (N·m or N per coordinate), gravity not included.
        """
        return inverse_dynamics(self, q, qdot, qddot)

    def actuator_effort(self, q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike) -> FloatArray:
        """Actuator inputs ``u = B⁻ᵀ (M q̈ + C q̇ + g)`` along a trajectory, ``shape=(..., n)``.

        Parameters
        ----------
        q, qdot, qddot : array_like, shape=(..., n)
            Configurations, velocities and accelerations.

        Returns
        -------
        ndarray, shape=(..., n)
            Actuator inputs (e.g. motor torques, N·m) of the inverse dynamics, eq. (3.12),
            gravity included when the system has it.
        """
        tau = self.generalized_force(q, qdot, qddot)
        if self.has_gravity:
            tau = tau + self.gravity_torque(q)
        b = self.actuator(q)
        if np.array_equal(b, np.broadcast_to(np.eye(self.dim), b.shape)):
            return tau
        return np.asarray(
            np.linalg.solve(np.swapaxes(b, -1, -2), tau[..., None])[..., 0], dtype=float
        )

    def casadi_generalized_force(self, q: Any, qd: Any, qdd: Any) -> Any:
        """Inertial inverse dynamics ``τ = M q̈ + C q̇`` as a CasADi expression (eq. 2.1).

        By Lagrange's equations on ``M``: ``C q̇ = ∂(M q̇)/∂q · q̇ − ½ ∂(q̇ᵀ M q̇)/∂q``.

        Parameters
        ----------
        q, qd, qdd : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration, velocity and acceleration.

        Returns
        -------
        casadi expression, shape=(n, 1)
            Generalised force ``τ``, gravity not included.
        """
        return self.casadi_metric(q) @ qdd + self.casadi_bias(q, qd)

    def solve_inverse_kinematics(self, x: ArrayLike) -> FloatArray:
        """Joint coordinates for a task-space point, ``shape=(n,)``.

        Parameters
        ----------
        x : array_like, shape=(d,)
            Task-space point, m.

        Returns
        -------
        ndarray, shape=(n,)
            A configuration with ``x(q) = x`` (the system's branch).
        """
        if self.inverse_kinematics is None:
            raise InvalidParameterError(
                f"system {self.name!r} has no inverse kinematics: give joint coordinates instead"
            )
        point = np.asarray(x, dtype=float).reshape(-1)
        if point.shape != (self.task_dim,) or not np.all(np.isfinite(point)):
            raise InvalidParameterError(
                f"task point for {self.name!r} must be {self.task_dim} finite numbers"
            )
        q = np.asarray(self.inverse_kinematics(point), dtype=float)
        self.validate(q, what=f"the inverse kinematics of {tuple(point.tolist())}")
        return q

    def validate(self, q: ArrayLike, what: str = "configuration", tol: float = 1e-9) -> None:
        """Raise unless ``q`` satisfies the path constraints and ``M(q)`` is SPD.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).
        what : str
            Name of ``q`` in error messages.
        tol : float
            Allowed constraint violation, in the constraint's units.

        Raises
        ------
        SingularConfigurationError
            A constraint is violated (e.g. a singular linkage pose, a joint limit).
        NotPositiveDefiniteError
            ``M`` is not SPD at some point.
        """
        pts = as_points(q, self.dim)
        for constraint, value in self.constraint_values(pts):
            span = max(1.0, abs(constraint.lower), abs(constraint.upper)) * tol
            bad = (value < constraint.lower - span) | (value > constraint.upper + span)
            if np.any(bad):
                worst = float(np.asarray(value)[bad].flat[0])
                raise SingularConfigurationError(
                    f"{what} violates '{constraint.name}' of {self.name} "
                    f"({worst:.4g} not in [{constraint.lower:.4g}, {constraint.upper:.4g}])"
                )
        check_spd(self.metric(pts), f"mass matrix of {self.name} at {what}")
