"""Fig. 6.8: the regions of vaulting, unsupported and aiming jumps over ``(α₁, ρ)`` (§6.5.4)."""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.jumping import STIFF_LIMIT_BOUNDARY, Jumper, vaulting_boundary
from geomotion.plots.jumping import region_map_figure
from geomotion.studies.jumping._common import (
    ERRATUM_6_2,
    alpha_grid,
    claims_paragraph,
    decimals,
    jump_type,
    rho_grid,
    sweep,
)
from geomotion.studies.section import Claim, FigureItem, Section, Table

__all__ = ["vaulting_region_study"]

_LIMIT_ATOL_DEG = 0.5
"""The dissertation prints the stiff-limit boundary as a whole degree (90°)."""


@functools.lru_cache(maxsize=4096)
def _boundary_deg(rho: float) -> float:
    """``α₁*(ρ)`` of the default jumper, deg (a root search: kept, asked once per grid point)."""
    return math.degrees(vaulting_boundary(Jumper.from_stiffness_ratio(float(rho))))


def _boundary_table(boundary_rhos: Sequence[float]) -> tuple[Table, dict[str, float]]:
    rows, bounds = [], {}
    for r in boundary_rhos:
        a_star = _boundary_deg(r)
        bounds[f"{r:g}"] = a_star
        j = Jumper.from_stiffness_ratio(float(r))
        aim = math.degrees(j.with_front_leg_angle(math.radians(a_star)).aim_angle)
        rows.append([r, decimals(a_star, 3), decimals(a_star - 90.0, 3), decimals(aim, 2)])
    table = Table(
        "Vaulting boundary α₁*(ρ) (L₃ = L₁ + L₂, α₂₀ = 2.2 rad)",
        ["ρ", "α₁* (deg)", "α₁* − 90° (deg)", "aim β at α₁* (deg)"],
        rows,
    )
    return table, bounds


def _grid_numbers(
    rows: Sequence[dict[str, Any]], configs: Sequence[dict[str, Any]]
) -> dict[str, Any]:
    """Type counts, falls and the agreement of the simulated starts with the boundary."""
    agree = total = 0
    counts: dict[str, int] = {}
    stiff_rho = max(float(c["stiffness_ratio"]) for c in configs)
    below_90_vault = above_90_lift = True
    stiff_vault_max = None
    for row, cfg in zip(rows, configs, strict=True):
        t = jump_type(row)
        counts[t] = counts.get(t, 0) + 1
        if "initial_front_reaction" not in row:
            continue
        alpha, rho = float(cfg["front_leg_angle_deg"]), float(cfg["stiffness_ratio"])
        loaded = row["initial_front_reaction"] > 0.0
        total += 1
        agree += int(loaded == (alpha < _boundary_deg(rho)))
        below_90_vault &= loaded or alpha > 90.0
        if rho == stiff_rho:
            above_90_lift &= not loaded or alpha <= 90.0
            if t == "vaulting":
                stiff_vault_max = max(alpha, stiff_vault_max or alpha)
    falls = [
        (float(c["stiffness_ratio"]), float(c["front_leg_angle_deg"]))
        for row, c in zip(rows, configs, strict=True)
        if jump_type(row) == "fall"
    ]
    return {
        "type_counts": counts,
        "grid_points": len(rows),
        "start_matches_boundary_fraction": agree / total if total else None,
        "fall_max_rho": max((f[0] for f in falls), default=None),
        "fall_max_alpha1_deg": max((f[1] for f in falls), default=None),
        "stiffest_rho": stiff_rho,
        "stiffest_max_vault_alpha1_deg": stiff_vault_max,
        "all_starts_below_90_load_front_foot": below_90_vault,
        "stiffest_starts_above_90_lift_off": above_90_lift,
    }


