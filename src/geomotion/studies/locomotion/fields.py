"""Ch. 4 and app. A studies of shape-space fields: curvature, metrics and body frames.

* :func:`locomotion_fields_study` — constraint curvature functions (figs. 4.4, A.4) and the
  inertia / power metric fields (figs. 4.8b–4.10b) of every catalogue locomotor, with the exact
  and Stokes displacement of one reference gait each.
* :func:`body_frames_study` — the Stokes approximation's error against gait size in the default
  and the minimum-perturbation body frames (app. A.3: "most accurate in minimum perturbation
  coordinates").
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter, ScalarFormatter

from geomotion.locomotion import (
    MINIMUM_PERTURBATION,
    CircleGait,
    LocomotionModel,
    build_connection,
    constraint_curvature,
    exact_displacement,
    shape_field,
    shape_grid,
    stokes_displacement,
)
from geomotion.plots.locomotion import locomotor_field_figure
from geomotion.studies.locomotion._shared import (
    Call,
    circle_displacement,
    shared_calls,
    shared_connection,
    shared_connections,
)
from geomotion.studies.section import Claim, FigureItem, Section, Table, rounded
from geomotion.systems.locomotors import LOCOMOTORS, get_locomotor

__all__ = ["FRAMES", "REFERENCE_RADIUS", "body_frames_study", "locomotion_fields_study"]

#: reference gait per system kind: clockwise circle about the straight shape (radius, rad or rad/m)
REFERENCE_RADIUS = {"chain": 1.0, "serpenoid": 4.0}
#: the three-link swimmers whose clockwise circles swim forward (figs. 4.9–4.10)
SWIMMERS = ("low-re-swimmer", "high-re-swimmer", "high-re-swimmer-coupled")
#: relative size below which a curvature or rotation counts as zero
ZERO = 1e-6


def _radius(name: str) -> float:
    return REFERENCE_RADIUS["serpenoid" if "serpenoid" in name or "contact" in name else "chain"]


def _reference_gait(name: str) -> tuple[list[float], float]:
    """Centre and radius of the reference gait: corners for the floating snake (fig. 4.8)."""
    if name == "floating-snake":
        return [1.0, 1.0], 0.8
    return [0.0, 0.0], _radius(name)


def _field_claims(numbers: dict[str, Any], grid: int) -> list[Claim]:
    """Fig. 4.4b (com-frame D_x = D_y = 0), figs. 4.9–4.10 (+x swimming), serpenoids' θ."""
    conn = shared_connection("floating-snake", frame="com")
    _, mesh = shape_grid([conn.shape_range] * 2, grid)
    peaks = np.max(np.abs(constraint_curvature(conn.values(mesh))[..., 0]), axis=(0, 1))
    translation = float(max(peaks[0], peaks[1]) / peaks[2])
    systems = numbers["systems"]
    forward = {n: systems[n]["exact"][0] for n in SWIMMERS if n in systems}
    serpenoids = [n for n in systems if "serpenoid" in n]
    turning = {
        n: abs(systems[n]["exact"][2]) / max(abs(systems[n]["exact"][0]), 1e-300)
        for n in serpenoids
    }
    return [
        Claim.holds(
            "the floating snake's D_x and D_y vanish in its centre-of-mass frame",
            "§4.7.1, fig. 4.4b",
            condition=translation < ZERO,
            ours=f"max(|D_x|, |D_y|) / max|D_θ| = {translation:.2g} on a {grid}² grid",
            dissertation="D_x = D_y = 0 (momentum conservation)",
        ),
        Claim.holds(
            "clockwise circles about the straight shape swim the three-link swimmers forward",
            "figs. 4.9–4.10",
            condition=all(x > 0 for x in forward.values()),
            ours=", ".join(f"{n}: x = {x:.4g}" for n, x in forward.items()),
            dissertation="net +x motion",
        ),
        Claim.holds(
            "a clockwise circle (travelling wave) swims a serpenoid with no net rotation",
            "§4.7.5, fig. 4.12",
            condition=all(v < ZERO for v in turning.values()),
            ours=", ".join(f"{n}: |θ|/x = {v:.2g}" for n, v in turning.items()),
            dissertation="straight swimming",
        ),
    ]


def _reference_call(name: str) -> Call:
    """The shareable displacement of ``name``'s reference gait (:mod:`._shared`)."""
    centre, radius = _reference_gait(name)
    frame = LOCOMOTORS[name].frame  # named, as the body-frames study names it
    return (
        circle_displacement,
        {"system": name, "centre": centre, "radius": radius, "frame": frame},
    )


