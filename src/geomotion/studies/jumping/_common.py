"""Helpers shared by the chapter-6 studies: sweeps, launch angles, curve summaries and prose."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.plots.jumping import RegimeCurve
from geomotion.studies.jumping._cache import shared_sweep
from geomotion.studies.section import Claim

__all__: list[str] = []

LEG = 2 * 0.0825
"""Default ``L₁ + L₂ = L₃``, m."""

ERRATUM_6_2 = "Eq. (6.2), initial front reaction"
"""Name of the eq. (6.2) erratum in :data:`geomotion.studies.notes.ERRATA`."""


def alpha_grid(quick: bool) -> FloatArray:
    """``α₁`` from 5° to 175°, deg: 10° steps (quick) or 2.5°."""
    return np.arange(5.0, 175.1, 10.0 if quick else 2.5)


def rho_grid(count: int) -> FloatArray:
    """``count`` log-spaced ``ρ`` in ``[0.1, 1000]``."""
    return np.logspace(-1.0, 3.0, count)


def sweep(configs: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """:func:`jump_sweep_point` rows of ``configs``, each jump simulated once per process.

    See :mod:`geomotion.studies.jumping._cache`: jumps already simulated (by this study or
    another) are reused, the others run on the local cores.
    """
    return shared_sweep(configs)


def launch(row: dict[str, Any], prefix: str = "") -> float:
    """Launch angle (deg) in ``[−90°, 270°)``, NaN where the jump did not take off.

    Backward, downward launches (below ``−90°``) are unwrapped by ``+360°`` so that a launch
    angle sweeping past straight backwards (180°) stays continuous.
    """
    if not row.get(f"{prefix}success", False):
        return math.nan
    a = float(row[f"{prefix}launch_angle_deg"])
    return a + 360.0 if a < -90.0 else a


def jump_type(row: dict[str, Any]) -> str:
    """The row's jump type, a failed simulation counted as a fall."""
    t = str(row.get("jump_type", "error"))
    return t if t != "error" else "fall"


def decimals(x: float, nd: int = 2) -> float | None:
    """``x`` decimals to ``nd`` decimals for a table, ``None`` if not finite."""
    return None if not math.isfinite(x) else round(float(x), nd)


def span(v: list[float] | None) -> str:
    """``"a–b"`` for a range, ``"—"`` for none."""
    return "—" if v is None else f"{v[0]:g}–{v[1]:g}"


def curve(
    rows: Sequence[dict[str, Any]], x: FloatArray, title: str
) -> tuple[RegimeCurve, dict[str, Any]]:
    """One panel of the regime figures and the summary numbers of its sweep."""
    launch_deg = np.array([launch(r) for r in rows])
    hyp = np.array([launch(r, "hypothetical_") for r in rows])
    aim = np.array([float(r["aim_angle_deg"]) for r in rows])
    types = [jump_type(r) for r in rows]
    xs = np.asarray(x, dtype=float)
    vault = np.array([t == "vaulting" for t in types])
    switches = [
        {"x": float(0.5 * (xs[i] + xs[i + 1])), "from": types[i], "to": types[i + 1]}
        for i in range(len(types) - 1)
        if types[i] != types[i + 1]
    ]
    summary: dict[str, Any] = {
        "types": sorted(set(types)),
        "switches": switches,
        "vault_launch_range_deg": (
            [float(np.nanmin(launch_deg[vault])), float(np.nanmax(launch_deg[vault]))]
            if np.any(vault)
            else None
        ),
        "max_abs_hypothetical_minus_aim_deg": float(np.nanmax(np.abs(hyp - aim))),
        "median_vault_minus_hypothetical_deg": (
            float(np.nanmedian((launch_deg - hyp)[vault])) if np.any(vault) else None
        ),
    }
    return RegimeCurve(title, xs, launch_deg, types, hyp, aim), summary


def claim_sentence(claim: Claim) -> str:
    """A claim record as one sentence of prose: statement, source, both findings, verdict."""
    ours = f"{claim.ours:.6g}" if isinstance(claim.ours, float) else claim.ours
    ref = f"{claim.dissertation:g}" if isinstance(claim.dissertation, float) else claim.dissertation
    said = "" if ref == "holds" else f"dissertation: {ref}; "
    note = f" ({claim.note})" if claim.note else ""
    return f"{claim.statement} ({claim.source}) — {said}here: {ours}: {claim.verdict}{note}."


def claims_paragraph(lead: str, claims: Sequence[Claim]) -> str:
    """``lead`` followed by one :func:`claim_sentence` per claim."""
    return " ".join([lead, *(claim_sentence(c) for c in claims)])
