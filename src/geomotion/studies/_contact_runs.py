"""The contact-weighted snake study's work (:mod:`geomotion.studies.contact_snake`) as calls.

Every case's two optima (:func:`optimise_contact_case`) and the fields of the fig. A.4 panels are
shareable calls (:mod:`geomotion.studies.locomotion._shared`): :func:`run_contact_cases` hands
them all to the local cores at once, the slowest first, and the study reads them back.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from geomotion.studies.locomotion._shared import Call, optimum_call, shared_calls

__all__ = [
    "BOUND",
    "DEFAULT_SHARPNESS",
    "OBJECTIVES",
    "PANEL_S",
    "RESTART_RADII",
    "START_RADIUS",
    "WAYPOINTS",
    "height_panel",
    "optimise_contact_case",
    "run_contact_cases",
]

START_RADIUS = 3.0
#: where a maximum-displacement optimisation that did not converge from START_RADIUS starts again
RESTART_RADII = (2.0, 4.0)
WAYPOINTS = 16
#: the catalogue's curvature bound, rad/m
BOUND = 8.0
DEFAULT_SHARPNESS = 4.0
#: the two optima of every case
OBJECTIVES = ("displacement", "efficiency")

Case = tuple[str, float, float, float]


def _optimum_call(case: Case, objective: str, radius: float = START_RADIUS) -> Call:
    """One optimisation of a case as a shareable call (:mod:`geomotion.studies.locomotion._shared`).

    From a clockwise circle of radius ``bound · radius / BOUND`` about the straight shape,
    16 waypoints, not refined: the study compares optima across some twenty cases.
    """
    contact, wavelengths, sharpness, bound = case
    params = {"contact": contact, "wavelengths": wavelengths, "sharpness": sharpness}
    return optimum_call(
        "contact-snake",
        [0.0, 0.0],
        radius * bound / BOUND,
        objective=objective,
        max_waypoints=WAYPOINTS,
        params=params,
        shape_range=[-bound, bound],
    )


def _restart_calls(case: Case, first: dict[str, Any]) -> list[Call]:
    """The restarts of ``case``'s maximum-displacement optimisation (none if ``first`` converged).

    ``first`` is the optimum from :data:`START_RADIUS`; the restarts start from each of
    :data:`RESTART_RADII`.
    """
    if first["result"].success:
        return []
    return [_optimum_call(case, "displacement", r) for r in RESTART_RADII]


def _furthest(optima: list[dict[str, Any]]) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The furthest converged optimum (else the first) and every start's summary.

    ``optima`` are the maximum-displacement optima from ``START_RADIUS`` and then from each of
    :data:`RESTART_RADII`.
    """
    radii = (START_RADIUS, *RESTART_RADII)[: len(optima)]
    starts = [
        {"radius": r, "moved": float(np.hypot(*o["result"].displacement[:2])),
         "success": bool(o["result"].success)}
        for r, o in zip(radii, optima, strict=True)
    ]  # fmt: skip
    converged = [i for i, start in enumerate(starts) if start["success"]]
    best = max(converged, key=lambda i: starts[i]["moved"]) if converged else 0
    return {**optima[best], "start_radius": radii[best]}, starts


def _case_result(case: Case, optima: list[dict[str, Any]]) -> dict[str, Any]:
    """:func:`optimise_contact_case`'s dict from the case's two optima."""
    contact, wavelengths, sharpness, bound = case
    out: dict[str, Any] = {
        "contact": contact,
        "wavelengths": wavelengths,
        "sharpness": sharpness,
        "bound": bound,
    }
    for objective, optimum in zip(OBJECTIVES, optima, strict=True):
        res = optimum["result"]
        out[objective] = {
            "moved": float(np.hypot(*res.displacement[:2])),
            "efficiency": res.efficiency,
            "path_length": res.costs.path_length,
            "waypoints": res.gait.waypoints.tolist(),
            "iterations": res.iterations,
            "success": res.success,
            "bounds": bool(res.active_bounds),
            "wall_s": optimum["wall_s"],
            "start_radius": optimum.get("start_radius", START_RADIUS),
        }
    return out


