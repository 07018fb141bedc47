"""Studies of chapter 5: bouncing a tethered puck (figs. 5.5, 5.7, 5.9–5.12, 5.14–5.16).

Each function reproduces one analysis of the dissertation with :mod:`geomotion.impact` and
returns a :class:`~geomotion.studies.section.Section` (paragraphs, tables, figures and JSON-safe
numbers) for the report. ``quick=True`` lowers the resolutions (a smoke test of the pipeline).

Conventions are those of :mod:`geomotion.impact.puck`: the tether angle ``ψ`` is the pre-impact
velocity's direction from the tether (the dissertation's "45° tether" is ``ψ = 45°`` and its
inline "90° tether" is ``ψ = 0``); the offset ``α`` is the attachment→centre direction from the
tether, counter-clockwise. Angles in tables are in degrees where the header says so.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.impact import (
    PRINTED_WORKED_EXAMPLE,
    BounceSweep,
    CriticalPoint,
    EllipsePrediction,
    Puck,
    Tether,
    bounce,
    bounce_sweep,
    contact_state,
    convergence_study,
    critical_points,
    damping_coefficient_as_printed,
    damping_ratio_from_restitution,
    deadspin_offsets,
    ellipse_prediction,
    extremal_offset,
    from_normalized,
    implied_puck_radius,
    kinetic_energy,
    line_of_action_slope,
    maximal_deceleration,
    maximal_deceleration_locus,
    restitution_by_coordinate_change,
    restitution_frame,
    restitution_from_damping_ratio,
    simulate_bounce,
    simulate_hybrid,
    tether_error_study,
    to_normalized,
    worked_example,
)
from geomotion.plots.impact import (
    DeflectionCurve,
    EllipseCase,
    LocusPanel,
    OffsetMark,
    RestitutionSeries,
    SweepPanel,
    bounce_hodograph_figure,
    convergence_figure,
    energy_ellipse_figure,
    experiment_comparison_figure,
    hybrid_trajectory_figure,
    offset_locus_figure,
    offset_sweep_figure,
    restitution_figure,
    tether_error_figure,
)
from geomotion.studies.section import CHAPTERS, FigureItem, Section, Study, Table

__all__ = [
    "impulse_bounce_study",
    "energy_ellipse_study",
    "spring_tether_study",
    "experiment_comparison_study",
]


TETHER_45 = math.pi / 4
"""The dissertation's 45° tether, ``ψ = π/4``."""

INLINE = 0.0
"""The dissertation's inline ("90°") tether, ``ψ = 0``."""


def _deg(x: float) -> float:
    return float(math.degrees(x))


def _f(x: Any) -> float:
    return float(np.asarray(x, dtype=float))


def _mirror(angles: tuple[float, ...]) -> list[float]:
    """Offsets in ``[0, π]`` and their mirrors ``−α`` (the sweep of fig. 5.7 is ``[−π, π]``)."""
    out = sorted({round(a, 12) for a in angles} | {round(-a, 12) for a in angles})
    return [float(a) for a in out]


def _deadspin_angles(sweep: BounceSweep) -> list[float]:
    return [float(a) for a in np.asarray(sweep.offset_angle)[np.asarray(sweep.deadspin)]]


def _sweep_summary(sweep: BounceSweep) -> dict[str, Any]:
    alpha = np.asarray(sweep.offset_angle)
    defl = np.asarray(sweep.deflection_deg)
    live = ~np.asarray(sweep.deadspin)
    speed = np.asarray(sweep.speed_ratio)
    rot = np.asarray(sweep.rotational_energy_fraction)
    min_speed = float(np.min(speed))
    i_max_defl = int(np.argmax(np.where(live, defl, -np.inf)))
    i_min_defl = int(np.argmin(np.where(live, defl, np.inf)))
    return {
        "max_deflection_deg": float(defl[i_max_defl]),
        "max_deflection_alpha_deg": _deg(alpha[i_max_defl]),
        "min_deflection_deg": float(defl[i_min_defl]),
        "min_deflection_alpha_deg": _deg(alpha[i_min_defl]),
        "min_speed_ratio": min_speed,
        "min_speed_ratio_alpha_deg": [_deg(a) for a in alpha[speed <= min_speed + 1e-9]],
        "max_rotational_energy_fraction": float(np.max(rot)),
        "deadspin_alpha_deg": [_deg(a) for a in _deadspin_angles(sweep)],
    }


# --- figs. 5.7 a–f, §5.6.1–5.6.2, §5.9 ---------------------------------------------------------


