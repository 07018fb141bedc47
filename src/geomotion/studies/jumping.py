"""Studies of chapter 6: the jumping-spider mechanism (figs. 6.4–6.8, §6.5 and §6.7).

Each function reproduces one analysis of the dissertation with :mod:`geomotion.jumping` and
returns a :class:`~geomotion.studies.section.Section` (paragraphs, tables, figures and JSON-safe
numbers) for the report. ``quick=True`` lowers the resolutions (a smoke test of the pipeline).

Conventions are those of :mod:`geomotion.jumping.model`: ``α₁`` is the front-leg angle at the
hip measured from the spring's line of action (0: the front leg along it, 90°: perpendicular),
``β`` the aim angle (the line of action's initial elevation, the launch of an ideal aiming jump),
``ρ = k / (m g (L₁ + L₂))`` (eq. 6.1 for the torsional knee spring). The dissertation's fixed
parameters are used: ``L₁ = L₂ = L₃ / 2`` (82.5 mm) and ``α₂₀ = 2.2 rad``. Angles in tables are
in degrees. The "hypothetical unsupported jump" is the same start with the front leg removed.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import GeomotionError
from geomotion.jumping import (
    STIFF_LIMIT_BOUNDARY,
    Jumper,
    jump_sweep_point,
    simulate_jump,
    vaulting_boundary,
)
from geomotion.plots.jumping import (
    FlatnessCurve,
    RegimeCurve,
    flatness_figure,
    regime_figure,
    region_map_figure,
    sample_jump_figure,
)
from geomotion.studies.section import CHAPTERS, FigureItem, Section, Study, Table
from geomotion.sweeps import run_sweep

__all__ = [
    "jump_regimes_study",
    "vaulting_region_study",
    "flatness_claim_study",
]


LEG = 2 * 0.0825
"""Default ``L₁ + L₂ = L₃``, m."""


def _safe_point(config: dict[str, Any], seed: int) -> dict[str, Any]:
    """:func:`jump_sweep_point`, with a failed simulation reported as jump type ``"error"``."""
    try:
        return jump_sweep_point(config, seed)
    except GeomotionError as exc:  # pragma: no cover - not met on the studies' grids
        return {"jump_type": "error", "success": False, "message": str(exc)}


def _sweep(configs: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    return run_sweep(_safe_point, list(configs), executor="serial", progress=False)


def _launch(row: dict[str, Any], prefix: str = "") -> float:
    """Launch angle (deg) in ``[−90°, 270°)``, NaN where the jump did not take off.

    Backward, downward launches (below ``−90°``) are unwrapped by ``+360°`` so that a launch
    angle sweeping past straight backwards (180°) stays continuous.
    """
    if not row.get(f"{prefix}success", False):
        return math.nan
    a = float(row[f"{prefix}launch_angle_deg"])
    return a + 360.0 if a < -90.0 else a


def _type(row: dict[str, Any]) -> str:
    t = str(row.get("jump_type", "error"))
    return t if t != "error" else "fall"


def _r(x: float, nd: int = 2) -> float | None:
    return None if not math.isfinite(x) else round(float(x), nd)


def _span(v: list[float] | None) -> str:
    return "—" if v is None else f"{v[0]:g}–{v[1]:g}"


def _curve(
    rows: Sequence[dict[str, Any]], x: FloatArray, title: str
) -> tuple[RegimeCurve, dict[str, Any]]:
    launch = np.array([_launch(r) for r in rows])
    hyp = np.array([_launch(r, "hypothetical_") for r in rows])
    aim = np.array([float(r["aim_angle_deg"]) for r in rows])
    types = [_type(r) for r in rows]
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
            [float(np.nanmin(launch[vault])), float(np.nanmax(launch[vault]))]
            if np.any(vault)
            else None
        ),
        "max_abs_hypothetical_minus_aim_deg": float(np.nanmax(np.abs(hyp - aim))),
        "median_vault_minus_hypothetical_deg": (
            float(np.nanmedian((launch - hyp)[vault])) if np.any(vault) else None
        ),
    }
    return RegimeCurve(title, xs, launch, types, hyp, aim), summary


# --- figs. 6.4–6.7 -------------------------------------------------------------------------------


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
    """
    t0 = time.perf_counter()
    alphas = np.arange(5.0, 175.1, 10.0 if quick else 2.5)
    rhos = np.logspace(-1.0, 3.0, 13 if quick else 41)
    lengths = np.linspace(0.05, 0.40, 12 if quick else 36)
    numbers: dict[str, Any] = {}

    # fig. 6.5: fixed L3, coarse rho, fine alpha1
    curves_a, sum_a = [], {}
    for rho in stiffness_ratios:
        rows = _sweep([{"stiffness_ratio": rho, "front_leg_angle_deg": a} for a in alphas])
        c, s = _curve(rows, alphas, f"ρ = {rho:g}, L₃ = {1e3 * LEG:.0f} mm")
        curves_a.append(c)
        sum_a[f"rho={rho:g}"] = s
    numbers["fig_6_5_alpha_sweep"] = sum_a

    # fig. 6.6: fixed L3, coarse alpha1, fine rho
    curves_b, sum_b = [], {}
    for a in front_leg_angles_deg:
        rows = _sweep([{"stiffness_ratio": r, "front_leg_angle_deg": a} for r in rhos])
        c, s = _curve(rows, rhos, f"α₁ = {a:g}°, L₃ = {1e3 * LEG:.0f} mm")
        s["distance_m_range"] = [float(rows[0]["distance"]), float(rows[-1]["distance"])]
        s["apex_height_m_range"] = [float(rows[0]["apex_height"]), float(rows[-1]["apex_height"])]
        curves_b.append(c)
        sum_b[f"alpha1={a:g}"] = s
    numbers["fig_6_6_rho_sweep"] = sum_b

    # fig. 6.7: fixed alpha1, coarse rho, fine L3
    a7 = length_study_angle_deg
    curves_c, sum_c = [], {}
    for rho in stiffness_ratios:
        rows = _sweep(
            [
                {"stiffness_ratio": rho, "front_leg_angle_deg": a7, "front_leg_length": L}
                for L in lengths
            ]
        )
        c, s = _curve(rows, lengths, f"ρ = {rho:g}, α₁ = {a7:g}°")
        launch = np.asarray(c.launch_deg, dtype=float)
        s["launch_at_shortest_deg"] = _r(float(launch[0]))
        s["launch_at_longest_deg"] = _r(float(launch[-1]))
        curves_c.append(c)
        sum_c[f"rho={rho:g}"] = s
    numbers["fig_6_7_length_sweep"] = sum_c

    # fig. 6.4: a sample vault
    sample_rho, sample_alpha = 5.0, 60.0
    sample = simulate_jump(
        Jumper.from_stiffness_ratio(sample_rho, front_leg_angle=math.radians(sample_alpha))
    )
    numbers["sample_vault"] = {
        "stiffness_ratio": sample_rho,
        "front_leg_angle_deg": sample_alpha,
        "jump_type": sample.jump_type,
        "phases": [p.to_dict() for p in sample.phases],
        "launch_angle_deg": sample.launch_angle_deg,
        "aim_angle_deg": sample.aim_angle_deg,
        "takeoff_speed": sample.takeoff_speed,
        "apex_height": sample.apex_height,
        "distance": sample.distance,
    }

    fig_a = regime_figure(
        curves_a,
        xlabel="front-leg angle α₁ (deg)",
        suptitle="Launch angle and type against front-leg angle (fig. 6.5)",
    )
    fig_b = regime_figure(
        curves_b,
        xlabel="stiffness ratio ρ",
        log_x=True,
        suptitle="Launch angle and type against stiffness (fig. 6.6)",
    )
    fig_c = regime_figure(
        curves_c,
        xlabel="front-leg length L₃ (m)",
        suptitle=f"Launch angle and type against front-leg length at α₁ = {a7:g}° (fig. 6.7)",
    )
    fig_s = sample_jump_figure(sample)

    # table: the 6.5 sweep at a few alpha1
    table_alphas = [a for a in (15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 150.0)]
    trows: list[list[Any]] = []
    for rho in stiffness_ratios:
        for a in table_alphas:
            j = Jumper.from_stiffness_ratio(rho, front_leg_angle=math.radians(a))
            res = simulate_jump(j)
            hyp = simulate_jump(j, front_leg=False)
            trows.append(
                [
                    rho,
                    a,
                    res.jump_type,
                    _r(res.launch_angle_deg, 1) if res.success else "—",
                    _r(res.aim_angle_deg, 1),
                    _r(hyp.launch_angle_deg, 1) if hyp.success else "—",
                    _r(res.takeoff_speed, 3) if res.success else "—",
                    _r(res.distance, 3) if res.success else "—",
                ]
            )
    table = Table(
        "Launch angle by front-leg angle and stiffness (L₃ = L₁ + L₂)",
        [
            "ρ",
            "α₁ (deg)",
            "type",
            "launch (deg)",
            "aim β (deg)",
            "unsupported (deg)",
            "take-off speed (m/s)",
            "distance (m)",
        ],
        trows,
    )

    hi = f"rho={stiffness_ratios[-1]:g}"
    lo = f"rho={stiffness_ratios[0]:g}"
    vr_hi = sum_a[hi]["vault_launch_range_deg"]
    vr_lo = sum_a[lo]["vault_launch_range_deg"]
    hyp_gap_hi = sum_a[hi]["max_abs_hypothetical_minus_aim_deg"]
    med_hi = sum_a[hi]["median_vault_minus_hypothetical_deg"]
    sw_hi = [s for s in sum_a[hi]["switches"] if s["from"] == "vaulting"]
    sw_lo = [s for s in sum_a[lo]["switches"] if s["from"] == "vaulting"]

    def _fmt_range(v: list[float] | None) -> str:
        return "—" if v is None else f"{v[0]:.1f}°–{v[1]:.1f}°"

    paragraphs = [
        "We simulate the jumper of §6.3 (point-mass body, two-segment rear leg with a torsional "
        "knee spring pre-loaded to α₂ = 2.2 rad, a freely pivoting front leg, L₁ = L₂ = L₃/2 = "
        "82.5 mm) from release through vaulting, unsupported and flight phases with event-detected "
        "transitions, and, as §6.5 does, fix one parameter, sample a second coarsely (one panel "
        "each) and a third finely (the x axis). Every panel shows the launch angle with the front "
        "leg (marker = jump type), the hypothetical unsupported jump from the same start with the "
        "front leg removed (dashed) and the aim direction β, the spring's initial line of action "
        "(dotted). Starts that fall over before take-off are marked on the lower edge; launch "
        "angles are in [−90°, 270°) (above 90°: backwards).",
        f"Fig. 6.5 (α₁ sweep). Jumps vault for α₁ up to the vaulting boundary and are unsupported "
        f"beyond it (at ρ = {stiffness_ratios[0]:g} the vault gives way near α₁ ≈ "
        f"{sw_lo[0]['x'] if sw_lo else math.nan:.0f}°, at ρ = {stiffness_ratios[-1]:g} near "
        f"{sw_hi[0]['x'] if sw_hi else math.nan:.0f}°). As in the dissertation, the hypothetical "
        f"unsupported jump converges on the aim direction as ρ grows (largest gap "
        f"{hyp_gap_hi:.1f}° at ρ = {stiffness_ratios[-1]:g}), and it is close to the vault at "
        f"low stiffness only near the boundary. Unlike the dissertation's reading, the vault does "
        f"not stay *below* the aiming line: its launch angle is almost independent of α₁ "
        f"({_fmt_range(vr_lo)} at ρ = {stiffness_ratios[0]:g}, {_fmt_range(vr_hi)} at ρ = "
        f"{stiffness_ratios[-1]:g}), so for small α₁ it leaves far *steeper* than the aim and "
        f"than the unsupported jump (median vault − unsupported {med_hi:.1f}° at the highest ρ). "
        "The front leg rotates the take-off velocity towards the perpendicular of the front leg; "
        "see the flatness study.",
        "Fig. 6.6 (ρ sweep). Increasing the stiffness raises take-off speed, height and distance "
        "at every α₁ (the table), and the unsupported jumps (large α₁) turn into aiming jumps. "
        "Small front-leg angles vault at every stiffness; at α₁ above 90° the vault only occurs "
        "at low ρ, where the boundary lies above α₁ (fig. 6.8).",
        f"Fig. 6.7 (L₃ sweep at α₁ = {a7:g}°, L₃ from {lengths[0]:g} to {lengths[-1]:g} m). A "
        "longer front leg steepens the launch at every stiffness, as §6.5.3 reports ("
        + "; ".join(
            f"ρ = {k.split('=')[1]}: {v['launch_at_shortest_deg']}° → "
            f"{v['launch_at_longest_deg']}°, types {', '.join(v['types'])}"
            for k, v in sum_c.items()
        )
        + "). "
        + (
            "At this front-leg angle the jump type does not change with L₃ in our model, unlike "
            "fig. 6.7(b): lengthening the front leg raises the aim β but α₁ stays below the "
            "vaulting boundary."
            if all(len(v["types"]) == 1 for v in sum_c.values())
            else "The jump type changes with L₃ at some stiffnesses, as in fig. 6.7(b)."
        ),
        f"Fig. 6.4-like sample (ρ = {sample_rho:g}, α₁ = {sample_alpha:g}°): "
        + " → ".join(f"{p.name} {1e3 * p.duration:.1f} ms" for p in sample.phases)
        + f" → flight; launch {sample.launch_angle_deg:.1f}° against an aim of "
        f"{sample.aim_angle_deg:.1f}°, take-off speed {sample.takeoff_speed:.2f} m/s, apex "
        f"{sample.apex_height:.3f} m, distance {sample.distance:.3f} m. The front foot carries "
        "load until its normal reaction vanishes (front lift-off), after which the rear leg "
        "alone finishes the push.",
    ]
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Jump regimes: launch angle against front-leg angle, stiffness and leg length",
        paragraphs=paragraphs,
        tables=[table],
        figures=[
            FigureItem(
                "fig_6_4_sample_vault",
                fig_s,
                f"A sample vault (ρ = {sample_rho:g}, α₁ = {sample_alpha:g}°, L₃ = L₁ + L₂): "
                "(a) legs at five instants from release to take-off (light to dark) with the body "
                "path coloured by phase; (b) the whole path; (c) ground reactions on both feet "
                "with the phases shaded.",
            ),
            FigureItem(
                "fig_6_5_launch_vs_front_leg_angle",
                fig_a,
                "Launch angle and jump type against the front-leg angle α₁ at low, medium and high "
                "stiffness, with the hypothetical unsupported jump (dashed) and the aim direction "
                "(dotted). The unsupported jump converges on the aim as ρ grows; the vault keeps "
                "a nearly constant launch angle.",
            ),
            FigureItem(
                "fig_6_6_launch_vs_stiffness",
                fig_b,
                "Launch angle and jump type against the stiffness ρ at small, medium and large "
                "front-leg angle.",
            ),
            FigureItem(
                "fig_6_7_launch_vs_front_leg_length",
                fig_c,
                f"Launch angle and jump type against the front-leg length L₃ at α₁ = {a7:g}° for "
                "low, medium and high stiffness. A longer front leg steepens the launch.",
            ),
        ],
        numbers=numbers,
    )


