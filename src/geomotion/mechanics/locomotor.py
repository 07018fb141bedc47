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
from geomotion.limits import check_size, size_limit
from geomotion.mechanics.media import Medium

__all__ = [
    "LINK_SCALE_RANGE",
    "COUPLED_PANELS",
    "MAX_CHAIN_LINKS",
    "MAX_PANELS",
    "MIN_PANELS",
    "MAX_SERPENOID_NODES",
    "SHAPE_RANGE_FACTOR",
    "Locomotor",
    "check_link_scale",
    "check_model_count",
    "check_model_size",
    "check_range",
    "pfaffian_blocks",
    "undefined_shape",
]

#: most links of a locomotor chain (``GEOMOTION_MAX_CHAIN_LINKS``): the symbolic build and the
#: first connection take about 1 s for 3 links, 12 s for 6, 30 s for 8 and 80 s for 10
MAX_CHAIN_LINKS = 8
#: most boundary panels per link of the coupled flow (``GEOMOTION_MAX_PANELS``): one shape costs
#: about 0.06 s at 96 panels and 0.4 s at 400, times the 625 shapes of a tabulation
MAX_PANELS = 400
#: boundary panels per link of the coupled flow by default: a 9:1 ellipse's added mass to ~4e-4
#: of its largest entry; the connection of the three-link swimmer within ~8e-5 of 192 panels
COUPLED_PANELS = 96
#: fewest boundary panels per link: below 16 a slender ellipse is a crude polygon
MIN_PANELS = 16
#: most Chebyshev nodes of a serpenoid (``GEOMOTION_MAX_SERPENOID_NODES``): a displacement takes
#: about 17 s at 513 nodes; 4097 nodes took 144 s for one connection
MAX_SERPENOID_NODES = 513
#: shapes beyond this many times the model's shape range (its largest bound, at least 1) are
#: refused: ±20 rad (three turns of a joint) for the chains, ±80 rad/m for the serpenoids. A
#: gait of 1000 rad took 14 s and 1.4 GB to reconstruct, and one of 2000 rad did not converge
SHAPE_RANGE_FACTOR = 10.0


#: link lengths and semi-axes (m) lie in this range; masses, inertias and added masses are 0 or
#: within its cube (SI): beyond it the Pfaffian's products overflow or lose their digits
LINK_SCALE_RANGE = (1e-12, 1e12)


def check_link_scale(where: str, lengths: Sequence[Any], inertias: Sequence[Any]) -> None:
    """Refuse a link whose numbers are not finite reals in :data:`LINK_SCALE_RANGE`.

    Parameters
    ----------
    where : str
        The link, for the message (``"link 2"``).
    lengths : sequence
        Its length and semi-axes, m.
    inertias : sequence
        Its mass, inertia and added masses (SI).
    """
    from geomotion.errors import SpecificationError

    values = [*lengths, *inertias]
    if any(isinstance(v, bool) or not isinstance(v, int | float | np.number) for v in values):
        raise SpecificationError(f"{where}: values must be numbers, got {values}")
    if not all(np.isfinite(v) for v in values):
        raise SpecificationError(f"{where}: values must be finite")
    lo, hi = LINK_SCALE_RANGE
    if any(not lo <= abs(v) <= hi for v in lengths) or any(
        v != 0 and not lo**3 <= abs(v) <= hi**3 for v in inertias
    ):
        raise SpecificationError(
            f"{where}: lengths must be within [{lo:g}, {hi:g}] m and masses, inertias 0 or "
            f"within [{lo**3:g}, {hi**3:g}] (SI), got {values}"
        )


def check_model_size(value: int, what: str, name: str, default: int, why: str) -> int:
    """:func:`geomotion.limits.check_size` for a model's size (links, panels, nodes).

    Parameters
    ----------
    value : int
        The requested size.
    what, name, default, why
        As :func:`~geomotion.limits.check_size`.

    Returns
    -------
    int
        ``value``.
    """
    return check_size(int(value), what, name, default, why)