def optimise_contact_case(
    contact: str, wavelengths: float, sharpness: float, bound: float = BOUND
) -> dict[str, Any]:
    """Maximum-displacement and maximum-efficiency gaits of one contact-weighted snake.

    The shape box is ``±bound`` rad/m and the start a clockwise circle of radius
    ``bound · START_RADIUS / BOUND`` about the straight shape. A maximum-displacement
    optimisation SLSQP does not converge in (the problem is multimodal) starts again from the
    circles of :data:`RESTART_RADII`, and the furthest converged optimum is kept (else the
    first, with ``success`` false). The optimisations run side by side where there are two
    cores, and are kept for the process (:mod:`geomotion.studies.locomotion._shared`).

    Parameters
    ----------
    contact : {'normal', 'elbow-up', 'elbow-down'}
        Contact mode (eqs. A.12–A.14).
    wavelengths : float
        Wavelengths along the body.
    sharpness : float
        Contact sharpness ``a``.
    bound : float
        Curvature bound, rad/m.

    Returns
    -------
    dict
        The case's settings and, under ``displacement`` and ``efficiency``, each optimum's
        ``moved`` (body lengths), ``efficiency``, ``path_length``, ``waypoints``, solver report
        and ``start_radius``; under ``displacement_starts`` each maximum-displacement start's
        ``radius``, ``moved`` and ``success``.
    """
    case = (contact, wavelengths, sharpness, bound)
    displacement, efficiency = shared_calls([_optimum_call(case, o) for o in OBJECTIVES])
    furthest, starts = _furthest([displacement, *shared_calls(_restart_calls(case, displacement))])
    return {**_case_result(case, [furthest, efficiency]), "displacement_starts": starts}


def _expected_s(case: Case, objective: str) -> float:
    """Rough seconds of one optimisation on one core (benchmarks/contact_snake.py): the order.

    The maximum-efficiency gaits in the ±8 rad/m box take the most SLSQP iterations, the
    elbow-down ones most of all; every maximum-displacement gait takes about a second.
    """
    contact, _, sharpness, bound = case
    if objective == "displacement":
        return 1.3
    if bound != BOUND or sharpness != DEFAULT_SHARPNESS:
        return 0.8
    return {"elbow-down": 5.0, "elbow-up": 1.8}.get(contact, 1.0)


#: rough seconds of a fig. A.4 panel (its minimum-perturbation frame and cartographic map)
PANEL_S = 0.9


def run_contact_cases(cases: list[Case], panels: list[tuple[str, float]]) -> list[dict[str, Any]]:
    """Every case's optima and the fig. A.4 panels' fields at once, the slowest first.

    One pool for the whole study (:func:`~geomotion.studies.locomotion._shared.shared_calls`),
    so that the two workers finish together; a worker makes the same calls as this process
    would.

    Parameters
    ----------
    cases : list of (str, float, float, float)
        ``(contact, wavelengths, sharpness, bound)`` of each case.
    panels : list of (str, float)
        ``(contact, wavelengths)`` of each fig. A.4 panel (:func:`height_panel` reads them).

    Returns
    -------
    list of dict
        :func:`optimise_contact_case` of each case, in ``cases`` order.
    """
    jobs = [(_expected_s(c, o), _optimum_call(c, o)) for c in cases for o in OBJECTIVES]
    jobs += [(PANEL_S, _panel_call(contact, n)) for contact, n in panels]
    shared_calls([call for _, call in sorted(jobs, key=lambda job: -job[0])])
    firsts = shared_calls([_optimum_call(case, "displacement") for case in cases])  # read back
    shared_calls(  # the restarts on the pool too
        [call for case, first in zip(cases, firsts, strict=True)
         for call in _restart_calls(case, first)]
    )  # fmt: skip
    return [optimise_contact_case(*case) for case in cases]  # kept: read back


def _panel_call(contact: str, wavelengths: float) -> Call:
    return (_height_field, {"contact": contact, "wavelengths": wavelengths})


def _height_field(contact: str, wavelengths: float) -> dict[str, Any]:
    """Fig. A.4 panel's fields: ``D_x`` in minimum perturbation and the power metric's chart."""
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
    }


def height_panel(contact: str, wavelengths: float, gait: list[list[float]]) -> dict[str, Any]:
    """Fig. A.4 panel: ``D_x`` in minimum perturbation on the power metric's cartographic map.

    Parameters
    ----------
    contact : str
        Contact mode.
    wavelengths : float
        Wavelengths along the body (sharpness and box: the catalogue's).
    gait : list of [float, float]
        The waypoints drawn over it, rad/m.

    Returns
    -------
    dict
        ``contact``, ``wavelengths``, ``chart`` (the cartographic map), ``ccf`` (``D_x`` on the
        31 × 31 frame grid) and ``gait``.
    """
    fields = shared_calls([_panel_call(contact, wavelengths)])[0]
    return {**fields, "gait": np.asarray(gait)}
