"""Scalar forms of the phase equations of :mod:`geomotion.jumping.dynamics`, for the integrator.

:func:`scipy.integrate.solve_ivp` calls a right-hand side and every event function with one
state at a time, about fifteen times per step. The vectorised equations of
:mod:`~geomotion.jumping.dynamics` cost some 50 µs per call on a scalar (a dozen NumPy calls on
0-d arrays and the :class:`~geomotion.jumping.Jumper`'s derived properties recomputed each time);
:class:`PhaseEquations` evaluates the same expressions, operation for operation and in the same
order, on Python floats with the jumper's constants computed once (about 4 µs). ``math``'s
``sin``, ``cos``, ``atan2``, ``atanh`` and ``sqrt`` are the C library's, which NumPy's scalar
loops also call where no SIMD variant is built (``sqrt`` is correctly rounded everywhere);
``hypot`` is NumPy's own (``math.hypot`` rounds differently). The equality with the vectorised
equations is pinned by ``tests/jumping/test_jumping_scalar.py``.
"""

from __future__ import annotations

import math

import numpy as np

from geomotion.jumping.dynamics import _FOLD_FLOOR, _SMALL_BEND, _TANH_CAP
from geomotion.jumping.model import Jumper

__all__ = ["PhaseEquations"]

_hypot = np.hypot


class PhaseEquations:
    """(J1)–(J4) of one jumper on Python floats: the rear-leg push and the phase dynamics.

    Parameters
    ----------
    jumper : Jumper
        Its masses, lengths, stiffness and placement are read once.
    """

    def __init__(self, jumper: Jumper) -> None:
        l1, l2, l3 = jumper.lengths
        self.l1, self.l2, self.l3 = l1, l2, l3
        self.lmax, self.lmin = l1 + l2, abs(l1 - l2)
        self.denom = 2.0 * l1 * l2
        self.l1l2 = l1 * l2
        self.k = jumper.knee_stiffness
        self.m, self.g = jumper.mass, jumper.gravity
        self.spacing = jumper.foot_spacing

    def rear_leg_force(self, ell: float) -> float:
        """``P(ℓ)`` (J1) as :func:`geomotion.jumping.dynamics.rear_leg_force`, N.

        Parameters
        ----------
        ell : float
            Foot–hip distance ``ℓ``, m.

        Returns
        -------
        float
        """
        lmax, lmin, denom = self.lmax, self.lmin, self.denom
        s = (lmax - ell) * (lmax + ell) / denom
        p = max((ell - lmin) * (ell + lmin) / denom, _FOLD_FLOOR)
        root_q, root_p = math.sqrt(abs(s)), math.sqrt(p)
        if s >= 0.0:
            angle, sign = 2.0 * math.atan2(root_q, root_p), 1.0
        else:
            angle, sign = 2.0 * math.atanh(min(root_q / root_p, _TANH_CAP)), -1.0
        if angle < _SMALL_BEND:
            ratio = 1.0 + sign * angle * angle / 6.0
        else:
            sine = root_q * root_p
            ratio = angle / sine if sine != 0.0 else (math.inf if angle > 0.0 else math.nan)
        return self.k * ell * ratio / self.l1l2

    def vaulting(self, phi: float, rate: float) -> tuple[float, float]:
        """``φ̈`` (J2) and ``C`` (J3) with both feet down, as ``vaulting_dynamics``.

        Parameters
        ----------
        phi, rate : float
            ``φ`` (rad) and ``φ̇`` (rad/s).

        Returns
        -------
        (float, float)
            ``φ̈`` (rad/s²) and the front leg's compression ``C`` (N).
        """
        m, g, l3 = self.m, self.g, self.l3
        cos_p, sin_p = math.cos(phi), math.sin(phi)
        bx, by = self.spacing + l3 * cos_p, l3 * sin_p
        ell = float(_hypot(bx, by))
        push_per_length = self.rear_leg_force(ell) / ell
        along_t = push_per_length * (-bx * sin_p + by * cos_p)
        along_r = push_per_length * (bx * cos_p + by * sin_p)
        accel = (along_t - m * g * cos_p) / (m * l3)
        compression = m * g * sin_p - m * l3 * rate * rate - along_r
        return accel, compression

    def pivoting(self, phi: float, rate: float) -> tuple[float, float]:
        """``φ̈`` and ``C`` on the front foot alone, as ``pivoting_dynamics``.

        Parameters
        ----------
        phi, rate : float
            ``φ`` (rad) and ``φ̇`` (rad/s).

        Returns
        -------
        (float, float)
            ``φ̈`` (rad/s²) and ``C`` (N).
        """
        m, g, l3 = self.m, self.g, self.l3
        cos_p, sin_p = math.cos(phi), math.sin(phi)
        accel = (0.0 - m * g * cos_p) / (m * l3)
        compression = m * g * sin_p - m * l3 * rate * rate - 0.0
        return accel, compression

    def unsupported(self, x: float, y: float) -> tuple[float, float]:
        """``B̈`` (J4) on the rear foot alone, as ``unsupported_acceleration``, m/s².

        Parameters
        ----------
        x, y : float
            Body position relative to the rear foot, m.

        Returns
        -------
        (float, float)
        """
        ell = float(_hypot(x, y))
        scale = self.rear_leg_force(ell) / (self.m * ell)
        return scale * x, scale * y - self.g
