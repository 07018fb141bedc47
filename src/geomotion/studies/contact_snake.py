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
net translation with zero net rotation (frame-invariant). The optimisations and the fig. A.4
fields run side by side on the local cores, the slowest first
(:mod:`geomotion.studies.locomotion._shared`). ``quick=True`` keeps two wavelengths and two
contact modes.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from geomotion.studies._contact_runs import (
    BOUND,
    DEFAULT_SHARPNESS,
    RESTART_RADII,
    height_panel,
    optimise_contact_case,
    run_contact_cases,
)
from geomotion.studies.locomotion._shared import shared_workers
from geomotion.studies.section import CHAPTERS, Claim, FigureItem, Section, Study, Table, rounded

__all__ = ["contact_snake_study", "optimise_contact_case"]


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


def _unconverged(rows: list[dict[str, Any]], objective: str) -> list[str]:
    """The cases whose ``objective`` optimum SLSQP did not converge to (``success`` false)."""
    return [f"{r['contact']} n = {r['wavelengths']:g}" for r in rows if not r[objective]["success"]]


def _restart_summary(r: dict[str, Any]) -> str:
    """Which start of a restarted maximum-displacement optimisation was kept, and why."""
    starts = ", ".join(
        f"R {s['radius']:g}: {s['moved']:.3g}{'' if s['success'] else '*'}"
        for s in r["displacement_starts"]
    )
    kept = r["displacement"]["start_radius"]
    return f"{r['contact']} n = {r['wavelengths']:g}: {starts}, kept R {kept:g}"


def _stalled_note(stalled: list[str]) -> str:
    """Why a claim is undecided: optima it rests on that did not converge (else empty)."""
    if not stalled:
        return ""
    return (
        f"undecided: the maximum-displacement optimisation did not converge for "
        f"{', '.join(stalled)} (a multimodal problem; the value is where SLSQP stopped)"
    )


def _cases(quick: bool) -> tuple[tuple[str, ...], tuple[float, ...], tuple[float, ...], list[Any]]:
    """Contact modes, wavelengths, sharpness values and the optimisation cases of the study."""
    contacts = ("normal", "elbow-up") if quick else ("normal", "elbow-up", "elbow-down")
    waves = (1.0, 2.0) if quick else (1.0, 2.0, 3.0, 4.0)
    sharp = () if quick else (1.0, 2.0, 8.0)
    a0 = DEFAULT_SHARPNESS
    cases = [(c, n, a0, BOUND) for c in contacts for n in waves]
    cases += [(c, n, a0, BOUND * n) for c in contacts for n in waves if n > 1]
    cases += [(c, 1.0, a, BOUND) for c in ("elbow-up", "elbow-down") for a in sharp]
    return contacts, waves, sharp, cases


def _series_row(r: dict[str, Any], series: str) -> dict[str, Any]:
    """One point of the wavelength or sharpness figure."""
    return {
        "contact": r["contact"],
        "wavelengths": r["wavelengths"],
        "sharpness": r["sharpness"],
        "series": series,
        "displacement": r["displacement"]["moved"],
        "efficiency": r["efficiency"]["efficiency"],
    }


def _mark(r: dict[str, Any], objective: str) -> str:
    """Iterations of one optimisation, starred when it did not converge."""
    star = "" if r[objective]["success"] else "*"
    return f"{r[objective]['iterations']}{star}"


def _tables(
    fixed: list[dict[str, Any]],
    angle: list[dict[str, Any]],
    by_sharpness: list[dict[str, Any]],
    contacts: tuple[str, ...],
) -> list[Table]:
    """The wavelength table and (when run) the sharpness table."""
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
            f"{_mark(r, 'displacement')} / {_mark(r, 'efficiency')}",
        ]
        for r in sorted(
            fixed + [r for r in angle if r["wavelengths"] > 1],
            key=lambda r: (contacts.index(r["contact"]), r["bound"] > BOUND, r["wavelengths"]),
        )
    ]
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
    sharp_rows = [
        [
            r["contact"],
            rounded(r["sharpness"]),
            rounded(r["displacement"]["moved"]),
            rounded(r["efficiency"]["efficiency"]),
            f"{_mark(r, 'displacement')} / {_mark(r, 'efficiency')}",
        ]
        for r in sorted(by_sharpness, key=lambda r: (r["contact"], r["sharpness"]))
    ]
    if sharp_rows:
        tables.append(
            Table(
                "Contact sharpness (n = 1, box ±8 rad/m)",
                ["contact", "a", "max |g|", "max η", "iterations"],
                sharp_rows,
            )
        )
    return tables