def check_model_count(
    value: Any, what: str, minimum: int, name: str, default: int, why: str
) -> int:
    """A whole-number model size from ``minimum`` to the ceiling of :func:`check_model_size`.

    Parameters
    ----------
    value : int or float
        The requested size (a float must be whole: ``96.0``).
    what : str
        Its name, for the message.
    minimum : int
        The smallest allowed size.
    name, default, why
        As :func:`~geomotion.limits.check_size`.

    Returns
    -------
    int
        ``value`` as an ``int``.

    Raises
    ------
    InvalidParameterError
        Not a whole number (a bool, NaN, ±inf, 96.5, …), below ``minimum`` or above the
        ceiling (the message says how to raise it).
    """
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InvalidParameterError(f"{what} must be an integer ≥ {minimum}, got {value!r}")
    if not minimum <= value < 2**53:  # NaN and ±inf fail here, before any int()
        if value > minimum:  # far above any ceiling: the float's own form, not 309 digits
            limit = size_limit(name, default)
            raise InvalidParameterError(
                f"{what} = {value:g} is above the limit of {limit} ({why}); "
                f"set GEOMOTION_MAX_{name.upper()} to raise it"
            )
        raise InvalidParameterError(f"{what} must be an integer ≥ {minimum}, got {value}")
    if value != int(value):
        raise InvalidParameterError(f"{what} must be an integer ≥ {minimum}, got {value}")
    return check_model_size(int(value), what, name, default, why)


class Locomotor(ABC):
    """A moving-base system: position ``g ∈ SE(2)``, shape ``r ∈ ℝⁿ``, one medium.

    This is the extension point for a new locomotor. Everything downstream (the local
    connection, constraint curvature, displacement, metric, gait optimisation and pacing) is
    computed from the Pfaffian, so a subclass declares:

    * the attributes ``name``, ``medium``, ``frame``, ``shape_range``, ``shape_labels``
      (``shape_dim``, ``kind`` and ``metric_name`` follow from them);
    * :meth:`pfaffian` (values and exact derivative) and :meth:`outlines` (for drawing);
    * optionally :meth:`check_shape` (raise where the model is undefined) and
      :meth:`parameters` (for ``--json``);
    * for a model with no closed-form derivative: ``tabulated = True`` and
      :meth:`pfaffian_values` (the connection is then tabulated on a grid,
      :func:`geomotion.locomotion.build_connection`);
    * for the gait optimizer's inertial cost in the model's own frame: ``casadi_form = True``
      and :meth:`pfaffian_casadi` (a CasADi expression of the same Pfaffian, exact gradients).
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
    #: True when derivatives come from a tabulation (no closed form): see :meth:`pfaffian_values`
    tabulated: bool = False
    #: True when :meth:`pfaffian_casadi` gives the Pfaffian as a CasADi expression
    casadi_form: bool = False

    @property
    def shape_dim(self) -> int:
        """Number of shape variables.

        Returns
        -------
        int
            ``n = len(shape_labels)``.
        """
        return len(self.shape_labels)

    @property
    def kind(self) -> str:
        """Which conservation law gives the connection.

        Returns
        -------
        str
            ``"inertial"`` (zero momentum) or ``"viscous"`` (zero net force).
        """
        return self.medium.kind

    @property
    def metric_name(self) -> str:
        """What the reduced metric measures.

        Returns
        -------
        str
            ``"inertia"`` (kinetic energy, eq. 4.7) or ``"power"`` (dissipation, eq. A.6).
        """
        return "inertia" if self.kind == "inertial" else "power"

    def points(self, r: ArrayLike) -> FloatArray:
        """Validated shapes.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes (rad, or rad/m for serpenoid curvature amplitudes).

        Returns
        -------
        ndarray, shape=(..., n)
            ``r`` as float64; raises on a wrong last axis or non-finite input.
        """
        arr = np.asarray(r, dtype=float)
        if arr.ndim == 0 or arr.shape[-1] != self.shape_dim:
            raise InvalidParameterError(
                f"{self.name} has {self.shape_dim} shape variables; got shape {arr.shape}"
            )
        if not np.all(np.isfinite(arr)):
            raise InvalidParameterError("shape values must be finite")
        bound = SHAPE_RANGE_FACTOR * max(1.0, *(abs(float(v)) for v in self.shape_range))
        if arr.size and float(np.max(np.abs(arr))) > bound:
            raise InvalidParameterError(
                f"shape values of {self.name} must be within ±{bound:g} ({SHAPE_RANGE_FACTOR:g} "
                f"times its shape range), got {float(np.max(np.abs(arr))):g}"
            )
        return arr

    def check_shape(self, r: ArrayLike) -> None:  # noqa: B027 - optional hook
        """Raise a :class:`~geomotion.errors.GeomotionError` where the model is not defined.

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes to check.

        Returns
        -------
        None
        """

    @abstractmethod
    def pfaffian(self, r: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """The Pfaffian and its exact derivative (module docstring; eqs. 4.2, A.6).

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        m : ndarray, shape=(..., 3+n, 3+n)
            ``𝓜`` (kg, kg·m, kg·m² blocks for inertia; N·s/m etc. for drag).
        dm : ndarray, shape=(..., 3+n, 3+n, n)
            ``∂𝓜/∂r_k`` in the last axis.
        """

    def _no_closed_form(self) -> InvalidParameterError:
        """The error :meth:`pfaffian` of a tabulated model raises."""
        return InvalidParameterError(
            f"{self.name} has no closed-form Pfaffian derivative; build its connection with "
            "geomotion.locomotion.build_connection (tabulated)"
        )

    def pfaffian_values(self, r: ArrayLike) -> FloatArray:
        """The Pfaffian alone, for tabulated models (no derivative needed).

        Parameters
        ----------
        r : array_like, shape=(..., n)
            Shapes.

        Returns
        -------
        ndarray, shape=(..., 3+n, 3+n)
            ``𝓜``; the default takes it from :meth:`pfaffian`.
        """
        return self.pfaffian(r)[0]

    def pfaffian_casadi(self, r: Any) -> Any:
        """The Pfaffian as a CasADi expression (needed where ``casadi_form`` is True).

        Parameters
        ----------
        r : casadi.SX, shape=(n, 1)
            Symbolic shape.

        Returns
        -------
        casadi.SX, shape=(3+n, 3+n)
            ``𝓜(r)``, the same model as :meth:`pfaffian`.
        """
        raise InvalidParameterError(f"{self.name} has no CasADi form of its Pfaffian")

    @abstractmethod
    def outlines(self, r: ArrayLike) -> list[FloatArray]:
        """The body at one shape, in the body frame (for drawing).

        Parameters
        ----------
        r : array_like, shape=(n,)
            One shape.

        Returns
        -------
        list of ndarray, each shape=(k, 2)
            Polylines, m.
        """

    def parameters(self) -> dict[str, Any]:
        """The model's parameters for ``--json`` and the report.

        Returns
        -------
        dict
            JSON-safe values in SI units.
        """
        return {"medium": self.medium.name}


def pfaffian_blocks(m: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The blocks of a Pfaffian (module docstring).

    Parameters
    ----------
    m : ndarray, shape=(..., 3+n, 3+n)
        A Pfaffian (or one slice of its derivative).

    Returns
    -------
    m_gg : ndarray, shape=(..., 3, 3)
    m_gr : ndarray, shape=(..., 3, n)
    m_rr : ndarray, shape=(..., n, n)
    """
    return m[..., :3, :3], m[..., :3, 3:], m[..., 3:, 3:]


