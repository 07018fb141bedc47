"""Paced gaits: a closed shape curve *with* its timing (§4.6's direct transcription).

A paced gait is ``N`` waypoints ``r_j = r(jT/N)`` evenly spaced in time over one period ``T``.
Between them the gait is the trigonometric interpolant (the band-limited periodic curve through
the waypoints), so the waypoint form and the Fourier-series form are the same object and convert
exactly in both directions (:meth:`PacedGait.to_fourier`, :meth:`PacedGait.from_fourier`).
Positions, velocities and accelerations at any times are linear maps of the waypoints
(:func:`trig_matrices`), which is what makes exact derivatives for the optimizer cheap.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.locomotion._arguments import checked_array, checked_gait
from geomotion.locomotion._limits import check_waypoints
from geomotion.locomotion.gaits import FourierGait, Gait
from geomotion.validation import bounded_scalar

__all__ = ["PacedGait", "circle_start", "trig_matrices"]


def trig_matrices(count: int, t: ArrayLike, period: float = 1.0) -> tuple[FloatArray, ...]:
    """Matrices ``E_d`` with ``dᵈr/dtᵈ(t) = E_d @ W`` for ``count`` waypoints ``W``, d = 0, 1, 2.

    The interpolant uses harmonics ``|k| < count/2``; for even ``count`` the Nyquist harmonic
    enters as a cosine with half weight on each side (the symmetric real interpolant).

    Parameters
    ----------
    count : int
        Number ``N`` of waypoints, evenly spaced in time over one period.
    t : array_like, shape=(T,)
        Times, s (periodic with ``period``).
    period : float
        The period ``T``, s.

    Returns
    -------
    tuple of three ndarray, each shape=(T, N)
        ``E_0``, ``E_1`` (1/s), ``E_2`` (1/s²).
    """
    times = np.atleast_1d(np.asarray(t, dtype=float))
    j = np.arange(count)
    half = count // 2
    ks = np.arange(-half, half + 1)  # for even counts both ends are the Nyquist harmonic
    weights = np.ones(ks.size)
    if count % 2 == 0:
        weights[[0, -1]] = 0.5
    omega = 2.0 * np.pi / period
    phase = np.exp(1j * omega * np.outer(times, ks))  # (T, K)
    basis = np.exp(-2j * np.pi * np.outer(ks, j) / count) * weights[:, None] / count  # (K, N)
    out = []
    for order in range(3):
        factor = (1j * omega * ks) ** order
        out.append(np.real((phase * factor) @ basis))
    return tuple(out)


@dataclass(frozen=True)
class PacedGait:
    """``N`` waypoints evenly spaced in time over one period (``shape=(N, n)``)."""

    waypoints: FloatArray
    period: float = 1.0

    def __post_init__(self) -> None:
        w = checked_array(self.waypoints, "waypoints")
        if w.ndim != 2 or w.shape[0] < 3 or w.shape[1] < 2:
            raise InvalidParameterError(
                f"a paced gait needs at least 3 waypoints of ≥ 2 shape variables, got {w.shape}"
            )
        check_waypoints(w.shape[0])
        period = bounded_scalar(self.period, "period")
        if not period > 0:
            raise InvalidParameterError(f"gait period must be > 0, got {self.period}")
        object.__setattr__(self, "waypoints", w)

    @property
    def count(self) -> int:
        """Number of waypoints N."""
        return int(self.waypoints.shape[0])

    @property
    def dim(self) -> int:
        """Number of shape variables n."""
        return int(self.waypoints.shape[1])

    @property
    def times(self) -> FloatArray:
        """Waypoint times ``jT/N``."""
        return np.arange(self.count) * self.period / self.count

    def evaluate(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Position, velocity and acceleration of the paced gait.

        Parameters
        ----------
        t : array_like, shape=(T,)
            Times, s (periodic).

        Returns
        -------
        r, rdot, rddot : ndarray, each shape=(T, n)
            Shapes (rad), shape velocities (rad/s) and accelerations (rad/s²).
        """
        e0, e1, e2 = trig_matrices(self.count, t, self.period)
        return e0 @ self.waypoints, e1 @ self.waypoints, e2 @ self.waypoints

    def as_gait(self) -> Gait:
        """The curve as a :class:`Gait` over the phase ``t/T ∈ [0, 1)`` (for displacement).

        Returns
        -------
        Gait
            The identical curve (:meth:`to_fourier`).
        """
        return self.to_fourier()

    def to_fourier(self) -> FourierGait:
        """The identical curve as a Fourier series in the phase (exact).

        Returns
        -------
        FourierGait
            Harmonics ``|k| < N/2`` (the Nyquist harmonic split between cosine terms).
        """
        coefficients = np.fft.rfft(self.waypoints, axis=0) / self.count
        mean = coefficients[0].real
        harmonics = coefficients[1:]
        if self.count % 2 == 0:
            harmonics = harmonics.copy()
            harmonics[-1] *= 0.5  # the Nyquist term, split evenly (symmetric interpolant)
        cos = 2.0 * harmonics.real
        sin = -2.0 * harmonics.imag
        return FourierGait(mean, cos, sin)

    @classmethod
    def from_fourier(cls, gait: FourierGait, count: int, period: float = 1.0) -> PacedGait:
        """Waypoints of a Fourier gait; exact when ``count`` exceeds twice its top harmonic.

        Parameters
        ----------
        gait : FourierGait
            The gait curve.
        count : int
            Number of waypoints (evenly spaced in phase).
        period : float, optional
            Cycle duration ``T``, s.

        Returns
        -------
        PacedGait
        """
        return cls(gait.point(np.arange(count) / count), period)

    @classmethod
    def from_gait(cls, gait: Gait, count: int, period: float = 1.0) -> PacedGait:
        """Samples of any gait at evenly spaced phases (its own pacing).

        Parameters
        ----------
        gait : Gait
            The gait curve.
        count : int
            Number of waypoints (an integer ≥ 3).
        period : float, optional
            Cycle duration ``T``, s.

        Returns
        -------
        PacedGait
        """
        integral = isinstance(count, int | np.integer | float) and float(count).is_integer()
        if isinstance(count, bool) or not integral or count < 3:
            raise InvalidParameterError(f"waypoints must be an integer ≥ 3, got {count!r}")
        check_waypoints(int(count))
        return cls(checked_gait(gait).point(np.arange(int(count)) / count), period)

    def to_dict(self) -> dict[str, Any]:
        """Waypoints, times and period.

        Returns
        -------
        dict
        """
        return {
            "waypoints": self.waypoints.tolist(),
            "times": self.times.tolist(),
            "period": self.period,
        }


def circle_start(
    radius: float,
    count: int,
    *,
    shape_range: tuple[float, float],
    centre: ArrayLike | None = None,
) -> PacedGait:
    """A circular starting gait for the optimizers: clockwise when ``radius < 0``.

    Parameters
    ----------
    radius : float
        Signed radius (rad, or rad/m): negative runs the circle clockwise.
    count : int
        Waypoints ``N``.
    shape_range : (float, float)
        The shape box; the circle is centred in it unless ``centre`` is given.
    centre : array_like, shape=(2,), optional
        The circle's centre.

    Returns
    -------
    PacedGait
        ``N`` waypoints evenly spaced in time over a unit period.
    """
    from geomotion.locomotion.gaits import CircleGait

    middle = np.full(2, 0.5 * (shape_range[0] + shape_range[1]))
    where = middle if centre is None else np.asarray(centre, dtype=float)
    return PacedGait.from_gait(CircleGait(where, abs(radius), clockwise=radius < 0), count)