def _claims(numbers: dict[str, Any], bounds: dict[str, float]) -> list[Claim]:
    """The claims of §6.5.4 and fig. 6.8 from the grid and the boundary."""
    src = "§6.5.4, fig. 6.8"
    last = list(bounds)[-1]
    agree = numbers["start_matches_boundary_fraction"]
    stiff, vmax = numbers["stiffest_rho"], numbers["stiffest_max_vault_alpha1_deg"]
    return [
        Claim.numeric(
            "The vaulting/unsupported division converges to α₁ = 90° as ρ grows",
            src,
            dissertation=90.0,
            ours=bounds[last],
            atol=_LIMIT_ATOL_DEG,
            note=f"boundary α₁* at ρ = {last}, deg; it falls monotonically with ρ: "
            f"{numbers['boundary_monotone_decreasing']}",
        ),
        Claim.holds(
            "Even a high-stiffness (explosive) spring vaults at some angles",
            src,
            condition=vmax is not None,
            ours=f"at ρ = {stiff:g} the jump vaults for α₁ up to {vmax or math.nan:g}°",
        ),
        Claim.holds(
            "α₁ ≤ 90° vaults, α₁ > 90° gives an unsupported (aiming) jump in the stiff limit",
            "§6.5.4, fig. 6.9",
            condition=bool(
                numbers["all_starts_below_90_load_front_foot"]
                and numbers["stiffest_starts_above_90_lift_off"]
            ),
            ours=f"every grid start with α₁ ≤ 90° loads the front foot: "
            f"{numbers['all_starts_below_90_load_front_foot']}; at ρ = {stiff:g} every start "
            f"beyond 90° lifts it at once: {numbers['stiffest_starts_above_90_lift_off']}",
        ),
        Claim.holds(
            "The sign of the front foot's reaction at release tells a vault from an unsupported "
            "start",
            "§6.5.4, eq. (6.2)",
            condition=agree == 1.0,
            ours=f"the simulated first phase agrees with the sign of F_R at "
            f"{100.0 * (agree if agree is not None else math.nan):.1f}% of the grid points",
            corrected=True,
            note=f"with F_R = m((ÿ + g)x − ẍy)/L (erratum '{ERRATUM_6_2}')",
        ),
    ]


def _paragraphs(
    alphas: FloatArray, rhos: FloatArray, numbers: dict[str, Any], claims: list[Claim]
) -> list[str]:
    max_fall_rho = numbers["fall_max_rho"]
    falls = (
        f"Soft springs at small α₁ cannot lift the body before it falls onto the ground (falls up "
        f"to ρ = {max_fall_rho:.3g}); the dissertation does not discuss this region."
        if max_fall_rho is not None
        else "No start on the grid fell over before take-off."
    )
    return [
        "The vault and the unsupported jump are told apart by the vertical reaction on the front "
        "foot at release under a zero-displacement constraint (eq. 6.2; the printed formula adds "
        "g to ÿx and is not dimensionally consistent, so the moment balance about the rear foot, "
        "F_R = m((ÿ + g)x − ẍy)/L, is used). The boundary α₁*(ρ) is the root of F_R in α₁, "
        "found with Brent's method; the map is the jump type of full simulations on a "
        f"{alphas.size} × {rhos.size} grid (α₁ from {alphas[0]:g}° to {alphas[-1]:g}°, ρ from "
        f"{rhos[0]:g} to {rhos[-1]:g}).",
        claims_paragraph("Fig. 6.8.", claims),
        "Types on the grid: "
        + ", ".join(f"{k} {v}" for k, v in sorted(numbers["type_counts"].items()))
        + ". Beyond the boundary the jump is unsupported, and it is reported as aiming when it "
        "leaves within 1° of β. " + falls,
    ]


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
        ``ρ`` of the boundary table (increasing; the last one checks the stiff limit).

    Returns
    -------
    Section
        The region map, the boundary table, the grid's numbers and the claims of §6.5.4.
    """
    t0 = time.perf_counter()
    alphas, rhos = alpha_grid(quick), rho_grid(9 if quick else 33)
    configs = [
        {"stiffness_ratio": float(r), "front_leg_angle_deg": float(a), "hypothetical": False}
        for r in rhos
        for a in alphas
    ]
    rows = sweep(configs)
    types = [
        [jump_type(rows[i * alphas.size + j]) for j in range(alphas.size)] for i in range(rhos.size)
    ]
    b_rho = np.logspace(-1.0, 3.0, 41)
    fig = region_map_figure(alphas, rhos, types, b_rho, [_boundary_deg(r) for r in b_rho])
    table, bounds = _boundary_table(boundary_rhos)
    vals = list(bounds.values())
    numbers: dict[str, Any] = {
        "boundary_deg": bounds,
        "boundary_monotone_decreasing": bool(
            all(x >= y for x, y in zip(vals, vals[1:], strict=False))
        ),
        "stiff_limit_deg": math.degrees(STIFF_LIMIT_BOUNDARY),
        **_grid_numbers(rows, configs),
    }
    claims = _claims(numbers, bounds)
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Vaulting region over front-leg angle and stiffness",
        paragraphs=_paragraphs(alphas, rhos, numbers, claims),
        tables=[table],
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
        claims=claims,
    )
