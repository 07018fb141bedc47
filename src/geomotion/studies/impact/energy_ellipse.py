"""Figs. 5.9–5.11: the energy ellipse, the line of action and the normalised coordinates."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from geomotion.impact import (
    EllipseConstruction,
    Puck,
    bounce,
    critical_points,
    ellipse_construction,
    from_normalized,
    puck_kinetic_energy,
    restitution_by_coordinate_change,
)
from geomotion.plots.impact import energy_ellipse_figure
from geomotion.studies.impact._common import (
    INLINE,
    TETHER_45,
    claims_paragraph,
    deg,
    scalar,
    stated,
)
from geomotion.studies.section import Claim, FigureItem, Section, Table

__all__ = ["energy_ellipse_study"]

WORKED_OFFSET = -math.pi / 2
"""The worked example's offset (positive printed spin), rad."""


def _restitution_cases(
    puck: Puck, c: EllipseConstruction
) -> tuple[list[list[Any]], dict[str, Any]]:
    """Impulse model, ellipse intersection and normalised route for each ``e`` (fig. 5.11)."""
    kw = {"mass": puck.mass, "inertia": puck.inertia, "attachment_radius": puck.attachment_radius}
    frame, w0 = c.frame, c.normalized_before
    rows: list[list[Any]] = []
    checks: dict[str, Any] = {}
    for i, e in enumerate(float(x) for x in c.restitutions):
        res = bounce(puck, INLINE, c.offset_angle, speed=c.v_r, restitution_coefficient=e)
        ell_vr, ell_w = float(c.dissipative.v_r[i]), float(c.dissipative.omega[i])
        after_norm = from_normalized(np.array([-e * w0[0], w0[1]]), frame)
        vr_cc, w_cc = restitution_by_coordinate_change(
            c.v_r, 0.0, c.offset_angle, restitution_coefficient=e, **kw
        )
        # eq. (5.26) as printed: q̇₁ scaled by +e (no reversal)
        q = np.linalg.solve(frame.jacobian, np.array([c.v_r, 0.0]))
        printed = frame.jacobian @ np.array([e * q[0], q[1]])
        w_after = c.normalized_after[i]
        diff = max(
            abs(ell_vr - res.v_r),
            abs(ell_w - res.omega),
            abs(float(after_norm[0]) - res.v_r),
            abs(float(after_norm[1]) - res.omega),
            abs(scalar(vr_cc) - res.v_r),
            abs(scalar(w_cc) - res.omega),
        )
        rows.append(
            [f"e = {e:g}, φ̇⁻ = 0", c.v_r, 0.0, res.v_r, res.omega, ell_vr, ell_w]
            + [float(after_norm[0]), float(after_norm[1]), diff]
        )
        checks[f"e={e:g}"] = {
            "impulse_v_r": res.v_r,
            "impulse_omega": res.omega,
            "ellipse_v_r": ell_vr,
            "ellipse_omega": ell_w,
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
    return rows, checks


def _spin_cases(puck: Puck, c: EllipseConstruction) -> tuple[list[list[Any]], dict[str, Any]]:
    """Elastic bounces with pre-impact spin: impulse model against the ellipse (§5.9, point 4)."""
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    m, inertia = puck.mass, puck.inertia
    for i, w in enumerate(float(x) for x in c.spins):
        res = bounce(puck, INLINE, c.offset_angle, speed=c.v_r, spin=w)
        ell_vr, ell_w = float(c.spinning.v_r[i]), float(c.spinning.omega[i])
        diff = max(abs(ell_vr - res.v_r), abs(ell_w - res.omega))
        energy_pre = scalar(puck_kinetic_energy(c.v_r, 0.0, w, mass=m, inertia=inertia))
        energy_post = scalar(puck_kinetic_energy(res.v_r, 0.0, res.omega, mass=m, inertia=inertia))
        rows.append([f"e = 1, φ̇⁻ = {w:g} rad/s", c.v_r, w, res.v_r, res.omega, ell_vr, ell_w])
        rows[-1] += ["—", "—", diff]
        numbers[f"spin={w:g}"] = {
            "impulse_v_r": res.v_r,
            "impulse_omega": res.omega,
            "ellipse_v_r": ell_vr,
            "ellipse_omega": ell_w,
            "max_difference": diff,
            "energy_change": energy_post - energy_pre,
        }
    cp4 = critical_points(puck, TETHER_45).spin_prediction
    diff = max(abs(cp4.predicted_v_r - cp4.result.v_r), abs(cp4.predicted_omega - cp4.result.omega))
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
            diff,
        ]
    )
    numbers["critical_point_4_45deg"] = {
        "impulse_v_r": cp4.result.v_r,
        "impulse_omega": cp4.result.omega,
        "ellipse_v_r": cp4.predicted_v_r,
        "ellipse_omega": cp4.predicted_omega,
    }
    return rows, numbers


