"""The racetrack of fig. 2.1: two straights joined by two semicircles, and its pacing grid."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError
from geomotion.validation import (
    bounded_scalar,
    finite_scalar,
    non_negative_scalar,
    positive_scalar,
)

__all__ = ["Racetrack", "FIGURE_TRACK", "TRACK_SIZE_RANGE"]

TRACK_SIZE_RANGE = (1e-3, 1e4)
"""Allowed curve radius, m (and largest straight length): the pacing NLP works in absolute
units, and beyond these its speeds and costs leave IPOPT's tolerances (1e-10)."""


@dataclass(frozen=True)
class Racetrack:
    """A closed racetrack: two straights joined by two semicircles.

    The lap starts at the beginning of the lower straight, at ``(-L/2, -R)``, heading in ``+x``;
    the track is run counter-clockwise: straight, left semicircle around ``(L/2, 0)``, straight
    back along ``y = R``, semicircle around ``(-L/2, 0)``.

    Parameters
    ----------
    radius : float
        Radius ``R`` of the two semicircles, m; must be > 0.
    straight_length : float
        Length ``L`` of each of the two straights, m; must be ≥ 0 (0 gives a circle).

    Raises
    ------
    InvalidParameterError
        If ``radius`` is not > 0 or ``straight_length`` is not ≥ 0 (or either is not finite),
        or either lies outside :data:`TRACK_SIZE_RANGE`.
    """

    radius: float = 1.0
    straight_length: float = 2.0

    def __post_init__(self) -> None:
        radius = positive_scalar(finite_scalar(self.radius, "radius"), "radius", "m")
        straight = non_negative_scalar(
            finite_scalar(self.straight_length, "straight_length"), "straight_length", "m"
        )
        low, high = TRACK_SIZE_RANGE
        object.__setattr__(self, "radius", bounded_scalar(radius, "radius", low, high, "m"))
        object.__setattr__(
            self,
            "straight_length",
            bounded_scalar(straight, "straight_length", 0.0, high, "m"),
        )

    @property
    def length(self) -> float:
        """Total length of one lap, ``2 L + 2 π R``, m."""
        return 2.0 * self.straight_length + 2.0 * math.pi * self.radius

    @property
    def segment_lengths(self) -> tuple[float, float, float, float]:
        """Lengths of the four pieces (straight, curve, straight, curve) in lap order, m."""
        arc = math.pi * self.radius
        return (self.straight_length, arc, self.straight_length, arc)

    @property
    def transitions(self) -> tuple[float, float, float, float]:
        """Arc lengths of the four straight/curve transitions, ``(0, L, L + πR, 2L + πR)``, m.

        Entries 0 and 2 are where a straight begins (a curve ends), 1 and 3 where a curve
        begins. The lap starts at transition 0; ``s = length`` is the same point again.
        """
        lengths = self.segment_lengths
        return (0.0, lengths[0], lengths[0] + lengths[1], lengths[0] + lengths[1] + lengths[2])

    def _wrap(self, s: ArrayLike) -> FloatArray:
        wrapped: FloatArray = np.mod(np.asarray(s, dtype=float), self.length)
        return wrapped

    def _pieces(self, s: ArrayLike) -> tuple[FloatArray, float, float, float]:
        """``s`` modulo the lap and the arc lengths where pieces 1, 2 and 3 begin."""
        _, s1, s2, s3 = self.transitions
        return self._wrap(s), s1, s2, s3

    def curvature(self, s: ArrayLike) -> FloatArray:
        """Signed curvature of the track at arc length ``s``.

        The track turns left, so the curvature is ``1/R`` on the curves and 0 on the straights.
        Each piece is taken half-open, ``[start, end)``, so a transition point gets the curvature
        of the piece that begins there. ``s`` is taken modulo :attr:`length`.

        Parameters
        ----------
        s : array_like, shape (...)
            Arc length along the lap, m.

        Returns
        -------
        numpy.ndarray, shape (...)
            Curvature, 1/m.
        """
        sw, s1, s2, s3 = self._pieces(s)
        in_curve = ((sw >= s1) & (sw < s2)) | (sw >= s3)
        return np.where(in_curve, 1.0 / self.radius, 0.0)

    def heading(self, s: ArrayLike) -> FloatArray:
        """Direction of travel at arc length ``s``, as the angle of the tangent to the ``x`` axis.

        Parameters
        ----------
        s : array_like, shape (...)
            Arc length along the lap, m (taken modulo :attr:`length`).

        Returns
        -------
        numpy.ndarray, shape (...)
            Heading angle, rad, in ``[0, 2π)``: 0 on the lower straight, π on the upper one.
        """
        sw, s1, s2, s3 = self._pieces(s)
        r = self.radius
        return np.select(
            [sw < s1, sw < s2, sw < s3],
            [np.zeros_like(sw), (sw - s1) / r, np.full_like(sw, math.pi)],
            default=math.pi + (sw - s3) / r,
        )

    def position(self, s: ArrayLike) -> FloatArray:
        """Position of the point at arc length ``s`` in the plane.

        Parameters
        ----------
        s : array_like, shape (...)
            Arc length along the lap, m (taken modulo :attr:`length`).

        Returns
        -------
        numpy.ndarray, shape (..., 2)
            ``(x, y)`` coordinates, m; the track is centred on the origin with its straights
            parallel to the ``x`` axis.
        """
        sw, s1, s2, s3 = self._pieces(s)
        r, half = self.radius, 0.5 * self.straight_length
        x = np.empty_like(sw)
        y = np.empty_like(sw)
        # Lower straight, heading +x.
        m = sw < s1
        x[m], y[m] = -half + sw[m], -r
        # Right semicircle around (half, 0), angle from -π/2 to π/2.
        m = (sw >= s1) & (sw < s2)
        phi = -0.5 * math.pi + (sw[m] - s1) / r
        x[m], y[m] = half + r * np.cos(phi), r * np.sin(phi)
        # Upper straight, heading -x.
        m = (sw >= s2) & (sw < s3)
        x[m], y[m] = half - (sw[m] - s2), r
        # Left semicircle around (-half, 0), angle from π/2 to 3π/2.
        m = sw >= s3
        phi = 0.5 * math.pi + (sw[m] - s3) / r
        x[m], y[m] = -half + r * np.cos(phi), r * np.sin(phi)
        return np.stack([x, y], axis=-1)

    def grid(self, nodes: int) -> tuple[FloatArray, FloatArray]:
        """Periodic grid of ``nodes`` nodes with nodes on all four transitions.

        Each piece gets a whole number of equal intervals, in proportion to its length (largest
        remainder rounding, at least one interval per piece of positive length); the two
        straights, and the two curves, get the same number whenever ``nodes`` allows it.

        Parameters
        ----------
        nodes : int
            Number of nodes ``N`` (= number of intervals) around the closed lap; ≥ 4.

        Returns
        -------
        s : numpy.ndarray, shape (N,)
            Node arc lengths, m, from 0 up to (not including) :attr:`length`.
        ds : numpy.ndarray, shape (N,)
            Interval lengths ``s_{k+1} - s_k``, m (the last interval closes the lap).
        """
        n = int(nodes)
        if n < 4:
            raise InvalidParameterError(f"nodes must be ≥ 4, got {nodes!r}")
        lengths = np.asarray(self.segment_lengths)
        counts = _allocate(lengths, n)
        starts = np.asarray(self.transitions)
        s_parts = [
            starts[j] + lengths[j] * np.arange(counts[j]) / counts[j]
            for j in range(4)
            if counts[j] > 0
        ]
        ds_parts = [np.full(counts[j], lengths[j] / counts[j]) for j in range(4) if counts[j] > 0]
        return np.concatenate(s_parts), np.concatenate(ds_parts)


