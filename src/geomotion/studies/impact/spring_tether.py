"""Figs. 5.5, 5.12, 5.14 and eqs. 5.30–5.31: the full spring tether against the impulse model."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from geomotion.impact import (
    ConvergenceStudy,
    HybridResult,
    Puck,
    RestitutionStudy,
    Tether,
    TetherErrorStudy,
    bounce,
    contact_state,
    convergence_study,
    restitution_study,
    simulate_hybrid,
    tether_error_study,
    tether_stiffness,
    trajectory_view,
    worked_example,
)
from geomotion.plots.impact import (
    convergence_figure,
    hybrid_trajectory_figure,
    restitution_figure,
    tether_error_figure,
)
from geomotion.studies.impact._common import TETHER_45, claims_paragraph, deg
from geomotion.studies.impact._spring_text import FIGURE_CAPTIONS, paragraphs
from geomotion.studies.section import Claim, FigureItem, Section, Table

__all__ = ["spring_tether_study"]

CONVERGED_RHO = 100.0
"""``ρ`` above which the dissertation calls the full model converged (fig. 5.5)."""

EXPERIMENT_RHO = 850.0
"""The experiments' smallest ``ρ`` (§5.8)."""


def _convergence(puck: Puck, quick: bool) -> tuple[Figure, Table, dict[str, Any]]:
    """Fig. 5.5: bounce direction of the full model against ``ρ``, three attachments."""
    center = puck.at_center()
    rho = np.geomspace(2.0, 5000.0, 6 if quick else 29)
    conv: list[tuple[str, ConvergenceStudy]] = [
        ("centre of mass (fig. 5.5)", convergence_study(rho, puck=center)),
        ("rim, α = 90°", convergence_study(rho, puck=puck, offset_angle=math.pi / 2)),
        ("rim, α = 45°", convergence_study(rho, puck=puck, offset_angle=math.pi / 4)),
    ]
    marks = convergence_study(np.array([CONVERGED_RHO, EXPERIMENT_RHO]), puck=center)
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    for label, st in conv:
        constant = float(st.error[-1] * st.rho[-1] / math.pi)
        converged = np.abs(st.error[st.rho >= CONVERGED_RHO])
        rows.append(
            [
                label,
                deg(st.direction_impulse),
                deg(float(st.direction_full[-1])),
                float(st.rho[-1]),
                constant,
                deg(float(np.max(converged))),
            ]
        )
        numbers[label] = {
            "rho": st.rho.tolist(),
            "error_rad": st.error.tolist(),
            "direction_impulse_deg": deg(st.direction_impulse),
            "asymptotic_constant": constant,
        }
    table = Table(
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
        rows,
    )
    out = {
        "convergence": numbers,
        "convergence_error_deg_at_rho_100": deg(float(marks.error[0])),
        "convergence_error_deg_at_rho_850": deg(float(marks.error[1])),
    }
    return convergence_figure(conv), table, out


def _hybrid_sample(puck: Puck, rho: float, psi: float, alpha: float) -> tuple[HybridResult, Tether]:
    """A run started a quarter second before the slack→taut instant of the given geometry."""
    length = Tether().length
    k = float(tether_stiffness(rho, mass=puck.mass, length=length, v_theta=math.sin(psi)))
    tether = Tether(length=length, stiffness=k)
    state = contact_state(puck, tether, psi, alpha)
    start = state.copy()
    start[:3] -= 0.25 * state[3:]
    return simulate_hybrid(puck, tether, start, t_max=5.0, max_bounces=1), tether


def _sample(puck: Puck) -> tuple[Figure, dict[str, Any]]:
    """A sample trajectory: rim at α = 45° on the 45° tether, ρ = 100."""
    rho, psi, alpha = CONVERGED_RHO, TETHER_45, math.pi / 4
    run, tether = _hybrid_sample(puck, rho, psi, alpha)
    rec = run.first_bounce
    imp = bounce(puck, psi, alpha)
    fig = hybrid_trajectory_figure(
        trajectory_view(run, 0.25),
        impulse=imp,
        title=f"45° tether, rim, α = 45°, ρ = {rho:g}",
    )
    numbers = {
        "rho": rho,
        "stiffness": tether.stiffness,
        "duration_s": rec.duration,
        "max_stretch_m": rec.max_stretch,
        "max_tension_N": rec.max_tension,
        "tether_rotation_deg": deg(rec.tether_rotation),
        "bounce_direction_deg": deg(rec.bounce_direction),
        "impulse_bounce_direction_deg": deg(imp.bounce_direction),
        "speed_ratio": rec.speed_ratio,
        "impulse_speed_ratio": imp.speed_ratio,
        "omega": rec.omega,
        "impulse_omega": imp.omega,
        "kinetic_energy_ratio": rec.kinetic_energy_ratio,
    }
    return fig, numbers


