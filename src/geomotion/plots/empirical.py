"""Figures of an empirical fit (figs. 7.1–7.2): connection field, CCFs, Tissot ellipses."""

from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from geomotion.empirical.fitted import FitFigureData
from geomotion.plots.locomotion import plot_ccf, plot_connection_field, plot_metric_ellipses

__all__ = ["empirical_figure"]


def empirical_figure(data: FitFigureData, *, fig: Figure | None = None) -> Figure:
    """Figs. 7.1–7.2 for a fit.

    Four panels: (a) the fitted x connection field over its CCF and (b) the θ CCF, in
    minimum-perturbation coordinates as in fig. 7.1; (c) the fitted power metric's Tissot
    ellipses (fig. 7.2A); (d) the same ellipses after the cartographic reparameterisation
    (fig. 7.2B), drawn at the relaxed node positions with the relaxed grid.

    Parameters
    ----------
    data : FitFigureData
        The fit's field and cartographic chart
        (:func:`~geomotion.empirical.fitted.fit_figure_data`).
    fig : Figure, optional
        Draw into this (empty) figure; default a new 11 × 9 in one.

    Returns
    -------
    Figure
    """
    field, chart = data.field, data.chart
    axes = field.axes
    mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    values = field.grid_values
    ccf = field.curvature[..., 0]
    fig = fig or Figure(figsize=(11.0, 9.0), layout="compressed")
    (ax_a, ax_b), (ax_c, ax_d) = fig.subplots(2, 2)
    plot_ccf(ax_a, axes, ccf[..., 0], label="D_x (m/(rad/m)²)")
    plot_connection_field(ax_a, axes, -values.connection[..., 0, :])
    plot_ccf(ax_b, axes, ccf[..., 2], label="D_θ (rad/(rad/m)²)")
    coarse = mesh[::4, ::4].reshape(-1, 2)
    plot_metric_ellipses(ax_c, coarse, values.metric[::4, ::4].reshape(-1, 2, 2))
    pos = chart.normalized_positions
    segments = [pos[i, :, :] for i in range(pos.shape[0])] + [
        pos[:, j, :] for j in range(pos.shape[1])
    ]
    ax_d.add_collection(LineCollection(segments, colors="0.85", linewidths=0.6))
    step = max(1, pos.shape[0] // 7)
    mapped = chart.mapped_metric()[::step, ::step].reshape(-1, 2, 2) / chart.scale**2
    plot_metric_ellipses(ax_d, pos[::step, ::step].reshape(-1, 2), mapped)
    ax_d.autoscale()
    titles = (
        "(a) −A_x field over D_x",
        "(b) D_θ",
        "(c) power metric (Tissot)",
        f"(d) cartographic coordinates (distortion {chart.distortion_before:.3f} → "
        f"{chart.distortion_after:.3f})",
    )
    for ax, title in zip((ax_a, ax_b, ax_c, ax_d), titles, strict=True):
        ax.set_title(title, loc="left", fontsize=10)
        ax.set_xlabel("α1 (rad/m)")
        ax.set_ylabel("α2 (rad/m)")
        ax.set_aspect("equal")
    ax_d.set_xlabel("φ1 (scaled to α1 units)")
    ax_d.set_ylabel("φ2 (scaled to α2 units)")
    label = "SYNTHETIC data" if data.synthetic else "measured data"
    frame = (
        "minimum-perturbation frame" if field.frame == "minimum-perturbation" else "measured frame"
    )
    fig.suptitle(f"Empirical connection and power metric ({label}; {frame})")
    return fig
