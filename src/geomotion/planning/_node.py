"""The NLP's per-node model: the cost integrand at one quadrature node and its derivatives.

Private to the planner (:mod:`geomotion.planning._transcription` assembles the NLP from it).
"""

from __future__ import annotations

from functools import cached_property
from typing import Any

import casadi as ca
import numpy as np

from geomotion.mechanics import FixedBaseSystem
from geomotion.planning._jit import compiled, compiled_by_key

__all__ = ["NodeModel"]


def _integrand(system: FixedBaseSystem, cost: str) -> ca.Function:
    """The cost integrand ``L(y)`` at one instant, ``y = (q, q̇, q̈)``.

    Common subexpressions (the trigonometry shared by ``J`` and ``J̇ q̇``, …) are merged with
    ``ca.cse`` before anything is differentiated, which roughly halves the expression and every
    derivative of it.
    """
    n = system.dim
    y = ca.SX.sym("y", 3 * n)
    residual = _residual(system, cost, y)
    if residual is not None:
        value = ca.sumsqr(residual)
    else:  # geodesic: Aᵀ M A = τᵀ M⁻¹ τ
        q, qd, qdd = y[:n], y[n : 2 * n], y[2 * n :]
        tau = system.casadi_generalized_force(q, qd, qdd)
        value = ca.dot(tau, ca.solve(system.casadi_metric(q), tau))
    return ca.Function("integrand", [y], [ca.cse(value)])


def _residual(system: FixedBaseSystem, cost: str, y: Any) -> Any | None:
    """``r(y)`` with ``L = ‖r‖²`` for the least-squares costs (None for ``geodesic``).

    ``joint-spline``: ``r = q̈``; ``torque``: ``r = u = B⁻ᵀ (τ + g)`` (the actuators hold the
    weight too; IC_F stays inertial).
    """
    n = system.dim
    q, qd, qdd = y[:n], y[n : 2 * n], y[2 * n :]
    if cost == "joint-spline":
        return qdd
    if cost != "torque":
        return None
    tau = system.casadi_generalized_force(q, qd, qdd)
    gravity = system.casadi_gravity_torque(q)
    if gravity is not None:
        tau = tau + gravity
    b = system.casadi_actuator(q)
    if isinstance(b, ca.DM) and np.array_equal(np.asarray(b), np.eye(n)):
        return tau
    return ca.solve(b.T, tau)


def _upper(matrix: Any, size: int) -> Any:
    """The upper triangle of a symmetric ``size × size`` matrix, in ``np.triu_indices`` order."""
    rows, cols = np.triu_indices(size)
    return ca.vertcat(*[matrix[int(r), int(c)] for r, c in zip(rows, cols, strict=True)])


def _symmetric(upper: Any, size: int) -> Any:
    """The symmetric matrix whose upper triangle is ``upper`` (``np.triu_indices`` order)."""
    rows, cols = np.triu_indices(size)
    entries: list[list[Any]] = [[0] * size for _ in range(size)]
    for index, (r, c) in enumerate(zip(rows, cols, strict=True)):
        entries[r][c] = entries[c][r] = upper[index]
    return ca.vertcat(*[ca.horzcat(*row) for row in entries])