def _reference_rows(grid: int) -> tuple[list[list[Any]], list[FigureItem], dict[str, Any]]:
    """Table rows, figures and numbers of the reference gait of every catalogue locomotor."""
    figures, rows = [], []
    numbers: dict[str, Any] = {"systems": {}}
    closed = [n for n in LOCOMOTORS if not get_locomotor(n).tabulated]
    closed.sort(key=lambda n: "serpenoid" not in n and "contact" not in n)  # slowest first
    for name in closed:
        shared_connection(name)  # built here: forked workers inherit them
    # the coupled fluid's tabulations (seconds with a cold cache) beside the other displacements
    calls = [_reference_call(n) for n in closed]
    results = dict(zip(closed, shared_connections(list(LOCOMOTORS), calls), strict=True))
    for name, entry in LOCOMOTORS.items():
        locomotor = get_locomotor(name)
        conn = shared_connection(name)
        centre, radius = _reference_gait(name)
        gait = CircleGait(centre, radius, clockwise=True)
        if name not in results:  # a tabulated one: its displacement is quick
            results[name] = shared_calls([_reference_call(name)])[0]
        result = results[name]
        field = shape_field(LocomotionModel(locomotor, conn), "metric", "x", grid=grid, lattice=5)
        # the curvature of the field's own grid values: the same grid as the figure's panels
        peaks = np.max(np.abs(field.curvature[..., 0]), axis=(0, 1))
        fig = locomotor_field_figure(
            locomotor, field, gait_points=gait.point(np.linspace(0, 1, 200))
        )
        figures.append(
            FigureItem(
                f"fig_4_locomotion_{name.replace('-', '_')}",
                fig,
                f"{name} ({entry.description}), body frame {conn.frame}: (a–c) constraint "
                "curvature functions D_x, D_y, D_θ (red positive, white zero, black negative; "
                "grey: zero contour) with the reference gait (blue, clockwise circle of radius "
                f"{radius:g} about ({centre[0]:g}, {centre[1]:g})); (d) the "
                f"{locomotor.metric_name} metric's unit ellipses (long axis: "
                "cheap direction) with the body drawn at each shape.",
            )
        )
        rows.append(
            [
                name,
                conn.frame,
                locomotor.metric_name,
                *(rounded(v, 3) for v in peaks),
                *(rounded(v) for v in result.exact),
                *(rounded(v) for v in result.stokes),
                rounded(result.path_length),
            ]
        )
        numbers["systems"][name] = {
            "frame": conn.frame,
            "ccf_peak": [float(v) for v in peaks],
            "gait_radius": radius,
            "exact": [float(v) for v in result.exact],
            "stokes": [float(v) for v in result.stokes],
            "path_length": result.path_length,
        }
    return rows, figures, numbers


_FIELDS_HEADER = [
    "system",
    "frame",
    "metric",
    "max|D_x|",
    "max|D_y|",
    "max|D_θ|",
    "exact x",
    "exact y",
    "exact θ",
    "Stokes x",
    "Stokes y",
    "Stokes θ",
    "path length",
]


def locomotion_fields_study(quick: bool = False) -> Section:
    """CCFs and metric ellipse fields of every catalogue locomotor (figs. 4.4, 4.8–4.10, A.4).

    Parameters
    ----------
    quick : bool
        A 21-point grid instead of 41 (a smoke test).

    Returns
    -------
    Section
        With claims for fig. 4.4b, figs. 4.9–4.10 and the serpenoids' straight swimming.
    """
    t0 = time.perf_counter()
    grid = 21 if quick else 41
    rows, figures, numbers = _reference_rows(grid)
    claims = _field_claims(numbers, grid)
    numbers["runtime_s"] = time.perf_counter() - t0
    table = Table(
        "Reference gait (clockwise circle; about (1, 1) for the floating snake, about the "
        "straight shape otherwise): net displacement per cycle",
        _FIELDS_HEADER,
        rows,
    )
    com, forward, straight = claims
    paragraphs = [
        "Every moving-base system of the dissertation, from one pipeline: the body velocity of "
        "each link (or backbone element) is linear in the frame's body velocity and the shape "
        "velocity (eqs. 4.38–4.40 generalised), the medium gives each element a tensor (inertia "
        "and added mass, eqs. 4.41–4.42, or resistive drag, eqs. A.3–A.5), and the summed "
        "Pfaffian gives the local connection A (ξ = −A ṙ) and the reduced metric (eq. 4.7). "
        "Constraint curvature D = −curl A + [A₁, A₂] (eq. A.2) is evaluated from exact "
        "derivatives (tabulated and spline-differentiated for the coupled fluid).",
        f"The floating snake's D_x and D_y in its centre-of-mass frame: {com.ours} "
        f"({com.verdict}; fig. 4.4b, momentum conservation); shown here in the middle-link "
        "frame they do not vanish, because that frame itself moves. Clockwise circles about "
        f"the straight shape move the three-link swimmers by {forward.ours} ({forward.verdict}, "
        "figs. 4.9–4.10). The serpenoid continua (κ = α₁ sin 2πs/L + α₂ cos 2πs/L) turn a "
        f"clockwise circle — a travelling wave — into swimming with {straight.ours} "
        f"({straight.verdict}).",
        f"Grid {grid}×{grid}; runtime {numbers['runtime_s']:.1f} s.",
    ]
    return Section(
        title="Locomotion geometry: constraint curvature and metric fields of every locomotor",
        paragraphs=paragraphs,
        tables=[table],
        figures=figures,
        numbers=numbers,
        claims=claims,
    )


