"""Predicted deflections the air-table experiments were compared against (figs. 5.15–5.16).

The curves are impulse-model deflections (:class:`~geomotion.impact.BounceSweep` results),
passed as :class:`DeflectionCurve` records; nothing is computed here.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from geomotion._typing import FloatArray
from geomotion.plots.impact._common import new_figure, panel_title

__all__ = ["DeflectionCurve", "experiment_comparison_figure"]


@dataclass(frozen=True)
class DeflectionCurve:
    """A predicted deflection curve.

    Attributes
    ----------
    label : str
    x : ndarray, shape=(n,)
        Abscissa, rad (tether angle ``β`` or offset ``α``).
    deflection_deg : ndarray, shape=(n,)
    color : str
    linestyle : str
    band : tuple of ndarray, optional
        Lower and upper deflection (deg) of a shaded sensitivity band.
    """

    label: str
    x: FloatArray
    deflection_deg: FloatArray
    color: str = "C0"
    linestyle: str = "-"
    band: tuple[FloatArray, FloatArray] | None = None


def _deflection_axes(ax: Axes, curves: Sequence[DeflectionCurve]) -> None:
    for c in curves:
        x = np.degrees(np.asarray(c.x, dtype=float))
        if c.band is not None:
            ax.fill_between(x, c.band[0], c.band[1], color=c.color, alpha=0.15, lw=0)
            for edge in c.band:
                ax.plot(x, edge, color=c.color, lw=0.6, alpha=0.7)
        ax.plot(x, c.deflection_deg, color=c.color, ls=c.linestyle, lw=1.7, label=c.label)
    ax.grid(alpha=0.3)
    ax.set_ylabel("predicted deflection (deg)")


def experiment_comparison_figure(
    tether_curves: Sequence[DeflectionCurve],
    offset_curves: Sequence[DeflectionCurve],
    *,
    fig: Figure | None = None,
) -> Figure:
    """Predicted deflections the experiments of §5.8 were compared against (figs. 5.15–5.16).

    Parameters
    ----------
    tether_curves : sequence of DeflectionCurve
        Deflection against the global tether angle ``β = 90° − ψ`` (``x`` in rad).
    offset_curves : sequence of DeflectionCurve
        Deflection against the offset ``α`` on the 45° tether (``x`` in rad).
    fig : Figure, optional
        Draw on this figure (default: a new one, 11.5 × 4.8 in).

    Returns
    -------
    Figure
    """
    fig = new_figure(fig, (11.5, 4.8))
    ax_t, ax_o = fig.subplots(1, 2)
    beta = np.linspace(0.0, 90.0, 2)
    _deflection_axes(ax_t, tether_curves)
    ax_t.plot(
        beta, 2.0 * beta, color="k", lw=1.0, ls=":", zorder=5, label="2:1 line, deflection = 2β"
    )
    ax_t.set_xlabel("tether angle β from the velocity normal (deg)")
    ax_t.set_xlim(0.0, 90.0)
    ax_t.set_ylim(0.0, 185.0)
    ax_t.set_xticks(np.arange(0.0, 91.0, 15.0))
    ax_t.set_yticks(np.arange(0.0, 181.0, 30.0))
    inset = ax_t.inset_axes((0.62, 0.12, 0.35, 0.3))
    for c in tether_curves:
        b = np.degrees(np.asarray(c.x, dtype=float))
        inset.plot(b, np.asarray(c.deflection_deg) - 2.0 * b, color=c.color, ls=c.linestyle)
    inset.axhline(0.0, color="k", lw=0.8, ls=":")
    inset.set_xlim(0.0, 90.0)
    inset.set_xticks(np.arange(0.0, 91.0, 30.0))
    inset.set_xlabel("β (deg)", fontsize=7, labelpad=1)
    inset.set_ylabel("deflection − 2β (deg)", fontsize=7, labelpad=1)
    inset.tick_params(labelsize=7)
    inset.grid(alpha=0.3)
    top = ax_t.secondary_xaxis("top", functions=(lambda x: 90.0 - x, lambda x: 90.0 - x))
    top.set_xlabel("ψ = 90° − β, velocity from the tether (deg)")
    ax_t.legend(fontsize=8, loc="upper left")
    panel_title(ax_t, "a", "centre-of-mass tether, tether angle varied (fig. 5.15)")
    _deflection_axes(ax_o, offset_curves)
    ax_o.set_xlabel("offset angle α (deg)")
    ax_o.set_xlim(0.0, 180.0)
    ax_o.set_xticks(np.arange(0.0, 181.0, 30.0))
    ax_o.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncols=2)
    panel_title(ax_o, "b", "45° tether, offset angle varied (fig. 5.16)")
    return fig