class NodeModel:
    """The integrand, path constraints and their exact derivatives at one quadrature node.

    Every NLP function is assembled from these small functions of ``y = (q, q̇, q̈)`` (3n
    variables) mapped over all quadrature nodes: the integrand's Hessian costs CasADi 3n
    directional sweeps of one node instead of ``6n + 1`` sweeps of a whole interval (four
    nodes), an order of magnitude fewer operations. All are SX functions (CasADi's
    interpreter); :meth:`compiled` turns one into machine code
    (:mod:`geomotion.planning._jit`).

    Attributes
    ----------
    size : int
        ``3n``.
    value : Function
        ``y ↦ L(y)``.
    hessian : Function
        ``y ↦ triu ∇²L(y)`` (``np.triu_indices(3n)`` order).
    derivatives : Function
        ``y ↦ (∇L(y), triu ∇²L(y))``.
    constraints : Function or None
        ``q ↦ g(q)``, the mechanism's path constraints; ``lower, upper`` are their bounds.
    constraint_hessian : Function or None
        ``(q, μ) ↦ triu ∇²(μᵀ g)(q)``; None when every constraint is linear in ``q``.
    """

    def __init__(self, system: FixedBaseSystem, cost: str, path_constraints: bool = True) -> None:
        n = system.dim
        self.size = 3 * n
        self._system, self._cost = system, cost
        model = system.model_key()
        self._key = (
            None if model is None else f"{model}\0{cost}\0{ca.CasadiMeta.version()}\0node-v2"
        )
        qc = ca.SX.sym("q", n)
        triples = system.casadi_constraints(qc) if path_constraints else []
        self.constraints: ca.Function | None = None
        self.constraint_hessian: ca.Function | None = None
        self.lower: list[float] = [t[1] for t in triples]
        self.upper: list[float] = [t[2] for t in triples]
        if triples:
            g = ca.vertcat(*[t[0] for t in triples])
            self.constraints = ca.Function("node_g", [qc], [g])
            mu = ca.SX.sym("mu", g.shape[0])
            g_hess = ca.hessian(ca.dot(mu, g), qc)[0]
            if g_hess.nnz():
                self.constraint_hessian = ca.Function(
                    "node_g_hessian", [qc, mu], ca.cse([_upper(g_hess, n)])
                )

    @cached_property
    def value(self) -> ca.Function:
        """``y ↦ L(y)``."""
        return _integrand(self._system, self._cost)

    @cached_property
    def _second_order(self) -> tuple[ca.Function, ca.Function]:
        """The node Hessian (upper triangle) and gradient, as SX functions.

        For ``L = ‖r‖²`` the Hessian is formed as ``2 (JᵀJ + Σ rᵢ ∇²rᵢ)`` (``J = ∂r/∂y``, the
        second term the Hessian of ``λᵀr`` at ``λ = r``): the same matrix as differentiating
        ``L`` twice, in about half the operations (104k against 190k for the Panda).
        """
        y = ca.SX.sym("y", self.size)
        residual = _residual(self._system, self._cost, y)
        if residual is None:
            hess, grad = ca.hessian(self.value(y), y)
        else:
            jac = ca.jacobian(residual, y)
            lam = ca.SX.sym("lam", residual.shape[0])
            curvature = ca.hessian(ca.dot(lam, residual), y)[0]
            hess = 2 * (jac.T @ jac + ca.substitute(curvature, lam, residual))
            grad = 2 * (jac.T @ residual)
        upper = _upper(hess, self.size)
        return (
            ca.Function("node_hessian", [y], ca.cse([upper])),
            ca.Function("node_derivatives", [y], ca.cse([grad, upper])),
        )

    @cached_property
    def _effort(self) -> tuple[ca.Function, ca.Function]:
        """``y ↦ u(y)`` (the actuator inputs, gravity included) and ``(y, μ) ↦ triu ∇²(μᵀu)``."""
        y = ca.SX.sym("y", self.size)
        effort = _residual(self._system, "torque", y)
        assert effort is not None  # the torque cost is a least-squares cost
        mu = ca.SX.sym("mu", effort.shape[0])
        hess = ca.hessian(ca.dot(mu, effort), y)[0]
        return (
            ca.Function("node_effort", [y], [ca.cse(effort)]),
            ca.Function("node_effort_hessian", [y, mu], ca.cse([_upper(hess, self.size)])),
        )

    @property
    def effort(self) -> ca.Function:
        """``y ↦ u(y)``, for effort limits."""
        return self._effort[0]

    @property
    def effort_hessian(self) -> ca.Function:
        """``(y, μ) ↦ triu ∇²(μᵀ u)(y)``."""
        return self._effort[1]

    @property
    def hessian(self) -> ca.Function:
        """``y ↦ triu ∇²L(y)``."""
        return self._second_order[0]

    @property
    def derivatives(self) -> ca.Function:
        """``y ↦ (∇L(y), triu ∇²L(y))``."""
        return self._second_order[1]

    def compiled(self, what: str, jit: bool) -> ca.Function:
        """``value``, ``hessian`` or ``derivatives``, compiled with ``jit``.

        A system with a model key (a URDF robot) has its compiled functions cached under that
        key, so a warm process never differentiates symbolically.

        Parameters
        ----------
        what : {'value', 'hessian', 'derivatives', 'effort', 'effort_hessian'}
        jit : bool

        Returns
        -------
        casadi.Function
        """
        names = {
            "value": "integrand",
            "hessian": "node_hessian",
            "derivatives": "node_derivatives",
            "effort": "node_effort",
            "effort_hessian": "node_effort_hessian",
        }
        differentiable = what in ("value", "effort")  # CasADi differentiates these
        if jit and self._key is not None:
            return compiled_by_key(
                names[what], self._key, lambda: getattr(self, what), differentiable
            )
        return compiled(getattr(self, what), jit, differentiable)
