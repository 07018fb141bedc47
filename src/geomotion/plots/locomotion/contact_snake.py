"""Figures of the contact-weighted snake study (app. A.4–A.5, figs. A.4–A.5)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from geomotion.empirical.cartographic import CartographicMap
from geomotion.plots.locomotion.primitives import CCF_CMAP

__all__ = [
    "drag_force_figure",
    "height_function_figure",
    "sharpness_figure",
    "wavelength_figure",
]


#: one colour per contact mode, in every figure of the study
CONTACT_COLOURS = {"normal": "#4d4d4d", "elbow-up": "#1f5fbf", "elbow-down": "#d95f02"}


def height_function_figure(
    panels: Sequence[Mapping[str, Any]], *, fig: Figure | None = None
) -> Figure:
    """Fig. A.4: the x height function in normalised coordinates, one panel per case.

    Rows are contact modes, columns numbers of wavelengths; each panel is scaled by its own
    largest ``|D_x|`` so that the shared colour bar reads as a fraction of it. The grey curve is
    the zero contour, the black curve the maximum-displacement gait.

    Parameters
    ----------
    panels : sequence of mapping
        Each holds ``contact``, ``wavelengths``, ``chart`` (a
        :class:`~geomotion.empirical.cartographic.CartographicMap` of the power metric),
        ``ccf`` (``D_x`` on the chart's grid, minimum-perturbation frame, m/(rad/m)²) and
        ``gait`` (the maximum-displacement gait's points ``(k, 2)``, rad/m).
    fig : Figure, optional
        Draw into this (empty) figure; default a new one.

    Returns
    -------
    Figure
    """
    contacts = list(dict.fromkeys(p["contact"] for p in panels))
    waves = list(dict.fromkeys(p["wavelengths"] for p in panels))
    fig = fig or Figure(figsize=(3.4 * len(waves) + 1.0, 3.2 * len(contacts)), layout="constrained")
    grid = fig.subplots(len(contacts), len(waves), squeeze=False)
    mesh = None
    for panel in panels:
        ax = grid[contacts.index(panel["contact"]), waves.index(panel["wavelengths"])]
        chart: CartographicMap = panel["chart"]
        pos = chart.normalized_positions
        z = np.asarray(panel["ccf"], dtype=float)
        peak = float(np.max(np.abs(z))) or 1.0
        mesh = ax.pcolormesh(
            pos[..., 0],
            pos[..., 1],
            z / peak,
            cmap=CCF_CMAP,
            vmin=-1.0,
            vmax=1.0,
            shading="gouraud",
            rasterized=True,
        )
        ax.contour(pos[..., 0], pos[..., 1], z, levels=[0.0], colors="0.45", linewidths=0.8)
        rim = np.concatenate([pos[0, :], pos[1:, -1], pos[-1, -2::-1], pos[-2:0:-1, 0]])
        ax.add_collection(LineCollection([np.vstack([rim, rim[:1]])], colors="0.3", linewidths=0.8))
        gait = chart.map_points(panel["gait"])
        closed = np.vstack([gait, gait[:1]])
        ax.plot(closed[:, 0], closed[:, 1], color="k", lw=1.6)
        ax.plot(gait[:, 0], gait[:, 1], "o", color="k", ms=2.5)
        ax.set_aspect("equal")
        ax.set_title(
            f"{panel['contact']}, n = {panel['wavelengths']:g}  (max |D_x| = {peak:.2g})",
            fontsize=9,
        )
        ax.set_xlabel("φ1 (normalised, rad/m)", fontsize=8)
        ax.set_ylabel("φ2 (normalised, rad/m)", fontsize=8)
        ax.tick_params(labelsize=7)
    if mesh is not None:
        fig.colorbar(mesh, ax=grid, shrink=0.6, label="D_x / max |D_x|  (minimum perturbation)")
    fig.suptitle(
        "Contact-weighted snake: x height function in power-metric normalised coordinates, "
        "its zero contour (grey) and the maximum-displacement gait (black)",
        fontsize=10,
    )
    return fig


def _by_contact(
    ax: Any, rows: Sequence[Mapping[str, Any]], x_key: str, y_key: str, odd_even: bool
) -> None:
    """One line per (contact, series); series after the first are dashed."""
    series = list(dict.fromkeys(str(r.get("series", "")) for r in rows))
    for contact, colour in CONTACT_COLOURS.items():
        for k, name in enumerate(series):
            mine = sorted(
                (r for r in rows if r["contact"] == contact and str(r.get("series", "")) == name),
                key=lambda r: r[x_key],
            )
            if not mine:
                continue
            x = np.array([r[x_key] for r in mine], dtype=float)
            y = np.array([r[y_key] for r in mine], dtype=float)
            label = f"{contact}, {name}" if name else contact
            ax.plot(x, y, "-" if k == 0 else "--", color=colour, lw=1.2, label=label)
            if odd_even:
                odd = np.mod(x, 2) == 1
                ax.plot(x[odd], y[odd], "o", color=colour, ms=6)
                ax.plot(x[~odd], y[~odd], "o", mfc="white", mec=colour, ms=6)
            else:
                ax.plot(x, y, "o", color=colour, ms=5)


def _optimum_panels(
    rows: Sequence[Mapping[str, Any]],
    x_key: str,
    x_label: str,
    odd_even: bool,
    fig: Figure | None = None,
) -> tuple[Figure, Any, Any]:
    """(a) max displacement and (b) max efficiency against ``x_key``, one line per contact."""
    fig = fig or Figure(figsize=(10.5, 4.2), layout="constrained")
    ax_d, ax_e = fig.subplots(1, 2)
    _by_contact(ax_d, rows, x_key, "displacement", odd_even)
    _by_contact(ax_e, rows, x_key, "efficiency", odd_even)
    ax_d.set_ylabel("max displacement |g_xy| per cycle (body lengths)")
    ax_e.set_ylabel("max efficiency |g_xy| / path length (m/√(J·s))")
    ticks = sorted({float(r[x_key]) for r in rows})
    for ax, letter in ((ax_d, "(a)"), (ax_e, "(b)")):
        ax.set_xlabel(x_label)
        ax.grid(alpha=0.3)
        ax.set_title(letter, loc="left", fontsize=10)
        if x_key == "sharpness":
            ax.set_xscale("log", base=2)
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
    return fig, ax_d, ax_e


def wavelength_figure(rows: Sequence[Mapping[str, Any]], *, fig: Figure | None = None) -> Figure:
    """Fig. A.5: maximum displacement and maximum efficiency against the number of wavelengths.

    Filled markers: odd ``n``; open: even.

    Parameters
    ----------
    rows : sequence of mapping
        Each holds ``contact``, ``wavelengths``, ``displacement`` (the max-displacement gait's
        ``|g_xy|``, body lengths per cycle), ``efficiency`` (the max-efficiency gait's
        ``|g_xy|`` over its power-metric path length) and optionally ``series`` (one line style
        each: solid for the first, dashed for the others).
    fig : Figure, optional
        Draw into this (empty) figure; default a new one.

    Returns
    -------
    Figure
    """
    fig, ax_d, _ = _optimum_panels(rows, "wavelengths", "wavelengths along the body n", True, fig)
    ax_d.set_yscale("log")
    ax_d.legend(title="contact, curvature bound (filled: odd n)", fontsize=7, loc="lower left")
    fig.suptitle("Contact-weighted snake: optimal gaits against the number of wavelengths")
    return fig


def sharpness_figure(rows: Sequence[Mapping[str, Any]], *, fig: Figure | None = None) -> Figure:
    """Displacement and efficiency of the optimal gaits against the contact sharpness ``a``.

    Parameters
    ----------
    rows : sequence of mapping
        Each holds ``contact``, ``sharpness``, ``displacement`` and ``efficiency`` (as for
        :func:`wavelength_figure`).
    fig : Figure, optional
        Draw into this (empty) figure; default a new one.

    Returns
    -------
    Figure
    """
    label = "contact sharpness a (eqs. A.12–A.13), log scale"
    fig, _, ax_e = _optimum_panels(rows, "sharpness", label, False, fig)
    ax_e.legend(title="contact", fontsize=8)
    fig.suptitle("Contact-weighted snake (n = 1): pointier contact against the gait optimum")
    return fig


def drag_force_figure(panels: Sequence[Mapping[str, Any]], *, fig: Figure | None = None) -> Figure:
    """Fig. A.6: drag force per unit length along the body, odd against even wavelengths.

    The backbone is shaded by the contact weight; the arrows are the forces, each panel scaled
    so that its longest arrow is a fifth of the body length (its title gives that force). All
    panels share their axes.

    Parameters
    ----------
    panels : sequence of mapping
        Each holds ``title``, ``poses`` (backbone ``(K, 3)`` in the body frame, m, m, rad),
        ``forces`` (``(K, 2)``, N/m) and ``contact`` (``(K,)`` weights).
    fig : Figure, optional
        Draw into this (empty) figure; default a new one.

    Returns
    -------
    Figure
    """
    count = len(panels)
    columns = 2 if count > 1 else 1
    rows = -(-count // columns)
    fig = fig or Figure(figsize=(5.6 * columns + 1.2, 2.9 * rows), layout="constrained")
    grid = fig.subplots(rows, columns, squeeze=False, sharex=True, sharey=True)
    span = max(float(np.max(np.abs(np.asarray(p["poses"])[:, :2]))) for p in panels)
    arrow = 0.4 * span
    norm = Normalize(0.0, 1.0)
    lines = None
    for ax, panel in zip(grid.ravel(), panels, strict=False):
        xy = np.asarray(panel["poses"])[:, :2]
        weight = np.asarray(panel["contact"])
        segments = np.stack([xy[:-1], xy[1:]], axis=1)
        lines = LineCollection(
            list(segments), cmap="copper_r", norm=norm, linewidths=4.0, capstyle="round"
        )
        lines.set_array(0.5 * (weight[:-1] + weight[1:]))
        ax.add_collection(lines)
        f = np.asarray(panel["forces"])
        largest = float(np.max(np.linalg.norm(f, axis=1))) or 1.0
        ax.quiver(
            xy[:, 0],
            xy[:, 1],
            f[:, 0],
            f[:, 1],
            angles="xy",
            scale_units="xy",
            scale=largest / arrow,
            width=0.003,
            color="#1f5fbf",
            zorder=3,
        )
        ax.set_title(f"{panel['title']}; longest arrow {largest:.2g} N/m", fontsize=9)
        ax.set_aspect("equal", adjustable="box")
    for ax in grid[-1]:
        ax.set_xlabel("x (m, body frame)")
    for ax in grid[:, 0]:
        ax.set_ylabel("y (m)")
    limit = 1.15 * span + arrow
    grid[0, 0].set_xlim(-limit, limit)
    grid[0, 0].set_ylim(-0.55 * limit, 0.55 * limit)
    for ax in grid.ravel()[count:]:
        ax.set_visible(False)
    if lines is not None:
        fig.colorbar(lines, ax=grid, shrink=0.7, label="contact weight (eq. A.13)")
    fig.suptitle("Drag force per unit length along the body (arrows) and ground contact (shade)")
    return fig