# --- fig. 6.8 ------------------------------------------------------------------------------------


def vaulting_region_study(
    quick: bool = False,
    boundary_rhos: Sequence[float] = (0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 1000.0, 10000.0),
) -> Section:
    """Fig. 6.8: the regions of vaulting, unsupported and aiming jumps over ``(α₁, ρ)``.

    Parameters
    ----------
    quick : bool
        A 10° × 9-value grid (default 2.5° × 33 values of ``ρ`` in ``[0.1, 1000]``).
    boundary_rhos : sequence of float
        ``ρ`` of the boundary table.

    Returns
    -------
    Section
    """
    t0 = time.perf_counter()
    alphas = np.arange(5.0, 175.1, 10.0 if quick else 2.5)
    rhos = np.logspace(-1.0, 3.0, 9 if quick else 33)
    configs = [
        {"stiffness_ratio": float(r), "front_leg_angle_deg": float(a), "hypothetical": False}
        for r in rhos
        for a in alphas
    ]
    rows = _sweep(configs)
    types = [
        [_type(rows[i * alphas.size + j]) for j in range(alphas.size)] for i in range(rhos.size)
    ]

    b_rho = np.logspace(-1.0, 3.0, 41)
    b_deg = np.array(
        [math.degrees(vaulting_boundary(Jumper.from_stiffness_ratio(float(r)))) for r in b_rho]
    )
    fig = region_map_figure(alphas, rhos, types, b_rho, b_deg)

    table_rows = []
    bounds: dict[str, float] = {}
    for r in boundary_rhos:
        j = Jumper.from_stiffness_ratio(float(r))
        a_star = math.degrees(vaulting_boundary(j))
        bounds[f"{r:g}"] = a_star
        aim = math.degrees(j.with_front_leg_angle(math.radians(a_star)).aim_angle)
        table_rows.append([r, _r(a_star, 3), _r(a_star - 90.0, 3), _r(aim, 2)])

    # consistency: the simulated start (vault or not) against the boundary
    agree = total = 0
    counts: dict[str, int] = {}
    for row, cfg in zip(rows, configs, strict=True):
        t = _type(row)
        counts[t] = counts.get(t, 0) + 1
        if "initial_front_reaction" not in row:
            continue
        a_star = math.degrees(
            vaulting_boundary(Jumper.from_stiffness_ratio(cfg["stiffness_ratio"]))
        )
        total += 1
        agree += int((row["initial_front_reaction"] > 0.0) == (cfg["front_leg_angle_deg"] < a_star))
    falls = [
        (float(c["stiffness_ratio"]), float(c["front_leg_angle_deg"]))
        for row, c in zip(rows, configs, strict=True)
        if _type(row) == "fall"
    ]
    max_fall_rho = max((f[0] for f in falls), default=None)
    vals = list(bounds.values())
    monotone = bool(all(x >= y for x, y in zip(vals, vals[1:], strict=False)))

    numbers: dict[str, Any] = {
        "boundary_deg": bounds,
        "boundary_monotone_decreasing": monotone,
        "stiff_limit_deg": math.degrees(STIFF_LIMIT_BOUNDARY),
        "type_counts": counts,
        "grid_points": len(rows),
        "start_matches_boundary_fraction": agree / total if total else None,
        "fall_max_rho": max_fall_rho,
        "fall_max_alpha1_deg": max((f[1] for f in falls), default=None),
    }
    r_lo, r_hi = boundary_rhos[0], boundary_rhos[-1]
    paragraphs = [
        "The vault and the unsupported jump are told apart by the vertical reaction on the front "
        "foot at release under a zero-displacement constraint (eq. 6.2; the printed formula adds "
        "g to ÿx and is not dimensionally consistent, so the moment balance about the rear foot, "
        "F_R = m((ÿ + g)x − ẍy)/L, is used). The boundary α₁*(ρ) is the root of F_R in α₁, "
        "found with Brent's method; the map is the jump type of full simulations on a "
        f"{alphas.size} × {rhos.size} grid (α₁ from {alphas[0]:g}° to {alphas[-1]:g}°, ρ from "
        f"{rhos[0]:g} to {rhos[-1]:g}).",
        f"The boundary falls monotonically from {bounds[f'{r_lo:g}']:.2f}° at ρ = {r_lo:g} to "
        f"{bounds[f'{r_hi:g}']:.4f}° at ρ = {r_hi:g}: it converges to α₁ = 90° as ρ grows, the "
        "limit §6.5.4 states (front leg perpendicular to the spring's line of action). Even an "
        "explosive spring vaults whenever α₁ < 90°, because the spring then pushes the body "
        "into the front leg; with a soft spring gravity's forward fall loads the front foot too, "
        "so vaulting extends past 90°.",
        f"The simulated starts agree with the boundary at "
        f"{100.0 * (agree / total if total else math.nan):.1f}% of the grid points. Beyond the "
        "boundary the jump is unsupported, and it becomes an aiming jump (within 1° of β) as ρ "
        "grows. "
        + (
            f"Soft springs at small α₁ cannot lift the body before it falls onto the ground "
            f"(falls up to ρ = {max_fall_rho:.3g}); the dissertation does not discuss this region."
            if max_fall_rho is not None
            else "No start on the grid fell over before take-off."
        ),
    ]
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Vaulting region over front-leg angle and stiffness",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Vaulting boundary α₁*(ρ) (L₃ = L₁ + L₂, α₂₀ = 2.2 rad)",
                ["ρ", "α₁* (deg)", "α₁* − 90° (deg)", "aim β at α₁* (deg)"],
                table_rows,
            )
        ],
        figures=[
            FigureItem(
                "fig_6_8_vaulting_region",
                fig,
                "Jump type of simulated jumps over the front-leg angle α₁ and the stiffness ratio "
                "ρ (log scale), with the vaulting boundary α₁*(ρ) where the initial front-foot "
                "reaction vanishes (solid) and its stiff limit α₁ = 90° (dashed).",
            )
        ],
        numbers=numbers,
    )


