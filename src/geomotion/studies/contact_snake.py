"""Contact-weighted snake study (app. A.4–A.5): optimal gaits, wavelengths, contact sharpness.

For the serpenoid snake whose drag is weighted by where it touches the ground (normal, elbow-up,
elbow-down; eqs. A.12–A.14) this reproduces

* fig. A.4 — the x height function (constraint curvature ``D_x`` in minimum-perturbation
  coordinates) drawn in coordinates normalised by the power metric (the cartographic map,
  app. A.3.2), with its zero contour and the maximum-displacement gait;
* fig. A.5 — the maximum displacement and the maximum efficiency against the number of
  wavelengths ``n``, odd and even ``n`` marked apart;
* fig. A.6 — the drag force along the body for odd and even ``n``;
* the effect of contact sharpness ``a`` on both optima (end of app. A.4).

Every optimum is found by :func:`~geomotion.locomotion.gait_optimizer.optimize_gait` from a
clockwise circle of radius 3 rad/m about the straight shape, 16 waypoints, for the norm of the
net translation with zero net rotation (frame-invariant). The optimisations run in parallel
processes. ``quick=True`` keeps two wavelengths and two contact modes.
"""

from __future__ import annotations

import os
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from geomotion.studies.section import CHAPTERS, FigureItem, Section, Study, Table, rounded

__all__ = ["contact_snake_study", "optimise_contact_case"]

START_RADIUS = 3.0
WAYPOINTS = 16
#: the catalogue's curvature bound, rad/m
BOUND = 8.0
DEFAULT_SHARPNESS = 4.0


def optimise_contact_case(
    contact: str, wavelengths: float, sharpness: float, bound: float = BOUND
) -> dict[str, Any]:
    """Maximum-displacement and maximum-efficiency gaits of one contact-weighted snake.

    The shape box is ``±bound`` rad/m and the start a clockwise circle of radius
    ``bound · START_RADIUS / BOUND`` about the straight shape.
    """
    from geomotion.locomotion import CircleGait, PacedGait, build_connection
    from geomotion.locomotion.gait_optimizer import optimize_gait
    from geomotion.systems.locomotors import get_locomotor

    params: dict[str, float | str] = {
        "contact": contact,
        "wavelengths": wavelengths,
        "sharpness": sharpness,
    }
    span = (-bound, bound)
    conn = build_connection(get_locomotor("contact-snake", params), shape_range=span)
    radius = START_RADIUS * bound / BOUND
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], radius, clockwise=True), WAYPOINTS)
    out: dict[str, Any] = {
        "contact": contact,
        "wavelengths": wavelengths,
        "sharpness": sharpness,
        "bound": bound,
    }
    for objective in ("displacement", "efficiency"):
        t0 = time.perf_counter()
        res = optimize_gait(conn, start, objective=objective, shape_range=span)
        out[objective] = {
            "moved": float(np.hypot(*res.displacement[:2])),
            "efficiency": res.efficiency,
            "path_length": res.costs.path_length,
            "waypoints": res.gait.waypoints.tolist(),
            "iterations": res.iterations,
            "success": res.success,
            "bounds": bool(res.active_bounds),
            "wall_s": time.perf_counter() - t0,
        }
    return out


def _run_all(cases: list[tuple[str, float, float, float]], parallel: bool) -> list[dict[str, Any]]:
    if not parallel:
        return [optimise_contact_case(*case) for case in cases]
    workers = max(1, min(len(cases), os.cpu_count() or 1))
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(optimise_contact_case, *zip(*cases, strict=True)))


def _height_panel(contact: str, wavelengths: float, gait: list[list[float]]) -> dict[str, Any]:
    """Fig. A.4 panel: ``D_x`` in minimum perturbation on the power metric's cartographic map."""
    from geomotion.empirical.cartographic import cartographic_map
    from geomotion.locomotion import build_connection, constraint_curvature
    from geomotion.locomotion.build import minimum_perturbation_connection
    from geomotion.systems.locomotors import get_locomotor

    params: dict[str, float | str] = {"contact": contact, "wavelengths": wavelengths}
    base = build_connection(get_locomotor("contact-snake", params))
    frame = minimum_perturbation_connection(base, base.shape_range, 31)
    mesh = np.stack(np.meshgrid(*frame.axes, indexing="ij"), axis=-1)
    values = frame.values(mesh)
    return {
        "contact": contact,
        "wavelengths": wavelengths,
        "chart": cartographic_map(frame.axes, values.metric),
        "ccf": constraint_curvature(values)[..., 0, 0],
        "gait": np.asarray(gait),
    }