FRAMES = ("middle", "com", MINIMUM_PERTURBATION)
_FRAME_STYLE = {
    "middle": ("^-", "0.6"),
    "com": ("o-", "0.2"),
    MINIMUM_PERTURBATION: ("s-", "#c0392b"),
}
_FRAME_CASES = {
    "low-re-swimmer": np.array([0.25, 0.5, 1.0, 1.5]),
    "high-re-swimmer": np.array([0.25, 0.5, 1.0, 1.5]),
    "serpenoid-low-re": np.array([1.0, 2.0, 4.0, 6.0]),
}


def _frame_calls(name: str, radii: np.ndarray, grid: int) -> list[Call]:
    """The shareable displacements of :func:`_frame_errors` (its connections built here)."""
    calls: list[Call] = []
    for frame in FRAMES:
        options: dict[str, Any] = {"frame": frame}
        if frame == MINIMUM_PERTURBATION:
            options["grid"] = grid
        shared_connection(name, **options)  # built here: forked workers inherit it
        calls += [
            (
                circle_displacement,
                {"system": name, "centre": [0.0, 0.0], "radius": float(r), **options},
            )
            for r in radii
        ]
    return calls


def _frame_errors(name: str, radii: np.ndarray, grid: int) -> dict[str, np.ndarray]:
    """Relative Stokes error of clockwise circles in each of :data:`FRAMES`."""
    results = iter(shared_calls(_frame_calls(name, radii, grid)))
    out = {}
    for frame in FRAMES:
        errors = []
        for _ in radii:
            result = next(results)
            errors.append(
                np.linalg.norm(result.stokes - result.exact) / np.linalg.norm(result.exact)
            )
        out[frame] = np.array(errors)
    return out