def _figures(
    fixed: list[dict[str, Any]],
    angle: list[dict[str, Any]],
    by_sharpness: list[dict[str, Any]],
    contacts: tuple[str, ...],
    waves: tuple[float, ...],
) -> list[FigureItem]:
    """Figs. A.4–A.6 and the sharpness figure."""
    from geomotion.plots.locomotion.contact_snake import (
        drag_force_figure,
        height_function_figure,
        sharpness_figure,
        wavelength_figure,
    )

    panels = [
        height_panel(r["contact"], r["wavelengths"], r["displacement"]["waypoints"])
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
    series = [_series_row(r, f"±{BOUND:g} rad/m") for r in fixed]
    series += [_series_row(r, f"±{BOUND:g}·n rad/m") for r in angle]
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
        FigureItem(
            "fig_A_6_contact_drag_forces",
            drag_force_figure(force_panels),
            f"Fig. A.6: drag force per unit length along the {force_contact} snake's body "
            "(arrows, body frame) at two phases of the maximum-efficiency gait, for one "
            "(odd) and two (even) wavelengths; the backbone is shaded by its contact weight. "
            "The forces integrate to zero net force and moment (eq. A.7).",
        ),
    ]
    if by_sharpness:
        figures.append(
            FigureItem(
                "fig_A_contact_sharpness",
                sharpness_figure([_series_row(r, "") for r in by_sharpness]),
                "Contact sharpness a (eqs. A.12–A.13) against (a) maximum displacement and (b) "
                "maximum efficiency, one wavelength, shape box ±8 rad/m.",
            )
        )
    return figures


def _series(
    rows: list[dict[str, Any]], contact: str, key: str, field: str
) -> tuple[list[float], list[float]]:
    """``(n, value)`` of one contact mode, sorted by n (``key`` "displacement"/"efficiency")."""
    mine = sorted((r for r in rows if r["contact"] == contact), key=lambda r: r["wavelengths"])
    return [r["wavelengths"] for r in mine], [r[key][field] for r in mine]


def _elbow_down_ratios(fixed: list[dict[str, Any]]) -> tuple[list[float], bool] | None:
    """Elbow-down displacement ratios from one n to the next and whether they alternate."""
    _, moved = _series(fixed, "elbow-down", "displacement", "moved")
    if len(moved) < 4:
        return None
    values = np.array(moved)
    ratios = values[:-1] / values[1:]
    return [float(x) for x in ratios], bool(np.all(np.diff(np.sign(np.diff(ratios))) != 0))


