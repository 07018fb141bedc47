"""§4.7.4: the hydrodynamically coupled three-link swimmer (boundary-element ideal fluid).

:func:`coupled_flow_study` validates the boundary-element added mass against the analytic
ellipse, and compares the coupled swimmer's curvature and displacement with the decoupled
model's (eq. 4.42).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from geomotion.locomotion import (
    CircleGait,
    build_connection,
    constraint_curvature,
    exact_displacement,
    shape_grid,
)
from geomotion.mechanics.media import ellipse_added_mass_diagonal
from geomotion.mechanics.potential_flow import ellipse_chain_added_mass
from geomotion.plots.locomotion import plot_ccf
from geomotion.studies.section import Claim, FigureItem, Section, Table, rounded
from geomotion.systems.locomotors import get_locomotor

__all__ = ["coupled_flow_study"]

#: gaits about the straight shape, where the two models are compared (table rows)
_STRAIGHT = ("clockwise circle r = 1", "clockwise circle r = 0.5")


def _coupled_claims(
    numbers: dict[str, Any], dd: np.ndarray, dc: np.ndarray
) -> tuple[list[Claim], list[float]]:
    """Same curvature signs and motion directions (§4.7.4); which model moves further."""
    big = np.abs(dd) > 0.1 * np.max(np.abs(dd), axis=(0, 1))
    agree = float(np.mean(np.sign(dd[big]) == np.sign(dc[big])))
    gaits = numbers["gaits"]
    same_way = all(np.sign(g["decoupled"][0]) == np.sign(g["coupled"][0]) for g in gaits.values())
    less = [
        100 * (1 - np.hypot(*gaits[k]["coupled"][:2]) / np.hypot(*gaits[k]["decoupled"][:2]))
        for k in _STRAIGHT
    ]
    claims = [
        Claim.holds(
            "the decoupled model is not precise but gives the coupled model's behaviour",
            "§4.7.4, fig. 4.10",
            condition=agree > 0.95 and same_way,
            ours=f"{100 * agree:.0f} % of the strong curvature has the same sign; the x "
            f"motion has the same sign for every gait: {same_way}",
            dissertation="a good qualitative comparison",
        ),
        Claim.holds(
            "the hydrodynamically decoupled model produces smaller net motion than the coupled",
            "ch. 4 (Kanso and Melli)",
            condition=all(v < 0 for v in less),
            ours="coupled moves " + ", ".join(f"{v:.1f} % less" for v in less),
            dissertation="decoupled moves less",
            note="here the links shield each other's sway added mass",
        ),
    ]
    return claims, less


def _validation(a: float, b: float, density: float) -> tuple[list[list[Any]], Any, list[float]]:
    """BEM added mass of one ellipse against the closed form, for doubling panel counts."""
    a, b = 0.45, 0.05
    exact = ellipse_added_mass_diagonal(a, b, density)
    validation = []
    errors: list[float] = []
    previous = None
    for panels in (24, 48, 96, 192):
        bem = np.diag(
            ellipse_chain_added_mass(np.zeros((1, 2)), np.zeros(1), [[a, b]], density, panels)
        )
        error = np.abs(bem - exact) / exact
        validation.append(
            [
                panels,
                *(rounded(v, 4) for v in bem),
                rounded(float(error.max()), 3),
                "" if previous is None else rounded(previous / float(error.max()), 3),
            ]
        )
        previous = float(error.max())
        errors.append(previous)
    return validation, exact, errors


def _curvature_panels(axes_: Any, dd: np.ndarray, dc: np.ndarray) -> Figure:
    """Fig. 4.10: decoupled (top) and coupled (bottom) D_x, D_y, D_θ."""
    fig = Figure(figsize=(11.0, 7.4), layout="compressed")
    panels_ax = fig.subplots(2, 3)
    labels = ("D_x (m/rad²)", "D_y (m/rad²)", "D_θ (rad/rad²)")
    for col in range(3):
        for row, (data, title) in enumerate(((dd, "decoupled"), (dc, "coupled"))):
            ax = panels_ax[row, col]
            plot_ccf(ax, axes_, data[..., col], label=labels[col])
            ax.set_title(
                f"({'abcdef'[3 * row + col]}) {title} {labels[col].split()[0]}",
                loc="left",
                fontsize=10,
            )
            ax.set_xlabel("α1 (rad)")
            ax.set_ylabel("α2 (rad)")
    fig.suptitle(
        "Three-link swimmer in an ideal fluid: decoupled (eq. 4.42) and coupled "
        "(BEM, eqs. 4.43–4.48)"
    )
    return fig


def coupled_flow_study(quick: bool = False) -> Section:
    """BEM validation and the hydrodynamically coupled against the decoupled swimmer.

    Parameters
    ----------
    quick : bool
        A 21-point curvature grid instead of 41.

    Returns
    -------
    Section
        With the claims of §4.7.4 (the decoupled model is qualitatively right) and of Kanso
        and Melli (the coupled model moves further).
    """
    t0 = time.perf_counter()
    a, b = 0.45, 0.05
    validation, exact, errors = _validation(a, b, 1.0)
    coupled = build_connection(get_locomotor("high-re-swimmer-coupled"))
    decoupled = build_connection(get_locomotor("high-re-swimmer"))
    grid = 21 if quick else 41
    axes_, mesh = shape_grid([coupled.shape_range] * 2, grid)
    dc = constraint_curvature(coupled.values(mesh))[..., 0]
    dd = constraint_curvature(decoupled.values(mesh))[..., 0]
    fig = _curvature_panels(axes_, dd, dc)
    gaits = [
        ("clockwise circle r = 1", CircleGait([0, 0], 1.0, clockwise=True)),
        ("clockwise circle r = 0.5", CircleGait([0, 0], 0.5, clockwise=True)),
        ("corner circle (1, 1), r = 0.6", CircleGait([1.0, 1.0], 0.6)),
    ]
    rows = []
    numbers: dict[str, Any] = {"validation": validation, "gaits": {}}
    for label, gait in gaits:
        g_c, g_d = exact_displacement(coupled, gait), exact_displacement(decoupled, gait)
        rows.append([label, *(rounded(v) for v in g_d), *(rounded(v) for v in g_c)])
        numbers["gaits"][label] = {"decoupled": g_d.tolist(), "coupled": g_c.tolist()}
    numbers["ccf_peak_decoupled"] = np.max(np.abs(dd), axis=(0, 1)).tolist()
    numbers["ccf_peak_coupled"] = np.max(np.abs(dc), axis=(0, 1)).tolist()
    claims, less = _coupled_claims(numbers, dd, dc)
    order = float(np.log2(errors[-2] / errors[-1]))
    numbers["bem_order"] = order
    numbers["runtime_s"] = time.perf_counter() - t0
    same, further = claims
    paragraphs = [
        "The coupled fluid's kinetic energy is found for the whole chain at each shape by a "
        "boundary-element solution of 2-D potential flow (direct formulation, constant-strength "
        "straight panels with exact panel integrals), so that the links shield each other "
        "(Kanso et al. 2005). A single ellipse checks it against the closed-form added masses "
        "(surge πρb², sway πρa², rotation πρ(a² − b²)²/8): the error falls at order "
        f"{order:.2f} with the panel count. The connection is "
        "tabulated on a 25×25 shape grid (cached) and "
        "interpolated by cubic splines.",
        "§4.7.4: the decoupled model is not precise but captures the behaviour — "
        f"{same.ours} ({same.verdict}). The coupled swimmer moves "
        f"{min(less):.0f}–{max(less):.0f} % less per cycle about the straight shape (table), "
        "consistent with neighbouring links shielding each other's sway added mass once the "
        "body bends; Kanso and Melli's finding, cited in ch. 4, that the decoupled model moves "
        f"less is {further.verdict} here ({further.ours}).",
        f"Runtime {numbers['runtime_s']:.1f} s (tabulation is cached between runs).",
    ]
    return Section(
        title="Hydrodynamically coupled swimmer: boundary-element ideal fluid",
        paragraphs=paragraphs,
        tables=[
            Table(
                f"Single ellipse a = {a}, b = {b} (ρ = 1): BEM against the analytic added mass "
                f"({', '.join(f'{v:.5g}' for v in exact)})",
                ["panels", "surge", "sway", "rotation", "max rel. error", "error ratio"],
                validation,
            ),
            Table(
                "Net displacement per cycle (x, y, θ): decoupled and coupled",
                ["gait", "dec. x", "dec. y", "dec. θ", "coupled x", "coupled y", "coupled θ"],
                rows,
            ),
        ],
        figures=[
            FigureItem(
                "fig_4_10_coupled_vs_decoupled",
                fig,
                "Constraint curvature of the three-link high-Reynolds swimmer (com frame), "
                "decoupled added mass (top) and coupled potential flow (bottom).",
            )
        ],
        numbers=numbers,
        claims=claims,
    )
