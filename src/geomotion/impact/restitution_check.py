"""The spring–dashpot tether against the restitution model (eqs. 5.30–5.31, fig. 5.12).

For each requested coefficient of restitution the full model (eqs. 5.1–5.6 plus a dashpot) is run
three ways on an inline tether: the corrected dashpot ``c = 2 ζ(e) √(k m_eff)`` on a centred tether
and on the rim at ``α = −π/2`` (the worked example), and the dashpot as printed, ``c = ζ √(k m)``,
on the centred tether. The realised ``e = −L̇⁺/L̇⁻`` is compared with the request, and the rim
run's post-impact state with the energy-ellipse prediction. Closed-form curves give the printed
dashpot's and the factor-2-only correction's restitution over a fine grid of ``e``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from geomotion._typing import FloatArray
from geomotion.impact._results import Evaluated
from geomotion.impact._validation import restitution
from geomotion.impact.damping import (
    damping_coefficient_as_printed,
    damping_ratio_from_restitution,
    restitution_from_damping_ratio,
)
from geomotion.impact.ellipse import EllipsePrediction, ellipse_prediction
from geomotion.impact.hybrid import simulate_bounce
from geomotion.impact.puck import Puck, Tether, as_puck

__all__ = ["RestitutionStudy", "restitution_study"]

WORKED_OFFSET = -math.pi / 2
"""Offset of the worked example of §5.6 (positive printed spin), rad."""


@dataclass(frozen=True)
class RestitutionStudy(Evaluated):
    """Realised against requested restitution, and the worked example's bounce (fig. 5.12).

    Attributes
    ----------
    puck : Puck
        The rim-tethered puck (its centred copy gives the centred runs).
    stiffness : float
        ``k`` of every run, N/m.
    requested : ndarray, shape=(n,)
        Requested ``e``.
    corrected_center, corrected_offset : ndarray, shape=(n,)
        Realised ``e`` with the corrected dashpot, centred and rim (``α = −π/2``) tether.
    printed_center : ndarray, shape=(n,)
        Realised ``e`` with the dashpot as printed (eq. 5.31), centred tether.
    v_r_sim, omega_sim : ndarray, shape=(n,)
        Post-impact ``v_r`` (m/s) and ``φ̇`` (rad/s) of the rim runs.
    fine : ndarray, shape=(m,)
        A fine grid of ``e`` for the closed-form curves.
    printed_line : ndarray, shape=(m,)
        Restitution the printed dashpot realises on a tension-only tether, closed form.
    factor_only_line : ndarray, shape=(m,)
        The same with only the factor 2 of eq. (5.31) corrected (length-termination ``ζ``).
    ellipse : EllipsePrediction
        The energy-ellipse post-impact state of the worked example over ``fine``, shape=(m,).
    """

    puck: Puck
    stiffness: float
    requested: FloatArray
    corrected_center: FloatArray
    corrected_offset: FloatArray
    printed_center: FloatArray
    v_r_sim: FloatArray
    omega_sim: FloatArray
    fine: FloatArray
    printed_line: FloatArray
    factor_only_line: FloatArray
    ellipse: EllipsePrediction

    _how = "spring–dashpot simulations (DOP853) and closed forms (eqs. 5.30–5.31)"


def restitution_study(
    requested: ArrayLike,
    *,
    puck: Puck | None = None,
    stiffness: float | None = None,
    fine: int = 96,
) -> RestitutionStudy:
    """Realised restitution of the spring–dashpot tether and the worked example's bounce.

    Parameters
    ----------
    requested : array_like, shape=(n,)
        Requested ``e``, each in ``(0, 1]``.
    puck : Puck, optional
        The rim-tethered puck; defaults to the catalogue disk.
    stiffness : float, optional
        ``k``, N/m; defaults to ``Tether().stiffness``.
    fine : int
        Points of the closed-form curves over ``e ∈ [0.05, 1]``.

    Returns
    -------
    RestitutionStudy
    """
    puck = as_puck(puck)
    center = puck.at_center()
    k = Tether().stiffness if stiffness is None else float(stiffness)
    e_req = np.atleast_1d(restitution(requested, "requested", allow_zero=False))
    runs: dict[str, list[float]] = {"center": [], "offset": [], "printed": [], "v_r": [], "w": []}
    for e in e_req:
        ev = float(e)
        tether = Tether(stiffness=k, restitution=ev)
        runs["center"].append(simulate_bounce(center, tether, 0.0, 0.0).first_bounce.restitution)
        rec = simulate_bounce(puck, tether, 0.0, WORKED_OFFSET).first_bounce
        runs["offset"].append(rec.restitution)
        runs["v_r"].append(rec.v_r)
        runs["w"].append(rec.omega)
        printed = Tether(stiffness=k, damping=damping_coefficient_as_printed(ev, k, center.mass))
        runs["printed"].append(simulate_bounce(center, printed, 0.0, 0.0).first_bounce.restitution)
    e_fine = np.linspace(0.05, 1.0, fine)
    return RestitutionStudy(
        puck=puck,
        stiffness=k,
        requested=e_req,
        corrected_center=np.array(runs["center"]),
        corrected_offset=np.array(runs["offset"]),
        printed_center=np.array(runs["printed"]),
        v_r_sim=np.array(runs["v_r"]),
        omega_sim=np.array(runs["w"]),
        fine=e_fine,
        printed_line=np.array(
            [
                restitution_from_damping_ratio(0.5 * damping_ratio_from_restitution(e, "length"))
                for e in e_fine
            ]
        ),
        factor_only_line=np.array(
            [
                restitution_from_damping_ratio(damping_ratio_from_restitution(e, "length"))
                for e in e_fine
            ]
        ),
        ellipse=ellipse_prediction(
            1.0,
            0.0,
            WORKED_OFFSET,
            mass=puck.mass,
            inertia=puck.inertia,
            attachment_radius=puck.attachment_radius,
            restitution_coefficient=e_fine,
        ),
    )
