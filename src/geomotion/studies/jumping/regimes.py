"""Figs. 6.4–6.7: launch angle and jump type against ``α₁``, ``ρ`` and ``L₃`` (§6.5.1–6.5.3)."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.jumping import Jumper, JumpResult, simulate_jump
from geomotion.plots.jumping import RegimeCurve, regime_figure, sample_jump_figure
from geomotion.studies.jumping._common import (
    LEG,
    alpha_grid,
    claims_paragraph,
    curve,
    decimals,
    rho_grid,
    sweep,
)
from geomotion.studies.section import Claim, FigureItem, Section, Table

__all__ = ["jump_regimes_study"]

_SAMPLE_RHO, _SAMPLE_ALPHA = 5.0, 60.0
"""``ρ`` and ``α₁`` (deg) of the fig. 6.4-like sample vault."""

_CLOSE_DEG = 5.0
"""Largest median |vault − unsupported| (deg) counted as "very close" (§6.5.1)."""

_AIMING_DEG = 1.0
"""Largest |unsupported − aim| (deg) counted as having reached the aiming jump."""

Panels = tuple[list[RegimeCurve], dict[str, Any]]


def _forward_ends(c: RegimeCurve) -> list[float] | None:
    """Launch angles (deg) at the first and last point of a sweep that leaves forwards."""
    launch = np.asarray(c.launch_deg, dtype=float)
    forward = np.nonzero(np.isfinite(launch) & (launch > 0.0) & (launch < 180.0))[0]
    return [float(launch[forward[0]]), float(launch[forward[-1]])] if forward.size else None


def _alpha_configs(rho: float, alphas: FloatArray) -> list[dict[str, Any]]:
    return [{"stiffness_ratio": rho, "front_leg_angle_deg": a} for a in alphas]


def _rho_configs(alpha: float, rhos: FloatArray) -> list[dict[str, Any]]:
    return [{"stiffness_ratio": r, "front_leg_angle_deg": alpha} for r in rhos]


def _length_configs(rho: float, alpha: float, lengths: FloatArray) -> list[dict[str, Any]]:
    return [
        {"stiffness_ratio": rho, "front_leg_angle_deg": alpha, "front_leg_length": L}
        for L in lengths
    ]


def _alpha_panels(stiffness_ratios: Sequence[float], alphas: FloatArray) -> Panels:
    """Fig. 6.5: fixed ``L₃``, coarse ``ρ``, fine ``α₁``."""
    curves, summaries = [], {}
    for rho in stiffness_ratios:
        rows = sweep(_alpha_configs(rho, alphas))
        c, s = curve(rows, alphas, f"ρ = {rho:g}, L₃ = {1e3 * LEG:.0f} mm")
        s["forward_launch_first_last_deg"] = _forward_ends(c)
        curves.append(c)
        summaries[f"rho={rho:g}"] = s
    return curves, summaries


def _rho_panels(front_leg_angles_deg: Sequence[float], rhos: FloatArray) -> Panels:
    """Fig. 6.6: fixed ``L₃``, coarse ``α₁``, fine ``ρ``."""
    curves, summaries = [], {}
    for a in front_leg_angles_deg:
        rows = sweep(_rho_configs(a, rhos))
        c, s = curve(rows, rhos, f"α₁ = {a:g}°, L₃ = {1e3 * LEG:.0f} mm")
        s["distance_m_range"] = [float(rows[0]["distance"]), float(rows[-1]["distance"])]
        s["apex_height_m_range"] = [float(rows[0]["apex_height"]), float(rows[-1]["apex_height"])]
        s["takeoff_speed_range"] = [
            float(rows[0]["takeoff_speed"]),
            float(rows[-1]["takeoff_speed"]),
        ]
        s["forward_launch_first_last_deg"] = _forward_ends(c)
        curves.append(c)
        summaries[f"alpha1={a:g}"] = s
    return curves, summaries


def _length_panels(
    stiffness_ratios: Sequence[float], alpha_deg: float, lengths: FloatArray
) -> Panels:
    """Fig. 6.7: fixed ``α₁``, coarse ``ρ``, fine ``L₃``."""
    curves, summaries = [], {}
    for rho in stiffness_ratios:
        configs = _length_configs(rho, alpha_deg, lengths)
        c, s = curve(sweep(configs), lengths, f"ρ = {rho:g}, α₁ = {alpha_deg:g}°")
        launch = np.asarray(c.launch_deg, dtype=float)
        s["launch_at_shortest_deg"] = decimals(float(launch[0]))
        s["launch_at_longest_deg"] = decimals(float(launch[-1]))
        curves.append(c)
        summaries[f"rho={rho:g}"] = s
    return curves, summaries


def _sample_numbers(sample: JumpResult) -> dict[str, Any]:
    return {
        "stiffness_ratio": _SAMPLE_RHO,
        "front_leg_angle_deg": _SAMPLE_ALPHA,
        "jump_type": sample.jump_type,
        "phases": [p.to_dict() for p in sample.phases],
        "launch_angle_deg": sample.launch_angle_deg,
        "aim_angle_deg": sample.aim_angle_deg,
        "takeoff_speed": sample.takeoff_speed,
        "apex_height": sample.apex_height,
        "distance": sample.distance,
    }


_TABLE_ANGLES = (15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 150.0)
"""``α₁`` of the launch table, deg."""


def _table_configs(stiffness_ratios: Sequence[float]) -> list[dict[str, Any]]:
    return [
        {"stiffness_ratio": rho, "front_leg_angle_deg": a}
        for rho in stiffness_ratios
        for a in _TABLE_ANGLES
    ]


def _launch_table(stiffness_ratios: Sequence[float]) -> Table:
    """The fig. 6.5 sweep at a few ``α₁``, from the simulations of those jumps."""
    rows: list[list[Any]] = []
    configs = _table_configs(stiffness_ratios)
    for config, r in zip(configs, sweep(configs), strict=True):
        ok = r["success"]
        rows.append(
            [
                config["stiffness_ratio"],
                config["front_leg_angle_deg"],
                r["jump_type"],
                decimals(r["launch_angle_deg"], 1) if ok else "—",
                decimals(r["aim_angle_deg"], 1),
                decimals(r["hypothetical_launch_angle_deg"], 1)
                if r["hypothetical_success"]
                else "—",
                decimals(r["takeoff_speed"], 3) if ok else "—",
                decimals(r["distance"], 3) if ok else "—",
            ]
        )
    header = ["ρ", "α₁ (deg)", "type", "launch (deg)", "aim β (deg)", "unsupported (deg)"]
    return Table(
        "Launch angle by front-leg angle and stiffness (L₃ = L₁ + L₂)",
        [*header, "take-off speed (m/s)", "distance (m)"],
        rows,
    )


def _rises(summaries: dict[str, Any], key: str) -> tuple[bool, str]:
    """Whether ``summaries[*][key]`` rises from its first to its last value, and the values."""
    pairs = {k: v[key] for k, v in summaries.items()}
    text = "; ".join(f"{k}: {v[0]:.3g} → {v[1]:.3g}" for k, v in pairs.items() if v is not None)
    return all(v is not None and v[1] > v[0] for v in pairs.values()), text


def _alpha_claims(sum_a: dict[str, Any]) -> list[Claim]:
    """The claims of §6.5.1 (fig. 6.5) checked on the ``α₁`` sweeps."""
    lo, hi = sum_a[min(sum_a, key=_value)], sum_a[max(sum_a, key=_value)]
    lo_k, hi_k = min(sum_a, key=_value), max(sum_a, key=_value)
    rises, rise_text = _rises(sum_a, "forward_launch_first_last_deg")
    close = lo["median_vault_minus_hypothetical_deg"]
    gap_lo, gap_hi = (e["max_abs_hypothetical_minus_aim_deg"] for e in (lo, hi))
    med_hi = hi["median_vault_minus_hypothetical_deg"]
    lifted = {"unsupported", "aiming"}
    splits = [
        "vaulting" in e["types"]
        and bool(lifted & set(e["types"]))
        and not any(w["from"] in lifted and w["to"] == "vaulting" for w in e["switches"])
        for e in sum_a.values()
    ]
    first_switch = "; ".join(
        f"{k}: α₁ ≈ "
        + ", ".join(
            f"{w['x']:.0f}°" for w in e["switches"] if w["from"] == "vaulting" and w["to"] in lifted
        )
        for k, e in sum_a.items()
    )
    src = "§6.5.1, fig. 6.5"
    return [
        Claim.holds(
            "Increasing the front-leg angle increases the launch angle",
            src,
            condition=rises,
            ours=f"launch (deg) from the smallest to the largest α₁: {rise_text}",
            note="forward launches (0°–180°) only",
        ),
        Claim.holds(
            "At low stiffness the hypothetical unsupported jump is very close to the vault",
            src,
            condition=close is not None and abs(close) <= _CLOSE_DEG,
            ours=f"median vault − unsupported {_deg(close)} at {lo_k}",
            note=f"'very close' taken as within {_CLOSE_DEG:g}°",
        ),
        Claim.holds(
            "As the stiffness grows the unsupported jump approaches the aiming jump",
            src,
            condition=gap_hi < min(gap_lo, _AIMING_DEG),
            ours=f"max |unsupported − aim| {gap_lo:.1f}° at {lo_k}, {gap_hi:.2f}° at {hi_k}",
        ),
        Claim.holds(
            "At high stiffness the vault keeps a significantly lower angle than the unsupported "
            "jump",
            src,
            condition=med_hi is not None and med_hi < 0.0,
            ours=f"median vault − unsupported {_deg(med_hi, '+.1f')} at {hi_k} (> 0: the vault "
            f"is steeper; vault launch {_deg_range(hi['vault_launch_range_deg'])})",
        ),
        Claim.holds(
            "Small front-leg angles vault, large ones give unsupported jumps",
            src,
            condition=all(splits),
            ours=f"vaulting gives way to unsupported or aiming jumps at {first_switch}, and never "
            "the reverse",
        ),
    ]


def _deg(x: float | None, fmt: str = ".1f") -> str:
    """An angle in degrees for prose, ``"—"`` when there is none."""
    return "—" if x is None or not math.isfinite(x) else f"{x:{fmt}}°"


def _deg_range(v: list[float] | None) -> str:
    return "—" if v is None else f"{_deg(v[0])}–{_deg(v[1])}"


def _value(key: str) -> float:
    """The number after ``=`` in a summary key (``"rho=0.5"`` → 0.5)."""
    return float(key.split("=")[1])


def _rho_claims(sum_b: dict[str, Any]) -> list[Claim]:
    """The claims of §6.5.2 (fig. 6.6) checked on the ``ρ`` sweeps."""
    src = "§6.5.2, fig. 6.6"
    further, further_text = _rises(sum_b, "distance_m_range")
    higher, higher_text = _rises(sum_b, "apex_height_m_range")
    faster, faster_text = _rises(sum_b, "takeoff_speed_range")
    steeper, steeper_text = _rises(sum_b, "forward_launch_first_last_deg")
    keys = sorted(sum_b, key=_value)
    gaps = [abs(sum_b[k]["median_vault_minus_hypothetical_deg"] or math.nan) for k in keys]
    gap_text = ", ".join(f"{_deg(g)} at {k}" for k, g in zip(keys, gaps, strict=True))
    return [
        Claim.holds(
            "Increasing the stiffness increases the launch angle to some extent",
            src,
            condition=steeper,
            ours=f"launch (deg) from the softest to the stiffest spring: {steeper_text}",
            note="forward launches (0°–180°) only",
        ),
        Claim.holds(
            "Stiffer springs jump further and higher at every front-leg angle",
            src,
            condition=further and higher,
            ours=f"distance (m) {further_text}; apex (m) {higher_text}",
        ),
        Claim.holds(
            "Stiffer springs jump faster",
            src,
            condition=faster,
            ours=f"take-off speed (m/s) {faster_text}",
        ),
        Claim.holds(
            "Small front-leg angles differ more from the unsupported jump than medium ones",
            src,
            condition=len(gaps) > 1 and gaps[0] > gaps[1],
            ours=f"median |vault − unsupported| {gap_text}",
        ),
    ]


def _length_claims(sum_c: dict[str, Any], sample: JumpResult) -> list[Claim]:
    """The claims of §6.5.3 (fig. 6.7) and the stages of fig. 6.4."""
    src = "§6.5.3, fig. 6.7"
    steeper = all(e["launch_at_longest_deg"] > e["launch_at_shortest_deg"] for e in sum_c.values())
    lengths_text = "; ".join(
        f"{k}: {e['launch_at_shortest_deg']}° → {e['launch_at_longest_deg']}°, types "
        f"{', '.join(e['types'])}"
        for k, e in sum_c.items()
    )
    return [
        Claim.holds(
            "A longer front leg increases the launch angle regardless of the jump type",
            src,
            condition=steeper,
            ours=lengths_text,
        ),
        Claim.holds(
            "The front-leg length can change the type of jump",
            "fig. 6.7(b)",
            condition=any(len(e["types"]) > 1 for e in sum_c.values()),
            ours="types along L₃: "
            + "; ".join(f"{k}: {', '.join(e['types'])}" for k, e in sum_c.items()),
        ),
        Claim.holds(
            "A vault pivots about the front foot, then launches off the rear leg alone",
            "§6.3, fig. 6.4",
            condition=sample.phase_sequence == ("vaulting", "unsupported"),
            ours=" → ".join(f"{p.name} {1e3 * p.duration:.1f} ms" for p in sample.phases)
            + " → flight",
        ),
    ]


_METHOD = (
    "We simulate the jumper of §6.3 (point-mass body, two-segment rear leg with a torsional "
    "knee spring pre-loaded to α₂ = 2.2 rad, a freely pivoting front leg, L₁ = L₂ = L₃/2 = "
    "82.5 mm) from release through vaulting, unsupported and flight phases with event-detected "
    "transitions, and, as §6.5 does, fix one parameter, sample a second coarsely (one panel "
    "each) and a third finely (the x axis). Every panel shows the launch angle with the front "
    "leg (marker = jump type), the hypothetical unsupported jump from the same start with the "
    "front leg removed (dashed) and the aim direction β, the spring's initial line of action "
    "(dotted). Starts that fall over before take-off are marked on the lower edge; launch "
    "angles are in [−90°, 270°) (above 90°: backwards)."
)


def _figures(
    panels: tuple[list[RegimeCurve], list[RegimeCurve], list[RegimeCurve]],
    sample: JumpResult,
    alpha_deg: float,
) -> list[FigureItem]:
    curves_a, curves_b, curves_c = panels
    return [
        FigureItem(
            "fig_6_4_sample_vault",
            sample_jump_figure(sample),
            f"A sample vault (ρ = {_SAMPLE_RHO:g}, α₁ = {_SAMPLE_ALPHA:g}°, L₃ = L₁ + L₂): "
            "(a) legs at five instants from release to take-off (light to dark) with the body "
            "path coloured by phase; (b) the whole path; (c) ground reactions on both feet "
            "with the phases shaded.",
        ),
        FigureItem(
            "fig_6_5_launch_vs_front_leg_angle",
            regime_figure(
                curves_a,
                xlabel="front-leg angle α₁ (deg)",
                suptitle="Launch angle and type against front-leg angle (fig. 6.5)",
            ),
            "Launch angle and jump type against the front-leg angle α₁ at low, medium and high "
            "stiffness, with the hypothetical unsupported jump (dashed) and the aim direction "
            "(dotted).",
        ),
        FigureItem(
            "fig_6_6_launch_vs_stiffness",
            regime_figure(
                curves_b,
                xlabel="stiffness ratio ρ",
                log_x=True,
                suptitle="Launch angle and type against stiffness (fig. 6.6)",
            ),
            "Launch angle and jump type against the stiffness ρ at small, medium and large "
            "front-leg angle.",
        ),
        FigureItem(
            "fig_6_7_launch_vs_front_leg_length",
            regime_figure(
                curves_c,
                xlabel="front-leg length L₃ (m)",
                suptitle="Launch angle and type against front-leg length at "
                f"α₁ = {alpha_deg:g}° (fig. 6.7)",
            ),
            f"Launch angle and jump type against the front-leg length L₃ at α₁ = {alpha_deg:g}° "
            "for low, medium and high stiffness.",
        ),
    ]


def jump_regimes_study(
    quick: bool = False,
    stiffness_ratios: Sequence[float] = (0.5, 5.0, 100.0),
    front_leg_angles_deg: Sequence[float] = (30.0, 60.0, 100.0),
    length_study_angle_deg: float = 30.0,
) -> Section:
    """Figs. 6.4–6.7: launch angle and jump type against ``α₁``, ``ρ`` and ``L₃``.

    Parameters
    ----------
    quick : bool
        Coarse fine-axes (about 12–18 points instead of 35–69).
    stiffness_ratios : sequence of float
        The coarse ``ρ`` values (low, medium, high) of figs. 6.5 and 6.7.
    front_leg_angles_deg : sequence of float
        The coarse ``α₁`` values (small, medium, large) of fig. 6.6, deg.
    length_study_angle_deg : float
        The fixed ``α₁`` of fig. 6.7 (30° in the dissertation), deg.

    Returns
    -------
    Section
        Four figures, a table of direct simulations, the sweep summaries in ``numbers`` and the
        claims of §6.5.1–6.5.3 and fig. 6.4 in ``claims`` (the prose is built from them).
    """
    t0 = time.perf_counter()
    alphas, rhos = alpha_grid(quick), rho_grid(13 if quick else 41)
    lengths = np.linspace(0.05, 0.40, 12 if quick else 36)
    sweep(  # every panel's jumps at once (one pool); the panels read them back
        [c for r in stiffness_ratios for c in _alpha_configs(r, alphas)]
        + [c for a in front_leg_angles_deg for c in _rho_configs(a, rhos)]
        + [c for r in stiffness_ratios for c in _length_configs(r, length_study_angle_deg, lengths)]
        + _table_configs(stiffness_ratios)
    )
    curves_a, sum_a = _alpha_panels(stiffness_ratios, alphas)
    curves_b, sum_b = _rho_panels(front_leg_angles_deg, rhos)
    curves_c, sum_c = _length_panels(stiffness_ratios, length_study_angle_deg, lengths)
    sample = simulate_jump(
        Jumper.from_stiffness_ratio(_SAMPLE_RHO, front_leg_angle=math.radians(_SAMPLE_ALPHA))
    )
    claims_a, claims_b = _alpha_claims(sum_a), _rho_claims(sum_b)
    claims_c = _length_claims(sum_c, sample)
    numbers: dict[str, Any] = {
        "fig_6_5_alpha_sweep": sum_a,
        "fig_6_6_rho_sweep": sum_b,
        "fig_6_7_length_sweep": sum_c,
        "sample_vault": _sample_numbers(sample),
    }
    paragraphs = [
        _METHOD,
        claims_paragraph("Fig. 6.5 (α₁ sweep).", claims_a),
        claims_paragraph("Fig. 6.6 (ρ sweep).", claims_b),
        claims_paragraph(
            f"Fig. 6.7 (L₃ sweep at α₁ = {length_study_angle_deg:g}°, L₃ from {lengths[0]:g} "
            f"to {lengths[-1]:g} m) and the fig. 6.4-like sample (ρ = {_SAMPLE_RHO:g}, α₁ = "
            f"{_SAMPLE_ALPHA:g}°: launch {sample.launch_angle_deg:.1f}° against an aim of "
            f"{sample.aim_angle_deg:.1f}°, take-off speed {sample.takeoff_speed:.2f} m/s, apex "
            f"{sample.apex_height:.3f} m, distance {sample.distance:.3f} m).",
            claims_c,
        ),
    ]
    figures = _figures((curves_a, curves_b, curves_c), sample, length_study_angle_deg)
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Jump regimes: launch angle against front-leg angle, stiffness and leg length",
        paragraphs=paragraphs,
        tables=[_launch_table(stiffness_ratios)],
        figures=figures,
        numbers=numbers,
        claims=[*claims_a, *claims_b, *claims_c],
    )
