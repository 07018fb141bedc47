"""Ch. 7: an empirical local connection and power metric, fitted to (SYNTHETIC) test motions.

:func:`empirical_study` fits the shipped SYNTHETIC dataset (test motions of
``serpenoid-low-re`` with noise), measures how well fits recover the known model, draws figs.
7.1–7.2 and checks the chapter's statements about the power metric.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from geomotion.locomotion import CircleGait, shape_grid
from geomotion.studies.locomotion._shared import (
    Call,
    optimum_call,
    shared_calls,
    shared_connection,
)
from geomotion.studies.section import Claim, FigureItem, Section, Table, rounded

__all__ = ["empirical_study"]

#: the ring of shapes (fraction of the fit box) where directions of motion are compared
_RING = 0.5


def _metric_claims(fitted: Any, chart: Any) -> list[Claim]:
    """Fig. 7.2A: around cheaper than across, α1 against α2; fig. 7.2B: less distortion."""
    lo, hi = fitted.axes[0][0], fitted.axes[0][-1]
    radius = _RING * 0.5 * (hi - lo)
    phase = np.linspace(0.0, 2 * np.pi, 64, endpoint=False)
    radial = np.stack([np.cos(phase), np.sin(phase)], axis=-1)
    tangent = np.stack([-np.sin(phase), np.cos(phase)], axis=-1)
    metric = fitted.connection_field().metric(0.5 * (lo + hi) + radius * radial)
    around = float(np.mean(np.einsum("pi,pij,pj->p", tangent, metric, tangent)))
    across = float(np.mean(np.einsum("pi,pij,pj->p", radial, metric, radial)))
    m11, m22 = float(np.mean(metric[:, 0, 0])), float(np.mean(metric[:, 1, 1]))
    before, after = chart.distortion_before, chart.distortion_after
    note = "SYNTHETIC data from serpenoid-low-re, not the CMU measurements"
    return [
        Claim.holds(
            "passing a wave down the body (around the shape space) costs less than crossing "
            "its centre",
            "§7.1, fig. 7.2A",
            condition=around < across,
            ours=f"mean tangential M = {around:.3g}, radial M = {across:.3g} on the ring "
            f"|α| = {radius:g}",
            dissertation="moving around the shape space is easier than crossing the center",
            note=note,
        ),
        Claim.holds(
            "moving in the α1 (sine) direction is slightly easier than in the α2 (cosine) one",
            "§7.1, fig. 7.2A",
            condition=m11 < m22,
            ours=f"mean M₁₁ = {m11:.3g} against M₂₂ = {m22:.3g} on the ring",
            dissertation="slightly easier in the α1 sine mode direction",
            note=note,
        ),
        Claim.holds(
            "the cartographic reparameterisation significantly reduces the metric's distortion",
            "§7.1, fig. 7.2B",
            condition=after < 0.75 * before,
            ours=f"{before:.3f} → {after:.3f}",
            dissertation="significantly reduces the distortion",
            note="'significantly' read as by more than a quarter; " + note,
        ),
    ]


#: motions per shape of the recovery table's fits
_PER_SHAPE = (2, 4, 8, 16)


def _recovery_point(per_shape: int) -> dict[str, Any]:
    """One row of the recovery table: a fit of synthetic samples of the known model (shareable)."""
    from geomotion.empirical import fit_samples, synthetic_samples

    truth_model = shared_connection("serpenoid-low-re")
    axes_, mesh = shape_grid([(-6.0, 6.0)] * 2, 15)
    true = truth_model.values(mesh)
    conn_samples, power_samples = synthetic_samples(
        truth_model, shapes=mesh.reshape(-1, 2), per_shape=per_shape, noise=0.02, seed=3
    )
    result = fit_samples(conn_samples, power_samples, axes=axes_)
    err_a = float(
        np.linalg.norm(result.connection - true.connection) / np.linalg.norm(true.connection)
    )
    err_m = float(np.linalg.norm(result.metric - true.metric) / np.linalg.norm(true.metric))
    row = [per_shape, conn_samples.shape.shape[0], rounded(100 * err_a, 3), rounded(100 * err_m, 3)]
    return {
        "row": row,
        "recovery": {"per_shape": per_shape, "connection_error": err_a, "metric_error": err_m},
    }


def _recovery_calls(quick: bool) -> list[Call]:
    return [(_recovery_point, {"per_shape": n}) for n in _PER_SHAPE[: 2 if quick else 4]]


def _recovery(quick: bool) -> tuple[list[list[Any]], list[dict[str, Any]]]:
    """Relative error of fits of synthetic samples of the known model, growing sample counts."""
    points = shared_calls(_recovery_calls(quick))
    return [p["row"] for p in points], [p["recovery"] for p in points]


def _shipped_fit() -> Any:
    """The fit of the shipped SYNTHETIC dataset (a shareable call: kept for the workers)."""
    from geomotion.empirical import fit_from_csv, shipped_dataset

    return fit_from_csv(shipped_dataset("connection"), shipped_dataset("power"))


def _fit_optimum(max_waypoints: int | None) -> dict[str, Any]:
    """Max-efficiency x gait on the fitted model from a clockwise circle r = 3 (shareable)."""
    from geomotion.locomotion import PacedGait
    from geomotion.locomotion.gait_optimizer import optimize_gait

    fitted = shared_calls([(_shipped_fit, {})])[0]
    start = PacedGait.from_gait(CircleGait([0.0, 0.0], 3.0, clockwise=True), 16)
    return {"result": optimize_gait(fitted.connection_field(), start, max_waypoints=max_waypoints)}


def _gait_calls(max_waypoints: int | None) -> list[Call]:
    """The two optimisations of :func:`_gait_on_fit`, the fitted model's (slower) first."""
    return [
        (_fit_optimum, {"max_waypoints": max_waypoints}),
        optimum_call("serpenoid-low-re", [0.0, 0.0], 3.0, max_waypoints=max_waypoints),
    ]


