"""Locomotors: SE(2) position, shape space, and the Pfaffian that gives A(r) and the metric.

One pipeline serves every medium (as in Hatton's GeometricSystemPlotter): the body velocity
``ζ_e`` of each element (a link, or a piece of a backbone) in its own frame is linear in the
body velocity ``ξ`` of the chosen body frame and the shape velocity ``ṙ``,
``ζ_e = J_e(r) (ξ, ṙ)`` (eqs. 4.38–4.40 generalised). With the element tensor ``C_e`` of the
medium (:mod:`geomotion.mechanics.media`) the *Pfaffian*

    𝓜(r) = Σ_e J_eᵀ C_e J_e,  partitioned  [[𝓜_gg, 𝓜_gr], [𝓜_grᵀ, 𝓜_rr]]

is the kinetic-energy matrix of eq. 4.2 (inertial media) or the dissipation matrix of
eq. A.6 (viscous media). Zero momentum (inertial) or zero net force (viscous) gives
``ξ = −A ṙ`` with ``A = 𝓜_gg⁻¹ 𝓜_gr`` (eqs. 4.3, A.8); the reduced metric is
``𝓜_rr − 𝓜_grᵀ A`` (eq. 4.7: kinetic energy, or dissipated power, per shape velocity).

The element's pose in the body frame is ``(q_e(r), θ_e(r))``, so

    J_e = [[R(−θ_e), R(−θ_e) q_e^⊥, R(−θ_e) ∂q_e/∂r], [0, 0, 1, ∂θ_e/∂r]],  q^⊥ = (−q_y, q_x).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SingularConfigurationError
from geomotion.mechanics.media import Medium

__all__ = ["Locomotor", "pfaffian_blocks", "undefined_shape"]



class Locomotor(ABC):
    """A moving-base system: position ``g ∈ SE(2)``, shape ``r ∈ ℝⁿ``, one medium.

    Subclasses provide :meth:`pfaffian` and :meth:`outlines`. Everything downstream (the local
    connection, constraint curvature, displacement, metric) is computed from the Pfaffian.
    """

    #: catalogue or user name
    name: str
    #: the medium the body moves in
    medium: Medium
    #: name of the body frame the Pfaffian is expressed in
    frame: str
    #: default plotting / tabulation range of every shape variable
    shape_range: tuple[float, float]
    #: labels of the shape variables, e.g. ``("α1", "α2")``
    shape_labels: tuple[str, ...]
    #: one line for ``geomotion systems``
    description: str = ""
    #: True when derivatives come from a tabulation (no closed form)
    tabulated: bool = False

    @property
    def shape_dim(self) -> int:
        """Number ``n`` of shape variables."""
        return len(self.shape_labels)

    @property
    def kind(self) -> str:
        """``inertial`` or ``viscous``: which conservation law gives the connection."""
        return self.medium.kind

    @property
    def metric_name(self) -> str:
        """What the reduced metric measures: ``inertia`` or ``power``."""
        return "inertia" if self.kind == "inertial" else "power"

    def points(self, r: ArrayLike) -> FloatArray:
        """``r`` as a float array ``(..., n)``; raises on a wrong last axis or non-finite input."""
        arr = np.asarray(r, dtype=float)
        if arr.ndim == 0 or arr.shape[-1] != self.shape_dim:
            raise InvalidParameterError(
                f"{self.name} has {self.shape_dim} shape variables; got shape {arr.shape}"
            )
        if not np.all(np.isfinite(arr)):
            raise InvalidParameterError("shape values must be finite")
        return arr

    def check_shape(self, r: ArrayLike) -> None:  # noqa: B027 - optional hook
        """Raise a :class:`~geomotion.errors.GeomotionError` where the model is not defined."""

    @abstractmethod
    def pfaffian(self, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(𝓜, ∂𝓜/∂r)`` with shapes ``(..., 3+n, 3+n)`` and ``(..., 3+n, 3+n, n)``."""

    @abstractmethod
    def outlines(self, r: ArrayLike) -> list[FloatArray]:
        """Polylines ``(k, 2)`` of the body at one shape, in the body frame (for drawing)."""

    def parameters(self) -> dict[str, Any]:
        """The model's parameters for ``--json`` and the report."""
        return {"medium": self.medium.name}


def pfaffian_blocks(m: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(𝓜_gg, 𝓜_gr, 𝓜_rr)`` of a Pfaffian ``(..., 3+n, 3+n)`` (or its derivative's slices)."""
    return m[..., :3, :3], m[..., :3, 3:], m[..., 3:, 3:]


def check_range(bounds: Sequence[float], what: str = "shape range") -> tuple[float, float]:
    """A validated ``(lo, hi)`` with ``lo < hi``."""
    if len(bounds) != 2:
        raise InvalidParameterError(f"{what} needs two numbers lo,hi; got {list(bounds)}")
    lo, hi = (float(b) for b in bounds)
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
        raise InvalidParameterError(f"{what} must have lo < hi, got {lo}, {hi}")
    return lo, hi


def undefined_shape(
    name: str, shape: FloatArray, cause: Exception, why: str
) -> SingularConfigurationError:
    """One readable error for a shape where a model is not defined (overlap, fold)."""
    where = ", ".join(f"{v:.3g}" for v in shape)
    return SingularConfigurationError(
        f"{name} at shape ({where}): {cause}; {why} (use a smaller shape range)"
    )