def _sharpness_trends(by_sharpness: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per elbow mode: trends of max |g| and max η with the sharpness a, and the end values."""
    out = {}
    for contact in ("elbow-up", "elbow-down"):
        mine = sorted(
            (r for r in by_sharpness if r["contact"] == contact), key=lambda r: r["sharpness"]
        )
        xs = [r["sharpness"] for r in mine]
        moved = [r["displacement"]["moved"] for r in mine]
        eta = [r["efficiency"]["efficiency"] for r in mine]
        out[contact] = {"a": xs, "moved": _trend(xs, moved), "eta": _trend(xs, eta), "values": eta}
    return out


def _contact_claims(
    fixed: list[dict[str, Any]],
    angle: list[dict[str, Any]],
    by_sharpness: list[dict[str, Any]],
    contacts: tuple[str, ...],
) -> tuple[list[Claim], dict[str, Any]]:
    """App. A.4–A.5's statements, each decided by the optima."""
    moved = {c: _trend(*_series(fixed, c, "displacement", "moved")) for c in contacts}
    eta_fixed = {c: _trend(*_series(fixed, c, "efficiency", "efficiency")) for c in contacts}
    eta_angle = {c: _trend(*_series(angle, c, "efficiency", "efficiency")) for c in contacts}
    one = {c: _series(fixed, c, "efficiency", "efficiency")[1][0] for c in contacts}
    far = {c: _series(fixed, c, "displacement", "moved")[1][0] for c in contacts}
    best, furthest = max(one, key=one.__getitem__), max(far, key=far.__getitem__)
    facts: dict[str, Any] = {
        "moved": moved,
        "eta_fixed": eta_fixed,
        "eta_angle": eta_angle,
        "best": best,
        "furthest": furthest,
    }
    stalled = _unconverged(fixed, "displacement")
    at_one = _unconverged([r for r in fixed if r["wavelengths"] == 1.0], "displacement")
    claims = [
        Claim.holds(
            "more wavelengths move the snake less per cycle",
            "app. A.4, fig. A.5a",
            condition=all(t == "falls" for t in moved.values()) and not stalled,
            ours=", ".join(f"{c}: {t}" for c, t in moved.items()),
            dissertation="increasing the number of wavelengths decreases the displacement",
            note=_stalled_note(stalled),
        ),
        Claim.holds(
            "elbow-up contact is the most efficient and moves furthest at one wavelength",
            "app. A.5",
            condition=best == "elbow-up" and furthest == "elbow-up" and not at_one,
            ours=f"most efficient: {best}; furthest: {furthest}",
            dissertation="the elbow up case is more efficient in both displacement and efficiency",
            note=_stalled_note(at_one),
        ),
    ]
    for contact in ("elbow-up", "normal"):
        if contact in contacts:
            claims.append(
                Claim.holds(
                    f"{contact}: the efficiency rises with the number of wavelengths, then falls",
                    "app. A.4, fig. A.5b",
                    condition=any(
                        t.startswith("peaks") for t in (eta_fixed[contact], eta_angle[contact])
                    ),
                    ours=f"bound ±{BOUND:g} rad/m: {eta_fixed[contact]}; bound ±{BOUND:g}n: "
                    f"{eta_angle[contact]}",
                    dissertation="increases the efficiency to some extent, then loses it",
                    note="either curvature bound counts: the dissertation does not say which",
                )
            )
    if "elbow-down" in contacts:
        claims.append(
            Claim.holds(
                "elbow-down: the most efficient gait has the fewest wavelengths",
                "app. A.4",
                condition=eta_fixed["elbow-down"] == "falls",
                ours=f"max η with n: {eta_fixed['elbow-down']}",
                dissertation="the more efficient case occurs in a lower number of wavelengths",
            )
        )
    return claims + _odd_even_and_sharpness(fixed, by_sharpness, facts), facts


def _odd_even_and_sharpness(
    fixed: list[dict[str, Any]], by_sharpness: list[dict[str, Any]], facts: dict[str, Any]
) -> list[Claim]:
    """The elbow-down odd/even effect and the sharpness effect, where the study ran them."""
    claims = []
    odd_even = _elbow_down_ratios(fixed)
    facts["odd_even"] = odd_even
    if odd_even is not None:
        ratios, alternates = odd_even
        claims.append(
            Claim.holds(
                "elbow-down: odd and even wavelengths behave differently",
                "app. A.4, fig. A.6",
                condition=alternates,
                ours="displacement drops by factors " + ", ".join(f"{x:.2f}" for x in ratios),
                dissertation="odd wavelengths move further than even ones",
                note="read as: the drop from one n to the next alternates between odd and even",
            )
        )
    if by_sharpness:
        trends = _sharpness_trends(by_sharpness)
        facts["sharpness"] = trends
        claims.append(
            Claim.holds(
                "pointier contact (larger a) moves further at less cost",
                "app. A.4",
                condition=all(
                    t["moved"] == "rises" and t["eta"] == "rises" for t in trends.values()
                ),
                ours="; ".join(
                    f"{c}: max |g| {t['moved']}, max η {t['eta']} with a" for c, t in trends.items()
                ),
                dissertation="as the contact becomes pointier it gets better in displacement "
                "and cost",
            )
        )
    return claims


def _contact_paragraphs(
    fixed: list[dict[str, Any]],
    claims: list[Claim],
    facts: dict[str, Any],
    contacts: tuple[str, ...],
) -> list[str]:
    """The study's prose: every number from the optima, every verdict from ``claims``."""
    verdict = {c.statement: c.verdict for c in claims}
    falls, best = claims[0], claims[1]
    on_bounds = sum(bool(r["displacement"]["bounds"]) for r in fixed)
    peaked = [c for c in contacts if facts["eta_angle"][c].startswith("peaks")]
    fixed_peaked = [c for c in peaked if facts["eta_fixed"][c].startswith("peaks")]
    if peaked and not fixed_peaked:
        shape = (
            f"the rise and fall app. A.4 describes appears ({', '.join(peaked)}) only when the "
            "bending angle is held"
        )
    elif peaked:
        shape = f"efficiency peaks at an interior n for {', '.join(peaked)}"
    else:
        shape = "neither comparison shows the rise and fall app. A.4 describes"
    text = [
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
        f"Fig. A.5: displacement per cycle against n: {falls.ours} ({falls.verdict}). With the "
        f"curvature bound fixed at ±{BOUND:g} rad/m a shorter wave bends the body less, and the "
        "maximum efficiency with n: "
        + ", ".join(f"{c} {facts['eta_fixed'][c]}" for c in contacts)
        + f". Holding the bending angle per wave instead (bound ±{BOUND:g}n rad/m): "
        + ", ".join(f"{c} {facts['eta_angle'][c]}" for c in contacts)
        + f"; {shape}. {best.ours} ({best.verdict}; app. A.5: elbow-up).",
    ]
    if facts.get("odd_even") is not None:
        ratios, _ = facts["odd_even"]
        key = "elbow-down: odd and even wavelengths behave differently"
        text[-1] += (
            " Elbow-down displacement drops by factors "
            + ", ".join(f"{x:.2f}" for x in ratios)
            + f" from one n to the next (the odd/even effect of app. A.4: {verdict[key]})."
        )
    if "sharpness" in facts:
        sentences = [
            f"{c}: max η {t['eta'].replace('n =', 'a =')} ({t['values'][0]:.3f} at a = "
            f"{t['a'][0]:g}, {t['values'][-1]:.3f} at a = {t['a'][-1]:g})"
            for c, t in facts["sharpness"].items()
        ]
        text.append(
            "Contact sharpness (app. A.4, last paragraph: pointier contact moves further at "
            f"less cost; {claims[-1].verdict}): " + "; ".join(sentences) + "."
        )
    return text


def contact_snake_study(quick: bool = False) -> Section:
    """Figs. A.4–A.6 and the sharpness effect (module docstring).

    Parameters
    ----------
    quick : bool
        Two contact modes and two wavelengths, no sharpness sweep.

    Returns
    -------
    Section
        With the claims of app. A.4–A.5 (wavelength trends, elbow-up best, odd/even effect,
        sharpness).
    """
    t0 = time.perf_counter()
    contacts, waves, sharp, cases = _cases(quick)
    results = run_contact_cases(cases, [(c, n) for c in contacts for n in waves[:3]])
    optimise_s = time.perf_counter() - t0
    a0 = DEFAULT_SHARPNESS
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
    figures = _figures(fixed, angle, by_sharpness, contacts, waves)
    numbers: dict[str, Any] = {
        f"{r['contact']}/n={r['wavelengths']:g}/a={r['sharpness']:g}/bound={r['bound']:g}": {
            "max_displacement": r["displacement"]["moved"],
            "max_displacement_efficiency": r["displacement"]["efficiency"],
            "max_efficiency": r["efficiency"]["efficiency"],
            "max_efficiency_displacement": r["efficiency"]["moved"],
            "success": bool(r["displacement"]["success"] and r["efficiency"]["success"]),
            "displacement_start_radius": r["displacement"]["start_radius"],
            "displacement_starts": r["displacement_starts"],
        }
        for r in results
    }
    numbers["optimise_s"] = optimise_s
    numbers["not_converged"] = len(failed)
    claims, facts = _contact_claims(fixed, angle, by_sharpness, contacts)
    paragraphs = _contact_paragraphs(fixed, claims, facts, contacts)
    restarted = [r for r in results if len(r["displacement_starts"]) > 1]
    gaits = sum(1 + len(r["displacement_starts"]) for r in results)
    paragraphs.append(
        f"Optimisations: {gaits} gaits in {optimise_s:.1f} s "
        f"({'parallel processes' if shared_workers() > 1 else 'sequential'}, with the fig. A.4 "
        "fields)"
        + (
            f"; {len(restarted)} maximum-displacement optimisation(s) started again from the "
            f"radius-{RESTART_RADII[0]:g} and -{RESTART_RADII[1]:g} circles ("
            + ", ".join(_restart_summary(r) for r in restarted)
            + ")"
            if restarted
            else ""
        )
        + (f"; {len(failed)} case(s) did not converge (marked *)" if failed else "")
        + f"; runtime {time.perf_counter() - t0:.1f} s."
    )
    numbers["runtime_s"] = time.perf_counter() - t0
    return Section(
        title="Contact-weighted snake: wavelengths and contact (app. A.4–A.5, figs. A.4–A.5)",
        paragraphs=paragraphs,
        tables=_tables(fixed, angle, by_sharpness, contacts),
        figures=figures,
        numbers=numbers,
        claims=claims,
    )


STUDIES: list[Study] = [
    Study(CHAPTERS[2], contact_snake_study),  # chapter 4
]
"""This module's report studies, in report order."""
