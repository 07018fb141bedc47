"""Figs. 5.7 a–f, §5.6.1–5.6.2 and §5.9: the impulse-model bounce against the offset angle."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from geomotion.impact import (
    BounceSweep,
    Puck,
    bounce,
    bounce_sweep,
    deadspin_offsets,
    maximal_deceleration,
    maximal_deceleration_locus,
)
from geomotion.plots.impact import (
    LocusPanel,
    OffsetMark,
    SweepPanel,
    bounce_hodograph_figure,
    offset_locus_figure,
    offset_sweep_figure,
)
from geomotion.studies.impact._common import (
    INLINE,
    TETHER_45,
    claims_paragraph,
    deg,
    mirror,
    stated,
    sweep_summary,
)
from geomotion.studies.impact._impulse_tables import (
    critical_point_table,
    extrema_table,
    worked_example_tables,
)
from geomotion.studies.section import Claim, FigureItem, Section

__all__ = ["impulse_bounce_study"]

_PUCK_MARKS = "deadspin (sin²α = I/(mR²))"


def _marks_45(decel: tuple[float, ...], merged: bool) -> list[OffsetMark]:
    out = [
        OffsetMark(a, "max deflection (line of action through centre)", "C2", "--")
        for a in (-math.pi, 0.0, math.pi)
    ]
    if merged:
        return out + [
            OffsetMark(a, "min deflection = max deceleration", "C3", ":")
            for a in (-math.pi / 2, math.pi / 2)
        ]
    out += [
        OffsetMark(a, "min deflection (largest moment arm)", "C1", "--")
        for a in (-math.pi / 2, math.pi / 2)
    ]
    return out + [OffsetMark(a, "max deceleration (eq. 5.10)", "C3", ":") for a in mirror(decel)]


def _marks_inline(dead: tuple[float, ...]) -> list[OffsetMark]:
    out = [
        OffsetMark(a, "reflection (line of action through centre)", "C2", "--")
        for a in (-math.pi, 0.0, math.pi)
    ]
    return out + [OffsetMark(a, _PUCK_MARKS, "C3", ":") for a in mirror(dead)]


def _offset_figures(
    sweeps: dict[tuple[str, str], BounceSweep], kappa_disk: float, closed: dict[str, Any]
) -> tuple[Figure, Figure]:
    """Figs. 5.7 a–b (45° tether) and d–e (inline tether)."""
    fig_45 = offset_sweep_figure(
        [
            SweepPanel(
                f"45° tether, solid disk (I/(mR²) = {kappa_disk:g})",
                sweeps[("45", "disk")],
                _marks_45(closed["decel_disk"], merged=False),
            ),
            SweepPanel(
                "45° tether, thin ring (I/(mR²) = 1)",
                sweeps[("45", "ring")],
                _marks_45(closed["decel_ring"], merged=True),
            ),
        ],
        letters="ab",
    )
    fig_inline = offset_sweep_figure(
        [
            SweepPanel(
                f"inline tether, solid disk (I/(mR²) = {kappa_disk:g})",
                sweeps[("inline", "disk")],
                _marks_inline(closed["dead_disk"]),
            ),
            SweepPanel(
                "inline tether, thin ring (I/(mR²) = 1)",
                sweeps[("inline", "ring")],
                _marks_inline(closed["dead_ring"]),
            ),
        ],
        letters="de",
    )
    return fig_45, fig_inline


def _loci(disk: Puck, quick: bool) -> tuple[Figure, dict[str, Any]]:
    """Figs. 5.7 c, f and the check of the locus against the sampled minimum speed."""
    kappa = np.linspace(0.02, 2.0, 60 if quick else 300)
    alpha_half = np.linspace(0.0, math.pi, 91 if quick else 361)
    grid = {"offset_angle": alpha_half[:, None], "inertia_ratio": kappa[None, :]}
    speed_45 = bounce_sweep(disk, tether_angle=TETHER_45, **grid).speed_ratio
    speed_inline = bounce_sweep(disk, tether_angle=INLINE, **grid).speed_ratio
    locus = maximal_deceleration_locus(kappa, attachment_ratio=disk.attachment_ratio)
    dead_locus = deadspin_offsets(kappa, attachment_ratio=disk.attachment_ratio)
    best_45 = np.degrees(alpha_half[np.argmin(speed_45, axis=0)])
    pucks = [(disk.inertia_ratio, "disk"), (1.0, "ring")]
    fig = offset_locus_figure(
        [
            LocusPanel(
                "45° tether: maximal deceleration (fig. 5.7c)",
                kappa,
                alpha_half,
                speed_45,
                locus,
                "max deceleration, sin²α = I/(mR²)",
                "I/(mR²) ≥ 1: at α = 90° (largest moment arm)",
                pucks,
            ),
            LocusPanel(
                "inline tether: deadspin points (fig. 5.7f)",
                kappa,
                alpha_half,
                speed_inline,
                dead_locus,
                "deadspin, sin²α = I/(mR²) (speed 0)",
                "I/(mR²) > 1: max deceleration at 90°, not a deadspin",
                pucks,
            ),
        ],
        letters="cf",
    )
    exists = np.asarray(dead_locus.exists)
    merge = float(kappa[exists][-1]) if np.any(exists) else float("nan")
    first_gone = float(kappa[~exists][0]) if np.any(~exists) else float("nan")
    return fig, {
        "locus_grid_check_max_error_deg": float(np.max(np.abs(best_45 - np.degrees(locus.lower)))),
        "locus_grid_step_deg": float(np.degrees(alpha_half[1] - alpha_half[0])),
        "deadspin_last_inertia_ratio": merge,
        "deadspin_first_missing_inertia_ratio": first_gone,
    }


def _hodograph(disk: Puck, ring: Puck, quick: bool) -> Figure:
    """The post-bounce velocities the attachment point can reach (not a dissertation figure)."""
    alpha_q = np.linspace(0.0, math.pi / 2, 91 if quick else 361)
    return bounce_hodograph_figure(
        [
            (
                f"ψ = {p:g}°",
                bounce_sweep(disk, offset_angle=alpha_q, tether_angle=math.radians(p)),
                bounce_sweep(ring, offset_angle=alpha_q, tether_angle=math.radians(p)),
            )
            for p in (0.0, 15.0, 30.0, 45.0, 60.0, 75.0)
        ],
        title="reachable post-bounce velocities, rim-tethered disk (ψ: tether angle)",
    )


def _closed_forms(disk: Puck, ring: Puck) -> dict[str, Any]:
    """Closed-form critical offsets (rad) of eq. (5.10) for the 45° and the inline tether."""
    spin_disk = deadspin_offsets([disk.inertia_ratio], attachment_ratio=disk.attachment_ratio)
    spin_ring = deadspin_offsets([ring.inertia_ratio], attachment_ratio=ring.attachment_ratio)
    return {
        "decel_disk": maximal_deceleration(disk, TETHER_45).offset_angles,
        "decel_ring": maximal_deceleration(ring, TETHER_45).offset_angles,
        "dead_disk": (float(spin_disk.lower[0]), float(spin_disk.upper[0])),
        "dead_ring": (float(spin_ring.lower[0]),),
    }


def _numbers(
    disk: Puck, sweeps: dict[tuple[str, str], BounceSweep], closed: dict[str, Any]
) -> dict[str, Any]:
    """The section's key numbers (sweep extremes, closed forms, three reference bounces)."""
    reflect = bounce(disk, INLINE, 0.0)
    center = bounce(disk.at_center(), TETHER_45, 0.0)
    center_rim = bounce(disk, TETHER_45, 0.0)
    dead = bounce(disk, INLINE, closed["dead_disk"][0])
    return {
        "puck": disk.to_dict(),
        "alpha_samples": int(np.size(sweeps[("45", "disk")].offset_angle)),
        "tether_45": {n: sweep_summary(sweeps[("45", n)]) for n in ("disk", "ring")},
        "inline": {n: sweep_summary(sweeps[("inline", n)]) for n in ("disk", "ring")},
        "closed_form": {
            "max_deceleration_alpha_deg_disk": [deg(a) for a in closed["decel_disk"]],
            "max_deceleration_alpha_deg_ring": [deg(a) for a in closed["decel_ring"]],
            "deadspin_alpha_deg_disk": [deg(a) for a in closed["dead_disk"]],
            "deadspin_alpha_deg_ring": [deg(a) for a in closed["dead_ring"]],
            "deadspin_merge_inertia_ratio": 1.0,
        },
        "inline_reflection": {
            "bounce_direction_deg": deg(reflect.bounce_direction),
            "speed_ratio": reflect.speed_ratio,
            "v_r": reflect.v_r,
            "omega": reflect.omega,
        },
        "centered_45_bank_shot": {
            "bounce_direction_deg": deg(center.bounce_direction),
            "speed_ratio": center.speed_ratio,
        },
        "rim_45_alpha_0": {
            "deflection_deg": center_rim.deflection_deg,
            "speed_ratio": center_rim.speed_ratio,
        },
        "deadspin_disk": {
            "alpha_deg": deg(closed["dead_disk"][0]),
            "speed_ratio": dead.speed_ratio,
            "omega": dead.omega,
            "rotational_energy_fraction": dead.rotational_energy_fraction,
            "deadspin": bool(dead.deadspin),
        },
    }