def check_range(bounds: Sequence[float], what: str = "shape range") -> tuple[float, float]:
    """A validated shape interval.

    Parameters
    ----------
    bounds : sequence of float, length 2
        ``(lo, hi)`` (rad, or rad/m).
    what : str
        Name used in the message.

    Returns
    -------
    (float, float)
        ``(lo, hi)`` with ``lo < hi``, both finite.
    """
    if len(bounds) != 2:
        raise InvalidParameterError(f"{what} needs two numbers lo,hi; got {list(bounds)}")
    lo, hi = (float(b) for b in bounds)
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
        raise InvalidParameterError(f"{what} must have lo < hi, got {lo}, {hi}")
    return lo, hi


def undefined_shape(
    name: str, shape: FloatArray, cause: Exception, why: str
) -> SingularConfigurationError:
    """One readable error for a shape where a model is not defined (overlap, fold).

    Parameters
    ----------
    name : str
        Model name.
    shape : ndarray, shape=(n,)
        The offending shape.
    cause : Exception
        The underlying error.
    why : str
        What it means for the model.

    Returns
    -------
    SingularConfigurationError
        To be raised by the caller.
    """
    where = ", ".join(f"{v:.3g}" for v in shape)
    return SingularConfigurationError(
        f"{name} at shape ({where}): {cause}; {why} (use a smaller shape range)"
    )