def _restitution(puck: Puck, quick: bool) -> tuple[Figure, Table, RestitutionStudy]:
    """Eqs. 5.30–5.31 and fig. 5.12: realised against requested restitution."""
    e_req = [0.3, 0.66, 1.0] if quick else [0.2, 0.3, 0.4, 0.5, 0.6, 0.66, 0.7, 0.8, 0.9, 1.0]
    st = restitution_study(e_req, puck=puck)
    rows: list[list[Any]] = []
    for i, e in enumerate(st.requested):
        we = worked_example(float(e), puck)
        rows.append(
            [float(e), st.corrected_center[i], st.corrected_offset[i], st.printed_center[i]]
            + [we.v_r, st.v_r_sim[i], we.omega, st.omega_sim[i]]
        )
    table = Table(
        f"Realised restitution of the spring–dashpot tether (k = {st.stiffness:.0e} N/m, inline "
        "tether) and, for the worked-example geometry (rim, α = −90°), the simulated post-impact "
        "state against the energy-ellipse prediction (fig. 5.12).",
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
        rows,
    )
    return restitution_figure(st, geometry="worked example"), table, st


def _tether_error(center: Puck, quick: bool) -> tuple[Figure, Table, TetherErrorStudy, Any]:
    """Fig. 5.14: the stretching tether's position error against the Lie-bracket estimate."""
    if quick:
        angles_deg, durations = np.array([5.0, 30.0, 60.0]), np.array([0.002, 0.006, 0.02])
    else:
        angles_deg = np.array([5.0, 10.0, 20.0, 30.0, 45.0, 60.0])
        durations = np.array([0.001, 0.002, 0.005, 0.01, 0.02, 0.05])
    terr = tether_error_study(np.radians(angles_deg), durations, puck=center)
    printed = tether_error_study(
        np.radians(angles_deg), durations, puck=center, tangential_field="constant"
    )
    tan_ratio = terr.estimate[..., 1] / terr.error[..., 1]
    rows = [
        [
            float(a),
            1e3 * float(terr.duration[i, j]),
            1e3 * float(terr.error[i, j, 0]),
            1e3 * float(terr.error[i, j, 1]),
            1e3 * float(terr.estimate[i, j, 1]),
            1e3 * float(printed.estimate[i, j, 1]),
            float(tan_ratio[i, j]),
            float(terr.relative_error[i, j]),
        ]
        for i, a in enumerate(angles_deg)
        for j in (0, durations.size - 1)
    ]
    table = Table(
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
        rows,
    )
    return tether_error_figure(terr, printed), table, terr, tan_ratio