def _geometry_claims(n: dict[str, Any]) -> list[Claim]:
    """Claims of §5.5 and figs. 5.7 a–f about where the critical offsets lie."""
    d45, r45 = n["tether_45"]["disk"], n["tether_45"]["ring"]
    ext = n["numerical_extrema"]
    step = n["locus_grid_step_deg"]
    found_dead = n["inline"]["disk"]["deadspin_alpha_deg"]
    return [
        Claim.numeric(
            "45° tether, rim-tethered disk: the deflection at α = 0 is the 90° bank shot",
            "§5.5.1, fig. 5.7a",
            dissertation=90.0,
            ours=n["rim_45_alpha_0"]["deflection_deg"],
            atol=0.5,
        ),
        Claim.holds(
            "45° tether, disk: minimal deflection at α = ±90° (largest moment arm)",
            "§5.5.1, fig. 5.7a",
            condition=abs(abs(d45["min_deflection_alpha_deg"]) - 90.0) <= step,
            ours=f"minimum {d45['min_deflection_deg']:.2f}° at α = "
            f"{d45['min_deflection_alpha_deg']:.1f}°",
            dissertation="minimal deflection at α = 90°",
        ),
        Claim.numeric(
            "45° tether, disk: maximal deceleration at α = 45°, not at 90°",
            "§5.5.1, fig. 5.7a, eq. (5.10)",
            dissertation=45.0,
            ours=ext["disk"]["numerical_max_deceleration_alpha_deg"],
            atol=0.5,
        ),
        Claim.numeric(
            "45° tether, ring: maximal deceleration and minimal deflection coincide at α = 90°",
            "§5.5.1, fig. 5.7b",
            dissertation=90.0,
            ours=ext["ring"]["numerical_max_deceleration_alpha_deg"],
            atol=0.5,
            note=f"ring minimal deflection {r45['min_deflection_deg']:.2f}° at α = "
            f"{abs(r45['min_deflection_alpha_deg']):.0f}°",
        ),
        Claim.holds(
            "inline tether, disk: deadspins at α = ±45°, ±135° (sin²α = I/(mR²))",
            "§5.5.2, fig. 5.7d",
            condition=np.allclose(sorted(found_dead), [-135.0, -45.0, 45.0, 135.0], atol=step),
            ours="deadspins found on the grid at " + ", ".join(f"{a:.0f}°" for a in found_dead),
            dissertation="deadspin at 45° for the disk",
        ),
        Claim.holds(
            "the deadspin branches merge at I = mR²; beyond it there is no deadspin",
            "§5.5.2, fig. 5.7f",
            condition=n["deadspin_last_inertia_ratio"]
            <= 1.0
            < n["deadspin_first_missing_inertia_ratio"],
            ours=f"last deadspin at I/(mR²) = {n['deadspin_last_inertia_ratio']:.3f}, none from "
            f"{n['deadspin_first_missing_inertia_ratio']:.3f} on",
            dissertation="deadspins merge for the ring (I = mR²)",
        ),
    ]


