"""Ellipsoids of a (possibly redundant) arm's end effector: velocities and accelerations.

For an end effector ``x(q)`` with Jacobian ``Jx`` (``d × n``, ``d ≤ n``):

- the *metric* ellipsoid holds the task velocities of unit kinetic-energy form,
  ``v = Jx q̇`` with ``q̇ᵀ M q̇ = 1``: ``{v : vᵀ E⁻¹ v ≤ 1}``, ``E = Jx M⁻¹ Jxᵀ``;
- the *everted* (torque) ellipsoid holds the task accelerations from rest with unit actuator
  effort, ``a = Jx M⁻¹ Bᵀ u`` with ``‖u‖ = 1``: ``E = Jx M⁻¹ W⁻¹ M⁻¹ Jxᵀ`` (``W = (BᵀB)⁻¹``) —
  for a square ``Jx`` the inverse of the dissertation's everted form ``Jx⁻ᵀ M W M Jx⁻¹``
  (eq. 3.6). With gravity the same effort set is shifted by the acceleration gravity leaves
  uncompensated, ``−Jx M⁻¹ g``.

Semi-axes are ``√λ_k e_k`` from the eigen-decomposition of ``E``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.mechanics import FixedBaseSystem
from geomotion.results import ClosedForm

__all__ = ["TaskEllipsoids", "task_ellipsoids"]


@dataclass(frozen=True)
class TaskEllipsoids(ClosedForm):
    """End-effector ellipsoids at configurations ``q``.

    Attributes
    ----------
    kind : {'metric', 'everted'}
    q : ndarray, shape=(K, n)
    centres : ndarray, shape=(K, d)
        End-effector positions, m.
    axes : ndarray, shape=(K, d, d)
        Semi-axis vectors as columns, longest first: m/s per unit ``√(q̇ᵀMq̇)`` (metric) or
        m/s² per unit effort (everted).
    gravity_shift : ndarray, shape=(K, d)
        ``−Jx M⁻¹ g``, m/s² (zeros without gravity or for the metric kind).
    """

    kind: str
    q: FloatArray
    centres: FloatArray
    axes: FloatArray
    gravity_shift: FloatArray

    @property
    def semi_axes(self) -> FloatArray:
        """Semi-axis lengths, ``shape=(K, d)``, longest first."""
        return np.asarray(np.linalg.norm(self.axes, axis=-2), dtype=float)

    def summary(self) -> str:
        """One line per configuration: the tip position and the semi-axes.

        Returns
        -------
        str
        """
        unit = "m/s per unit √(q̇ᵀMq̇)" if self.kind == "metric" else "m/s² per unit effort"
        lines = [f"{self.kind} ellipsoids of the end effector (semi-axes in {unit})"]
        for centre, axes in zip(self.centres, self.semi_axes, strict=True):
            where = ", ".join(f"{v:.4g}" for v in centre)
            lines.append(f"  at ({where}) m: " + ", ".join(f"{a:.4g}" for a in axes))
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe record.

        Returns
        -------
        dict
        """
        return {
            "kind": self.kind,
            "q": self.q.tolist(),
            "centres": self.centres.tolist(),
            "semi_axes": self.semi_axes.tolist(),
            "axes": self.axes.tolist(),
            "gravity_shift": self.gravity_shift.tolist(),
        }


def task_ellipsoids(system: FixedBaseSystem, q: ArrayLike, kind: str = "everted") -> TaskEllipsoids:
    """The metric or everted ellipsoids of the end effector at ``q``.

    Parameters
    ----------
    system : FixedBaseSystem
        With a task space (``Jx`` of full row rank at ``q``).
    q : array_like, shape=(K, n)
        Configurations.
    kind : {'metric', 'everted'}

    Returns
    -------
    TaskEllipsoids
    """
    if kind not in ("metric", "everted"):
        raise InvalidParameterError(f"`kind` must be 'metric' or 'everted', got {kind!r}")
    if not system.has_task_space:
        raise InvalidParameterError(f"system {system.name!r} has no task space")
    pts = np.atleast_2d(np.asarray(q, dtype=float))
    jac = system.task_jacobian(pts)  # (K, d, n)
    mass = system.metric(pts)
    m_inv_jt = np.linalg.solve(mass, np.swapaxes(jac, -1, -2))  # M⁻¹ Jxᵀ, (K, n, d)
    if kind == "metric":
        form = jac @ m_inv_jt
        shift = np.zeros(pts.shape[:-1] + (jac.shape[-2],))
    else:
        b = system.actuator(pts)
        w_inv = np.swapaxes(b, -1, -2) @ b  # W⁻¹ = BᵀB
        form = np.swapaxes(m_inv_jt, -1, -2) @ w_inv @ m_inv_jt
        accel = np.linalg.solve(mass, system.gravity_torque(pts)[..., None])[..., 0]
        shift = -np.einsum("kdn,kn->kd", jac, accel)
    values, vectors = np.linalg.eigh(0.5 * (form + np.swapaxes(form, -1, -2)))
    order = np.argsort(values, axis=-1)[..., ::-1]
    values = np.take_along_axis(values, order, axis=-1)
    vectors = np.take_along_axis(vectors, order[..., None, :], axis=-1)
    axes = vectors * np.sqrt(np.maximum(values, 0.0))[..., None, :]
    return TaskEllipsoids(kind, pts, system.forward_kinematics(pts), axes, shift)