def empirical_study(quick: bool = False) -> Section:
    """Ch. 7: fitting a connection and a power metric to (SYNTHETIC) test motions.

    Parameters
    ----------
    quick : bool
        Two sample counts in the recovery table instead of four.

    Returns
    -------
    Section
        With the claims of fig. 7.2 (the metric's anisotropy and the cartographic map).
    """
    from geomotion.empirical.fitted import fit_figure_data
    from geomotion.plots.empirical import empirical_figure

    t0 = time.perf_counter()
    truth_model = shared_connection("serpenoid-low-re")
    fitted = shared_calls([(_shipped_fit, {})])[0]  # kept here: forked workers inherit it
    # the two gait optimisations and the recovery fits side by side, the slowest first
    shared_calls([*_gait_calls(16 if quick else None), *_recovery_calls(quick)[::-1]])
    rows, recovery = _recovery(quick)
    numbers: dict[str, Any] = {"recovery": recovery}
    views = fit_figure_data(fitted)
    fig = empirical_figure(views)
    claims = _metric_claims(fitted, views.chart)
    numbers["metric"] = {
        "distortion_before": views.chart.distortion_before,
        "distortion_after": views.chart.distortion_after,
    }
    gait = _gait_on_fit(truth_model, 16 if quick else None)
    numbers["gait"] = gait
    worst = max(r["connection_error"] for r in recovery[-1:]) * 100
    worst_m = max(r["metric_error"] for r in recovery[-1:]) * 100
    improving = all(
        b["connection_error"] <= a["connection_error"]
        for a, b in zip(recovery[:-1], recovery[1:], strict=True)
    )
    around, sine, flatter = claims
    numbers["runtime_s"] = time.perf_counter() - t0
    paragraphs = [
        "Chapter 7 fits a local connection and a dissipative power metric to small test motions "
        "of a snake on granular media. The CMU measurements are not available, so the data here "
        "are SYNTHETIC: test motions of the serpenoid-low-re model with 2 % noise (shipped as "
        "CSV in the package, and the default input of geomotion fit). A is fitted by "
        "kernel-weighted local-linear regression of ξ on α̇ around each grid node; the metric "
        "by the least-squares solution of eqs. 7.4–7.6 (with the cross term c·dα1·dα2; see "
        "Errata), clipped to be positive definite.",
        f"The fit recovers the known model to {worst:.1f} % (connection) and {worst_m:.1f} % "
        f"(metric) with {recovery[-1]['per_shape']} motions per shape"
        + (", improving as the samples grow (table). " if improving else " (table). ")
        + "Its curvature in minimum-perturbation coordinates and its Tissot ellipses show the "
        f"structure of figs. 7.1–7.2: moving around the shape space is cheaper than crossing "
        f"its centre ({around.ours}; {around.verdict}), and the sine mode α1 against the cosine "
        f"mode α2: {sine.ours} ({sine.verdict}). The cartographic reparameterisation (grid "
        "nodes relaxed as springs whose rest lengths are their metric lengths) takes the "
        f"metric's distortion {flatter.ours} ({flatter.verdict}). A maximum-efficiency gait "
        "optimised on the fitted model "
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
        claims=claims,
    )


def _gait_on_fit(truth: Any, max_waypoints: int | None = None) -> dict[str, float]:
    """Max-efficiency x gait on the shipped fit and on the true model (path-length cost).

    ``max_waypoints`` caps the waypoint refinement (16: none, for the quick report).
    """
    from geomotion.locomotion import exact_displacement, gait_path_length

    on_fit, on_true = (v["result"] for v in shared_calls(_gait_calls(max_waypoints)))
    g = exact_displacement(truth, on_fit.gait.as_gait())
    return {
        "fitted": on_fit.efficiency,
        "true": on_true.efficiency,
        "fitted_on_true": float(
            np.hypot(g[0], g[1]) / gait_path_length(truth, on_fit.gait.as_gait())
        ),
    }