def _worked_claims(disk: Puck, we: dict[str, Any], critical: dict[str, Any]) -> list[Claim]:
    """Claims of the worked example (§5.6.1–5.6.2) and of the geometric predictions (§5.9)."""
    elastic, lossy = we["e=1"], we["e=0.66"]
    x = disk.attachment_ratio**2 / disk.inertia_ratio  # m ℓ² / I at α = ±90°
    rounded_closed_form = round((x - 0.66) / (1.0 + x), 2)
    worst = max(p["prediction_difference"] for pts in critical.values() for p in pts.values())
    return [
        Claim.numeric(
            "worked example, elastic: v_r⁺",
            "§5.6.1",
            dissertation=elastic["printed_v_r"],
            ours=elastic["v_r"],
            atol=0.005,
        ),
        Claim.numeric(
            "worked example, elastic: φ̇⁺ (rad/s)",
            "§5.6.1",
            dissertation=elastic["printed_omega"],
            ours=elastic["omega"],
            atol=0.005,
            note="with the implied radius R = 0.063 m",
        ),
        Claim.numeric(
            "worked example, e = 0.66: v_r⁺",
            "§5.6.2",
            dissertation=lossy["printed_v_r"],
            ours=lossy["v_r"],
            atol=0.005,
            corrected=rounded_closed_form,
            erratum="§5.6 worked example",
            note="(2 − 0.66)/3 rounds to 0.45; the printed 0.44 truncates it",
        ),
        Claim.numeric(
            "worked example, e = 0.66: φ̇⁺ (rad/s)",
            "§5.6.2",
            dissertation=lossy["printed_omega"],
            ours=lossy["omega"],
            atol=0.005,
        ),
        Claim.numeric(
            "worked example: the bounce realises the coefficient of restitution 0.66",
            "§5.6.2, eq. (5.15)",
            dissertation=0.66,
            ours=lossy["attachment_restitution"],
            atol=0.005,
            note="Newton restitution −u⁺/u⁻ at the attachment point (erratum Eq. (5.15)); the "
            f"centre-velocity ratio is {lossy['v_r_ratio']:.3f}",
        ),
        Claim.holds(
            "the critical points' geometric predictions equal the impulse model",
            "§5.9",
            condition=worst < 1e-9,
            ours=f"largest difference {worst:.1e} over both pucks and all five points",
            dissertation="ellipse and line of action predict each critical point",
        ),
    ]