def _force_panels(case: dict[str, Any], phases: tuple[float, ...]) -> list[dict[str, Any]]:
    """Fig. A.6 panels: drag along the body at phases of the case's max-efficiency gait."""
    from geomotion.locomotion import PacedGait, build_connection
    from geomotion.systems.locomotors import get_locomotor

    params: dict[str, float | str] = {
        "contact": case["contact"],
        "wavelengths": case["wavelengths"],
        "sharpness": case["sharpness"],
    }
    body = get_locomotor("contact-snake", params)
    conn = build_connection(body)
    gait = PacedGait(np.asarray(case["efficiency"]["waypoints"]), 1.0)
    shapes, rates, _ = gait.evaluate(np.asarray(phases))
    xi = -np.einsum("tci,ti->tc", conn.values(shapes).connection, rates)
    panels = []
    for phase, shape, rate, twist in zip(phases, shapes, rates, xi, strict=True):
        forces, contact = body.drag_forces(shape, np.concatenate([twist, rate]))  # type: ignore[attr-defined]
        panels.append(
            {
                "title": f"{case['contact']}, n = {case['wavelengths']:g}, phase {phase:g} "
                f"(α = {shape[0]:.1f}, {shape[1]:.1f} rad/m)",
                "poses": body.element_poses(shape),  # type: ignore[attr-defined]
                "forces": forces,
                "contact": contact,
            }
        )
    return panels


def _trend(xs: list[float], values: list[float]) -> str:
    """``falls``, ``rises`` or ``peaks at n = …`` for a short series."""
    steps = np.sign(np.diff(values))
    if np.all(steps < 0):
        return "falls"
    if np.all(steps > 0):
        return "rises"
    peak = int(np.argmax(values))
    return f"peaks at n = {xs[peak]:g}" if 0 < peak < len(values) - 1 else "varies"