def _allocate(lengths: FloatArray, total: int) -> list[int]:
    """Whole numbers of intervals per piece, proportional to ``lengths``, summing to ``total``.

    The pieces come in equal pairs (0, 2) and (1, 3); allocating per pair keeps the grid
    symmetric under the half-lap shift whenever ``total`` is even.
    """
    pair_len = np.array([lengths[0], lengths[1]])
    positive = pair_len > 0.0
    half, odd = divmod(total, 2)
    ideal = half * pair_len / pair_len.sum()
    counts = np.where(positive, np.maximum(np.floor(ideal), 1.0), 0.0).astype(int)
    while counts.sum() < half:  # hand out the rest by largest remainder
        j = int(np.argmax(np.where(positive, ideal - counts, -np.inf)))
        counts[j] += 1
    while counts.sum() > half:  # only if the minimum of one interval overshot
        j = int(np.argmax(np.where(counts > 1, counts - ideal, -np.inf)))
        counts[j] -= 1
    out = [int(counts[0]), int(counts[1]), int(counts[0]), int(counts[1])]
    if odd:  # one interval left over: give it to the first curve
        out[1] += 1
    return out


FIGURE_TRACK = Racetrack(radius=1.0, straight_length=10.0)
"""The long track on which fig. 2.1 is laid out (R = 1 m, L = 10 m): the CLI's default."""