def _paragraphs(n: dict[str, Any], claims: dict[str, Claim], implied: Any) -> list[str]:
    """The section's prose, from its numbers and claims."""
    d45, r45 = n["tether_45"]["disk"], n["tether_45"]["ring"]
    sind, sinr = n["inline"]["disk"], n["inline"]["ring"]
    refl, dead = n["inline_reflection"], n["deadspin_disk"]
    return [
        "A puck slides freely until its tether goes taut; the tether then applies a short "
        "impulse along itself at the attachment point, like a virtual wall perpendicular to the "
        "tether (§5.1). The impulse model (eqs. 5.7–5.8) keeps the velocity across the tether, "
        "changes the velocity along it and the spin in the fixed ratio Δφ̇/Δv_r = mℓ sin α / I "
        "(eq. 5.13), and conserves energy; equivalently the attachment point's velocity along "
        "the tether reverses. With x = mℓ² sin²α / I the post-impact along-tether velocity is "
        "v_r⁺ = v_r⁻ (x − 1)/(1 + x), so everything depends on the moment arm ℓ sin α and the "
        "inertia ratio I/(mR²).",
        "45° tether (figs. 5.7a–b). The dissertation reports, for the disk, maximal deflection at "
        "α = 0 (a bank shot with no speed change), minimal deflection at α = 90°, and maximal "
        "deceleration at 45° and 135°, not at 90°; for the ring, maximal deceleration and "
        "minimal deflection coincide at 90°. Disk deflection at α = 0°: "
        f"{stated(claims['bank'], '.2f')}° with speed ratio "
        f"{n['rim_45_alpha_0']['speed_ratio']:.3f}; "
        f"minimal {d45['min_deflection_deg']:.2f}° at α = ±90°; maximal deceleration at "
        f"α = {stated(claims['decel_disk'], '.2f')}° (smallest speed ratio "
        f"{d45['min_speed_ratio']:.4f} = sin 45°: v_r⁺ = 0, on the grid at "
        + ", ".join(f"{a:.0f}°" for a in d45["min_speed_ratio_alpha_deg"])
        + f"); ring: maximal deceleration at α = {stated(claims['decel_ring'], '.2f')}°, minimal "
        f"deflection {r45['min_deflection_deg']:.2f}° and speed ratio "
        f"{r45['min_speed_ratio']:.4f}, both at α = ±90°. The sweep covers α ∈ [−180°, 180°]; "
        "the curves are symmetric under α → −α and α → 180° − α (only sin²α enters the "
        "translation; the spin changes sign).",
        "Inline tether (figs. 5.7d–e). The tether cannot deflect the puck sideways: it either "
        "rebounds (bounce direction 180°) or carries on (0°). Through the centre (α = 0) it "
        f"reflects: direction {refl['bounce_direction_deg']:.0f}°, speed ratio "
        f"{refl['speed_ratio']:.3f}. Between the two regimes is the deadspin, where all the "
        "kinetic energy goes into spin: for the disk at α = "
        f"{', '.join(f'{a:.0f}°' for a in sind['deadspin_alpha_deg'])} (closed form "
        f"sin²α = I/(mR²), α = {dead['alpha_deg']:.0f}° and mirrors), with φ̇⁺ = "
        f"{dead['omega']:.2f} rad/s for 1 m/s (|φ̇⁺| = |v⁻|/√(I/m): all the energy in spin); for "
        "the ring the two deadspins merge at α = ±90° "
        f"(found at {', '.join(f'{a:.0f}°' for a in sinr['deadspin_alpha_deg'])}).",
        "Loci (figs. 5.7c, f). The maximal-deceleration offsets of the 45° tether and the "
        "deadspin offsets of the inline tether follow the same curve sin²α = I/(mR²), two "
        f"branches that merge at I = mR² ({claims['merge'].ours}). Above it the maximal "
        "deceleration stays at α = 90° (largest moment arm) and is no longer a deadspin: the "
        "speed-ratio background of panel (f) never reaches zero there. The minimum of the "
        "sampled speed ratio at each inertia ratio agrees with the closed-form branch to "
        f"{n['locus_grid_check_max_error_deg']:.2f}° (grid step {n['locus_grid_step_deg']:.2f}°).",
        "The hodograph (not a dissertation figure) summarises the control authority of the "
        "attachment point: the post-impact velocities reachable by choosing α at one tether "
        "angle. Since v_θ is fixed, they form a segment parallel to the tether, from the mirror "
        "reflection (α = 0) to the least-deflected exit at α = 90°; a disk (κ = ½) reaches past "
        "v_r⁺ = 0 (it keeps moving away from the anchor), a ring stops exactly there.",
        "Worked example (§5.6.1–5.6.2): for an elastic tether v_r⁺ = "
        f"{stated(claims['we_vr'])} m/s and φ̇⁺ = {stated(claims['we_w'], '.5g')} rad/s; for "
        f"e = 0.66, v_r⁺ = {stated(claims['we066_vr'])} m/s and φ̇⁺ = "
        f"{stated(claims['we066_w'], '.5g')} rad/s. The realised restitution at the attachment "
        f"point is {stated(claims['we_e'])}, while the ratio of the centre velocities is "
        f"{n['worked_example']['e=0.66']['v_r_ratio']:.4f}. The dissertation gives no puck "
        "radius; both printed spins round correctly only for "
        f"R ∈ [{implied.low:.7f}, {implied.high:.7f}] m, hence R = {implied.value:g} m, used "
        "throughout. The printed spins are positive, which with eq. (5.13)'s sign is the mirror "
        "configuration α = −90°.",
        claims_paragraph(list(claims.values())),
    ]