def contact_snake_study(quick: bool = False) -> Section:
    """Figs. A.4–A.5 and the sharpness effect (module docstring)."""
    from geomotion.plots.locomotion.contact_snake import (
        drag_force_figure,
        height_function_figure,
        sharpness_figure,
        wavelength_figure,
    )

    t0 = time.perf_counter()
    contacts = ("normal", "elbow-up") if quick else ("normal", "elbow-up", "elbow-down")
    waves = (1.0, 2.0) if quick else (1.0, 2.0, 3.0, 4.0)
    sharp = () if quick else (1.0, 2.0, 8.0)
    a0 = DEFAULT_SHARPNESS
    cases = [(c, n, a0, BOUND) for c in contacts for n in waves]
    cases += [(c, n, a0, BOUND * n) for c in contacts for n in waves if n > 1]
    cases += [(c, 1.0, a, BOUND) for c in ("elbow-up", "elbow-down") for a in sharp]
    results = _run_all(cases, parallel=not quick)
    optimise_s = time.perf_counter() - t0

    def row(r: dict[str, Any], series: str) -> dict[str, Any]:
        return {
            "contact": r["contact"],
            "wavelengths": r["wavelengths"],
            "sharpness": r["sharpness"],
            "series": series,
            "displacement": r["displacement"]["moved"],
            "efficiency": r["efficiency"]["efficiency"],
        }

    fixed = [r for r in results if r["sharpness"] == a0 and r["bound"] == BOUND]
    angle = [r for r in results if r["sharpness"] == a0 and r["bound"] == BOUND * r["wavelengths"]]
    by_sharpness = [
        r
        for r in results
        if sharp
        and r["wavelengths"] == 1.0
        and r["bound"] == BOUND
        and r["contact"] in ("elbow-up", "elbow-down")
    ]
    failed = [
        r for r in results if not (r["displacement"]["success"] and r["efficiency"]["success"])
    ]

    def mark(r: dict[str, Any], objective: str) -> str:
        star = "" if r[objective]["success"] else "*"
        return f"{r[objective]['iterations']}{star}"

    table_rows = [
        [
            r["contact"],
            int(r["wavelengths"]),
            f"±{r['bound']:g}",
            rounded(r["displacement"]["moved"]),
            rounded(r["displacement"]["efficiency"]),
            rounded(r["efficiency"]["efficiency"]),
            rounded(r["efficiency"]["moved"]),
            "yes" if r["displacement"]["bounds"] or r["efficiency"]["bounds"] else "no",
            f"{mark(r, 'displacement')} / {mark(r, 'efficiency')}",
        ]
        for r in sorted(
            fixed + [r for r in angle if r["wavelengths"] > 1],
            key=lambda r: (contacts.index(r["contact"]), r["bound"] > BOUND, r["wavelengths"]),
        )
    ]
    sharp_rows = [
        [
            r["contact"],
            rounded(r["sharpness"]),
            rounded(r["displacement"]["moved"]),
            rounded(r["efficiency"]["efficiency"]),
            f"{mark(r, 'displacement')} / {mark(r, 'efficiency')}",
        ]
        for r in sorted(by_sharpness, key=lambda r: (r["contact"], r["sharpness"]))
    ]
    panels = [
        _height_panel(r["contact"], r["wavelengths"], r["displacement"]["waypoints"])
        for r in fixed
        if r["wavelengths"] in waves[:3]
    ]
    force_contact = "elbow-down" if "elbow-down" in contacts else contacts[-1]
    force_panels = [
        panel
        for r in sorted(fixed, key=lambda r: r["wavelengths"])
        if r["contact"] == force_contact and r["wavelengths"] in (1.0, 2.0)
        for panel in _force_panels(r, (0.0, 0.25))
    ]
    series = [row(r, f"±{BOUND:g} rad/m") for r in fixed]
    series += [row(r, f"±{BOUND:g}·n rad/m") for r in angle]
    figures = [
        FigureItem(
            "fig_A_4_contact_height_functions",
            height_function_figure(panels),
            "Fig. A.4: the x height function D_x (minimum-perturbation coordinates) of the "
            "contact-weighted snake, drawn in coordinates normalised by its power metric (the "
            "cartographic map of app. A.3.2; the dark outline is the shape box ±8 rad/m), for "
            "each contact mode (rows) and number of wavelengths (columns). Grey: the zero "
            "contour. Black: the maximum-displacement gait, dots evenly spaced in time.",
        ),
        FigureItem(
            "fig_A_5_contact_wavelengths",
            wavelength_figure(series),
            "Fig. A.5: (a) maximum displacement per cycle and (b) maximum efficiency against "
            "the number of wavelengths n, for normal, elbow-up and elbow-down contact (a = 4). "
            "Solid: curvature bounded by ±8 rad/m for every n; dashed: bound ±8n rad/m, the "
            "same bending angle per wave. Filled markers: odd n; open: even n.",
        ),
    ]
    figures.append(
        FigureItem(
            "fig_A_6_contact_drag_forces",
            drag_force_figure(force_panels),
            f"Fig. A.6: drag force per unit length along the {force_contact} snake's body "
            "(arrows, body frame) at two phases of the maximum-efficiency gait, for one "
            "(odd) and two (even) wavelengths; the backbone is shaded by its contact weight. "
            "The forces integrate to zero net force and moment (eq. A.7).",
        )
    )
    if by_sharpness:
        figures.append(
            FigureItem(
                "fig_A_contact_sharpness",
                sharpness_figure([row(r, "") for r in by_sharpness]),
                "Contact sharpness a (eqs. A.12–A.13) against (a) maximum displacement and (b) "
                "maximum efficiency, one wavelength, shape box ±8 rad/m.",
            )
        )
    numbers: dict[str, Any] = {
        f"{r['contact']}/n={r['wavelengths']:g}/a={r['sharpness']:g}/bound={r['bound']:g}": {
            "max_displacement": r["displacement"]["moved"],
            "max_displacement_efficiency": r["displacement"]["efficiency"],
            "max_efficiency": r["efficiency"]["efficiency"],
            "max_efficiency_displacement": r["efficiency"]["moved"],
            "success": bool(r["displacement"]["success"] and r["efficiency"]["success"]),
        }
        for r in results
    }
    numbers["optimise_s"] = optimise_s
    numbers["not_converged"] = len(failed)

    def eta(rows: list[dict[str, Any]], contact: str) -> tuple[list[float], list[float]]:
        mine = sorted((r for r in rows if r["contact"] == contact), key=lambda r: r["wavelengths"])
        return [r["wavelengths"] for r in mine], [r["efficiency"]["efficiency"] for r in mine]

    one = {c: eta(fixed, c) for c in contacts}
    best = max(contacts, key=lambda c: one[c][1][0])
    angle_all = angle  # n = 1 is in both series
    trend_fixed = {c: _trend(*one[c]) for c in contacts}
    trend_angle = {c: _trend(*eta(angle_all, c)) for c in contacts}

    def moved_trend(rows: list[dict[str, Any]], contact: str) -> str:
        mine = sorted((r for r in rows if r["contact"] == contact), key=lambda r: r["wavelengths"])
        return _trend([r["wavelengths"] for r in mine], [r["displacement"]["moved"] for r in mine])

    falls = all(moved_trend(rows, c) == "falls" for rows in (fixed, angle) for c in contacts)
    peaked = [c for c in contacts if trend_angle[c].startswith("peaks")]
    if peaked and not any(trend_fixed[c].startswith("peaks") for c in peaked):
        verdict = (
            f"the rise and fall app. A.4 describes appears ({', '.join(peaked)}) only when the "
            "bending angle is held"
        )
    elif peaked:
        verdict = f"efficiency peaks at an interior n for {', '.join(peaked)}"
    else:
        verdict = "neither comparison shows the rise and fall app. A.4 describes"
    on_bounds = sum(bool(r["displacement"]["bounds"]) for r in fixed)
    odd_even = ""
    down = sorted(
        (r for r in fixed if r["contact"] == "elbow-down"), key=lambda r: r["wavelengths"]
    )
    if len(down) >= 4:
        moved = np.array([r["displacement"]["moved"] for r in down])
        ratios = moved[:-1] / moved[1:]
        alternates = bool(np.all(np.diff(np.sign(np.diff(ratios))) != 0))
        odd_even = (
            " Elbow-down displacement drops by factors "
            + ", ".join(f"{x:.2f}" for x in ratios)
            + " from one n to the next: "
            + (
                "they alternate between odd and even n, the odd/even effect of app. A.4."
                if alternates
                else "a smooth decline, without the odd/even alternation app. A.4 reports."
            )
        )
    paragraphs = [
        "The serpenoid snake of app. A with drag weighted by ground contact: uniform (normal), "
        "concentrated where the body is straight (elbow-up, exp(−aK²)) or where it bends most "
        "(elbow-down, exp(−a(|K| − 1)²)), K the curvature normalised by the mode amplitude. For "
        "each case the maximum-displacement and the maximum-efficiency gait are found from the "
        "geometry (§4.6: exact Magnus displacement and exact gradients, SLSQP, the gait kept "
        "simple and inside the shape box), from a clockwise circle of 3/8 of the box.",
        "Fig. A.4: the maximum-displacement gait encloses the sign-definite region of D_x: it "
        "follows the zero contour where that lies inside the box and runs along the box where "
        f"the contour leaves it ({on_bounds} of {len(fixed)} maximum-displacement gaits touch "
        "the bound).",
        "Fig. A.5: "
        + (
            "displacement per cycle falls with n for every contact mode and either bound. "
            if falls
            else "displacement per cycle against n: "
            + ", ".join(f"{c} {moved_trend(fixed, c)}" for c in contacts)
            + ". "
        )
        + f"With the curvature bound fixed at ±{BOUND:g} rad/m a shorter wave bends the body "
        "less, and the "
        "maximum efficiency with n: "
        + ", ".join(f"{c} {trend_fixed[c]}" for c in contacts)
        + f". Holding the bending angle per wave instead (bound ±{BOUND:g}n rad/m): "
        + ", ".join(f"{c} {trend_angle[c]}" for c in contacts)
        + f"; {verdict}. {best.capitalize()} contact is the most efficient at one wavelength"
        + (", as app. A.5 concludes." if best == "elbow-up" else " (app. A.5: elbow-up).")
        + odd_even,
    ]
    if by_sharpness:
        sentences = []
        for contact in ("elbow-up", "elbow-down"):
            xs, values = zip(
                *sorted(
                    (r["sharpness"], r["efficiency"]["efficiency"])
                    for r in by_sharpness
                    if r["contact"] == contact
                ),
                strict=True,
            )
            sentences.append(
                f"{contact}: max η {_trend(list(xs), list(values)).replace('n =', 'a =')} "
                f"({values[0]:.3f} at a = {xs[0]:g}, {values[-1]:.3f} at a = {xs[-1]:g})"
            )
        paragraphs.append(
            "Contact sharpness (app. A.4, last paragraph: pointier contact moves further at "
            "less cost): " + "; ".join(sentences) + "."
        )
    paragraphs.append(
        f"Optimisations: {len(results) * 2} gaits in {optimise_s:.1f} s "
        f"({'sequential' if quick else 'parallel processes'})"
        + (f"; {len(failed)} case(s) did not converge (marked *)" if failed else "")
        + f"; runtime {time.perf_counter() - t0:.1f} s."
    )
    numbers["runtime_s"] = time.perf_counter() - t0
    tables = [
        Table(
            "Optimal gaits against the number of wavelengths (a = 4; |g| in body lengths per "
            "cycle, η = |g| / power-metric path length; * not converged)",
            [
                "contact",
                "n",
                "box (rad/m)",
                "max |g|",
                "η of that gait",
                "max η",
                "|g| of that gait",
                "bound active",
                "iterations (disp. / eff.)",
            ],
            table_rows,
        )
    ]
    if sharp_rows:
        tables.append(
            Table(
                "Contact sharpness (n = 1, box ±8 rad/m)",
                ["contact", "a", "max |g|", "max η", "iterations"],
                sharp_rows,
            )
        )
    return Section(
        title="Contact-weighted snake: wavelengths and contact (app. A.4–A.5, figs. A.4–A.5)",
        paragraphs=paragraphs,
        tables=tables,
        figures=figures,
        numbers=numbers,
    )


STUDIES: list[Study] = [
    Study(CHAPTERS[2], contact_snake_study),  # chapter 4
]
"""This module's report studies, in report order."""
