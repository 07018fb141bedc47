"""§6.1 / §6.7: whether a vault launches flatter than the aim direction, at any stiffness."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.jumping.results import IntArray
from geomotion.plots.jumping import FlatnessCurve, flatness_figure
from geomotion.studies.jumping._cache import vault_starts
from geomotion.studies.jumping._common import (
    claims_paragraph,
    decimals,
    jump_type,
    launch,
    rho_grid,
    span,
    sweep,
)
from geomotion.studies.section import Claim, FigureItem, Section, Table

__all__ = ["flatness_claim_study"]

_AIMING_DEG = 1.0
"""A launch within this of the aim (deg) counts as aiming."""


def _starting_vaults(configs: list[dict[str, Any]]) -> tuple[IntArray, list[dict[str, Any]]]:
    """The configurations that start with a vault, and where they are in ``configs``.

    Only vaults are compared, and a jump is a vault only if it starts as one: the other starts
    are left out before any simulation (what they would give is never used).
    """
    index = np.flatnonzero(vault_starts(configs))
    return index, [configs[i] for i in index]


def _curve_configs(rho: float, alphas: FloatArray) -> tuple[IntArray, list[dict[str, Any]]]:
    return _starting_vaults([{"stiffness_ratio": rho, "front_leg_angle_deg": a} for a in alphas])


def _vault_curve(rho: float, alphas: FloatArray) -> tuple[FlatnessCurve, dict[str, Any]]:
    """Launch − aim and vault − unsupported over ``α₁`` at one ``ρ``, and their summary."""
    index, configs = _curve_configs(rho, alphas)
    rows, alphas = sweep(configs), alphas[index]
    launch_deg = np.array([launch(r) for r in rows])
    is_vault = np.array([jump_type(r) == "vaulting" for r in rows])
    vault = is_vault & (launch_deg > 0.0) & (launch_deg < 180.0)
    aim = np.array([float(r["aim_angle_deg"]) for r in rows])
    hyp = np.array([launch(r, "hypothetical_") for r in rows])
    a_v, d_aim, d_hyp = alphas[vault], (launch_deg - aim)[vault], (launch_deg - hyp)[vault]
    flat, below90 = d_aim < 0.0, a_v < 90.0
    i_min = int(np.nanargmin(d_aim)) if d_aim.size else -1
    finite_hyp = d_hyp[np.isfinite(d_hyp)]
    entry: dict[str, Any] = {
        "vault_alpha1_range_deg": [float(a_v.min()), float(a_v.max())] if a_v.size else None,
        "vault_count": int(a_v.size),
        "downward_vault_count": int(np.sum(is_vault & ~vault)),
        "flatter_count": int(np.sum(flat)),
        "flatter_fraction": float(np.mean(flat)) if a_v.size else None,
        "flatter_alpha1_range_deg": (
            [float(a_v[flat].min()), float(a_v[flat].max())] if np.any(flat) else None
        ),
        "min_launch_minus_aim_deg": float(d_aim[i_min]) if d_aim.size else None,
        "min_at_alpha1_deg": float(a_v[i_min]) if d_aim.size else None,
        "max_launch_minus_aim_deg": float(np.nanmax(d_aim)) if d_aim.size else None,
        "flatter_fraction_below_90": float(np.mean(flat[below90])) if np.any(below90) else None,
        "median_vault_minus_hypothetical_deg": (
            float(np.nanmedian(d_hyp)) if finite_hyp.size else None
        ),
        "vault_flatter_than_hypothetical_fraction": (
            float(np.mean(finite_hyp < 0.0)) if finite_hyp.size else None
        ),
    }
    return FlatnessCurve(float(rho), a_v, d_aim, d_hyp), entry


def _table_row(rho: float, entry: dict[str, Any]) -> list[Any]:
    return [
        rho,
        entry["vault_count"],
        span(entry["vault_alpha1_range_deg"]),
        entry["flatter_count"],
        span(entry["flatter_alpha1_range_deg"]),
        decimals(entry["min_launch_minus_aim_deg"] or math.nan, 2),
        decimals(entry["min_at_alpha1_deg"] or math.nan, 1),
        decimals(entry["max_launch_minus_aim_deg"] or math.nan, 2),
        decimals(entry["median_vault_minus_hypothetical_deg"] or math.nan, 2),
    ]


def _map_axes(quick: bool) -> tuple[FloatArray, FloatArray]:
    return np.arange(5.0, 175.1, 10.0 if quick else 2.5), rho_grid(7 if quick else 25)


def _map_configs(m_alpha: FloatArray, m_rho: FloatArray) -> tuple[IntArray, list[dict[str, Any]]]:
    return _starting_vaults(
        [
            {"stiffness_ratio": float(r), "front_leg_angle_deg": float(a), "hypothetical": False}
            for r in m_rho
            for a in m_alpha
        ]
    )


def _launch_map(quick: bool) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Vault launch − aim over ``(α₁, ρ)``, deg (NaN where the jump is not an upward vault)."""
    m_alpha, m_rho = _map_axes(quick)
    index, configs = _map_configs(m_alpha, m_rho)
    z = np.full((m_rho.size, m_alpha.size), np.nan)
    for k, row in zip(index.tolist(), sweep(configs), strict=True):
        if jump_type(row) == "vaulting" and 0.0 < launch(row) < 180.0:
            z[k // m_alpha.size, k % m_alpha.size] = launch(row) - float(row["aim_angle_deg"])
    return m_alpha, m_rho, z


def _sample_configs(
    stiffness_ratios: Sequence[float], sample_angles_deg: Sequence[float]
) -> list[dict[str, Any]]:
    return [
        {"stiffness_ratio": rho, "front_leg_angle_deg": a}
        for rho in stiffness_ratios
        for a in sample_angles_deg
    ]


def _samples(
    stiffness_ratios: Sequence[float], sample_angles_deg: Sequence[float]
) -> tuple[list[dict[str, Any]], list[list[Any]]]:
    """The jumps at a few ``(ρ, α₁)`` with their hypothetical twins: records and table rows."""
    samples: list[dict[str, Any]] = []
    rows: list[list[Any]] = []
    configs = _sample_configs(stiffness_ratios, sample_angles_deg)
    for config, r in zip(configs, sweep(configs), strict=True):
        rho, a = config["stiffness_ratio"], config["front_leg_angle_deg"]
        ok, hyp_ok = r["success"], r["hypothetical_success"]
        d = r["launch_angle_deg"] - r["aim_angle_deg"] if ok else math.nan
        samples.append(
            {
                "stiffness_ratio": float(rho),
                "front_leg_angle_deg": float(a),
                "jump_type": r["jump_type"],
                "launch_angle_deg": r["launch_angle_deg"] if ok else None,
                "aim_angle_deg": r["aim_angle_deg"],
                "hypothetical_launch_angle_deg": r["hypothetical_launch_angle_deg"]
                if hyp_ok
                else None,
                "launch_minus_aim_deg": d if math.isfinite(d) else None,
            }
        )
        rows.append(
            [
                rho,
                a,
                r["jump_type"],
                decimals(r["launch_angle_deg"], 2) if ok else "—",
                decimals(r["aim_angle_deg"], 2),
                decimals(d, 2) if math.isfinite(d) else "—",
                decimals(r["hypothetical_launch_angle_deg"], 2) if hyp_ok else "—",
            ]
        )
    return samples, rows


def _map_numbers(m_alpha: FloatArray, z: FloatArray) -> dict[str, Any]:
    flat = np.isfinite(z) & (z < 0)
    alpha = np.broadcast_to(m_alpha, z.shape)
    return {
        "map_flatter_fraction": float(np.mean(z[np.isfinite(z)] < 0.0))
        if np.any(np.isfinite(z))
        else None,
        "map_flatter_alpha1_range_deg": (
            [float(np.min(alpha[flat])), float(np.max(alpha[flat]))] if np.any(flat) else None
        ),
    }


def _alpha_text(v: list[float] | None) -> str:
    if v is None:
        return "none"
    return f"α₁ = {v[0]:g}°" if v[0] == v[1] else f"α₁ = {v[0]:g}°–{v[1]:g}°"


def _claims(per_rho: dict[str, Any], overall_flat: float) -> list[Claim]:
    """The flatness claim of §6.1 / §6.7 in three parts, decided by the vault curves."""
    hi_k, lo_k = list(per_rho)[-1], list(per_rho)[0]
    hi, lo = per_rho[hi_k], per_rho[lo_k]
    src = "§6.1, §6.7"
    return [
        Claim.holds(
            "The vaulting leg lets the jumper launch flatter than its aimed direction",
            src,
            condition=overall_flat >= 0.5,
            ours=f"{100 * overall_flat:.1f}% of the upward vaults leave flatter than the aim β; "
            f"at ρ = {lo_k} flatter at {lo['flatter_count']} of {lo['vault_count']} angles "
            f"({_alpha_text(lo['flatter_alpha1_range_deg'])}, by up to "
            f"{-min(lo['min_launch_minus_aim_deg'], 0.0):.1f}° at "
            f"α₁ = {lo['min_at_alpha1_deg']:g}°)",
            note="a majority of vaults taken as the test",
        ),
        Claim.holds(
            "The flatter launch persists as the spring stiffness is increased",
            src,
            condition=hi["flatter_fraction"] is not None and hi["flatter_fraction"] >= 0.5,
            ours=f"at ρ = {hi_k} flatter at {hi['flatter_count']} of {hi['vault_count']} angles "
            f"({_alpha_text(hi['flatter_alpha1_range_deg'])}, at most "
            f"{-min(hi['min_launch_minus_aim_deg'], 0.0):.2f}° flatter) and up to "
            f"{hi['max_launch_minus_aim_deg']:.1f}° steeper",
        ),
        Claim.holds(
            "The vault's launch direction is a geometric effect, not the slow release's",
            src,
            condition=hi["max_launch_minus_aim_deg"] is not None
            and abs(hi["max_launch_minus_aim_deg"]) > _AIMING_DEG,
            ours=f"at ρ = {hi_k} vaults still leave up to {hi['max_launch_minus_aim_deg']:.1f}° "
            f"from the aim (median vault − unsupported "
            f"{hi['median_vault_minus_hypothetical_deg']:.1f}°): they do not converge on it",
            note=f"converged taken as within {_AIMING_DEG:g}° of the aim",
        ),
    ]


_WHY = (
    "During the vault the body moves on a circle about the front foot, so its velocity is "
    "perpendicular to the front leg, not along the spring's line of action; for small α₁ the "
    "front leg is nearly along the line of action and that perpendicular is steep. The "
    "dissertation's own model parameters (mass, spring constant) and launch-angle convention are "
    "not printed, so a different definition of the aim direction could change this comparison."
)


def _figure_item(curves: list[FlatnessCurve], quick: bool) -> tuple[FigureItem, dict[str, Any]]:
    m_alpha, m_rho, z = _launch_map(quick)
    fig = flatness_figure(curves, map_alpha_deg=m_alpha, map_rho=m_rho, map_launch_minus_aim_deg=z)
    item = FigureItem(
        "fig_6_flatness_claim",
        fig,
        "Vault launch angle minus the aim direction (a) and minus the hypothetical "
        "unsupported jump (b) against α₁, one line per stiffness ρ; (c) launch − aim over "
        "(α₁, ρ) for vaults (blue: flatter than the aim, zero contour in black).",
    )
    return item, _map_numbers(m_alpha, z)


def flatness_claim_study(
    quick: bool = False,
    stiffness_ratios: Sequence[float] = (0.3, 1.0, 3.0, 10.0, 100.0, 1000.0),
    sample_angles_deg: Sequence[float] = (30.0, 60.0, 85.0, 95.0),
) -> Section:
    """Test the claim that vaulting launches flatter than the aim direction, at any ``ρ``.

    §6.1 and §6.7 state that the vaulting leg lets the jumper leave along trajectories flatter
    than its initial aimed direction, an effect that persists as the spring stiffness grows.
    Here the vault's launch angle is compared with the aim angle ``β`` and with the
    hypothetical unsupported jump from the same start, over ``α₁`` at several ``ρ``.

    Parameters
    ----------
    quick : bool
        5° steps in ``α₁`` and a 10° × 7 map (default: 1° steps and a 2.5° × 25 map).
    stiffness_ratios : sequence of float
        ``ρ`` of the curves (increasing).
    sample_angles_deg : sequence of float
        ``α₁`` of the sample table, deg.

    Returns
    -------
    Section
        Two tables, the three-panel figure, the per-``ρ`` numbers and the claim in three parts.
    """
    t0 = time.perf_counter()
    alphas = np.arange(5.0, 175.1, 5.0 if quick else 1.0)
    # every curve's and the map's jumps at once (one pool); they are read back below
    sweep([c for r in stiffness_ratios for c in _curve_configs(r, alphas)[1]]
          + _map_configs(*_map_axes(quick))[1]
          + _sample_configs(stiffness_ratios, sample_angles_deg))  # fmt: skip
    curves: list[FlatnessCurve] = []
    per_rho: dict[str, Any] = {}
    table_rows: list[list[Any]] = []
    all_diff: list[float] = []
    for rho in stiffness_ratios:
        c, entry = _vault_curve(rho, alphas)
        curves.append(c)
        all_diff += [float(x) for x in np.asarray(c.launch_minus_aim_deg) if math.isfinite(x)]
        per_rho[f"{rho:g}"] = entry
        table_rows.append(_table_row(rho, entry))
    figure, map_numbers = _figure_item(curves, quick)
    samples, s_rows = _samples(stiffness_ratios, sample_angles_deg)
    overall_flat = float(np.mean(np.array(all_diff) < 0.0)) if all_diff else math.nan
    claims = _claims(per_rho, overall_flat)
    supported = claims[0].verdict != "not reproduced" and claims[1].verdict != "not reproduced"
    verdict = "supported" if supported else "not supported in general (holds only in a narrow band)"
    numbers: dict[str, Any] = {
        "per_rho": per_rho,
        "samples": samples,
        "overall_flatter_fraction": overall_flat,
        **map_numbers,
        "claim_supported": supported,
        "verdict": verdict,
    }
    n_down = sum(int(e["downward_vault_count"]) for e in per_rho.values())
    down_rhos = [k for k, e in per_rho.items() if e["downward_vault_count"]]
    paragraphs = [
        "Claim (§6.1, §6.7): the vaulting leg lets the jumper launch along trajectories flatter "
        "than its initial aimed direction, and the effect persists as the spring stiffness "
        "grows. We compare, for every vault, the launch angle with the aim angle β (the spring's "
        "initial line of action) and with the hypothetical unsupported jump from the same start, "
        f"over α₁ from {alphas[0]:g}° to {alphas[-1]:g}° at ρ = "
        + ", ".join(f"{r:g}" for r in stiffness_ratios)
        + ". Only vaults that take off upwards (launch between 0° and 180°) are compared: "
        f"{n_down} very soft vaults (at ρ = {', '.join(down_rhos) or '—'}) that tip over the "
        "front foot and leave downwards are left out, since a downward launch is not a flat jump.",
        claims_paragraph(f"Verdict: {verdict}.", claims[:2]),
        claims_paragraph(_WHY, claims[2:]),
    ]
    numbers["runtime_s"] = time.perf_counter() - t0
    header = ["ρ", "vaults", "vault α₁ (deg)", "flatter than aim", "flatter α₁ (deg)"]
    return Section(
        title="Do vaults launch flatter than the aim? (§6.1, §6.7)",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Vault launch − aim over α₁, by stiffness",
                [
                    *header,
                    "min launch − aim (deg)",
                    "at α₁ (deg)",
                    "max launch − aim (deg)",
                    "median vault − unsupported (deg)",
                ],
                table_rows,
            ),
            Table(
                "Sample jumps (direct simulations)",
                [
                    "ρ",
                    "α₁ (deg)",
                    "type",
                    "launch (deg)",
                    "aim β (deg)",
                    "launch − aim (deg)",
                    "unsupported (deg)",
                ],
                s_rows,
            ),
        ],
        figures=[figure],
        numbers=numbers,
        claims=claims,
    )