def _figures(
    fig_45: Figure, fig_inline: Figure, fig_loci: Figure, fig_hodo: Figure
) -> list[FigureItem]:
    return [
        FigureItem(
            "fig_5_7ab_45deg_tether",
            fig_45,
            "Dissertation fig. 5.7a–b: 45° tether attached at the rim. Top: signed bounce "
            "direction (angle from the pre- to the post-impact velocity). Bottom: speed ratio "
            "|v⁺|/|v⁻|, the along-tether velocity v_r⁺/|v⁻| and the rotational share of the "
            "post-impact energy. (a) solid disk: maximal deflection (90°) at α = 0°, ±180°, "
            "minimal at ±90°, maximal deceleration at ±45°, ±135° where v_r⁺ = 0 and the "
            "speed ratio is sin 45°. (b) thin ring: maximal deceleration and minimal "
            "deflection coincide at ±90°.",
        ),
        FigureItem(
            "fig_5_7de_inline_tether",
            fig_inline,
            "Dissertation fig. 5.7d–e: inline tether (the dissertation's 90° tether, anchored "
            "directly behind the puck). The bounce is either a 180° rebound or no change of "
            "direction; at the transition (hollow circles) the puck stops translating and "
            "spins in place — the deadspin, all kinetic energy in spin. (d) disk: deadspins "
            "at ±45°, ±135°; (e) ring: they merge at ±90°.",
        ),
        FigureItem(
            "fig_5_7cf_loci",
            fig_loci,
            "Dissertation fig. 5.7c and f against the inertia ratio I/(mR²) (rim "
            "attachment): background, the translational speed ratio over (I/(mR²), α); red, "
            "the branches sin²α = I/(mR²) (eq. 5.10: the line of action tangent to the "
            "radius of gyration, fig. 5.8), merging at I = mR². (c) 45° tether: maximal "
            "deceleration, at α = 90° beyond the merge (orange dashed). (f) inline tether: "
            "deadspins (speed 0, the dark valley); beyond the merge there is none. Dotted "
            "lines mark the disk (0.5) and ring (1).",
        ),
        FigureItem(
            "fig_5_7_hodograph",
            fig_hodo,
            "Post-bounce velocities reachable by moving the attachment point (not a "
            "dissertation figure). World frame, pre-impact velocity along +y; for each tether "
            "angle ψ the post-impact velocity tip runs along a segment parallel to the tether "
            "(only v_r changes) as α goes from 0° (star: mirror reflection) to 90° (colour); "
            "α, −α and 180° − α give the same translation. Diamonds: where the ring's "
            "(I = mR²) segment ends, at v_r⁺ = 0; the disk's reaches beyond. The inline "
            "tether (ψ = 0) runs along the y axis through the deadspin at the origin. "
            "Dashed circle: no change of translational speed.",
        ),
    ]