# --- §6.1 / §6.7: the flatness claim -------------------------------------------------------------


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
        ``ρ`` of the curves.
    sample_angles_deg : sequence of float
        ``α₁`` of the sample table, deg.

    Returns
    -------
    Section
    """
    t0 = time.perf_counter()
    alphas = np.arange(5.0, 175.1, 5.0 if quick else 1.0)
    curves: list[FlatnessCurve] = []
    per_rho: dict[str, Any] = {}
    table_rows: list[list[Any]] = []
    all_diff: list[float] = []
    for rho in stiffness_ratios:
        rows = _sweep([{"stiffness_ratio": rho, "front_leg_angle_deg": a} for a in alphas])
        launch = np.array([_launch(r) for r in rows])
        is_vault = np.array([_type(r) == "vaulting" for r in rows])
        vault = is_vault & (launch > 0.0) & (launch < 180.0)
        aim = np.array([float(r["aim_angle_deg"]) for r in rows])
        hyp = np.array([_launch(r, "hypothetical_") for r in rows])
        a_v = alphas[vault]
        d_aim = (launch - aim)[vault]
        d_hyp = (launch - hyp)[vault]
        curves.append(FlatnessCurve(float(rho), a_v, d_aim, d_hyp))
        all_diff += [float(x) for x in d_aim if math.isfinite(x)]
        flat = d_aim < 0.0
        below90 = a_v < 90.0
        i_min = int(np.nanargmin(d_aim)) if d_aim.size else -1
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
            "flatter_fraction_below_90": (
                float(np.mean(flat[below90])) if np.any(below90) else None
            ),
            "median_vault_minus_hypothetical_deg": (
                float(np.nanmedian(d_hyp)) if np.any(np.isfinite(d_hyp)) else None
            ),
            "vault_flatter_than_hypothetical_fraction": (
                float(np.mean(d_hyp[np.isfinite(d_hyp)] < 0.0))
                if np.any(np.isfinite(d_hyp))
                else None
            ),
        }
        per_rho[f"{rho:g}"] = entry
        table_rows.append(
            [
                rho,
                entry["vault_count"],
                _span(entry["vault_alpha1_range_deg"]),
                entry["flatter_count"],
                _span(entry["flatter_alpha1_range_deg"]),
                _r(entry["min_launch_minus_aim_deg"] or math.nan, 2),
                _r(entry["min_at_alpha1_deg"] or math.nan, 1),
                _r(entry["max_launch_minus_aim_deg"] or math.nan, 2),
                _r(entry["median_vault_minus_hypothetical_deg"] or math.nan, 2),
            ]
        )

    # map of launch - aim for vaults
    m_alpha = np.arange(5.0, 175.1, 10.0 if quick else 2.5)
    m_rho = np.logspace(-1.0, 3.0, 7 if quick else 25)
    mrows = _sweep(
        [
            {"stiffness_ratio": float(r), "front_leg_angle_deg": float(a), "hypothetical": False}
            for r in m_rho
            for a in m_alpha
        ]
    )
    z = np.full((m_rho.size, m_alpha.size), np.nan)
    for k, row in enumerate(mrows):
        if _type(row) == "vaulting" and 0.0 < _launch(row) < 180.0:
            z[k // m_alpha.size, k % m_alpha.size] = _launch(row) - float(row["aim_angle_deg"])
    flat_map = z[np.isfinite(z)] < 0.0
    fig = flatness_figure(curves, map_alpha_deg=m_alpha, map_rho=m_rho, map_launch_minus_aim_deg=z)

    # sample table (direct simulate_jump calls)
    samples: list[dict[str, Any]] = []
    s_rows: list[list[Any]] = []
    for rho in stiffness_ratios:
        for a in sample_angles_deg:
            j = Jumper.from_stiffness_ratio(rho, front_leg_angle=math.radians(a))
            res = simulate_jump(j)
            hyp_r = simulate_jump(j, front_leg=False)
            d = res.launch_angle_deg - res.aim_angle_deg if res.success else math.nan
            samples.append(
                {
                    "stiffness_ratio": float(rho),
                    "front_leg_angle_deg": float(a),
                    "jump_type": res.jump_type,
                    "launch_angle_deg": res.launch_angle_deg if res.success else None,
                    "aim_angle_deg": res.aim_angle_deg,
                    "hypothetical_launch_angle_deg": (
                        hyp_r.launch_angle_deg if hyp_r.success else None
                    ),
                    "launch_minus_aim_deg": d if math.isfinite(d) else None,
                }
            )
            s_rows.append(
                [
                    rho,
                    a,
                    res.jump_type,
                    _r(res.launch_angle_deg, 2) if res.success else "—",
                    _r(res.aim_angle_deg, 2),
                    _r(d, 2) if math.isfinite(d) else "—",
                    _r(hyp_r.launch_angle_deg, 2) if hyp_r.success else "—",
                ]
            )

    # verdict
    hi = per_rho[f"{stiffness_ratios[-1]:g}"]
    lo = per_rho[f"{stiffness_ratios[0]:g}"]
    overall_flat = float(np.mean(np.array(all_diff) < 0.0)) if all_diff else math.nan
    persists = bool(hi["flatter_fraction"] is not None and hi["flatter_fraction"] >= 0.5)
    supported = bool(overall_flat >= 0.5 and persists)
    verdict = "supported" if supported else "not supported in general (holds only in a narrow band)"
    numbers: dict[str, Any] = {
        "per_rho": per_rho,
        "samples": samples,
        "overall_flatter_fraction": overall_flat,
        "map_flatter_fraction": float(np.mean(flat_map)) if flat_map.size else None,
        "map_flatter_alpha1_range_deg": (
            [
                float(np.min(np.broadcast_to(m_alpha, z.shape)[np.isfinite(z) & (z < 0)])),
                float(np.max(np.broadcast_to(m_alpha, z.shape)[np.isfinite(z) & (z < 0)])),
            ]
            if np.any(np.isfinite(z) & (z < 0))
            else None
        ),
        "claim_supported": supported,
        "verdict": verdict,
    }

    def _rng(v: list[float] | None) -> str:
        if v is None:
            return "none"
        return f"α₁ = {v[0]:g}°" if v[0] == v[1] else f"α₁ = {v[0]:g}°–{v[1]:g}°"

    n_down = sum(int(e["downward_vault_count"]) for e in per_rho.values())
    down_rhos = [k for k, e in per_rho.items() if e["downward_vault_count"]]

    paragraphs = [
        "Claim (§6.1, §6.7): the vaulting leg lets the jumper launch along trajectories flatter "
        "than its initial aimed direction, and the effect persists as the spring stiffness "
        "grows, so it is geometric rather than a consequence of a slow energy release. We test "
        "it by comparing, for every vault, the launch angle with the aim angle β (the spring's "
        "initial line of action) and with the hypothetical unsupported jump from the same start, "
        f"over α₁ from {alphas[0]:g}° to {alphas[-1]:g}° at ρ = "
        + ", ".join(f"{r:g}" for r in stiffness_ratios)
        + ". Only vaults that take off upwards (launch between 0° and 180°) are compared: "
        f"{n_down} very soft vaults (at ρ = {', '.join(down_rhos) or '—'}) that tip over the "
        "front foot and leave downwards are left out, since a downward launch is not a flat jump.",
        f"Verdict: {verdict}. Over all simulated upward vaults only {100 * overall_flat:.1f}% "
        f"leave flatter than the aim. At ρ = {stiffness_ratios[-1]:g} the vault is flatter at "
        f"{hi['flatter_count']} of {hi['vault_count']} angles "
        f"({_rng(hi['flatter_alpha1_range_deg'])}, at most "
        f"{-min(hi['min_launch_minus_aim_deg'], 0.0):.2f}° flatter) and up to "
        f"{hi['max_launch_minus_aim_deg']:.1f}° steeper; at ρ = {stiffness_ratios[0]:g} it is "
        f"flatter at {lo['flatter_count']} of {lo['vault_count']} angles "
        f"({_rng(lo['flatter_alpha1_range_deg'])}, by up to "
        f"{-min(lo['min_launch_minus_aim_deg'], 0.0):.1f}° at α₁ = {lo['min_at_alpha1_deg']:g}°). "
        "So in this model vaults leave steeper than the aim for α₁ well below 90°, and "
        "noticeably flatter only at low stiffness with α₁ near and above 90°, where the slow "
        "release leaves gravity time to tip the body forward about the front foot (the "
        "mechanism §6.7 proposes); that band shrinks to α₁ = 90° as ρ grows.",
        "Why: during the vault the body moves on a circle about the front foot, so its velocity "
        "is perpendicular to the front leg, not along the spring's line of action. For small α₁ "
        "the front leg is nearly along the line of action and the perpendicular is steep: at "
        f"high ρ the vault's launch angle stays near {_hi_launch_text(samples, stiffness_ratios)} "
        "regardless of α₁, while the aim β falls with α₁. Compared with the hypothetical "
        f"unsupported jump the vault is steeper (median vault − unsupported "
        f"{hi['median_vault_minus_hypothetical_deg']:.1f}° at ρ = {stiffness_ratios[-1]:g}), the "
        "opposite of fig. 6.5's statement that the vault keeps a significantly lower angle.",
        "What does persist with ρ is the other half of the claim: vaults do not converge on the "
        "aiming behaviour as the spring stiffens (the unsupported jumps do, to within 1°), so the "
        "vault's launch direction is indeed a geometric effect of the front leg, but in this "
        "model that effect mostly raises, rather than flattens, the launch. The dissertation's "
        "own model parameters (mass, spring constant) and launch-angle convention are not "
        "printed, so a different definition of the aim direction could change this comparison.",
    ]
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Do vaults launch flatter than the aim? (§6.1, §6.7)",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Vault launch − aim over α₁, by stiffness",
                [
                    "ρ",
                    "vaults",
                    "vault α₁ (deg)",
                    "flatter than aim",
                    "flatter α₁ (deg)",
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
        figures=[
            FigureItem(
                "fig_6_flatness_claim",
                fig,
                "Vault launch angle minus the aim direction (a) and minus the hypothetical "
                "unsupported jump (b) against α₁, one line per stiffness ρ; (c) launch − aim over "
                "(α₁, ρ) for vaults (blue: flatter than the aim, zero contour in black). Vaults "
                "are flatter than the aim only in a band near α₁ ≈ 90° at low ρ.",
            )
        ],
        numbers=numbers,
    )


def _hi_launch_text(samples: Sequence[dict[str, Any]], rhos: Sequence[float]) -> str:
    """Text of the vault launch angles at the highest ``ρ`` over the sample angles (internal)."""
    vals = [
        s["launch_angle_deg"]
        for s in samples
        if s["stiffness_ratio"] == float(rhos[-1])
        and s["jump_type"] == "vaulting"
        and s["launch_angle_deg"] is not None
    ]
    if not vals:
        return "a constant"
    return f"{min(vals):.0f}°–{max(vals):.0f}°"


STUDIES: list[Study] = [
    Study(CHAPTERS[4], jump_regimes_study),  # chapter 6
    Study(CHAPTERS[4], vaulting_region_study),  # chapter 6
    Study(CHAPTERS[4], flatness_claim_study),  # chapter 6
]
"""This module's report studies, in report order."""
