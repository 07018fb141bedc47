"""Fixed-base mechanisms: joint coordinates, mass matrix, kinematics and actuation (ch. 2–3).

A :class:`Mechanism` is built from sympy expressions — mass matrix ``M(q)``, optional task map
``x(q)`` (end effector), optional elevation ``z(q)``, optional actuator matrix ``B(q)`` with
generalised forces ``τ = Bᵀ u`` — and path constraints ``lo ≤ g(q) ≤ hi``. It is a
:class:`~geomotion.geometry.MetricField`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.geometry import as_points
from geomotion.mechanics.fixed_base import FixedBaseSystem
from geomotion.mechanics.symbolic import CompiledArray
from geomotion.validation import finite_scalar, non_negative_scalar

if TYPE_CHECKING:
    import sympy as sp

__all__ = ["Body", "Mechanism", "PathConstraint", "mass_matrix_of_bodies"]


@dataclass(frozen=True)
class PathConstraint:
    """A scalar constraint ``lower ≤ g(q) ≤ upper`` that must hold along every trajectory.

    Attributes
    ----------
    name : str
        What the constraint keeps (used in error messages).
    expression : sympy.Expr
        ``g(q)``.
    lower, upper : float
        Bounds (``±inf`` for none).
    """

    name: str
    expression: sp.Expr
    lower: float
    upper: float


@dataclass(frozen=True)
class Body:
    """A rigid body (or point mass) of a mechanism, as functions of the joint coordinates.

    Attributes
    ----------
    mass : float
        kg, ≥ 0.
    position : sympy.Matrix, shape (d, 1)
        Centre of mass in the base frame, m (d = 2 or 3).
    inertia : float
        Moment of inertia about the centre of mass for planar bodies, kg·m².
    angle : sympy.Expr, optional
        Planar orientation of the body, rad (needed when ``inertia > 0``).
    """

    mass: float
    position: sp.Matrix
    inertia: float = 0.0
    angle: sp.Expr | None = None

    def __post_init__(self) -> None:
        import sympy as sp

        for name, unit in (("mass", "kg"), ("inertia", "kg·m²")):
            value = non_negative_scalar(finite_scalar(getattr(self, name), name), name, unit)
            object.__setattr__(self, name, value)
        if not isinstance(self.position, sp.MatrixBase) or self.position.shape[1:] != (1,):
            raise InvalidParameterError(
                "`position` of a Body must be a sympy column Matrix of the coordinates, got "
                f"{type(self.position).__name__}"
            )
        if self.inertia and self.angle is None:
            raise InvalidParameterError("a Body with `inertia` > 0 needs its `angle`")


def mass_matrix_of_bodies(bodies: Sequence[Body], coordinates: Sequence[sp.Symbol]) -> sp.Matrix:
    """``M(q) = Σ mᵢ J_vᵢᵀ J_vᵢ + Iᵢ ∇φᵢ ∇φᵢᵀ`` from the bodies' kinetic energy.

    Parameters
    ----------
    bodies : sequence of Body
        Point masses and rigid bodies with their positions as sympy expressions.
    coordinates : sequence of sympy.Symbol
        The generalised coordinates ``q``.

    Returns
    -------
    sympy.Matrix, shape=(n, n)
        The symbolic mass matrix.
    """
    import sympy as sp

    n = len(coordinates)
    total = sp.zeros(n, n)
    for body in bodies:
        jv = body.position.jacobian(list(coordinates))
        total += body.mass * (jv.T * jv)
        if body.inertia and body.angle is not None:
            jw = sp.Matrix([[sp.diff(body.angle, c) for c in coordinates]])
            total += body.inertia * (jw.T * jw)
    return total


@dataclass
class Mechanism(FixedBaseSystem):
    """A fixed-base mechanism with the mass matrix as metric.

    Parameters
    ----------
    name, description : str
    coordinates : sequence of sympy.Symbol
        Joint coordinates ``q``.
    coordinate_names, coordinate_units : sequence of str
    mass_matrix : sympy.Matrix, shape (n, n)
    params : mapping of str to float
        Parameter values the expressions were built with (for display and JSON).
    task_map : sympy.Matrix, shape (d, 1), optional
        End-effector position in the task space, m.
    elevation : sympy.Expr, optional
        Height of the end effector or mass, m (``max_elevation`` of a plan).
    actuator_matrix : sympy.Matrix, shape (n, n), optional
        ``B`` with ``τ = Bᵀ u`` for actuator inputs ``u``; identity (joint torques) when omitted.
    constraints : sequence of PathConstraint
    inverse_kinematics : callable, optional
        ``x (2,) -> q (n,)``; raises :class:`~geomotion.errors.UnreachableError`.
    task_label, effort_label : str
        Names for plots ("toe", "motor torque").
    effort_units : sequence of str, optional
        Units of each actuator input.
    embedding : sympy.Matrix, shape (3, 1), optional
        Position in 3-D for plots (sphere, gimbal).
    chart_range, task_range : tuple of 4 floats, optional
        Default plotting windows ``(x0, x1, y0, y1)`` of the joint chart and the task plane.
    linkage : sequence of sympy.Matrix, optional
        Drawn links: polylines, ``(k, d)`` matrices of points (m) joined in order
        (:func:`~geomotion.mechanics.linkage.linkage_points`).
    """

    name: str
    description: str
    coordinates: Sequence[sp.Symbol]
    coordinate_names: Sequence[str]
    coordinate_units: Sequence[str]
    mass_matrix: sp.Matrix | None = None
    bodies: Sequence[Body] = ()
    params: Mapping[str, float] = field(default_factory=dict)
    task_map: sp.Matrix | None = None
    elevation: sp.Expr | None = None
    actuator_matrix: sp.Matrix | None = None
    constraints: Sequence[PathConstraint] = ()
    inverse_kinematics: Callable[[FloatArray], FloatArray] | None = None
    task_label: str = "end effector"
    effort_label: str = "joint torque"
    effort_units: Sequence[str] | None = None
    embedding: sp.Matrix | None = None
    chart_range: tuple[float, float, float, float] | None = None
    task_range: tuple[float, float, float, float] | None = None
    linkage: Sequence[sp.Matrix] = ()

    def __post_init__(self) -> None:
        import sympy as sp

        n = len(self.coordinates)
        if self.mass_matrix is None:
            if not self.bodies:
                raise InvalidParameterError(f"{self.name}: give a mass matrix or bodies")
            self.mass_matrix = mass_matrix_of_bodies(self.bodies, self.coordinates)
        if self.mass_matrix.shape != (n, n):
            raise InvalidParameterError(
                f"mass matrix of {self.name} must be {n}×{n}, got {self.mass_matrix.shape}"
            )
        self._metric = CompiledArray(self.coordinates, self.mass_matrix)
        self._dmetric = self._metric.jacobian()
        self._task = (
            None if self.task_map is None else CompiledArray(self.coordinates, self.task_map)
        )
        self._dtask = None if self._task is None else self._task.jacobian()
        self._elev = (
            None
            if self.elevation is None
            else CompiledArray(self.coordinates, sp.Matrix([self.elevation]))
        )
        self._embed = (
            None if self.embedding is None else CompiledArray(self.coordinates, self.embedding)
        )
        self._actuator = (
            None
            if self.actuator_matrix is None
            else CompiledArray(self.coordinates, self.actuator_matrix)
        )
        self._bodies = [
            (
                b.mass,
                b.inertia,
                CompiledArray(self.coordinates, b.position),
                None if b.angle is None else CompiledArray(self.coordinates, sp.Matrix([b.angle])),
            )
            for b in self.bodies
        ]
        self._linkage = [CompiledArray(self.coordinates, line) for line in self.linkage]
        self._constraints: list[tuple[Any, CompiledArray]] = [
            (c, CompiledArray(self.coordinates, sp.Matrix([c.expression])))
            for c in self.constraints
        ]

    # --- metric field -------------------------------------------------------------------
    @property
    def dim(self) -> int:
        """Number of joint coordinates ``n``."""
        return self._metric.count

    def metric(self, q: ArrayLike) -> FloatArray:
        """Mass matrix ``M(q)``, ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n, n)
            SPD mass matrix, SI units.
        """
        return self._metric(as_points(q, self.dim))

    def metric_derivative(self, q: ArrayLike) -> FloatArray:
        """Exact ``∂M_ij/∂q_k``, ``shape=(..., n, n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n, n, n)
            ``dM[..., i, j, k] = ∂M_ij/∂q_k``.
        """
        return self._dmetric(as_points(q, self.dim))

    # --- kinematics ---------------------------------------------------------------------
    @property
    def has_task_space(self) -> bool:
        """Whether the mechanism has an end-effector map."""
        return self._task is not None

    @property
    def task_dim(self) -> int:
        """Dimension of the task space (0 if none)."""
        return 0 if self._task is None else self._task.shape[0]

    def forward_kinematics(self, q: ArrayLike) -> FloatArray:
        """End-effector position ``x(q)``, ``shape=(..., d)``, m.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., d)
            End-effector positions, m.
        """
        if self._task is None:
            raise InvalidParameterError(f"system {self.name!r} has no task space")
        return self._task(as_points(q, self.dim))[..., :, 0]

    def task_jacobian(self, q: ArrayLike) -> FloatArray:
        """``∂x/∂q``, ``shape=(..., d, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., d, n)
            Task Jacobian ``Jx``.
        """
        if self._dtask is None:
            raise InvalidParameterError(f"system {self.name!r} has no task space")
        return self._dtask(as_points(q, self.dim))[..., :, 0, :]

    def elevation_of(self, q: ArrayLike) -> FloatArray | None:
        """Height of the end effector or mass, ``shape=(...)``, m (None if undefined).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(...), or None
            Height, m; None for systems without a vertical.
        """
        if self._elev is None:
            return None
        return self._elev(as_points(q, self.dim))[..., 0, 0]

    def embed(self, q: ArrayLike) -> FloatArray | None:
        """Position in the embedding space used for 3-D plots, ``shape=(..., 3)`` (or None).

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., 3), or None
            Positions, m; None without an embedding.
        """
        if self._embed is None:
            return None
        return self._embed(as_points(q, self.dim))[..., :, 0]

    # --- actuation ----------------------------------------------------------------------
    def actuator(self, q: ArrayLike) -> FloatArray:
        """Actuator matrix ``B(q)`` with ``τ = Bᵀ u``, ``shape=(..., n, n)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        ndarray, shape=(..., n, n)
            ``B(q)``; the identity for direct joint actuation.
        """
        pts = as_points(q, self.dim)
        if self._actuator is None:
            return np.broadcast_to(np.eye(self.dim), pts.shape[:-1] + (self.dim, self.dim))
        return self._actuator(pts)

    # --- CasADi -------------------------------------------------------------------------
    def casadi_metric(self, q: Any) -> Any:
        """CasADi expression of ``M(q)`` for a symbolic ``q`` (length ``n``).

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        casadi expression, shape=(n, n)
            The mass matrix.
        """
        return self._metric.casadi(q)

    def casadi_generalized_force(self, q: Any, qd: Any, qdd: Any, from_bodies: bool = True) -> Any:
        """Inverse dynamics ``τ = M q̈ + C q̇`` as a CasADi expression.

        From the bodies, ``τ = Σ mᵢ J_vᵢᵀ (J_vᵢ q̈ + J̇_vᵢ q̇) + Iᵢ ∇φᵢ (∇φᵢ·q̈ + q̇ᵀ∇²φᵢ q̇)``;
        otherwise (or with ``from_bodies=False``) by Lagrange's equations on ``M``:
        ``C q̇ = ∂(M q̇)/∂q · q̇ − ½ ∂(q̇ᵀ M q̇)/∂q``.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.
        qd : casadi.SX or MX, shape=(n, 1)
            Symbolic velocity.
        qdd : casadi.SX or MX, shape=(n, 1)
            Symbolic acceleration.
        from_bodies : bool
            Use the bodies' Jacobians (exact and short) instead of Lagrange's equations on
            ``M``.

        Returns
        -------
        casadi expression, shape=(n, 1)
            Generalised force ``τ`` (eq. 2.1).
        """
        if not self._bodies or not from_bodies:
            return super().casadi_generalized_force(q, qd, qdd)
        tau = 0
        for mass, inertia, position, angle in self._bodies:
            # directional derivatives: v = J q̇, a = J q̈ + J̇ q̇, force Jᵀ(m a) by reverse mode
            pos = position.casadi(q)
            vel = ca.jtimes(pos, q, qd)
            acc = ca.jtimes(pos, q, qdd) + ca.jtimes(vel, q, qd)
            tau = tau + mass * ca.jtimes(pos, q, acc, True)
            if inertia and angle is not None:
                phi = angle.casadi(q)
                omega = ca.jtimes(phi, q, qd)
                alpha = ca.jtimes(phi, q, qdd) + ca.jtimes(omega, q, qd)
                tau = tau + inertia * ca.jtimes(phi, q, alpha, True)
        return tau

    def casadi_actuator(self, q: Any) -> Any:
        """CasADi expression of ``B(q)`` (identity when the mechanism has none).

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        casadi.SX or DM, shape=(n, n)
            ``B(q)`` (a DM identity when the mechanism has no actuator map).
        """
        if self._actuator is None:
            return ca.DM.eye(self.dim)
        return self._actuator.casadi(q)

    def casadi_task(self, q: Any) -> Any:
        """CasADi expression of the task map ``x(q)``.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        casadi expression, shape=(d, 1)
            End-effector position, m.
        """
        if self._task is None:
            raise InvalidParameterError(f"system {self.name!r} has no task space")
        return self._task.casadi(q)

    def casadi_constraints(self, q: Any) -> list[tuple[Any, float, float]]:
        """Path constraints as ``(g(q), lower, upper)`` CasADi triples.

        Parameters
        ----------
        q : casadi.SX or MX, shape=(n, 1)
            Symbolic configuration.

        Returns
        -------
        list of (expression, float, float)
            Each path constraint's ``g(q)`` with its lower and upper bound.
        """
        return [(compiled.casadi(q)[0], c.lower, c.upper) for c, compiled in self._constraints]

    # --- validation ---------------------------------------------------------------------
    def constraint_values(self, q: ArrayLike) -> list[tuple[PathConstraint, FloatArray]]:
        """Each path constraint's value ``g(q)``, ``shape=(...)``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        list of (PathConstraint, ndarray)
            Each constraint with its values, ``shape=(...)``, in the constraint's units.
        """
        pts = as_points(q, self.dim)
        return [(c, compiled(pts)[..., 0, 0]) for c, compiled in self._constraints]

    @property
    def path_constraints(self) -> Sequence[Any]:
        """The declared path constraints.

        :class:`PathConstraint` each; a mechanism restored from a snapshot gives each one's
        ``name``, ``lower`` and ``upper`` without its expression (``constraints`` has them).
        """
        return tuple(c for c, _ in self._constraints)

    @property
    def direct_joint_torques(self) -> bool:
        """Whether ``B = I`` (no actuator map declared)."""
        return self._actuator is None

    def linkage_points(self, q: ArrayLike) -> list[FloatArray]:
        """Positions of the drawn polylines (``linkage``) at ``q``.

        Parameters
        ----------
        q : array_like, shape=(..., n)
            Configurations (rad or m per coordinate).

        Returns
        -------
        list of ndarray, each shape=(..., k, d)
            One polyline per entry of ``linkage``, m.
        """
        pts = as_points(q, self.dim)
        return [line(pts) for line in self._linkage]

    def summary(self) -> dict[str, Any]:
        """JSON-safe description: name, description, coordinates, parameters.

        Returns
        -------
        dict
        """
        return {
            "name": self.name,
            "description": self.description,
            "coordinates": list(self.coordinate_names),
            "units": list(self.coordinate_units),
            "parameters": {k: float(v) for k, v in self.params.items()},
            "task_space": self.has_task_space,
        }
