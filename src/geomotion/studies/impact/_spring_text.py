"""Prose and captions of the spring-tether study, generated from its numbers and claims."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from geomotion.impact import Puck, RestitutionStudy, worked_example
from geomotion.studies.section import Claim

__all__ = ["FIGURE_CAPTIONS", "paragraphs"]


def _convergence_text(n: dict[str, Any], claims: dict[str, Claim]) -> list[str]:
    conv = n["convergence"]
    c_cm = conv["centre of mass (fig. 5.5)"]["asymptotic_constant"]
    rim = [(k, v) for k, v in conv.items() if k.startswith("rim")]
    return [
        "The full model (eqs. 5.1–5.6) is a hybrid system: free flight while the tether is "
        "slack, a tension-only linear spring while it is stretched, with the transitions found "
        "by event detection. Its accuracy relative to the impulse model is governed by "
        "ρ = √(k/m)·L₀/v_θ (eq. 5.9), the ratio of the spring frequency to the rate at which the "
        f"tether turns. The dissertation states (fig. 5.5, 45° tether at the centre of mass): "
        f"'{claims['converged'].dissertation}', and that its experiment has ρ > 850.",
        "We find the bounce-direction error decays exactly like π/ρ — the angle the tether turns "
        f"during the stretch (c = {c_cm:.4f} at the largest ρ): "
        f"{n['convergence_error_deg_at_rho_100']:.2f}° at ρ = 100 and "
        f"{n['convergence_error_deg_at_rho_850']:.3f}° at ρ = 850 ({claims['converged'].verdict}). "
        "'Converged for ρ > 100' therefore means an error below about 2°. For a rim attachment "
        "the error still decays as 1/ρ, but with an offset-dependent constant (c ≈ "
        + " and ".join(f"{v['asymptotic_constant']:.2f} ({k})" for k, v in rim)
        + "): the puck also turns during the contact, which ρ does not measure. On soft "
        "tethers the rim-tethered contact can last more than twice the spring half-period "
        "π√(m_eff/k) — the puck turns so far during the stretch that the tether keeps pulling — "
        "and the direction jumps to another branch, tens of degrees off.",
    ]


def _sample_text(n: dict[str, Any]) -> str:
    t = n["sample_trajectory"]
    gap = abs(t["bounce_direction_deg"] - t["impulse_bounce_direction_deg"])
    return (
        f"The sample trajectory (ρ = {t['rho']:g}, rim attachment at α = 45°: the "
        "maximal-deceleration configuration) stretches the tether by "
        f"{1e3 * t['max_stretch_m']:.2f} mm for {1e3 * t['duration_s']:.1f} ms with a peak "
        f"tension of {t['max_tension_N']:.1f} N; "
        f"the tether turns {t['tether_rotation_deg']:.2f}° meanwhile. The puck leaves at "
        f"{t['bounce_direction_deg']:.2f}° (impulse model "
        f"{t['impulse_bounce_direction_deg']:.2f}°) "
        f"with speed ratio {t['speed_ratio']:.4f} ({t['impulse_speed_ratio']:.4f}) and spin "
        f"{t['omega']:.2f} rad/s ({t['impulse_omega']:.2f}) — this offset converges slowest, so "
        f"ρ = {t['rho']:g} still leaves a {gap:.1f}° error. With v_r⁺ ≈ 0 and that spin the "
        "attachment point swings back out, and a second bounce would follow (cross in panel b)."
    )


def _damping_text(rest: RestitutionStudy, claims: dict[str, Claim], puck: Puck) -> str:
    i = int(np.argmin(np.abs(rest.requested - 0.66)))
    e = float(rest.requested[i])
    we = worked_example(e, puck)
    return (
        "Dissipation (eqs. 5.30–5.31, fig. 5.12). Eq. (5.31) as printed, c = ζ√(km), is half "
        "the standard dashpot of damping ratio ζ = c/(2√(km)); moreover eq. (5.30) assumes the "
        "contact ends when the stretch returns to zero, whereas a tension-only tether goes slack "
        f"earlier, when k·s + c·ṡ = 0. Requesting e = {e:g} with the printed formula realises "
        f"e = {rest.printed_center[i]:.3f} on a centred inline tether; the corrected dashpot, "
        "c = 2ζ(e)√(k m_eff) with the tension-termination ζ(e), realises "
        f"{rest.corrected_center[i]:.6f} (and {rest.corrected_offset[i]:.4f} for the rim "
        "attachment, where the puck turns during the contact) — "
        f"{claims['damping'].verdict}. With it, the simulated post-impact state of the worked "
        f"example matches the energy-ellipse prediction: v_r⁺ = {rest.v_r_sim[i]:.4f} vs "
        f"{we.v_r:.4f} m/s and φ̇⁺ = {rest.omega_sim[i]:.3f} vs {we.omega:.3f} rad/s "
        f"(fig. 5.12 {claims['fig512'].verdict})."
    )


def _bracket_text(n: dict[str, Any], claims: dict[str, Claim]) -> str:
    terr = n["tether_error"]
    ratio = np.asarray(terr["tangential_ratio_estimate_over_sim"])
    rel = np.asarray(terr["relative_error"])
    angles = terr["tether_angle_deg"]
    return (
        "Non-ideal tether (§5.7, fig. 5.14). During a stretch of duration T the tether turns, "
        "so the puck leaves from a point other than the ideal virtual-wall one. The Lie bracket "
        "of the radial and tangential fields times the loop area (2T²/π²) predicts the "
        "tangential part of that error: with the angular-momentum tangential field the ratio "
        f"estimate/simulation is {float(np.min(ratio)):.3f}–{float(np.max(ratio)):.3f} over the "
        "grid, closest to 1 for short impacts; eq. (5.33) as printed (constant-speed field) "
        "gives half of it, and eq. (5.36) has the opposite sign for the convention of eq. (5.35) "
        f"({claims['bracket'].verdict}). The bracket misses the radial curvature term "
        "−(v_θT)²/(2L₀), which grows with the tether angle: the total relative discrepancy rises "
        f"from {100 * float(np.min(rel)):.0f}% at ψ = {angles[0]:g}° to "
        f"{100 * float(np.max(rel)):.0f}% at ψ = {angles[-1]:g}°, while the tangential mismatch "
        "grows with T. This is the dissertation's conclusion (good for small tether angles and "
        f"short impacts, {claims['small_angles'].verdict}), made quantitative."
    )


def paragraphs(
    n: dict[str, Any], claims: dict[str, Claim], rest: RestitutionStudy, puck: Puck
) -> list[str]:
    """The spring-tether section's prose.

    Parameters
    ----------
    n : dict
        The section's numbers.
    claims : dict of str to Claim
        Its claims, keyed ``converged``, ``damping``, ``fig512``, ``bracket``,
        ``small_angles``.
    rest : RestitutionStudy
        The restitution runs.
    puck : Puck
        The rim-tethered puck.

    Returns
    -------
    list of str
    """
    return [
        *_convergence_text(n, claims),
        _sample_text(n),
        _damping_text(rest, claims, puck),
        _bracket_text(n, claims),
    ]


def _trajectory_caption(n: dict[str, Any]) -> str:
    t = n["sample_trajectory"]
    return (
        "A full hybrid bounce (not a dissertation figure): rim-tethered disk on the 45° "
        f"tether at α = 45°, ρ = {t['rho']:g} (k = {t['stiffness']:.0f} N/m, "
        "L₀ = 1 m, |v⁻| = 1 m/s). (a) centre path (red while taut), attachment-point "
        "path (blue), tether at the slack→taut (green) and taut→slack (orange) "
        "instants; (b) zoom with puck outlines during the stretch; (c) tether stretch "
        "and tension against time; (d) centre velocity along/across the contact-time "
        "tether and spin through the contact, with the impulse-model post-impact values "
        "(dashed)."
    )


def _fixed(text: str) -> Callable[[dict[str, Any]], str]:
    return lambda n: text


FIGURE_CAPTIONS: list[tuple[str, Callable[[dict[str, Any]], str]]] = [
    (
        "fig_5_5_convergence",
        _fixed(
            "Dissertation fig. 5.5: (a) post-bounce direction of the full spring-tether model "
            "against ρ = √(k/m)L₀/v_θ on the 45° tether (dashed: impulse model); (b) its "
            "error, log–log, with the π/ρ reference (dotted). Centre-of-mass tether as in "
            "the dissertation, plus two rim attachments (the error constant depends on α). "
            "Vertical lines: ρ = 100 ('converged') and the experiment's ρ > 850."
        ),
    ),
    ("fig_hybrid_trajectory", _trajectory_caption),
    (
        "fig_5_12_restitution",
        _fixed(
            "Eqs. (5.30)–(5.31) and dissertation fig. 5.12: (a) restitution realised by the "
            "spring–dashpot tether against the requested e — the corrected dashpot "
            "realises it exactly on a centred inline tether, the printed one (c = ζ√(km)) "
            "dissipates far too little; (b) post-impact v_r⁺ and φ̇⁺ of the worked example "
            "(inline tether, rim, α = −90°) from the simulation (markers) and the energy "
            "ellipse (lines)."
        ),
    ),
    (
        "fig_5_14_tether_error",
        _fixed(
            "Dissertation fig. 5.14: error of a stretching tether (centred, L₀ = 1 m, "
            "|v⁻| = 1 m/s) relative to the ideal virtual wall. (a) tangential error against "
            "the impact duration for each tether angle ψ: simulation (circles), Lie-bracket "
            "estimate (lines), eq. 5.33 as printed (dotted, half); (b) error components "
            "against ψ at one duration, with the radial curvature term the bracket omits; "
            "(c) total and (d) tangential relative discrepancy (%) over ψ × T."
        ),
    ),
]
"""``(file stem, caption from the numbers)`` of each figure, in order."""
