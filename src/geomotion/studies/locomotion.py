"""Studies of chapter 4 and appendix A: locomotion geometry of the moving-base systems.

* :func:`locomotion_fields_study` — constraint curvature functions (figs. 4.4, A.4) and the
  inertia / power metric fields (figs. 4.8b–4.10b) of every catalogue locomotor, with the exact
  and Stokes displacement of one reference gait each.
* :func:`body_frames_study` — the Stokes approximation's error against gait size in the default
  and the minimum-perturbation body frames (app. A.3: "most accurate in minimum perturbation
  coordinates").
* :func:`coupled_flow_study` — the boundary-element ideal fluid: validation against the
  analytic ellipse, panel convergence, and coupled against decoupled swimmers (§4.7.4).

``quick=True`` lowers the grid resolutions (a smoke test of the pipeline).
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
    build_connection,
    constraint_curvature,
    displacement,
    exact_displacement,
    shape_grid,
    stokes_displacement,
)
from geomotion.locomotion.fields import cartographic_chart, shape_field
from geomotion.locomotion.models import LocomotionModel
from geomotion.mechanics.media import ellipse_added_mass_diagonal
from geomotion.mechanics.potential_flow import ellipse_chain_added_mass
from geomotion.plots.locomotion import locomotor_figure, plot_ccf, shape_unit
from geomotion.studies.section import CHAPTERS, FigureItem, Section, Study, Table, rounded
from geomotion.systems.locomotors import LOCOMOTORS, get_locomotor

__all__ = [
    "body_frames_study",
    "coupled_flow_study",
    "locomotion_fields_study",
    "empirical_study",
    "gait_optimizer_study",
    "pacing_study",
]

#: reference gait per system kind: clockwise circle about the straight shape (radius, rad or rad/m)
REFERENCE_RADIUS = {"chain": 1.0, "serpenoid": 4.0}


def _radius(name: str) -> float:
    return REFERENCE_RADIUS["serpenoid" if "serpenoid" in name or "contact" in name else "chain"]


def locomotion_fields_study(quick: bool = False) -> Section:
    """CCFs and metric ellipse fields of every catalogue locomotor (figs. 4.4, 4.8–4.10, A.4)."""
    t0 = time.perf_counter()
    grid = 21 if quick else 41
    figures, rows = [], []
    numbers: dict[str, Any] = {"systems": {}}
    for name, entry in LOCOMOTORS.items():
        locomotor = get_locomotor(name)
        conn = build_connection(locomotor)
        radius = _radius(name)
        # the floating snake turns with gaits in the corners (fig. 4.8); the others swim with
        # gaits about the straight shape
        centre = [1.0, 1.0] if name == "floating-snake" else [0.0, 0.0]
        radius = 0.8 if name == "floating-snake" else radius
        gait = CircleGait(centre, radius, clockwise=True)
        result = displacement(conn, gait)
        _, mesh = shape_grid([conn.shape_range] * 2, grid)
        ccf = constraint_curvature(conn.values(mesh))[..., 0]
        peaks = np.max(np.abs(ccf), axis=(0, 1))
        fig = locomotor_figure(
            locomotor, conn, grid=grid, gait_points=gait.point(np.linspace(0, 1, 200))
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
    numbers["runtime_s"] = time.perf_counter() - t0
    table = Table(
        "Reference gait (clockwise circle; about (1, 1) for the floating snake, about the "
        "straight shape otherwise): net displacement per cycle",
        [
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
        ],
        rows,
    )
    paragraphs = [
        "Every moving-base system of the dissertation, from one pipeline: the body velocity of "
        "each link (or backbone element) is linear in the frame's body velocity and the shape "
        "velocity (eqs. 4.38–4.40 generalised), the medium gives each element a tensor (inertia "
        "and added mass, eqs. 4.41–4.42, or resistive drag, eqs. A.3–A.5), and the summed "
        "Pfaffian gives the local connection A (ξ = −A ṙ) and the reduced metric (eq. 4.7). "
        "Constraint curvature D = −curl A + [A₁, A₂] (eq. A.2) is evaluated from exact "
        "derivatives (tabulated and spline-differentiated for the coupled fluid).",
        "The floating snake's D_x and D_y vanish in its centre-of-mass frame (momentum "
        "conservation, fig. 4.4b); shown here in the middle-link frame they do not, because that "
        "frame itself moves. The three-link swimmers' D_x is sign-definite around the straight "
        "shape, so clockwise circles there swim forward (+x), as in figs. 4.9–4.10. The serpenoid "
        "continua (κ = α₁ sin 2πs/L + α₂ cos 2πs/L, one wavelength) turn a clockwise circle — a "
        "travelling wave — into forward swimming with no net rotation (D_θ is odd in α₂).",
        f"Grid {grid}×{grid}; runtime {numbers['runtime_s']:.1f} s.",
    ]
    return Section(
        title="Locomotion geometry: constraint curvature and metric fields of every locomotor",
        paragraphs=paragraphs,
        tables=[table],
        figures=figures,
        numbers=numbers,
    )


FRAMES = ("middle", "com", MINIMUM_PERTURBATION)
_FRAME_STYLE = {
    "middle": ("^-", "0.6"),
    "com": ("o-", "0.2"),
    MINIMUM_PERTURBATION: ("s-", "#c0392b"),
}


def _frame_errors(name: str, radii: np.ndarray, grid: int) -> dict[str, np.ndarray]:
    """Relative Stokes error of clockwise circles in each of :data:`FRAMES`."""
    connections = {
        "middle": build_connection(get_locomotor(name, frame="middle")),
        "com": build_connection(get_locomotor(name, frame="com")),
        MINIMUM_PERTURBATION: build_connection(
            get_locomotor(name), frame=MINIMUM_PERTURBATION, grid=grid
        ),
    }
    out = {}
    for frame, conn in connections.items():
        errors = []
        for radius in radii:
            result = displacement(conn, CircleGait([0.0, 0.0], radius, clockwise=True))
            errors.append(
                np.linalg.norm(result.stokes - result.exact) / np.linalg.norm(result.exact)
            )
        out[frame] = np.array(errors)
    return out


def body_frames_study(quick: bool = False) -> Section:
    """Stokes error in a link frame, the com frame and minimum-perturbation coordinates."""
    t0 = time.perf_counter()
    grid = 25 if quick else 41
    cases = {
        "low-re-swimmer": np.array([0.25, 0.5, 1.0, 1.5]),
        "high-re-swimmer": np.array([0.25, 0.5, 1.0, 1.5]),
        "serpenoid-low-re": np.array([1.0, 2.0, 4.0, 6.0]),
    }
    fig = Figure(figsize=(11.5, 3.8), layout="constrained")
    axes = fig.subplots(1, 3)
    rows: list[list[Any]] = []
    numbers: dict[str, Any] = {}
    for ax, (letter, (name, radii)) in zip(
        axes, zip("abc", cases.items(), strict=True), strict=True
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
    # the error of the Stokes approximation is cubic in the amplitude for small gaits
    conn = build_connection(get_locomotor("low-re-swimmer"))
    small = np.array([0.04, 0.02, 0.01])
    errors_small = []
    for radius in small:
        gait = CircleGait([0.5, 0.3], radius)
        errors_small.append(
            float(np.linalg.norm(stokes_displacement(conn, gait) - exact_displacement(conn, gait)))
        )
    orders = np.log2(np.array(errors_small[:-1]) / np.array(errors_small[1:]))
    numbers["cubic_scaling"] = {
        "radii": small.tolist(),
        "errors": errors_small,
        "orders": orders.tolist(),
    }
    numbers["runtime_s"] = time.perf_counter() - t0
    ratio = {
        name: float(
            np.min(
                np.array(numbers[name]["middle"]) / np.array(numbers[name][MINIMUM_PERTURBATION])
            )
        )
        for name in cases
    }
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
        + ", ".join(f"{ratio[n]:.0f}× ({n})" for n in cases)
        + ". Against the centre-of-mass frame it wins clearly for the viscous systems "
        "(low-Re swimmer, serpenoid) and is on par for the high-Re swimmer, whose com frame is "
        "already nearly optimal — minimising ‖A‖² bounds the neglected terms but is not the "
        "same as minimising the error of each gait. For small gaits the error falls like the "
        f"cube of the amplitude: halving a circle about (0.5, 0.3) on the low-Re swimmer "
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
    )


def coupled_flow_study(quick: bool = False) -> Section:
    """BEM validation and the hydrodynamically coupled against the decoupled swimmer."""
    t0 = time.perf_counter()
    density = 1.0
    a, b = 0.45, 0.05
    exact = ellipse_added_mass_diagonal(a, b, density)
    validation = []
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
    coupled_sys = get_locomotor("high-re-swimmer-coupled")
    coupled = build_connection(coupled_sys)
    decoupled_sys = get_locomotor("high-re-swimmer")
    decoupled = build_connection(decoupled_sys)
    grid = 21 if quick else 41
    axes_, mesh = shape_grid([coupled.shape_range] * 2, grid)
    dc = constraint_curvature(coupled.values(mesh))[..., 0]
    dd = constraint_curvature(decoupled.values(mesh))[..., 0]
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
    numbers["runtime_s"] = time.perf_counter() - t0
    paragraphs = [
        "The coupled fluid's kinetic energy is found for the whole chain at each shape by a "
        "boundary-element solution of 2-D potential flow (direct formulation, constant-strength "
        "straight panels with exact panel integrals), so that the links shield each other "
        "(Kanso et al. 2005). A single ellipse checks it against the closed-form added masses "
        "(surge πρb², sway πρa², rotation πρ(a² − b²)²/8): the error falls at second order with "
        "the panel count. The connection is tabulated on a 25×25 shape grid (cached) and "
        "interpolated by cubic splines.",
        "As §4.7.4 says, the decoupled model is not precise but captures the behaviour: the "
        "curvature maps have the same structure and signs, and the coupled swimmer moves "
        "4–10 % less per cycle about the straight shape (table), consistent with neighbouring "
        "links shielding each other's sway added mass once the body bends.",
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
    )


def pacing_study(quick: bool = False) -> Section:
    """Fig. 4.11: pacing a fixed circular gait of the low-Re serpenoid for both costs."""
    from geomotion.locomotion.pacing import pace_gait
    from geomotion.plots.locomotion.pacing import pacing_figure

    t0 = time.perf_counter()
    locomotor = get_locomotor("serpenoid-low-re")
    conn = build_connection(locomotor)
    gait = CircleGait([0.0, 0.0], 4.0, clockwise=True)
    nodes = 64 if quick else 128
    results = {
        cost: pace_gait(conn, gait, cost=cost, nodes=nodes) for cost in ("pathlength", "inertial")
    }
    rows = []
    numbers: dict[str, Any] = {}
    for cost, result in results.items():
        c = result.costs
        rows.append(
            [
                cost,
                rounded(c.torque_squared),
                rounded(c.cost_pointwise),
                rounded(c.cost_mean_effort),
                rounded(float(result.metric_speed.min())),
                rounded(float(result.metric_speed.max())),
            ]
        )
        numbers[cost] = {
            "torque_squared": c.torque_squared,
            "cost_pointwise": c.cost_pointwise,
            "cost_mean_effort": c.cost_mean_effort,
            "metric_speed_range": [
                float(result.metric_speed.min()),
                float(result.metric_speed.max()),
            ],
        }
    uniform = results["inertial"].uniform_costs
    rows.append(
        [
            "constant phase rate",
            rounded(uniform.torque_squared),
            rounded(uniform.cost_pointwise),
            rounded(uniform.cost_mean_effort),
            "",
            "",
        ]
    )
    model = LocomotionModel(locomotor, conn)
    ccf = shape_field(model, "ccf", "x", grid=41)
    fig = pacing_figure(
        ccf,
        cartographic_chart(ccf),
        gait,
        list(results.values()),
        shape_unit=shape_unit(locomotor),
    )
    ratio = results["inertial"].costs.torque_squared / results["pathlength"].costs.torque_squared
    numbers["torque_squared_ratio_inertial_to_pathlength"] = ratio
    speeds = results["inertial"].metric_speed
    spread = 100 * np.ptp(speeds) / (2 * np.mean(speeds))
    numbers["runtime_s"] = time.perf_counter() - t0
    paragraphs = [
        "Fig. 4.11: the low-Reynolds serpenoid runs a fixed circle in shape space (radius "
        "4 rad/m about the straight shape, clockwise) in a fixed period; only the pacing along "
        "it changes. The path-length cost does not depend on the pacing, and the pacing it "
        "implies is constant metric speed. The inertial cost ∫‖τ‖² (τ = M r̈ + C ṙ in the power "
        "metric, the reduced dynamics) is minimised over the phase rate at fixed period by IPOPT "
        "with the exact Hessian.",
        f"The inertial pacing varies its metric speed by ±{spread:.0f} % "
        "around the gait — speeding up and slowing down where the metric's curvature changes, "
        "as the dissertation describes — and needs "
        f"{100 * (1 - ratio):.0f} % less ∫‖τ‖² than the constant-metric-speed pacing.",
        f"Runtime {numbers['runtime_s']:.1f} s.",
    ]
    return Section(
        title="Pacing a fixed gait: path-length against inertial cost (fig. 4.11)",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Costs of the paced circle (period 1 s)",
                ["pacing", "∫‖τ‖²", "C_i", "C_ii", "min |ṙ|_M", "max |ṙ|_M"],
                rows,
            )
        ],
        figures=[
            FigureItem(
                "fig_4_11_pacing",
                fig,
                "(a) The circular gait over the x constraint curvature with points evenly spaced "
                "in time for the path-length (blue) and inertial (orange) pacings; (b) the same "
                "in coordinates normalised by the power metric (its cartographic map, fig. "
                "4.11c): the circle is not a circle of the metric, so its curvature varies along "
                "it; (c) the metric speed along the gait; (d) the shape velocities over one "
                "period.",
            )
        ],
        numbers=numbers,
    )


def empirical_study(quick: bool = False) -> Section:
    """Ch. 7: fitting a connection and a power metric to (SYNTHETIC) test motions."""
    from geomotion.empirical import fit_from_csv, fit_samples, shipped_dataset, synthetic_samples
    from geomotion.plots.empirical import empirical_figure

    t0 = time.perf_counter()
    truth_model = build_connection(get_locomotor("serpenoid-low-re"))
    fitted = fit_from_csv(shipped_dataset("connection"), shipped_dataset("power"))
    axes_, mesh = shape_grid([(-6.0, 6.0)] * 2, 15)
    true = truth_model.values(mesh)
    rows = []
    numbers: dict[str, Any] = {"recovery": []}
    for per_shape in (2, 4) if quick else (2, 4, 8, 16):
        conn_samples, power_samples = synthetic_samples(
            truth_model, shapes=mesh.reshape(-1, 2), per_shape=per_shape, noise=0.02, seed=3
        )
        result = fit_samples(conn_samples, power_samples, axes=axes_)
        err_a = float(
            np.linalg.norm(result.connection - true.connection) / np.linalg.norm(true.connection)
        )
        err_m = float(np.linalg.norm(result.metric - true.metric) / np.linalg.norm(true.metric))
        rows.append(
            [
                per_shape,
                conn_samples.shape.shape[0],
                rounded(100 * err_a, 3),
                rounded(100 * err_m, 3),
            ]
        )
        numbers["recovery"].append(
            {"per_shape": per_shape, "connection_error": err_a, "metric_error": err_m}
        )
    fig = empirical_figure(fitted)
    gait = optimize_gait_summary(fitted, truth_model)
    numbers["gait"] = gait
    numbers["runtime_s"] = time.perf_counter() - t0
    paragraphs = [
        "Chapter 7 fits a local connection and a dissipative power metric to small test motions "
        "of a snake on granular media. The CMU measurements are not available, so the data here "
        "are SYNTHETIC: test motions of the serpenoid-low-re model with 2 % noise (shipped as "
        "CSV in the package, and the default input of geomotion fit). A is fitted by "
        "kernel-weighted local-linear regression of ξ on α̇ around each grid node; the metric "
        "by the least-squares solution of eqs. 7.4–7.6 (with the cross term c·dα1·dα2; see "
        "Errata), clipped to be positive definite.",
        "The fit recovers the known model to about 1 %, improving as the samples grow (table). "
        "Its curvature in minimum-perturbation coordinates and its Tissot ellipses reproduce "
        "the structure of figs. 7.1–7.2; the cartographic reparameterisation (grid nodes "
        "relaxed as springs whose rest lengths are their metric lengths) cuts the metric's "
        "distortion by about half. A maximum-efficiency gait optimised on the fitted model "
        f"reaches η = {gait['fitted']:.4g} against {gait['true']:.4g} on the true model "
        f"(the fitted model's gait, run on the true model: {gait['fitted_on_true']:.4g}).",
        f"Runtime {numbers['runtime_s']:.1f} s.",
    ]
    return Section(
        title="Empirical connection and power metric (ch. 7, SYNTHETIC data)",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Recovery of the known model (15×15 grid over ±6 rad/m, 2 % noise): relative "
                "error, %",
                ["motions per shape", "samples", "connection A", "power metric"],
                rows,
            )
        ],
        figures=[
            FigureItem(
                "fig_7_1_7_2_empirical",
                fig,
                "Fit of SYNTHETIC test motions: (a) the −A_x vector field over D_x and (b) D_θ "
                "in minimum-perturbation coordinates (fig. 7.1); (c) the fitted power metric's "
                "Tissot ellipses (fig. 7.2A); (d) the same after the cartographic "
                "reparameterisation (fig. 7.2B).",
            )
        ],
        numbers=numbers,
    )


def optimize_gait_summary(fitted: Any, truth: Any) -> dict[str, float]:
    """Max-efficiency x gait on a fitted and on the true model (path-length cost)."""
    from geomotion.locomotion import PacedGait, exact_displacement, gait_path_length
    from geomotion.locomotion.gait_optimizer import optimize_gait

    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 3.0, clockwise=True), 16)
    on_fit = optimize_gait(fitted.connection_field(), start)
    on_true = optimize_gait(truth, start)
    g = exact_displacement(truth, on_fit.gait.as_gait())
    return {
        "fitted": on_fit.efficiency,
        "true": on_true.efficiency,
        "fitted_on_true": float(
            np.hypot(g[0], g[1]) / gait_path_length(truth, on_fit.gait.as_gait())
        ),
    }


GAIT_CASES: list[tuple[str, str, tuple[float, float], float, str]] = [
    ("floating-snake", "theta", (1.2, 1.2), 0.6, "fig. 4.8"),
    ("high-re-swimmer", "x", (0.0, 0.0), 1.0, "fig. 4.9"),
    ("high-re-swimmer-coupled", "x", (0.0, 0.0), 1.0, "fig. 4.10"),
    ("serpenoid-high-re", "x", (0.0, 0.0), 3.0, "fig. 4.12"),
]


def _high_re_serpenoid_surface(
    conn: Any, results: dict[tuple[str, str], Any], numbers: dict[str, Any]
) -> FigureItem:
    """Fig. 4.12b: the high-Re serpenoid's metric as a surface in ℝ³, with its optimal gaits."""
    from geomotion.locomotion.embedding import metric_surface
    from geomotion.plots.locomotion.embedding import metric_surface_figure

    runs = {
        "max displacement": results["displacement", "pathlength"],
        "max efficiency, inertial C_ii": results["efficiency", "inertial"],
        "max efficiency, path length": results["efficiency", "pathlength"],
    }
    axes, mesh = shape_grid([conn.shape_range] * 2, 25)
    surface = metric_surface(axes, conn.metric(mesh))
    phase = np.linspace(0.0, 1.0, 129)
    gaits = [(label, res.gait.as_gait().point(phase)) for label, res in runs.items()]
    moved = float(np.hypot(*runs["max displacement"].displacement[:2]))
    numbers["serpenoid-high-re/surface"] = {
        "distortion_flat": surface.flat_distortion,
        "distortion_surface": surface.distortion,
        "extent": np.ptp(surface.positions.reshape(-1, 3), axis=0).tolist(),
    }
    fig = metric_surface_figure(
        surface,
        gaits,
        "serpenoid-high-re: kinetic-energy metric as a surface in ℝ³ with its optimal gaits",
        shape_labels=conn.shape_labels,
        shape_unit="rad/m",
    )
    return FigureItem(
        "fig_4_12b_metric_surface",
        fig,
        "Fig. 4.12b: the high-Re serpenoid's reduced kinetic-energy metric relaxed into a "
        "surface in ℝ³ whose distances are metric distances (spring distortion "
        f"{surface.flat_distortion:.3f} for the flat shape grid, {surface.distortion:.4f} on the "
        f"surface), with the maximum-displacement gait (|g| = {moved:.4f} body lengths per "
        "cycle) and the maximum-efficiency gaits for the inertial and path-length costs; "
        "markers are waypoints, evenly spaced in time.",
    )