def _frame_panels(grid: int) -> tuple[Figure, list[list[Any]], dict[str, Any]]:
    """Fig. A (Stokes error against radius per frame), its table rows and numbers."""
    fig = Figure(figsize=(11.5, 3.8), layout="constrained")
    axes = fig.subplots(1, 3)
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    # every displacement of the figure at once, the slowest system's first
    shared_calls([c for n, r in reversed(_FRAME_CASES.items()) for c in _frame_calls(n, r, grid)])
    for ax, (letter, (name, radii)) in zip(
        axes, zip("abc", _FRAME_CASES.items(), strict=True), strict=True
    ):
        errors = _frame_errors(name, radii, grid)
        for frame, values in errors.items():
            marker, colour = _FRAME_STYLE[frame]
            ax.loglog(radii, values, marker, color=colour, label=f"{frame} frame")
        ax.set_xlabel("gait radius (rad/m)" if "serpenoid" in name else "gait radius (rad)")
        ax.set_ylabel("|Stokes − exact| / |exact|")
        ax.set_title(f"({letter}) {name}", loc="left", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.set_xticks(radii)
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.legend(fontsize=8)
        for k, radius in enumerate(radii):
            rows.append([name, rounded(radius), *(rounded(float(errors[f][k]), 3) for f in FRAMES)])
        numbers[name] = {"radii": radii.tolist(), **{f: errors[f].tolist() for f in FRAMES}}
    return fig, rows, numbers


def _cubic_orders() -> tuple[list[float], list[float]]:
    """Stokes error of small circles about (0.5, 0.3) on the low-Re swimmer, and its orders."""
    conn = build_connection(get_locomotor("low-re-swimmer"))
    errors = []
    for radius in (0.04, 0.02, 0.01):
        gait = CircleGait([0.5, 0.3], radius)
        errors.append(
            float(np.linalg.norm(stokes_displacement(conn, gait) - exact_displacement(conn, gait)))
        )
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    return errors, [float(v) for v in orders]


def _frame_claims(numbers: dict[str, Any]) -> tuple[list[Claim], dict[str, float], list[str]]:
    """App. A.3: where minimum perturbation beats a link frame and the com frame."""
    mp = MINIMUM_PERTURBATION
    ratio = {
        name: float(np.min(np.array(numbers[name]["middle"]) / np.array(numbers[name][mp])))
        for name in _FRAME_CASES
    }
    beats_com = [
        name for name in _FRAME_CASES if np.all(np.array(numbers[name][mp]) < numbers[name]["com"])
    ]
    claims = [
        Claim.holds(
            "the Stokes approximation is more accurate in minimum-perturbation coordinates than "
            "in a link frame",
            "app. A.3",
            condition=all(r > 1 for r in ratio.values()),
            ours="error cut at least " + ", ".join(f"{r:.0f}× ({n})" for n, r in ratio.items()),
            dissertation="most accurate in minimum perturbation coordinates",
        ),
        Claim.holds(
            "the Stokes approximation is more accurate in minimum-perturbation coordinates than "
            "in the centre-of-mass frame",
            "app. A.3",
            condition=len(beats_com) == len(_FRAME_CASES),
            ours=f"smaller error at every radius for {', '.join(beats_com) or 'no system'} "
            f"of {len(_FRAME_CASES)}",
            dissertation="most accurate in minimum perturbation coordinates",
            note="minimising ∫‖A‖² bounds the neglected terms; it does not minimise each gait's "
            "error",
        ),
    ]
    return claims, ratio, beats_com


def body_frames_study(quick: bool = False) -> Section:
    """Stokes error in a link frame, the com frame and minimum-perturbation coordinates.

    Parameters
    ----------
    quick : bool
        A 25-point frame grid instead of 41.

    Returns
    -------
    Section
        With the claims of app. A.3 (minimum perturbation against a link and the com frame).
    """
    t0 = time.perf_counter()
    grid = 25 if quick else 41
    fig, rows, numbers = _frame_panels(grid)
    errors_small, orders = _cubic_orders()
    numbers["cubic_scaling"] = {
        "radii": [0.04, 0.02, 0.01],
        "errors": errors_small,
        "orders": orders,
    }
    claims, ratio, beats_com = _frame_claims(numbers)
    numbers["runtime_s"] = time.perf_counter() - t0
    others = [n for n in _FRAME_CASES if n not in beats_com]
    paragraphs = [
        "The Stokes approximation (the area integral of D over the region a gait encloses, "
        "eq. A.2) neglects the non-commutativity of SE(2) beyond the Lie bracket, and how much "
        "it misses depends on the body frame. Hatton & Choset's minimum-perturbation "
        "coordinates choose the frame (a function of shape) that makes ∫‖A‖² over the shape "
        "range as small as possible, by a Hodge–Helmholtz (least-squares) decomposition, and so "
        "make the approximation accurate (app. A.3). The exact displacement is the "
        "reconstruction integrated on SE(2), conjugated into each frame.",
        "Measured: against a link frame (the middle link) the minimum-perturbation frame cuts "
        "the error at least "
        + ", ".join(f"{ratio[n]:.0f}× ({n})" for n in _FRAME_CASES)
        + f" ({claims[0].verdict}). Against the centre-of-mass frame it is more accurate at "
        f"every radius for {', '.join(beats_com) or 'no system'}"
        + (f", not for {', '.join(others)}" if others else "")
        + f" ({claims[1].verdict}): minimising ‖A‖² bounds the neglected terms but is not the "
        "same as minimising the error of each gait. For small gaits the error falls like the "
        "cube of the amplitude: halving a circle about (0.5, 0.3) on the low-Re swimmer "
        f"divides it by 2^{orders[0]:.2f} and 2^{orders[1]:.2f}.",
        f"Frame grid {grid}×{grid}; runtime {numbers['runtime_s']:.1f} s.",
    ]
    return Section(
        title="Body frames: the minimum-perturbation frame and the Stokes approximation",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Relative Stokes error |Stokes − exact| / |exact| of clockwise circles about the "
                "straight shape",
                ["system", "radius", "middle link", "com", "min. perturbation"],
                rows,
            )
        ],
        figures=[
            FigureItem(
                "fig_A_stokes_error_frames",
                fig,
                "Relative error of the Stokes approximation against gait radius in the "
                "middle-link frame (light grey), the centre-of-mass frame (dark grey) and "
                "minimum-perturbation coordinates (red).",
            )
        ],
        numbers=numbers,
        claims=claims,
    )
