"""Pieces shared by the chapter-5 studies: the two tether geometries, unit helpers, claim prose."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion.impact import BounceSweep
from geomotion.studies.section import NOT_REPRODUCED, REPRODUCED, Claim

__all__ = [
    "INLINE",
    "TETHER_45",
    "claims_paragraph",
    "deg",
    "mirror",
    "scalar",
    "stated",
    "sweep_summary",
]

TETHER_45 = math.pi / 4
"""The dissertation's 45° tether, ``ψ = π/4``."""

INLINE = 0.0
"""The dissertation's inline ("90°") tether, ``ψ = 0``."""


def deg(x: float) -> float:
    """Radians to degrees, as a plain float.

    Parameters
    ----------
    x : float
        rad.

    Returns
    -------
    float
        deg.
    """
    return float(math.degrees(x))


def scalar(x: Any) -> float:
    """A 0-d array or NumPy scalar as a plain float.

    Parameters
    ----------
    x : array_like, shape=()

    Returns
    -------
    float
    """
    return float(np.asarray(x, dtype=float))


def mirror(angles: tuple[float, ...]) -> list[float]:
    """Offsets in ``[0, π]`` and their mirrors ``−α`` (the sweep of fig. 5.7 is ``[−π, π]``).

    Parameters
    ----------
    angles : tuple of float
        Offsets, rad.

    Returns
    -------
    list of float
        The offsets and their negatives, sorted, without repeats (rad).
    """
    out = sorted({round(a, 12) for a in angles} | {round(-a, 12) for a in angles})
    return [float(a) for a in out]


def sweep_summary(sweep: BounceSweep) -> dict[str, Any]:
    """Extremes of a 1-D offset sweep.

    Parameters
    ----------
    sweep : BounceSweep
        A sweep over the offset angle, shape=(n,).

    Returns
    -------
    dict
        Largest and smallest deflection (deg) and their offsets (deg; deadspins excluded), the
        smallest speed ratio and every offset attaining it, the largest spin share of the
        post-impact energy, and the deadspin offsets (deg).
    """
    alpha = np.asarray(sweep.offset_angle)
    defl = np.asarray(sweep.deflection_deg)
    live = ~np.asarray(sweep.deadspin)
    speed = np.asarray(sweep.speed_ratio)
    min_speed = float(np.min(speed))
    i_max_defl = int(np.argmax(np.where(live, defl, -np.inf)))
    i_min_defl = int(np.argmin(np.where(live, defl, np.inf)))
    return {
        "max_deflection_deg": float(defl[i_max_defl]),
        "max_deflection_alpha_deg": deg(alpha[i_max_defl]),
        "min_deflection_deg": float(defl[i_min_defl]),
        "min_deflection_alpha_deg": deg(alpha[i_min_defl]),
        "min_speed_ratio": min_speed,
        "min_speed_ratio_alpha_deg": [deg(a) for a in alpha[speed <= min_speed + 1e-9]],
        "max_rotational_energy_fraction": float(np.max(sweep.rotational_energy_fraction)),
        "deadspin_alpha_deg": [deg(a) for a in alpha[np.asarray(sweep.deadspin)]],
    }


def stated(claim: Claim, fmt: str = ".4g") -> str:
    """A numeric claim in prose: ``"0.4467 (printed 0.44; reproduced with correction)"``.

    Parameters
    ----------
    claim : Claim
        A claim built with :meth:`Claim.numeric`.
    fmt : str
        Format of our value.

    Returns
    -------
    str
    """
    ours = format(float(claim.ours), fmt) if isinstance(claim.ours, float) else str(claim.ours)
    verdict = "" if claim.verdict == REPRODUCED else f"; {claim.verdict}"
    return f"{ours} (printed {claim.dissertation:g}{verdict})"


def claims_paragraph(claims: Sequence[Claim]) -> str:
    """A closing paragraph that counts the section's verdicts and names the exceptions.

    Parameters
    ----------
    claims : sequence of Claim

    Returns
    -------
    str
    """
    counts = {v: sum(c.verdict == v for c in claims) for v in {c.verdict for c in claims}}
    parts = [f"{n} {v}" for v, n in sorted(counts.items())]
    text = f"Dissertation claims checked in this section: {len(claims)} ({', '.join(parts)})."
    exceptions = [c for c in claims if c.verdict != REPRODUCED]
    for c in exceptions:
        how = "not reproduced" if c.verdict == NOT_REPRODUCED else "reproduced after correction"
        text += f" {c.statement} ({c.source}): {how} — {c.note or c.ours}."
    return text