def _tables(puck: Puck, c: EllipseConstruction, rows: list[list[Any]]) -> list[Table]:
    a_axis = scalar(c.elastic.ellipse_before.semi_axis_velocity)
    b_axis = scalar(c.elastic.ellipse_before.semi_axis_spin)
    jac, metric, tissot = (
        np.asarray(x) for x in (c.frame.jacobian, c.frame.metric, c.frame.tissot)
    )
    cases = Table(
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
    geometry = Table(
        "Ellipse and coordinate change of this geometry (eqs. 5.11–5.13, 5.25, 5.28–5.29).",
        ["quantity", "value", "unit"],
        [
            ["semi-axis a = √(2KE/m) (eq. 5.11)", a_axis, "m/s"],
            ["semi-axis b = √(2KE/I) (eq. 5.12)", b_axis, "rad/s"],
            ["line of action tan γ = mℓ sin α / I (eq. 5.13)", c.slope, "(rad/s)/(m/s)"],
            ["Ĵ₁₂ = −ℓ sin α (eq. 5.24)", float(jac[0, 1]), "m"],
            ["Ĵ₂₁ = mℓ sin α / I (eq. 5.20)", float(jac[1, 0]), "1/m"],
            ["ℳ₁₁ (eq. 5.28)", float(metric[0, 0]), "kg"],
            ["ℳ₂₂ (eq. 5.28)", float(metric[1, 1]), "kg·m²"],
            ["ℳ₁₂ (zero: q̇₁ ⟂ q̇₂ in the mass metric)", float(metric[0, 1]), "kg·m"],
            ["T₁₁ = ℳ₁₁^(−½) (eq. 5.29)", float(tissot[0, 0]), "kg^−½"],
            ["T₂₂ = ℳ₂₂^(−½) (eq. 5.29)", float(tissot[1, 1]), "kg^−½·m⁻¹"],
        ],
    )
    return [cases, geometry]


def _claims(n: dict[str, Any], printed: dict[float, tuple[float, float]]) -> dict[str, Claim]:
    """The section's dissertation claims, from its numbers."""
    cases = n["restitution_cases"]
    elastic, lossy = cases["e=1"], cases["e=0.66"]
    w1_ok = all(
        abs(v["w1_ratio"] + float(k.split("=")[1])) < 1e-12 and abs(v["w2_change"]) < 1e-12
        for k, v in cases.items()
    )
    as_printed_approaches = lossy["eq_5_26_as_printed_v_r"] > lossy["ellipse_v_r"] + 0.1
    spin = n["spin_cases"]
    spin_diff = max(v["max_difference"] for v in spin.values() if "max_difference" in v)
    return {
        "elastic_vr": Claim.numeric(
            "energy ellipse, elastic worked example: v_r⁺",
            "§5.6.1, fig. 5.9",
            dissertation=printed[1.0][0],
            ours=elastic["ellipse_v_r"],
            atol=0.005,
        ),
        "elastic_w": Claim.numeric(
            "energy ellipse, elastic worked example: φ̇⁺ (rad/s)",
            "§5.6.1, fig. 5.9",
            dissertation=printed[1.0][1],
            ours=elastic["ellipse_omega"],
            atol=0.005,
        ),
        "lossy_w": Claim.numeric(
            "normalised coordinates, e = 0.66: φ̇⁺ (rad/s)",
            "§5.6.2, figs. 5.10–5.11",
            dissertation=printed[0.66][1],
            ours=lossy["normalized_omega"],
            atol=0.005,
        ),
        "diagonal": Claim.holds(
            "the metric ℳ = ĴᵀMĴ of the restitution coordinates is diagonal",
            "eq. (5.28)",
            condition=abs(n["metric_off_diagonal"]) < 1e-12,
            ours=f"off-diagonal entry {n['metric_off_diagonal']:.1e} kg·m",
            dissertation="ℳ diagonal",
        ),
        "circles": Claim.holds(
            "in the normalised coordinates restitution is w₁ → −e w₁ with w₂ unchanged",
            "eqs. (5.27)–(5.29), fig. 5.10",
            condition=w1_ok,
            ours="w₁⁺/w₁⁻ = "
            + ", ".join(f"{v['w1_ratio']:.4f}" for v in cases.values())
            + " for e = "
            + ", ".join(k.split("=")[1] for k in cases),
            dissertation="energy ellipses become circles; the impulse moves w₁ only",
        ),
        "eq526": Claim.holds(
            "the coordinate change of eq. (5.26) maps the pre- to the post-impact state",
            "eq. (5.26)",
            condition=n["max_difference"] < 1e-9 and as_printed_approaches,
            ours=f"with −e q̇₁ all routes agree to {n['max_difference']:.1e}; as printed (+e q̇₁) "
            f"e = 0.66 gives v_r = {lossy['eq_5_26_as_printed_v_r']:.3f} m/s, still approaching",
            dissertation="(v_r⁺, φ̇⁺) = Ĵ(e q̇₁, q̇₂)",
            corrected=True,
            note="erratum Eq. (5.26), coordinate change",
        ),
        "spin": Claim.holds(
            "with pre-impact spin the ellipse construction still predicts the bounce",
            "§5.9, critical point 4",
            condition=spin_diff < 1e-9,
            ours=f"largest difference {spin_diff:.1e} over {len(spin)} spins",
            dissertation="prediction with non-zero spin",
        ),
    }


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
        Coefficients of restitution of the family of ellipses (fig. 5.11); must hold 1 and 0.66
        (the printed cases).
    spins : tuple of float
        Pre-impact spins (rad/s) of the spin panel (critical point 4).

    Returns
    -------
    Section
    """
    del quick
    from geomotion.impact import PRINTED_WORKED_EXAMPLE

    t0 = time.perf_counter()
    puck = Puck() if puck is None else puck
    kw = {"mass": puck.mass, "inertia": puck.inertia, "attachment_radius": puck.attachment_radius}
    c = ellipse_construction(WORKED_OFFSET, v_r=1.0, restitutions=restitutions, spins=spins, **kw)
    rows, checks = _restitution_cases(puck, c)
    spin_rows, spin_numbers = _spin_cases(puck, c)
    cp4 = spin_numbers.pop("critical_point_4_45deg")
    rows += spin_rows
    numbers: dict[str, Any] = {
        "puck": puck.to_dict(),
        "offset_angle_deg": deg(WORKED_OFFSET),
        "semi_axis_velocity": scalar(c.elastic.ellipse_before.semi_axis_velocity),
        "semi_axis_spin": scalar(c.elastic.ellipse_before.semi_axis_spin),
        "line_of_action_slope": c.slope,
        "metric_off_diagonal": float(np.asarray(c.frame.metric)[0, 1]),
        "restitution_cases": checks,
        "spin_cases": spin_numbers,
        "critical_point_4_45deg": cp4,
        "max_difference": float(max(float(r[-1]) for r in rows)),
    }
    claims = _claims(numbers, PRINTED_WORKED_EXAMPLE)
    numbers["claims"] = [x.to_dict() for x in claims.values()]
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Energy ellipse, line of action and restitution (figs. 5.9–5.11)",
        paragraphs=_paragraphs(numbers, claims),
        tables=_tables(puck, c, rows),
        figures=[_figure(c, restitutions, spins)],
        numbers=numbers,
        claims=list(claims.values()),
    )


def _paragraphs(n: dict[str, Any], claims: dict[str, Claim]) -> list[str]:
    lossy = n["restitution_cases"]["e=0.66"]
    return [
        "In the (v_r, φ̇) plane the kinetic energy the tether can exchange, "
        "½ m v_r² + ½ I φ̇² (the ½ m v_θ² across the tether is untouched), has elliptic level "
        "sets with semi-axes a = √(2KE/m) and b = √(2KE/I) (eqs. 5.11–5.12), and every impulse "
        "moves the state along the line of action of slope mℓ sin α / I (eq. 5.13). The "
        "post-impact state of an elastic bounce is therefore the second intersection of the line "
        "through the pre-impact state, parallel to the line of action, with the ellipse (fig. "
        f"5.9). For the worked example (v_r⁻ = 1 m/s, no spin) this gives v_r⁺ = "
        f"{stated(claims['elastic_vr'])} m/s and φ̇⁺ = {stated(claims['elastic_w'], '.5g')} rad/s.",
        "With a coefficient of restitution e the dissertation changes coordinates, "
        "(v_r, φ̇) = Ĵ (q̇₁, q̇₂), so that the impulse moves only q̇₁ (eqs. 5.16–5.25), and "
        "normalises them with the Tissot transform T = U Σ^(−½) Uᵀ of ℳ = Ĵᵀ M Ĵ (eqs. "
        f"5.27–5.29). We find ℳ diagonal ({claims['diagonal'].ours}): in the normalised "
        "coordinates the ellipses are circles, ½|w|² = KE, and the line of action is horizontal "
        "(fig. 5.10). Restitution is then w₁ → −e w₁ with w₂ fixed "
        f"({claims['circles'].ours}): the post-impact state lies on the smaller ellipse of the "
        f"family (fig. 5.11). For e = 0.66 we get v_r⁺ = {lossy['normalized_v_r']:.4f} m/s and "
        f"φ̇⁺ = {stated(claims['lossy_w'], '.5g')} rad/s.",
        "Eq. (5.26) as printed maps (e q̇₁, q̇₂) back to the pre-impact state, i.e. it scales q̇₁ "
        "by +e without reversing it: for e = 0.66 it returns "
        f"({lossy['eq_5_26_as_printed_v_r']:.3f} m/s, {lossy['eq_5_26_as_printed_omega']:.3f} "
        "rad/s), a state still approaching the tether, and the identity for e = 1. The "
        "construction the figures describe (the intersection on the far side, 'the point with "
        "opposite direction in q̇₁') is q̇₁ → −e q̇₁, which is Newton restitution at the "
        f"attachment point ({claims['eq526'].verdict}).",
        "Non-zero pre-impact spin (critical point 4 of §5.9) only moves the start point: the "
        "same chord construction predicts the bounce, and all three routes — impulse model, "
        f"ellipse intersection and normalised coordinates — agree to {n['max_difference']:.1e} "
        "in every case of the table.",
        claims_paragraph(list(claims.values())),
    ]


def _figure(
    c: EllipseConstruction, restitutions: tuple[float, ...], spins: tuple[float, ...]
) -> FigureItem:
    return FigureItem(
        "fig_5_9_5_11_energy_ellipse",
        energy_ellipse_figure(c, geometry="inline tether, α = −90°"),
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