SCALING_RADII = (0.05, 0.1, 0.2, 0.4)


def _scaling_rows(numbers: dict[str, Any]) -> list[list[Any]]:
    """§4.5.1: log–log slopes of the two costs of circles of radius r about the straight shape."""
    from geomotion.locomotion import PacedGait, gait_costs

    rows = []
    for name in ("low-re-swimmer", "high-re-swimmer", "floating-snake"):
        conn = build_connection(get_locomotor(name))
        costs = [
            gait_costs(conn, PacedGait.from_gait(CircleGait([0.0, 0.0], r), 64))
            for r in SCALING_RADII
        ]
        logr = np.log(SCALING_RADII)
        drag = float(np.polyfit(logr, np.log([c.path_length for c in costs]), 1)[0])
        inertial = float(np.polyfit(logr, np.log([c.cost_mean_effort for c in costs]), 1)[0])
        numbers[f"scaling/{name}"] = {"path_length_slope": drag, "mean_effort_slope": inertial}
        rows.append([name, rounded(drag, 3), rounded(inertial, 3)])
    return rows


def gait_optimizer_study(quick: bool = False) -> Section:
    """Figs. 4.8–4.10, 4.12: max-efficiency gaits for the inertial and the path-length cost."""
    from geomotion.locomotion import PacedGait
    from geomotion.locomotion.gait_optimizer import optimize_gait
    from geomotion.plots.locomotion.gait import (
        GAIT_ELLIPSE_GRID,
        GAIT_FIGURE_GRID,
        gait_figure,
    )

    t0 = time.perf_counter()
    rows, figures = [], []
    numbers: dict[str, Any] = {}
    cases = GAIT_CASES[:2] if quick else GAIT_CASES
    for name, direction, centre, radius, figure in cases:
        locomotor = get_locomotor(name)
        conn = build_connection(locomotor)
        model = LocomotionModel(locomotor, conn)
        start = PacedGait.from_gait(CircleGait(list(centre), radius, clockwise=True), 16)
        runs = [("efficiency", "pathlength"), ("efficiency", "inertial")]
        if direction != "theta":
            runs.append(("displacement", "pathlength"))
        results = {}
        for objective, cost in runs:
            res = optimize_gait(conn, start, objective=objective, direction=direction, cost=cost)
            results[objective, cost] = res
            moved = res.displacement[2] if direction == "theta" else np.hypot(*res.displacement[:2])
            area = abs(res.gait.as_gait().signed_area())
            rows.append(
                [
                    name,
                    objective,
                    cost,
                    rounded(float(moved)),
                    rounded(res.cost),
                    rounded(res.efficiency),
                    rounded(res.initial_efficiency),
                    rounded(area),
                    res.iterations,
                    rounded(res.solve_time_s, 3),
                    ", ".join(f"α{b['shape']} {b['side']}" for b in res.active_bounds) or "—",
                ]
            )
            key = f"{name}/{cost}" if objective == "efficiency" else f"{name}/max-displacement"
            numbers[key] = {
                "displacement": res.displacement.tolist(),
                "efficiency": res.efficiency,
                "cost": res.cost,
                "area": area,
                "success": res.success,
                "solve_time_s": res.solve_time_s,
            }
        others = []
        if ("displacement", "pathlength") in results:
            others.append(("max displacement", results["displacement", "pathlength"]))
        figures.append(
            FigureItem(
                f"fig_4_gait_{name.replace('-', '_')}",
                gait_figure(
                    shape_field(model, "ccf", direction, grid=GAIT_FIGURE_GRID),
                    shape_field(model, "metric", "x", grid=GAIT_ELLIPSE_GRID),
                    results["efficiency", "inertial"],
                    start,
                    others=others,
                    shape_unit=shape_unit(locomotor),
                ),
                f"{name} ({figure}): maximum-efficiency {direction} gait for the inertial cost "
                "C_ii (blue, dots evenly spaced in time) from a clockwise circle (dashed)"
                + (", and the maximum-displacement gait (orange)" if others else "")
                + ", over the curvature (a) and the metric ellipses (b).",
            )
        )
        if name == "serpenoid-high-re":
            figures.append(_high_re_serpenoid_surface(conn, results, numbers))
    scaling = _scaling_rows(numbers)
    from geomotion.locomotion.soap_bubble import soap_bubble_flow

    low_re = build_connection(get_locomotor("low-re-swimmer"))
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 1.0, clockwise=True), 16)
    t_flow = time.perf_counter()
    flowed = soap_bubble_flow(low_re, start)
    eta_flow, flow_iterations = flowed.value, flowed.iterations
    t_flow = time.perf_counter() - t_flow
    t_nlp = time.perf_counter()
    eta_nlp = optimize_gait(low_re, start).efficiency
    t_nlp = time.perf_counter() - t_nlp
    numbers["soap_bubble_vs_nlp"] = {
        "flow": eta_flow,
        "nlp": eta_nlp,
        "flow_iterations": flow_iterations,
        "flow_s": t_flow,
        "nlp_s": t_nlp,
    }
    numbers["runtime_s"] = time.perf_counter() - t0
    paragraphs = [
        "Maximum-efficiency gaits found from the geometry alone (§4.6): the discrete gait's "
        "exact displacement (Magnus integration of the reconstruction) and cost, both with "
        "exact gradients, maximised by SLSQP with the gait kept simple and inside the shape "
        "range. Each is found in under a second; optimisation by forward simulation of the "
        "same gaits takes 80–230 s for equal or lower efficiency (benchmarks/gaits.py).",
        "As §4.5.1 predicts, the inertial-cost gait encloses more area than the path-length one: "
        "for small circles about the straight shape the drag cost grows like r and the inertial "
        "cost like √r (the log–log slopes in the second table). The floating snake's turning "
        "gait presses on the shape bounds (active bounds in the table): it has no interior "
        "optimum. For the x-swimmers the maximum-displacement gait (figs. 4.9, 4.10 and 4.12, "
        "orange) moves further than the maximum-efficiency gaits and is less efficient under "
        "the path-length cost.",
        "The dissertation's own optimizer, the soap-bubble gradient flow ẇ = ∇η (eq. 4.16, the "
        "Lie-bracket 'pressure' ∇g against the cost's 'stiffness' (g/C)∇C), run to equilibrium "
        f"on the low-Re swimmer reaches η = {eta_flow:.6f} in {flow_iterations} steps "
        f"({t_flow:.1f} s); the constrained NLP on the same discrete objective reaches "
        f"η = {eta_nlp:.6f} in {t_nlp:.2f} s.",
        f"Runtime {numbers['runtime_s']:.1f} s.",
    ]
    return Section(
        title="Optimal gaits: inertial against path-length cost (figs. 4.8–4.10, 4.12)",
        paragraphs=paragraphs,
        tables=[
            Table(
                "Optimal gaits (x: |translation| with zero net rotation; θ: rotation)",
                [
                    "system",
                    "objective",
                    "cost",
                    "displacement",
                    "cost value",
                    "efficiency",
                    "initial η",
                    "area",
                    "iterations",
                    "solve s",
                    "active bounds",
                ],
                rows,
            ),
            Table(
                "§4.5.1 scaling: slope of log cost against log r for circles of radius "
                f"{', '.join(f'{r:g}' for r in SCALING_RADII)} rad about the straight shape "
                "(r: 1, √r: 0.5)",
                ["system", "path length (drag)", "mean-effort C_ii (inertial)"],
                scaling,
            ),
        ],
        figures=figures,
        numbers=numbers,
    )


STUDIES: list[Study] = [
    Study(CHAPTERS[2], locomotion_fields_study),  # chapter 4
    Study(CHAPTERS[2], body_frames_study),  # chapter 4
    Study(CHAPTERS[2], coupled_flow_study),  # chapter 4
    Study(CHAPTERS[2], pacing_study),  # chapter 4
    Study(CHAPTERS[2], gait_optimizer_study),  # chapter 4
    Study(CHAPTERS[5], empirical_study),  # chapter 7
]
"""This module's report studies, in report order."""