_CLAIM_KEYS = ("bank", "min_defl", "decel_disk", "decel_ring", "dead_disk", "merge")
_WORKED_KEYS = ("we_vr", "we_w", "we066_vr", "we066_w", "we_e", "critical")


def impulse_bounce_study(quick: bool = False, puck: Puck | None = None) -> Section:
    """Figs. 5.7 a–f: bounce direction and speed change against the offset angle.

    Also the worked example of §5.6.1–5.6.2 and the critical points of §5.9, each checked
    against the dissertation as a :class:`~geomotion.studies.section.Claim`.

    Parameters
    ----------
    quick : bool
        Use 1° steps in ``α`` and a coarse ``I/(mR²)`` grid (default: 0.25° and 300 values).
    puck : Puck, optional
        The rim-tethered solid disk (defaults to the catalogue puck, ``R = 0.063 m``); the ring is
        the same puck with ``I = m R²``.

    Returns
    -------
    Section
    """
    t0 = time.perf_counter()
    disk = Puck() if puck is None else puck
    ring = disk.with_inertia_ratio(1.0)
    alpha = np.linspace(-math.pi, math.pi, 361 if quick else 1441)
    sweeps = {
        (tether, name): bounce_sweep(p, offset_angle=alpha, tether_angle=psi)
        for tether, psi in (("45", TETHER_45), ("inline", INLINE))
        for name, p in (("disk", disk), ("ring", ring))
    }
    closed = _closed_forms(disk, ring)
    fig_45, fig_inline = _offset_figures(sweeps, disk.inertia_ratio, closed)
    fig_loci, loci_numbers = _loci(disk, quick)
    pucks = {"disk": disk, "ring": ring}
    cp_table, cp_numbers = critical_point_table(pucks)
    ext_table, ext_numbers = extrema_table(pucks)
    we_tables, we_numbers, implied = worked_example_tables(disk)
    numbers = _numbers(disk, sweeps, closed)
    numbers.update(loci_numbers)
    numbers.update(
        critical_points=cp_numbers,
        numerical_extrema=ext_numbers,
        worked_example=we_numbers,
        implied_radius=implied.to_dict(),
    )
    claims = dict(zip(_CLAIM_KEYS, _geometry_claims(numbers), strict=True))
    claims.update(zip(_WORKED_KEYS, _worked_claims(disk, we_numbers, cp_numbers), strict=True))
    numbers["claims"] = [c.to_dict() for c in claims.values()]
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Bounce direction and speed against the offset angle (fig. 5.7, §5.9)",
        paragraphs=_paragraphs(numbers, claims, implied),
        tables=[cp_table, ext_table, *we_tables],
        figures=_figures(fig_45, fig_inline, fig_loci, _hodograph(disk, ring, quick)),
        numbers=numbers,
        claims=list(claims.values()),
    )