def _claims(n: dict[str, Any], rest: RestitutionStudy, puck: Puck) -> dict[str, Claim]:
    """The section's dissertation claims, each decided by its numbers."""
    conv = n["convergence"]["centre of mass (fig. 5.5)"]
    err = np.abs(np.asarray(conv["error_rad"]))
    i066 = int(np.argmin(np.abs(rest.requested - 0.66)))
    printed_miss = float(abs(rest.printed_center[i066] - rest.requested[i066]))
    corrected_miss = float(np.max(np.abs(rest.corrected_center - rest.requested)))
    we = worked_example(float(rest.requested[i066]), puck)
    fig_512 = max(
        abs(rest.v_r_sim[i066] - we.v_r), abs(rest.omega_sim[i066] - we.omega) * puck.radius
    )
    ratio = np.asarray(n["tether_error"]["tangential_ratio_estimate_over_sim"])
    rel = np.asarray(n["tether_error"]["relative_error"])
    return {
        "converged": Claim.holds(
            "the full spring-tether model agrees with the impulse model for ρ > 100",
            "§5.4, eq. (5.9), fig. 5.5",
            condition=bool(np.all(np.diff(err) < 0))
            and n["convergence_error_deg_at_rho_100"] < 2.0,
            ours=f"error {n['convergence_error_deg_at_rho_100']:.2f}° at ρ = 100, "
            f"{n['convergence_error_deg_at_rho_850']:.3f}° at ρ = 850, decreasing in ρ",
            dissertation="converged for ρ > 100",
        ),
        "damping": Claim.holds(
            "the dashpot of eqs. (5.30)–(5.31) realises the requested restitution",
            "eqs. (5.30)–(5.31)",
            condition=corrected_miss < 1e-6 and printed_miss > 0.1,
            ours=f"corrected dashpot misses by at most {corrected_miss:.1e}; as printed, "
            f"e = 0.66 → {rest.printed_center[i066]:.3f} (off by {printed_miss:.3f})",
            dissertation="c = ζ√(km) with ζ = −ln e/√(π² + ln² e)",
            corrected=True,
            note="errata Eq. (5.31), damping and Eq. (5.30), tension-only termination",
        ),
        "fig512": Claim.holds(
            "the damped simulation reproduces the energy-ellipse bounce of the worked example",
            "fig. 5.12",
            condition=fig_512 < 5e-3,
            ours=f"e = 0.66: v_r⁺ {rest.v_r_sim[i066]:.4f} vs {we.v_r:.4f} m/s, φ̇⁺ "
            f"{rest.omega_sim[i066]:.3f} vs {we.omega:.3f} rad/s",
            dissertation="simulation matches the ellipse prediction",
        ),
        "bracket": Claim.holds(
            "the Lie bracket estimates the tangential error of a stretching tether",
            "§5.7, eqs. (5.32)–(5.36), fig. 5.14",
            condition=bool(np.all(np.abs(ratio - 1.0) < 0.05)),
            ours=f"estimate/simulation {float(np.min(ratio)):.3f}–{float(np.max(ratio)):.3f}",
            dissertation="bracket × loop area predicts the error",
            corrected=True,
            note="erratum Eq. (5.36), bracket sign; angular-momentum tangential field (twice "
            "eq. 5.33's)",
        ),
        "small_angles": Claim.holds(
            "the estimate is good for small tether angles and short impacts only",
            "§5.7, fig. 5.14",
            condition=bool(np.all(np.diff(rel[:, 0]) > 0))
            and bool(np.all(np.abs(ratio[:, 0] - 1.0) <= np.abs(ratio[:, -1] - 1.0))),
            ours=f"total discrepancy {100 * float(np.min(rel)):.0f}%–"
            f"{100 * float(np.max(rel)):.0f}%, growing with ψ; tangential mismatch growing with T",
            dissertation="small tether angles and short impacts",
        ),
    }


def spring_tether_study(quick: bool = False, puck: Puck | None = None) -> Section:
    """Full spring-tether model vs the impulse model (figs. 5.5, 5.12, 5.14; eqs. 5.30–5.31).

    Parameters
    ----------
    quick : bool
        A few ``ρ`` values, three restitutions and a 3×3 tether-error grid.
    puck : Puck, optional
        Defaults to the catalogue disk (rim attachment; fig. 5.5 and §5.7 use it tethered at
        its centre of mass).

    Returns
    -------
    Section
    """
    t0 = time.perf_counter()
    puck = Puck() if puck is None else puck
    fig_conv, conv_table, numbers = _convergence(puck, quick)
    fig_traj, traj_numbers = _sample(puck)
    fig_rest, rest_table, rest = _restitution(puck, quick)
    fig_err, err_table, terr, tan_ratio = _tether_error(puck.at_center(), quick)
    numbers["sample_trajectory"] = traj_numbers
    numbers["restitution"] = {
        "requested": rest.requested.tolist(),
        "corrected_center": rest.corrected_center.tolist(),
        "corrected_offset": rest.corrected_offset.tolist(),
        "printed_center": rest.printed_center.tolist(),
        "offset_v_r_sim": rest.v_r_sim.tolist(),
        "offset_omega_sim": rest.omega_sim.tolist(),
    }
    numbers["tether_error"] = {
        "tether_angle_deg": np.degrees(terr.tether_angle).tolist(),
        "nominal_duration_s": terr.nominal_duration.tolist(),
        "tangential_ratio_estimate_over_sim": tan_ratio.tolist(),
        "relative_error": terr.relative_error.tolist(),
    }
    claims = _claims(numbers, rest, puck)
    numbers["claims"] = [c.to_dict() for c in claims.values()]
    numbers["runtime_s"] = time.perf_counter() - t0
    text = paragraphs(numbers, claims, rest, puck) + [claims_paragraph(list(claims.values()))]
    figures = (fig_conv, fig_traj, fig_rest, fig_err)
    return Section(
        title="Full spring-tether model vs the impulse model (figs. 5.5, 5.12, 5.14)",
        paragraphs=text,
        tables=[conv_table, rest_table, err_table],
        figures=[
            FigureItem(name, fig, caption(numbers))
            for (name, caption), fig in zip(FIGURE_CAPTIONS, figures, strict=True)
        ],
        numbers=numbers,
        claims=list(claims.values()),
    )