def impulse_bounce_study(quick: bool = False, puck: Puck | None = None) -> Section:
    """Figs. 5.7 a–f: bounce direction and speed change against the offset angle.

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
    n_alpha = 361 if quick else 1441
    alpha = np.linspace(-math.pi, math.pi, n_alpha)
    sweeps = {
        (tether, name): bounce_sweep(p, offset_angle=alpha, tether_angle=psi)
        for tether, psi in (("45", TETHER_45), ("inline", INLINE))
        for name, p in (("disk", disk), ("ring", ring))
    }

    # closed-form critical offsets
    decel_disk = maximal_deceleration(disk, TETHER_45).offset_angles
    decel_ring = maximal_deceleration(ring, TETHER_45).offset_angles
    spin_disk = deadspin_offsets([disk.inertia_ratio], attachment_ratio=disk.attachment_ratio)
    spin_ring = deadspin_offsets([ring.inertia_ratio], attachment_ratio=ring.attachment_ratio)
    dead_disk = (float(spin_disk.lower[0]), float(spin_disk.upper[0]))
    dead_ring = (float(spin_ring.lower[0]),)

    def marks_45(decel: tuple[float, ...], merged: bool) -> list[OffsetMark]:
        out = [
            OffsetMark(a, "max deflection (line of action through centre)", "C2", "--")
            for a in (-math.pi, 0.0, math.pi)
        ]
        if merged:
            out += [
                OffsetMark(a, "min deflection = max deceleration", "C3", ":")
                for a in (-math.pi / 2, math.pi / 2)
            ]
        else:
            out += [
                OffsetMark(a, "min deflection (largest moment arm)", "C1", "--")
                for a in (-math.pi / 2, math.pi / 2)
            ]
            out += [OffsetMark(a, "max deceleration (eq. 5.10)", "C3", ":") for a in _mirror(decel)]
        return out

    def marks_inline(dead: tuple[float, ...]) -> list[OffsetMark]:
        out = [
            OffsetMark(a, "reflection (line of action through centre)", "C2", "--")
            for a in (-math.pi, 0.0, math.pi)
        ]
        out += [OffsetMark(a, "deadspin (sin²α = I/(mR²))", "C3", ":") for a in _mirror(dead)]
        return out

    kappa_d = disk.inertia_ratio
    fig_45 = offset_sweep_figure(
        [
            SweepPanel(
                f"45° tether, solid disk (I/(mR²) = {kappa_d:g})",
                sweeps[("45", "disk")],
                marks_45(decel_disk, merged=False),
            ),
            SweepPanel(
                "45° tether, thin ring (I/(mR²) = 1)",
                sweeps[("45", "ring")],
                marks_45(decel_ring, merged=True),
            ),
        ],
        letters="ab",
    )
    fig_inline = offset_sweep_figure(
        [
            SweepPanel(
                f"inline tether, solid disk (I/(mR²) = {kappa_d:g})",
                sweeps[("inline", "disk")],
                marks_inline(dead_disk),
            ),
            SweepPanel(
                "inline tether, thin ring (I/(mR²) = 1)",
                sweeps[("inline", "ring")],
                marks_inline(dead_ring),
            ),
        ],
        letters="de",
    )

    # loci against the inertia ratio (figs. 5.7 c, f)
    kappa = np.linspace(0.02, 2.0, 60 if quick else 300)
    alpha_half = np.linspace(0.0, math.pi, 91 if quick else 361)
    speed_45 = bounce_sweep(
        disk, offset_angle=alpha_half[:, None], tether_angle=TETHER_45, inertia_ratio=kappa[None, :]
    ).speed_ratio
    speed_inline = bounce_sweep(
        disk, offset_angle=alpha_half[:, None], tether_angle=INLINE, inertia_ratio=kappa[None, :]
    ).speed_ratio
    locus = maximal_deceleration_locus(kappa, attachment_ratio=disk.attachment_ratio)
    dead_locus = deadspin_offsets(kappa, attachment_ratio=disk.attachment_ratio)
    # numerical check of the locus: the minimum speed ratio over α at each κ
    best_45 = np.degrees(alpha_half[np.argmin(speed_45, axis=0)])
    lower_deg = np.degrees(locus.lower)
    locus_grid_error = float(np.max(np.abs(best_45 - lower_deg)))
    pucks = [(kappa_d, "disk"), (1.0, "ring")]
    fig_loci = offset_locus_figure(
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

    # hodograph: the post-bounce velocities the attachment point can reach
    alpha_q = np.linspace(0.0, math.pi / 2, 91 if quick else 361)
    fig_hodo = bounce_hodograph_figure(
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

    # critical points of §5.9 (45° tether)
    cp_rows: list[list[Any]] = []
    cp_numbers: dict[str, Any] = {}
    for name, p in (("disk", disk), ("ring", ring)):
        cps = critical_points(p, TETHER_45)
        entry: dict[str, Any] = {}
        for key in cps.__dataclass_fields__:
            point: CriticalPoint = getattr(cps, key)
            res = point.result
            diff = max(abs(point.predicted_v_r - res.v_r), abs(point.predicted_omega - res.omega))
            condition = {
                "spin_prediction": f"φ̇⁻ = {res.spin:g} rad/s",
                "dissipation_prediction": f"e = {res.restitution:g}",
            }.get(key, "elastic, no spin")
            cp_rows.append(
                [
                    name,
                    key.replace("_", " "),
                    condition,
                    ", ".join(f"{_deg(a):.2f}" for a in point.offset_angles),
                    res.deflection_deg,
                    res.speed_ratio,
                    res.v_r,
                    res.omega,
                    point.predicted_v_r,
                    point.predicted_omega,
                    diff,
                    res.rotational_energy_fraction,
                ]
            )
            entry[key] = {
                "offset_angles_deg": [_deg(a) for a in point.offset_angles],
                "deflection_deg": res.deflection_deg,
                "speed_ratio": res.speed_ratio,
                "v_r": res.v_r,
                "omega": res.omega,
                "predicted_v_r": point.predicted_v_r,
                "predicted_omega": point.predicted_omega,
                "prediction_difference": diff,
                "rotational_energy_fraction": res.rotational_energy_fraction,
            }
        cp_numbers[name] = entry
    cp_table = Table(
        "The five critical points of §5.9 on the 45° tether (rim attachment, |v⁻| = 1 m/s): the "
        "impulse-model bounce (eqs. 5.7–5.8, 5.15) against the geometric prediction (points 1–4: "
        "energy ellipse and line of action; point 5: normalised Tissot coordinates). Points 4 and "
        "5 are evaluated at α = 90°.",
        [
            "puck",
            "critical point",
            "condition",
            "α (deg)",
            "deflection (deg)",
            "speed ratio |v⁺|/|v⁻|",
            "v_r⁺ (m/s)",
            "φ̇⁺ (rad/s)",
            "geometric v_r⁺ (m/s)",
            "geometric φ̇⁺ (rad/s)",
            "max |difference|",
            "rotational share of KE⁺",
        ],
        cp_rows,
    )

    # numerical extrema vs closed forms
    ext_rows: list[list[Any]] = []
    ext_numbers: dict[str, Any] = {}
    for name, p in (("disk", disk), ("ring", ring)):
        num_decel = extremal_offset(p, TETHER_45, "max_deceleration")
        num_min = extremal_offset(p, TETHER_45, "min_deflection")
        num_max = extremal_offset(p, TETHER_45, "max_deflection")
        closed = maximal_deceleration(p, TETHER_45).offset_angles[0]
        ext_rows.append(
            [name, _deg(num_max), 0.0, _deg(num_min), 90.0, _deg(num_decel), _deg(closed)]
        )
        ext_numbers[name] = {
            "numerical_max_deflection_alpha_deg": _deg(num_max),
            "numerical_min_deflection_alpha_deg": _deg(num_min),
            "numerical_max_deceleration_alpha_deg": _deg(num_decel),
            "closed_form_max_deceleration_alpha_deg": _deg(closed),
        }
    ext_table = Table(
        "Extremal offsets on the 45° tether found numerically over α ∈ [0°, 180°] (grid + bounded "
        "minimisation) against the closed forms of §5.5 and eq. (5.10).",
        [
            "puck",
            "max deflection α, numerical (deg)",
            "closed form (deg)",
            "min deflection α, numerical (deg)",
            "closed form (deg)",
            "max deceleration α, numerical (deg)",
            "closed form arcsin√(I/(mR²)) (deg)",
        ],
        ext_rows,
    )

    # worked example §5.6.1–5.6.2
    implied = implied_puck_radius()
    we_rows: list[list[Any]] = []
    we_numbers: dict[str, Any] = {}
    for e, (vr_printed, w_printed) in PRINTED_WORKED_EXAMPLE.items():
        res = worked_example(e, disk)
        we_rows.append([e, vr_printed, res.v_r, w_printed, res.omega, res.kinetic_energy_ratio])
        we_numbers[f"e={e:g}"] = {
            "printed_v_r": vr_printed,
            "v_r": res.v_r,
            "printed_omega": w_printed,
            "omega": res.omega,
            "kinetic_energy_ratio": res.kinetic_energy_ratio,
        }
    we_table = Table(
        "Worked example of §5.6.1–5.6.2 (inline tether, offset perpendicular to the tether, "
        f"v_r⁻ = 1 m/s, no spin, solid disk of R = {disk.radius:g} m tethered at its rim): printed "
        "against computed. The printed 0.44 is the truncation of (2 − 0.66)/3 = 0.4467.",
        [
            "e",
            "printed v_r⁺ (m/s)",
            "computed v_r⁺ (m/s)",
            "printed φ̇⁺ (rad/s)",
            "computed φ̇⁺ (rad/s)",
            "KE⁺/KE⁻",
        ],
        we_rows,
    )
    radius_table = Table(
        "Puck radius implied by the printed spins (each rounded to 2 decimals): "
        "|φ̇⁺| = (1 + e) v_r⁻ / ((1 + I/(mR²)) R).",
        ["case", "R low (m)", "R high (m)"],
        [[f"e = {e:g}", lo, hi] for e, (lo, hi) in implied.intervals.items()]
        + [["both (intersection)", implied.low, implied.high]],
    )

    s45d = _sweep_summary(sweeps[("45", "disk")])
    s45r = _sweep_summary(sweeps[("45", "ring")])
    sind = _sweep_summary(sweeps[("inline", "disk")])
    sinr = _sweep_summary(sweeps[("inline", "ring")])
    reflect = bounce(disk, INLINE, 0.0)
    center = bounce(disk.at_center(), TETHER_45, 0.0)
    center_rim = bounce(disk, TETHER_45, 0.0)
    dead = bounce(disk, INLINE, dead_disk[0])
    numbers: dict[str, Any] = {
        "puck": disk.to_dict(),
        "alpha_samples": int(n_alpha),
        "tether_45": {"disk": s45d, "ring": s45r},
        "inline": {"disk": sind, "ring": sinr},
        "closed_form": {
            "max_deceleration_alpha_deg_disk": [_deg(a) for a in decel_disk],
            "max_deceleration_alpha_deg_ring": [_deg(a) for a in decel_ring],
            "deadspin_alpha_deg_disk": [_deg(a) for a in dead_disk],
            "deadspin_alpha_deg_ring": [_deg(a) for a in dead_ring],
            "deadspin_merge_inertia_ratio": 1.0,
        },
        "inline_reflection": {
            "bounce_direction_deg": _deg(reflect.bounce_direction),
            "speed_ratio": reflect.speed_ratio,
            "v_r": reflect.v_r,
            "omega": reflect.omega,
        },
        "centered_45_bank_shot": {
            "bounce_direction_deg": _deg(center.bounce_direction),
            "speed_ratio": center.speed_ratio,
        },
        "deadspin_disk": {
            "alpha_deg": _deg(dead_disk[0]),
            "speed_ratio": dead.speed_ratio,
            "omega": dead.omega,
            "rotational_energy_fraction": dead.rotational_energy_fraction,
            "deadspin": bool(dead.deadspin),
        },
        "locus_grid_check_max_error_deg": locus_grid_error,
        "locus_grid_step_deg": float(np.degrees(alpha_half[1] - alpha_half[0])),
        "critical_points": cp_numbers,
        "numerical_extrema": ext_numbers,
        "worked_example": we_numbers,
        "implied_radius": implied.to_dict(),
    }
    numbers["runtime_s"] = time.perf_counter() - t0

    paragraphs = [
        "A puck slides freely until its tether goes taut; the tether then applies a short "
        "impulse along itself at the attachment point, like a virtual wall perpendicular to the "
        "tether (§5.1). The impulse model (eqs. 5.7–5.8) keeps the velocity across the tether, "
        "changes the velocity along it and the spin in the fixed ratio Δφ̇/Δv_r = mℓ sin α / I "
        "(eq. 5.13), and conserves energy; equivalently the attachment point's velocity along "
        "the tether reverses. With x = mℓ² sin²α / I the post-impact along-tether velocity is "
        "v_r⁺ = v_r⁻ (x − 1)/(1 + x), so everything depends on the moment arm ℓ sin α and the "
        "inertia ratio I/(mR²).",
        "45° tether (figs. 5.7a–b). The dissertation reports, for the disk, maximal deflection at "
        "α = 0 (a 90° bank shot with no speed change), minimal deflection at α = 90°, and maximal "
        "deceleration at α = 45° and 135°, not at 90°; for the ring, maximal deceleration and "
        "minimal deflection coincide at 90°. We reproduce all of it: disk deflection "
        f"{center_rim.deflection_deg:.2f}° at α = 0° (and ±180°) with speed ratio "
        f"{center_rim.speed_ratio:.3f}, minimal {s45d['min_deflection_deg']:.2f}° at α = ±90°, "
        f"smallest speed ratio {s45d['min_speed_ratio']:.4f} (= sin 45°: v_r⁺ = 0) at α = "
        + ", ".join(f"{a:.0f}°" for a in s45d["min_speed_ratio_alpha_deg"])
        + " on the grid; ring minimal deflection "
        f"{s45r['min_deflection_deg']:.2f}° and speed ratio {s45r['min_speed_ratio']:.4f}, both "
        "at α = ±90°. The sweep covers α ∈ [−180°, 180°]; the curves are symmetric under α → −α "
        "and α → 180° − α (only sin²α enters the translation; the spin changes sign).",
        "Inline tether (figs. 5.7d–e). The tether cannot deflect the puck sideways: it either "
        "rebounds (bounce direction 180°) or carries on (0°). Through the centre (α = 0) it "
        f"reflects: direction {_deg(reflect.bounce_direction):.0f}°, speed ratio "
        f"{reflect.speed_ratio:.3f}. Between the two regimes is the deadspin, where all the "
        "kinetic energy goes into spin: for the disk at α = "
        f"{', '.join(f'{a:.0f}°' for a in sind['deadspin_alpha_deg'])} (closed form "
        "sin²α = I/(mR²), α = 45°, 135° and mirrors), with φ̇⁺ = "
        f"{dead.omega:.2f} rad/s for 1 m/s (|φ̇⁺| = |v⁻|/√(I/m): all the energy in spin); for "
        "the ring the two deadspins merge at α = ±90° "
        f"(found at {', '.join(f'{a:.0f}°' for a in sinr['deadspin_alpha_deg'])}).",
        "Loci (figs. 5.7c, f). The maximal-deceleration offsets of the 45° tether and the "
        "deadspin offsets of the inline tether follow the same curve sin²α = I/(mR²), two "
        "branches that merge at I = mR². Above it the maximal deceleration stays at α = 90° "
        "(largest moment arm) and is no longer a deadspin: the speed-ratio background of panel "
        "(f) never reaches zero there. The minimum of the sampled speed ratio at each inertia "
        f"ratio agrees with the closed-form branch to {locus_grid_error:.2f}° (grid step "
        f"{numbers['locus_grid_step_deg']:.2f}°).",
        "The hodograph (not a dissertation figure) summarises the control authority of the "
        "attachment point: the post-impact velocities reachable by choosing α at one tether "
        "angle. Since v_θ is fixed, they form a segment parallel to the tether, from the mirror "
        "reflection (α = 0) to the least-deflected exit at α = 90°; a disk (κ = ½) reaches past "
        "v_r⁺ = 0 (it keeps moving away from the anchor), a ring stops exactly there.",
        "Worked example (§5.6.1–5.6.2): the closed form gives v_r⁺ = 1/3 and φ̇⁺ = 21.164 rad/s "
        "(printed 0.33 and 21.16) for an elastic tether, and v_r⁺ = 0.4467, φ̇⁺ = 17.566 rad/s "
        "(printed 0.44 and 17.57) for e = 0.66 — the printed 0.44 is a truncation of 0.4467. "
        "The dissertation gives no puck radius; both printed spins round correctly only for "
        f"R ∈ [{implied.low:.7f}, {implied.high:.7f}] m, hence R = {implied.value:g} m, used "
        "throughout. The printed spins are positive, which with eq. (5.13)'s sign is the mirror "
        "configuration α = −90°.",
    ]
    return Section(
        title="Bounce direction and speed against the offset angle (fig. 5.7, §5.9)",
        paragraphs=paragraphs,
        tables=[cp_table, ext_table, we_table, radius_table],
        figures=[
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
        ],
        numbers=numbers,
    )


# --- figs. 5.9–5.11 ----------------------------------------------------------------------------


def _case(label: str, v_r: float, omega: float, pred: EllipsePrediction, color: str) -> EllipseCase:
    return EllipseCase(
        label=label,
        before=(float(v_r), float(omega)),
        after=(_f(pred.v_r), _f(pred.omega)),
        ellipse_before=pred.ellipse_before,
        ellipse_after=pred.ellipse_after,
        color=color,
    )


def energy_ellipse_study(
    quick: bool = False,
    puck: Puck | None = None,
    restitutions: tuple[float, ...] = (1.0, 0.66, 0.33),
    spins: tuple[float, ...] = (-12.0, 0.0, 6.0),
) -> Section:
    """Figs. 5.9–5.11: the energy ellipse, the line of action and the normalised coordinates.

    Parameters
    ----------
    quick : bool
        Unused (the study is fast); accepted for the report's interface.
    puck : Puck, optional
        Defaults to the catalogue disk tethered at its rim.
    restitutions : tuple of float
        Coefficients of restitution of the family of ellipses (fig. 5.11).
    spins : tuple of float
        Pre-impact spins (rad/s) of the spin panel (critical point 4).

    Returns
    -------
    Section
    """
    del quick
    t0 = time.perf_counter()
    puck = Puck() if puck is None else puck
    m, inertia, ell = puck.mass, puck.inertia, puck.attachment_radius
    alpha = -math.pi / 2  # the worked example's geometry (positive printed spin)
    v_r0 = 1.0
    kw = {"mass": m, "inertia": inertia, "attachment_radius": ell}
    slope = _f(line_of_action_slope(alpha, **kw))
    frame = restitution_frame(alpha, **kw)
    colours = ("C3", "C1", "C4", "C5")

    elastic_pred = ellipse_prediction(v_r0, 0.0, alpha, **kw)
    elastic = _case("elastic", v_r0, 0.0, elastic_pred, "C3")
    dissipative = []
    rows: list[list[Any]] = []
    checks: dict[str, Any] = {}
    w0 = to_normalized(v_r0, 0.0, frame)
    for i, e in enumerate(restitutions):
        pred = ellipse_prediction(v_r0, 0.0, alpha, restitution_coefficient=e, **kw)
        dissipative.append((e, _case(f"e = {e:g}", v_r0, 0.0, pred, colours[i % len(colours)])))
        res = bounce(puck, INLINE, alpha, speed=v_r0, restitution_coefficient=e)
        after_norm = from_normalized(np.array([-e * w0[0], w0[1]]), frame)
        vr_cc, w_cc = restitution_by_coordinate_change(
            v_r0, 0.0, alpha, restitution_coefficient=e, **kw
        )
        # eq. (5.26) as printed: q̇₁ scaled by +e (no reversal)
        q = np.linalg.solve(frame.jacobian, np.array([v_r0, 0.0]))
        printed = frame.jacobian @ np.array([e * q[0], q[1]])
        w_after = to_normalized(_f(pred.v_r), _f(pred.omega), frame)
        diff = max(
            abs(_f(pred.v_r) - res.v_r),
            abs(_f(pred.omega) - res.omega),
            abs(float(after_norm[0]) - res.v_r),
            abs(float(after_norm[1]) - res.omega),
            abs(_f(vr_cc) - res.v_r),
            abs(_f(w_cc) - res.omega),
        )
        rows.append(
            [
                f"e = {e:g}, φ̇⁻ = 0",
                v_r0,
                0.0,
                res.v_r,
                res.omega,
                _f(pred.v_r),
                _f(pred.omega),
                float(after_norm[0]),
                float(after_norm[1]),
                diff,
            ]
        )
        checks[f"e={e:g}"] = {
            "impulse_v_r": res.v_r,
            "impulse_omega": res.omega,
            "ellipse_v_r": _f(pred.v_r),
            "ellipse_omega": _f(pred.omega),
            "normalized_v_r": float(after_norm[0]),
            "normalized_omega": float(after_norm[1]),
            "max_difference": diff,
            "w_before": [float(w0[0]), float(w0[1])],
            "w_after": [float(w_after[0]), float(w_after[1])],
            "w1_ratio": float(w_after[0] / w0[0]),
            "w2_change": float(w_after[1] - w0[1]),
            "eq_5_26_as_printed_v_r": float(printed[0]),
            "eq_5_26_as_printed_omega": float(printed[1]),
            "kinetic_energy_ratio": res.kinetic_energy_ratio,
        }
    spinning = []
    spin_numbers: dict[str, Any] = {}
    for i, w in enumerate(spins):
        pred = ellipse_prediction(v_r0, w, alpha, **kw)
        spinning.append(_case(f"φ̇⁻ = {w:g} rad/s", v_r0, w, pred, ("C0", "C3", "C2", "C4")[i % 4]))
        res = bounce(puck, INLINE, alpha, speed=v_r0, spin=w)
        diff = max(abs(_f(pred.v_r) - res.v_r), abs(_f(pred.omega) - res.omega))
        energy_pre = _f(kinetic_energy(v_r0, 0.0, w, mass=m, inertia=inertia))
        energy_post = _f(kinetic_energy(res.v_r, 0.0, res.omega, mass=m, inertia=inertia))
        rows.append(
            [
                f"e = 1, φ̇⁻ = {w:g} rad/s",
                v_r0,
                w,
                res.v_r,
                res.omega,
                _f(pred.v_r),
                _f(pred.omega),
                "—",
                "—",
                diff,
            ]
        )
        spin_numbers[f"spin={w:g}"] = {
            "impulse_v_r": res.v_r,
            "impulse_omega": res.omega,
            "ellipse_v_r": _f(pred.v_r),
            "ellipse_omega": _f(pred.omega),
            "max_difference": diff,
            "energy_change": energy_post - energy_pre,
        }
    # critical point 4 on the 45° tether, as in critical_points
    cp4 = critical_points(puck, TETHER_45).spin_prediction
    rows.append(
        [
            f"45° tether, α = 90°, φ̇⁻ = {cp4.result.spin:g} rad/s (§5.9 point 4)",
            cp4.result.speed * math.cos(TETHER_45),
            cp4.result.spin,
            cp4.result.v_r,
            cp4.result.omega,
            cp4.predicted_v_r,
            cp4.predicted_omega,
            "—",
            "—",
            max(
                abs(cp4.predicted_v_r - cp4.result.v_r), abs(cp4.predicted_omega - cp4.result.omega)
            ),
        ]
    )
    fig = energy_ellipse_figure(
        elastic,
        dissipative,
        spinning,
        slope=slope,
        frame=frame,
        geometry="inline tether, α = −90°",
    )
    table = Table(
        "Post-impact (v_r, φ̇) from the impulse model, the energy-ellipse construction and the "
        "normalised coordinates (w₁ → −e w₁, mapped back by Ĵ T) for the worked-example "
        f"geometry (inline tether, α = −90°, rim-tethered disk, R = {puck.radius:g} m), "
        "v_r⁻ = 1 m/s; the last row is critical point 4 of §5.9.",
        [
            "case",
            "v_r⁻ (m/s)",
            "φ̇⁻ (rad/s)",
            "impulse v_r⁺ (m/s)",
            "impulse φ̇⁺ (rad/s)",
            "ellipse v_r⁺ (m/s)",
            "ellipse φ̇⁺ (rad/s)",
            "normalised v_r⁺ (m/s)",
            "normalised φ̇⁺ (rad/s)",
            "max |difference|",
        ],
        rows,
    )
    a_axis = _f(elastic_pred.ellipse_before.semi_axis_velocity)
    b_axis = _f(elastic_pred.ellipse_before.semi_axis_spin)
    jac = np.asarray(frame.jacobian)
    metric = np.asarray(frame.metric)
    tissot = np.asarray(frame.tissot)
    geometry_table = Table(
        "Ellipse and coordinate change of this geometry (eqs. 5.11–5.13, 5.25, 5.28–5.29).",
        ["quantity", "value", "unit"],
        [
            ["semi-axis a = √(2KE/m) (eq. 5.11)", a_axis, "m/s"],
            ["semi-axis b = √(2KE/I) (eq. 5.12)", b_axis, "rad/s"],
            ["line of action tan γ = mℓ sin α / I (eq. 5.13)", slope, "(rad/s)/(m/s)"],
            ["Ĵ₁₂ = −ℓ sin α (eq. 5.24)", float(jac[0, 1]), "m"],
            ["Ĵ₂₁ = mℓ sin α / I (eq. 5.20)", float(jac[1, 0]), "1/m"],
            ["ℳ₁₁ (eq. 5.28)", float(metric[0, 0]), "kg"],
            ["ℳ₂₂ (eq. 5.28)", float(metric[1, 1]), "kg·m²"],
            ["ℳ₁₂ (zero: q̇₁ ⟂ q̇₂ in the mass metric)", float(metric[0, 1]), "kg·m"],
            ["T₁₁ = ℳ₁₁^(−½) (eq. 5.29)", float(tissot[0, 0]), "kg^−½"],
            ["T₂₂ = ℳ₂₂^(−½) (eq. 5.29)", float(tissot[1, 1]), "kg^−½·m⁻¹"],
        ],
    )
    e066 = checks.get("e=0.66", {})
    numbers: dict[str, Any] = {
        "puck": puck.to_dict(),
        "offset_angle_deg": _deg(alpha),
        "semi_axis_velocity": a_axis,
        "semi_axis_spin": b_axis,
        "line_of_action_slope": slope,
        "metric_off_diagonal": float(metric[0, 1]),
        "restitution_cases": checks,
        "spin_cases": spin_numbers,
        "critical_point_4_45deg": {
            "impulse_v_r": cp4.result.v_r,
            "impulse_omega": cp4.result.omega,
            "ellipse_v_r": cp4.predicted_v_r,
            "ellipse_omega": cp4.predicted_omega,
        },
        "max_difference": float(max(float(r[-1]) for r in rows)),
    }
    numbers["runtime_s"] = time.perf_counter() - t0
    paragraphs = [
        "In the (v_r, φ̇) plane the kinetic energy the tether can exchange, "
        "½ m v_r² + ½ I φ̇² (the ½ m v_θ² across the tether is untouched), has elliptic level "
        "sets with semi-axes a = √(2KE/m) and b = √(2KE/I) (eqs. 5.11–5.12), and every impulse "
        "moves the state along the line of action of slope mℓ sin α / I (eq. 5.13). The "
        "post-impact state of an elastic bounce is therefore the second intersection of the line "
        "through the pre-impact state, parallel to the line of action, with the ellipse (fig. "
        "5.9). For the worked example (v_r⁻ = 1 m/s, no spin) this gives "
        f"({elastic.after[0]:.4f} m/s, {elastic.after[1]:.3f} rad/s), printed as (0.33, 21.16).",
        "With a coefficient of restitution e the dissertation changes coordinates, "
        "(v_r, φ̇) = Ĵ (q̇₁, q̇₂), so that the impulse moves only q̇₁ (eqs. 5.16–5.25), and "
        "normalises them with the Tissot transform T = U Σ^(−½) Uᵀ of ℳ = Ĵᵀ M Ĵ (eqs. "
        "5.27–5.29). We find ℳ diagonal (off-diagonal "
        f"{numbers['metric_off_diagonal']:.1e}): in the normalised coordinates the ellipses are "
        "circles, ½|w|² = KE, and the line of action is horizontal (fig. 5.10). Restitution is "
        "then w₁ → −e w₁ with w₂ fixed: the post-impact state lies on the smaller ellipse of "
        "the family (fig. 5.11). For e = 0.66 we get "
        f"({e066.get('normalized_v_r', float('nan')):.4f} m/s, "
        f"{e066.get('normalized_omega', float('nan')):.3f} rad/s), printed (0.44, 17.57); in w "
        f"the ratio w₁⁺/w₁⁻ is {e066.get('w1_ratio', float('nan')):.4f} and w₂ changes by "
        f"{e066.get('w2_change', float('nan')):.1e}.",
        "Eq. (5.26) as printed maps (e q̇₁, q̇₂) back to the pre-impact state, i.e. it scales q̇₁ "
        "by +e without reversing it: for e = 0.66 it returns "
        f"({e066.get('eq_5_26_as_printed_v_r', float('nan')):.3f} m/s, "
        f"{e066.get('eq_5_26_as_printed_omega', float('nan')):.3f} rad/s), a state still "
        "approaching the tether, and the identity for e = 1. The construction the figures "
        "describe (the intersection on the far side, 'the point with opposite direction in "
        "q̇₁') is q̇₁ → −e q̇₁, which is Newton restitution at the attachment point.",
        "Non-zero pre-impact spin (critical point 4 of §5.9) only moves the start point: the "
        "same chord construction predicts the bounce, and all three routes — impulse model, "
        "ellipse intersection and normalised coordinates — agree to "
        f"{numbers['max_difference']:.1e} in every case of the table.",
    ]
    return Section(
        title="Energy ellipse, line of action and restitution (figs. 5.9–5.11)",
        paragraphs=paragraphs,
        tables=[table, geometry_table],
        figures=[
            FigureItem(
                "fig_5_9_5_11_energy_ellipse",
                fig,
                "Dissertation figs. 5.9–5.11 for the worked example (inline tether, offset "
                "perpendicular, rim-tethered disk, v_r⁻ = 1 m/s). (a) elastic: the chord through "
                "the pre-impact state (open circle) parallel to the line of action (blue dashed) "
                "meets the energy ellipse again at the post-impact state (filled). (b) the family "
                "of ellipses of post-impact energy for e = "
                + ", ".join(f"{e:g}" for e in restitutions)
                + "; blue arrows: the restitution coordinates q̇₁ (along the line of action) and "
                "q̇₂ (mass-orthogonal, unchanged). (c) elastic bounces from pre-impact spins "
                + ", ".join(f"{w:g}" for w in spins)
                + " rad/s, each on its own ellipse. (d) normalised Tissot coordinates: the "
                "ellipses become circles and the line of action horizontal; restitution maps "
                "w₁ → −e w₁ (equal aspect).",
            )
        ],
        numbers=numbers,
    )


# --- figs. 5.5, 5.12, 5.14, eqs. 5.30–5.31 -----------------------------------------------------


def _hybrid_sample(puck: Puck, rho: float, psi: float, alpha: float) -> tuple[Any, Tether]:
    length = Tether().length
    tether = Tether(length=length, stiffness=puck.mass * (rho * math.sin(psi) / length) ** 2)
    state = contact_state(puck, tether, psi, alpha)
    lead = 0.25
    start = state.copy()
    start[0] -= lead * state[3]
    start[1] -= lead * state[4]
    start[2] -= lead * state[5]
    run = simulate_hybrid(puck, tether, start, t_max=5.0, max_bounces=1)
    return run, tether


def spring_tether_study(quick: bool = False, puck: Puck | None = None) -> Section:
    """Full spring-tether model vs the impulse model (figs. 5.5, 5.12, 5.14; eqs. 5.30–5.31).

    Parameters
    ----------
    quick : bool
        A few ``ρ`` values, three restitutions and a 3×2 tether-error grid.
    puck : Puck, optional
        Defaults to the catalogue disk (rim attachment; fig. 5.5 and §5.7 use it tethered at
        its centre of mass).

    Returns
    -------
    Section
    """
    t0 = time.perf_counter()
    puck = Puck() if puck is None else puck
    center = puck.at_center()

    # fig. 5.5: convergence with ρ
    rho = np.geomspace(2.0, 5000.0, 6 if quick else 29)
    conv = [
        ("centre of mass (fig. 5.5)", convergence_study(rho, puck=center)),
        ("rim, α = 90°", convergence_study(rho, puck=puck, offset_angle=math.pi / 2)),
        ("rim, α = 45°", convergence_study(rho, puck=puck, offset_angle=math.pi / 4)),
    ]
    marks = convergence_study(np.array([100.0, 850.0]), puck=center)
    conv_rows: list[list[Any]] = []
    conv_numbers: dict[str, Any] = {}
    for label, st in conv:
        constant = float(st.error[-1] * st.rho[-1] / math.pi)
        conv_rows.append(
            [
                label,
                _deg(st.direction_impulse),
                _deg(float(st.direction_full[-1])),
                float(st.rho[-1]),
                constant,
                _deg(float(np.max(np.abs(st.error[st.rho >= 100.0])))),
            ]
        )
        conv_numbers[label] = {
            "rho": st.rho.tolist(),
            "error_rad": st.error.tolist(),
            "direction_impulse_deg": _deg(st.direction_impulse),
            "asymptotic_constant": constant,
        }
    fig_conv = convergence_figure(conv)
    conv_table = Table(
        "Bounce direction of the full spring-tether model against the impulse model on the 45° "
        "tether (|v⁻| = 1 m/s, L₀ = 1 m). The error decays as c·π/ρ; c is its value at the "
        "largest ρ (c = 1: the tether's rotation θ̇·T = π/ρ during the stretch).",
        [
            "attachment",
            "impulse direction (deg)",
            "full direction at largest ρ (deg)",
            "largest ρ",
            "c = error·ρ/π",
            "max |error| for ρ ≥ 100 (deg)",
        ],
        conv_rows,
    )

    # a sample trajectory
    rho_sample, psi_s, alpha_s = 100.0, TETHER_45, math.pi / 4
    run, tether_s = _hybrid_sample(puck, rho_sample, psi_s, alpha_s)
    rec = run.first_bounce
    imp = bounce(puck, psi_s, alpha_s)
    fig_traj = hybrid_trajectory_figure(
        run,
        impulse=imp,
        post_time=0.25,
        title=f"45° tether, rim, α = 45°, ρ = {rho_sample:g}",
    )
    traj_numbers = {
        "rho": rho_sample,
        "stiffness": tether_s.stiffness,
        "duration_s": rec.duration,
        "max_stretch_m": rec.max_stretch,
        "max_tension_N": rec.max_tension,
        "tether_rotation_deg": _deg(rec.tether_rotation),
        "bounce_direction_deg": _deg(rec.bounce_direction),
        "impulse_bounce_direction_deg": _deg(imp.bounce_direction),
        "speed_ratio": rec.speed_ratio,
        "impulse_speed_ratio": imp.speed_ratio,
        "omega": rec.omega,
        "impulse_omega": imp.omega,
        "kinetic_energy_ratio": rec.kinetic_energy_ratio,
    }

    # eqs. 5.30–5.31: realised vs requested restitution; fig. 5.12
    e_req = (
        np.array([0.3, 0.66, 1.0])
        if quick
        else np.array([0.2, 0.3, 0.4, 0.5, 0.6, 0.66, 0.7, 0.8, 0.9, 1.0])
    )
    k = Tether().stiffness
    corr_center, corr_offset, printed_center = [], [], []
    vr_sim, w_sim = [], []
    for e in e_req:
        ev = float(e)
        corr_center.append(
            simulate_bounce(center, Tether(restitution=ev), INLINE, 0.0).first_bounce.restitution
        )
        rec_off = simulate_bounce(puck, Tether(restitution=ev), INLINE, -math.pi / 2).first_bounce
        corr_offset.append(rec_off.restitution)
        vr_sim.append(rec_off.v_r)
        w_sim.append(rec_off.omega)
        c_printed = damping_coefficient_as_printed(ev, k, center.mass)
        printed_center.append(
            simulate_bounce(center, Tether(damping=c_printed), INLINE, 0.0).first_bounce.restitution
        )
    e_fine = np.linspace(0.05, 1.0, 96)
    printed_line = np.array(
        [
            restitution_from_damping_ratio(0.5 * damping_ratio_from_restitution(e, "length"))
            for e in e_fine
        ]
    )
    factor_only = np.array(
        [
            restitution_from_damping_ratio(damping_ratio_from_restitution(e, "length"))
            for e in e_fine
        ]
    )
    series = [
        RestitutionSeries(
            "corrected c = 2ζ(e)√(k m_eff), centred tether (sim.)",
            e_req,
            np.array(corr_center),
            "markers",
            "C0",
        ),
        RestitutionSeries(
            "corrected, rim tether α = −90° (sim.)", e_req, np.array(corr_offset), "markers", "C2"
        ),
        RestitutionSeries(
            "as printed c = ζ√(km), centred tether (sim.)",
            e_req,
            np.array(printed_center),
            "markers",
            "C3",
        ),
        RestitutionSeries("as printed (analytic)", e_fine, printed_line, "line", "C3"),
        RestitutionSeries(
            "c = 2ζ₅.₃₀√(km): factor 2 fixed, length-termination ζ (analytic)",
            e_fine,
            factor_only,
            "line",
            "C1",
        ),
    ]
    pred = ellipse_prediction(
        1.0,
        0.0,
        -math.pi / 2,
        mass=puck.mass,
        inertia=puck.inertia,
        attachment_radius=puck.attachment_radius,
        restitution_coefficient=e_fine,
    )
    fig_rest = restitution_figure(
        series,
        e_fine,
        np.asarray(pred.v_r),
        np.asarray(pred.omega),
        e_req,
        np.array(vr_sim),
        np.array(w_sim),
        geometry="worked example",
    )
    rest_rows: list[list[Any]] = []
    for i, e in enumerate(e_req):
        we = worked_example(float(e), puck)
        rest_rows.append(
            [
                float(e),
                corr_center[i],
                corr_offset[i],
                printed_center[i],
                we.v_r,
                vr_sim[i],
                we.omega,
                w_sim[i],
            ]
        )
    rest_table = Table(
        "Realised restitution of the spring–dashpot tether (k = 5·10⁴ N/m, inline tether) and, "
        "for the worked-example geometry (rim, α = −90°), the simulated post-impact state "
        "against the energy-ellipse prediction (fig. 5.12).",
        [
            "requested e",
            "realised, corrected, centred",
            "realised, corrected, rim α = −90°",
            "realised, as printed, centred",
            "ellipse v_r⁺ (m/s)",
            "simulated v_r⁺ (m/s)",
            "ellipse φ̇⁺ (rad/s)",
            "simulated φ̇⁺ (rad/s)",
        ],
        rest_rows,
    )

    # fig. 5.14: non-ideal tether
    if quick:
        angles_deg = np.array([5.0, 30.0, 60.0])
        durations = np.array([0.002, 0.006, 0.02])
    else:
        angles_deg = np.array([5.0, 10.0, 20.0, 30.0, 45.0, 60.0])
        durations = np.array([0.001, 0.002, 0.005, 0.01, 0.02, 0.05])
    terr = tether_error_study(np.radians(angles_deg), durations, puck=center)
    terr_printed = tether_error_study(
        np.radians(angles_deg), durations, puck=center, tangential_field="constant"
    )
    fig_err = tether_error_figure(terr, terr_printed)
    err_rows: list[list[Any]] = []
    tan_ratio = terr.estimate[..., 1] / terr.error[..., 1]
    for i, a in enumerate(angles_deg):
        for j in (0, durations.size - 1):
            err_rows.append(
                [
                    float(a),
                    1e3 * float(terr.duration[i, j]),
                    1e3 * float(terr.error[i, j, 0]),
                    1e3 * float(terr.error[i, j, 1]),
                    1e3 * float(terr.estimate[i, j, 1]),
                    1e3 * float(terr_printed.estimate[i, j, 1]),
                    float(tan_ratio[i, j]),
                    float(terr.relative_error[i, j]),
                ]
            )
    err_table = Table(
        "Position error of the stretching tether (centred tether, |v⁻| = 1 m/s, L₀ = 1 m) after "
        "the stretch, relative to the ideal virtual wall, against the Lie-bracket estimate "
        "(shortest and longest impact of the grid).",
        [
            "ψ (deg)",
            "duration T (ms)",
            "radial error, sim. (mm)",
            "tangential error, sim. (mm)",
            "tangential, Lie bracket (mm)",
            "tangential, eq. 5.33 as printed (mm)",
            "estimate / sim. (tangential)",
            "total relative discrepancy",
        ],
        err_rows,
    )
    numbers: dict[str, Any] = {
        "convergence": conv_numbers,
        "convergence_error_deg_at_rho_100": _deg(float(marks.error[0])),
        "convergence_error_deg_at_rho_850": _deg(float(marks.error[1])),
        "sample_trajectory": traj_numbers,
        "restitution": {
            "requested": e_req.tolist(),
            "corrected_center": [float(x) for x in corr_center],
            "corrected_offset": [float(x) for x in corr_offset],
            "printed_center": [float(x) for x in printed_center],
            "offset_v_r_sim": [float(x) for x in vr_sim],
            "offset_omega_sim": [float(x) for x in w_sim],
        },
        "tether_error": {
            "tether_angle_deg": angles_deg.tolist(),
            "nominal_duration_s": durations.tolist(),
            "tangential_ratio_estimate_over_sim": tan_ratio.tolist(),
            "relative_error": terr.relative_error.tolist(),
        },
    }
    numbers["runtime_s"] = time.perf_counter() - t0
    i066 = int(np.argmin(np.abs(e_req - 0.66)))
    c_cm = conv_numbers["centre of mass (fig. 5.5)"]["asymptotic_constant"]
    paragraphs = [
        "The full model (eqs. 5.1–5.6) is a hybrid system: free flight while the tether is "
        "slack, a tension-only linear spring while it is stretched, with the transitions found "
        "by event detection. Its accuracy relative to the impulse model is governed by "
        "ρ = √(k/m)·L₀/v_θ (eq. 5.9), the ratio of the spring frequency to the rate at which the "
        "tether turns. The dissertation shows (fig. 5.5, 45° tether at the centre of mass) that "
        "the two agree for ρ > 100 and that its experiment has ρ > 850.",
        "We find the bounce-direction error decays exactly like π/ρ — the angle the tether turns "
        f"during the stretch (c = {c_cm:.4f} at the largest ρ): "
        f"{numbers['convergence_error_deg_at_rho_100']:.2f}° at ρ = 100 and "
        f"{numbers['convergence_error_deg_at_rho_850']:.3f}° at ρ = 850. 'Converged for ρ > 100' "
        "therefore means an error below about 2°. For a rim attachment the error still decays "
        "as 1/ρ, but with an offset-dependent constant (c ≈ "
        + " and ".join(
            f"{conv_numbers[lbl]['asymptotic_constant']:.2f} ({lbl})" for lbl, _ in conv[1:]
        )
        + "): the puck also turns during the contact, which ρ does not measure. On soft "
        "tethers (ρ below about 25 for α = 90° and 55 for α = 45°) the rim-tethered contact "
        "lasts more than twice the spring half-period π√(m_eff/k) — the puck turns so far "
        "during the stretch that the tether keeps pulling — and the direction jumps to "
        "another branch, tens of degrees off.",
        "The sample trajectory (ρ = 100, rim attachment at α = 45°: the maximal-deceleration "
        f"configuration) stretches the tether by {1e3 * rec.max_stretch:.2f} mm for "
        f"{1e3 * rec.duration:.1f} ms with a peak tension of {rec.max_tension:.1f} N; the tether "
        f"turns {_deg(rec.tether_rotation):.2f}° meanwhile. The puck leaves at "
        f"{_deg(rec.bounce_direction):.2f}° (impulse model {_deg(imp.bounce_direction):.2f}°) "
        f"with speed ratio {rec.speed_ratio:.4f} ({imp.speed_ratio:.4f}) and spin "
        f"{rec.omega:.2f} rad/s ({imp.omega:.2f}) — this offset converges slowest (c ≈ 2.9), "
        f"so ρ = 100 still leaves a {abs(_deg(rec.bounce_direction - imp.bounce_direction)):.1f}° "
        "error. With v_r⁺ ≈ 0 and that spin the attachment point "
        "swings back out, and a second bounce would follow (cross in panel b).",
        "Dissipation (eqs. 5.30–5.31, fig. 5.12). Eq. (5.31) as printed, c = ζ√(km), is half "
        "the standard dashpot of damping ratio ζ = c/(2√(km)); moreover eq. (5.30) assumes the "
        "contact ends when the stretch returns to zero, whereas a tension-only tether goes slack "
        "earlier, when k·s + c·ṡ = 0. Requesting e = "
        f"{e_req[i066]:g} with the printed formula realises e = {printed_center[i066]:.3f} on a "
        f"centred inline tether; the corrected dashpot, c = 2ζ(e)√(k m_eff) with the "
        f"tension-termination ζ(e), realises {corr_center[i066]:.6f} (and "
        f"{corr_offset[i066]:.4f} for the rim attachment, where the puck turns during the "
        "contact). With it, the simulated post-impact state of the worked example matches the "
        f"energy-ellipse prediction: v_r⁺ = {vr_sim[i066]:.4f} vs "
        f"{worked_example(float(e_req[i066]), puck).v_r:.4f} m/s and φ̇⁺ = {w_sim[i066]:.3f} vs "
        f"{worked_example(float(e_req[i066]), puck).omega:.3f} rad/s, reproducing fig. 5.12.",
        "Non-ideal tether (§5.7, fig. 5.14). During a stretch of duration T the tether turns, "
        "so the puck leaves from a point other than the ideal virtual-wall one. The Lie bracket "
        "of the radial and tangential fields times the loop area (2T²/π²) predicts the "
        "tangential part of that error: with the angular-momentum tangential field the ratio "
        f"estimate/simulation is {float(np.min(tan_ratio)):.3f}–{float(np.max(tan_ratio)):.3f} "
        "over the grid, closest to 1 for short impacts; eq. (5.33) as printed (constant-speed "
        "field) gives half of it, and eq. (5.36) has the opposite sign for the convention of "
        "eq. (5.35). The bracket misses the radial curvature term −(v_θT)²/(2L₀), which grows "
        "with the tether angle: the total relative discrepancy rises from "
        f"{100 * float(np.min(terr.relative_error)):.0f}% at ψ = {angles_deg[0]:g}° to "
        f"{100 * float(np.max(terr.relative_error)):.0f}% at ψ = {angles_deg[-1]:g}°, while the "
        "tangential mismatch grows with T. This is the dissertation's conclusion (good for "
        "small tether angles and short impacts), made quantitative.",
    ]
    return Section(
        title="Full spring-tether model vs the impulse model (figs. 5.5, 5.12, 5.14)",
        paragraphs=paragraphs,
        tables=[conv_table, rest_table, err_table],
        figures=[
            FigureItem(
                "fig_5_5_convergence",
                fig_conv,
                "Dissertation fig. 5.5: (a) post-bounce direction of the full spring-tether model "
                "against ρ = √(k/m)L₀/v_θ on the 45° tether (dashed: impulse model); (b) its "
                "error, log–log, with the π/ρ reference (dotted). Centre-of-mass tether as in "
                "the dissertation, plus two rim attachments (the error constant depends on α). "
                "Vertical lines: ρ = 100 ('converged') and the experiment's ρ > 850.",
            ),
            FigureItem(
                "fig_hybrid_trajectory",
                fig_traj,
                "A full hybrid bounce (not a dissertation figure): rim-tethered disk on the 45° "
                f"tether at α = 45°, ρ = {rho_sample:g} (k = {tether_s.stiffness:.0f} N/m, "
                "L₀ = 1 m, |v⁻| = 1 m/s). (a) centre path (red while taut), attachment-point "
                "path (blue), tether at the slack→taut (green) and taut→slack (orange) "
                "instants; (b) zoom with puck outlines during the stretch; (c) tether stretch "
                "and tension against time; (d) centre velocity along/across the contact-time "
                "tether and spin through the contact, with the impulse-model post-impact values "
                "(dashed).",
            ),
            FigureItem(
                "fig_5_12_restitution",
                fig_rest,
                "Eqs. (5.30)–(5.31) and dissertation fig. 5.12: (a) restitution realised by the "
                "spring–dashpot tether against the requested e — the corrected dashpot "
                "realises it exactly on a centred inline tether, the printed one (c = ζ√(km)) "
                "dissipates far too little; (b) post-impact v_r⁺ and φ̇⁺ of the worked example "
                "(inline tether, rim, α = −90°) from the simulation (markers) and the energy "
                "ellipse (lines).",
            ),
            FigureItem(
                "fig_5_14_tether_error",
                fig_err,
                "Dissertation fig. 5.14: error of a stretching tether (centred, L₀ = 1 m, "
                "|v⁻| = 1 m/s) relative to the ideal virtual wall. (a) tangential error against "
                "the impact duration for each tether angle ψ: simulation (circles), Lie-bracket "
                "estimate (lines), eq. 5.33 as printed (dotted, half); (b) error components "
                "against ψ at one duration, with the radial curvature term the bracket omits; "
                "(c) total and (d) tangential relative discrepancy (%) over ψ × T.",
            ),
        ],
        numbers=numbers,
    )


# --- figs. 5.15–5.16 ---------------------------------------------------------------------------


def _deflection(sweep: BounceSweep) -> FloatArray:
    return np.asarray(sweep.deflection_deg, dtype=float)


def experiment_comparison_study(
    quick: bool = False, puck: Puck | None = None, spin_disturbance: float = 2.0
) -> Section:
    """Figs. 5.15–5.16: the predictions the air-table experiments were compared against.

    Parameters
    ----------
    quick : bool
        Coarser angle grids.
    puck : Puck, optional
        Defaults to the catalogue disk (rim attachment); the ring has ``I = m R²``.
    spin_disturbance : float
        Half-width (rad/s) of the pre-impact spin band of fig. 5.16, standing in for the
        "small rotational disturbance" the dissertation blames for part of its error.

    Returns
    -------
    Section
    """
    t0 = time.perf_counter()
    disk = Puck() if puck is None else puck
    ring = disk.with_inertia_ratio(1.0)
    center = disk.at_center()
    n = 91 if quick else 361
    beta = np.linspace(0.0, math.pi / 2, n)[1:]  # β = 0: grazing, no bounce
    psi = math.pi / 2 - beta
    restitutions = (1.0, 0.8, 0.66)
    tether_curves = []
    by_e: dict[float, FloatArray] = {}
    for e, colour, ls in zip(restitutions, ("C0", "C1", "C3"), ("-", "--", "-."), strict=True):
        d = _deflection(bounce_sweep(center, offset_angle=0.0, tether_angle=psi, **_e(e)))
        by_e[e] = d
        tether_curves.append(DeflectionCurve(f"centred tether, e = {e:g}", beta, d, colour, ls))
    alpha = np.linspace(0.0, math.pi, n)
    offset_curves = []
    offset_data: dict[str, FloatArray] = {}
    for name, p, colour in (("disk", disk, "C0"), ("ring", ring, "C2")):
        d1 = _deflection(bounce_sweep(p, offset_angle=alpha, tether_angle=TETHER_45))
        d2 = _deflection(
            bounce_sweep(
                p, offset_angle=alpha, tether_angle=TETHER_45, restitution_coefficient=0.66
            )
        )
        lo_hi = np.stack(
            [
                _deflection(bounce_sweep(p, offset_angle=alpha, tether_angle=TETHER_45, spin=s))
                for s in (-spin_disturbance, spin_disturbance)
            ]
        )
        band = (np.min(lo_hi, axis=0), np.max(lo_hi, axis=0))
        offset_data[name] = d1
        offset_data[f"{name}_e066"] = d2
        offset_curves.append(
            DeflectionCurve(
                f"{name}, e = 1 (band: pre-spin ±{spin_disturbance:g} rad/s)",
                alpha,
                d1,
                colour,
                "-",
                band,
            )
        )
        offset_curves.append(DeflectionCurve(f"{name}, e = 0.66", alpha, d2, colour, "--"))
    marks_beta = np.radians([15.0, 30.0, 45.0, 60.0, 75.0, 90.0])
    fig = experiment_comparison_figure(tether_curves, offset_curves)

    slope = float(np.polyfit(np.degrees(beta), by_e[1.0], 1)[0])
    t_rows: list[list[Any]] = []
    for b in np.degrees(marks_beta):
        row: list[Any] = [float(b), 2.0 * float(b)]
        for e in restitutions:
            row.append(
                bounce(
                    center, math.radians(90.0 - b), 0.0, restitution_coefficient=e
                ).deflection_deg
            )
        t_rows.append(row)
    t_table = Table(
        "Fig. 5.15 prediction: deflection of a puck tethered at its centre of mass against the "
        "tether angle β (from the normal to the velocity; ψ = 90° − β).",
        ["β (deg)", "2:1 line (deg)"] + [f"e = {e:g} (deg)" for e in restitutions],
        t_rows,
    )
    o_rows: list[list[Any]] = []
    for a in (0.0, 30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 180.0):
        ar = math.radians(a)
        o_rows.append(
            [
                a,
                bounce(disk, TETHER_45, ar).deflection_deg,
                bounce(disk, TETHER_45, ar, restitution_coefficient=0.66).deflection_deg,
                bounce(ring, TETHER_45, ar).deflection_deg,
                bounce(ring, TETHER_45, ar, restitution_coefficient=0.66).deflection_deg,
            ]
        )
    o_table = Table(
        "Fig. 5.16 prediction: deflection on the 45° tether against the offset angle α (rim "
        "attachment).",
        ["α (deg)", "disk, e = 1 (deg)", "disk, e = 0.66 (deg)", "ring, e = 1", "ring, e = 0.66"],
        o_rows,
    )
    dead_alpha = float(
        deadspin_offsets([disk.inertia_ratio], attachment_ratio=disk.attachment_ratio).lower[0]
    )
    dead = bounce(disk, INLINE, dead_alpha)
    conv850 = convergence_study(np.array([850.0]), puck=center)
    dead_table = Table(
        "Deadspin test (fig. 5.17): the impulse-model prediction for the disk with the impulse "
        "inline with the velocity and the pin at the radius of gyration (|v⁻| = 1 m/s).",
        ["quantity", "value", "unit"],
        [
            ["offset α = arcsin √(I/(mR²))", _deg(dead.offset_angle), "deg"],
            ["post-impact speed ratio", dead.speed_ratio, "–"],
            ["post-impact spin φ̇⁺", dead.omega, "rad/s"],
            ["time per revolution 2π/|φ̇⁺|", 2.0 * math.pi / abs(dead.omega), "s"],
            ["rotational share of KE⁺", dead.rotational_energy_fraction, "–"],
        ],
    )
    numbers: dict[str, Any] = {
        "data": "none: the dissertation's measurements are not available; predictions only",
        "centered_slope_deg_per_deg": slope,
        "centered_deflection_at_beta45_deg": {
            f"e={e:g}": bounce(center, TETHER_45, 0.0, restitution_coefficient=e).deflection_deg
            for e in restitutions
        },
        "disk_45deg_min_deflection_deg": float(np.min(offset_data["disk"])),
        "ring_45deg_min_deflection_deg": float(np.min(offset_data["ring"])),
        "disk_45deg_e066_min_deflection_deg": float(np.min(offset_data["disk_e066"])),
        "impulse_error_deg_at_rho_850": _deg(float(conv850.error[0])),
        "deadspin": {
            "alpha_deg": _deg(dead.offset_angle),
            "speed_ratio": dead.speed_ratio,
            "omega": dead.omega,
            "revolution_s": 2.0 * math.pi / abs(dead.omega),
        },
        "spin_disturbance_rad_s": float(spin_disturbance),
    }
    numbers["runtime_s"] = time.perf_counter() - t0
    at45 = numbers["centered_deflection_at_beta45_deg"]
    paragraphs = [
        "The dissertation's air-table experiments (§5.8: a puck launched by a pendulum hammer, "
        "filmed at 60 fps) are not available to us, so this section shows only the predictions "
        "they were compared against; nothing here is a measurement.",
        "Fig. 5.15: with the tether at the centre of mass the impulse model is a mirror "
        "reflection of the velocity in the virtual wall, so the deflection is twice the tether "
        "angle β measured from the normal to the velocity — the 2:1 line (fitted slope "
        f"{slope:.6f}). The dissertation attributes the small negative error of its data to "
        "dissipation in the tether; with restitution the prediction indeed falls below the line "
        f"(at β = 45°: {at45['e=0.8']:.1f}° for e = 0.8 and {at45['e=0.66']:.1f}° for "
        "e = 0.66, against 90°).",
        "Fig. 5.16: on the 45° tether with a rim attachment the deflection falls from 90° at "
        f"α = 0° to {numbers['disk_45deg_min_deflection_deg']:.1f}° (disk) or "
        f"{numbers['ring_45deg_min_deflection_deg']:.1f}° (ring) at α = 90° and rises back "
        "symmetrically. Dissipation lowers it further (dashed), and a pre-impact spin of "
        f"±{spin_disturbance:g} rad/s — a stand-in for the rotational disturbance from the "
        "hammer and the slack tether the dissertation mentions — shifts it by the shaded band, "
        "most near α = 90° where the moment arm is largest.",
        "The experiments ran at ρ > 850, where the full spring-tether model's bounce direction "
        f"differs from the impulse model by only {numbers['impulse_error_deg_at_rho_850']:.2f}°, "
        "so the impulse predictions are the right reference. For the deadspin test (fig. 5.17) "
        f"the model predicts zero translational speed and a spin of {abs(dead.omega):.1f} rad/s "
        f"(one revolution in {numbers['deadspin']['revolution_s']:.2f} s) for a 1 m/s approach "
        "with the pin at the radius of gyration, consistent with the reported puck that spins "
        "in place for more than a revolution.",
    ]
    return Section(
        title="Predictions for the air-table experiments (figs. 5.15–5.16)",
        paragraphs=paragraphs,
        tables=[t_table, o_table, dead_table],
        figures=[
            FigureItem(
                "fig_5_15_5_16_experiment_predictions",
                fig,
                "Predictions behind dissertation figs. 5.15–5.16 (no experimental data are "
                "available; curves only). (a) Centre-of-mass tether, tether angle varied: the "
                "elastic prediction is the 2:1 line (deflection = 2β); dissipation "
                "(e = 0.8, 0.66) bends it below, as the dissertation's data did (inset: "
                "deflection − 2β). (b) 45° tether, offset angle varied, disk and ring, elastic "
                "(solid, with the band of a ±"
                f"{spin_disturbance:g} rad/s pre-impact spin) and e = 0.66 (dashed).",
            )
        ],
        numbers=numbers,
    )


def _e(e: float) -> dict[str, float]:
    return {"restitution_coefficient": float(e)}


STUDIES: list[Study] = [
    Study(CHAPTERS[3], impulse_bounce_study),  # chapter 5
    Study(CHAPTERS[3], energy_ellipse_study),  # chapter 5
    Study(CHAPTERS[3], spring_tether_study),  # chapter 5
    Study(CHAPTERS[3], experiment_comparison_study),  # chapter 5
]
"""This module's report studies, in report order."""
