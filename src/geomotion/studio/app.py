"""The studio's web page (Panel and Bokeh, served locally with no CDN): ``geomotion studio``.

The page binds Bokeh glyphs and Panel widgets to a
:class:`~geomotion.studio.locomotion_tab.LocomotionTab`: the constraint-curvature heat map of
the chosen direction, the shape bounds, the drawn gait through draggable control points (drag,
tap to add, select and Backspace to delete), the readout of the library's numbers on every edit,
"optimise" with the optimum drawn beside the drawing, and exports (CSV readable by ``geomotion
displacement --gait csv``, JSON) with the equivalent command line.
"""

from __future__ import annotations

import io
import json
from typing import Any

from geomotion.studio.locomotion_tab import LocomotionTab, readout_markdown

__all__ = ["free_port", "locomotion_page", "serve_studio"]


def _figure(tab: LocomotionTab) -> tuple[Any, dict[str, Any]]:
    """The Bokeh figure of a tab and its data sources."""
    from bokeh.models import ColumnDataSource, LinearColorMapper, PointDrawTool, Range1d
    from bokeh.models.annotations import ColorBar
    from bokeh.palettes import RdBu11, interp_palette
    from bokeh.plotting import figure

    conn = tab.session.connection
    lo, hi = conn.shape_range
    heat = tab.heat_map()
    sources: dict[str, Any] = {
        "heat": ColumnDataSource({k: v for k, v in heat.items() if k != "limit"}),
        "curve": ColumnDataSource(tab.curve()),
        "best": ColumnDataSource(tab.optimum_curve()),
        "points": ColumnDataSource(tab.points()),
        "ellipses": ColumnDataSource(tab.ellipses()),
    }
    mapper = LinearColorMapper(
        palette=list(reversed(interp_palette(RdBu11, 256))), low=-heat["limit"], high=heat["limit"]
    )
    sources["mapper"] = mapper
    pad = 0.05 * (hi - lo)
    fig = figure(
        width=600,
        height=540,
        x_range=Range1d(lo - pad, hi + pad),
        y_range=Range1d(lo - pad, hi + pad),
        tools="pan,wheel_zoom,reset,save",
        title=f"{conn.name} ({conn.frame}): constraint curvature D_{tab.session.direction}",
    )
    fig.xaxis.axis_label = f"{conn.shape_labels[0]} (rad)"
    fig.yaxis.axis_label = f"{conn.shape_labels[1]} (rad)"
    fig.image(  # type: ignore[call-arg]
        "image", x="x", y="y", dw="dw", dh="dh", source=sources["heat"], color_mapper=mapper
    )
    fig.add_layout(ColorBar(color_mapper=mapper, title="D per rad²"), "right")
    fig.rect(
        x=0.5 * (lo + hi),
        y=0.5 * (lo + hi),
        width=hi - lo,
        height=hi - lo,
        fill_alpha=0.0,
        line_color="black",
        line_dash="dashed",
        legend_label="shape bounds",
    )
    sources["ellipse_layer"] = fig.ellipse(
        x="x",
        y="y",
        width="width",
        height="height",
        angle="angle",
        source=sources["ellipses"],
        fill_alpha=0.0,
        line_color="#555555",
        line_width=1.0,
        visible=False,
        name="metric-ellipses",
    )
    fig.line(
        "x", "y", source=sources["curve"], line_width=2.5, color="black", legend_label="drawn gait"
    )
    fig.line(
        "x", "y", source=sources["best"], line_width=2.5, color="#2ca02c", legend_label="optimum"
    )
    handles = fig.scatter(
        "x",
        "y",
        source=sources["points"],
        size=11,
        color="#ff7f0e",
        legend_label="control points",
        name="control-points",
    )
    draw = PointDrawTool(renderers=[handles], add=True)  # type: ignore[list-item]
    fig.add_tools(draw)
    fig.toolbar.active_tap = draw
    fig.toolbar.active_drag = draw
    fig.legend.location = "bottom_right"
    fig.legend.background_fill_alpha = 0.7
    return fig, sources


def locomotion_page(system: str = "low-re-swimmer") -> Any:
    """The locomotion tab as a Panel layout (one per browser session).

    Parameters
    ----------
    system : str
        The locomotor shown first.

    Returns
    -------
    panel.viewable.Viewable
    """
    import panel as pn

    from geomotion.systems.locomotors import LOCOMOTORS

    tab = LocomotionTab(system)
    fig, sources = _figure(tab)
    readout = pn.pane.Markdown(readout_markdown(tab.session), width=420)
    alert = pn.pane.Alert("", alert_type="danger", visible=False, width=420)
    command = pn.pane.Markdown("", width=420)
    system_select = pn.widgets.Select(label="system", options=list(LOCOMOTORS), value=system)
    frame_select = pn.widgets.Select(
        label="body frame", options=["own", "minimum-perturbation"], value="own"
    )
    direction_select = pn.widgets.Select(label="direction", options=["x", "y", "theta"])
    cost_select = pn.widgets.Select(label="cost", options=["pathlength", "inertial"])
    optimise_button = pn.widgets.Button(label="optimise", color="primary")
    ellipse_toggle = pn.widgets.Checkbox(label="metric ellipses", value=False)
    best_readout = pn.pane.Markdown("", width=420)

    def refresh(redraw_field: bool = False) -> None:
        sources["points"].data = tab.points()
        sources["curve"].data = tab.curve()
        sources["best"].data = tab.optimum_curve()
        if redraw_field:
            sources["ellipses"].data = tab.ellipses()
            heat = tab.heat_map()
            sources["heat"].data = {k: v for k, v in heat.items() if k != "limit"}
            sources["mapper"].low, sources["mapper"].high = -heat["limit"], heat["limit"]
        readout.object = readout_markdown(tab.session)
        alert.object, alert.visible = tab.message, bool(tab.message)
        command.object = f"```\n{tab.session.cli_command()}\n```"

    def on_points(attr: str, old: Any, new: Any) -> None:
        if (
            list(new.get("x", [])) == tab.points()["x"]
            and list(new.get("y", [])) == tab.points()["y"]
        ):
            return
        tab.drag(new["x"], new["y"])
        refresh()

    def on_choice(event: Any) -> None:
        tab.choose(
            system=system_select.value,
            frame=frame_select.value,
            direction=direction_select.value,
            cost=cost_select.value,
        )
        refresh(redraw_field=True)

    def on_optimise(event: Any) -> None:
        optimise_button.loading = True
        try:
            tab.optimise()
        finally:
            optimise_button.loading = False
        best_readout.object = (
            "" if tab.optimum is None else tab.optimum.summary().replace("\n", "  \n")
        )
        refresh()

    sources["points"].on_change("data", on_points)
    for widget in (system_select, frame_select, direction_select, cost_select):
        widget.param.watch(on_choice, "value")
    optimise_button.on_click(on_optimise)

    def on_ellipses(event: Any) -> None:
        sources["ellipse_layer"].visible = bool(event.new)

    ellipse_toggle.param.watch(on_ellipses, "value")
    csv_download = pn.widgets.FileDownload(
        callback=lambda: io.StringIO(tab.session.export_csv()),
        filename="gait.csv",
        label="export CSV",
    )
    json_download = pn.widgets.FileDownload(
        callback=lambda: io.StringIO(json.dumps(tab.session.export_json())),
        filename="gait.json",
        label="export JSON",
    )
    refresh()
    controls = pn.Column(
        system_select,
        frame_select,
        direction_select,
        cost_select,
        ellipse_toggle,
        readout,
        alert,
        optimise_button,
        best_readout,
        pn.Row(csv_download, json_download),
        command,
    )
    return pn.Row(pn.pane.Bokeh(fig), controls)


def serve_studio(
    system: str = "low-re-swimmer", *, port: int = 0, open_browser: bool = True
) -> Any:
    """Serve the studio on 127.0.0.1 (all resources from the local server, no CDN).

    Parameters
    ----------
    system : str
        The locomotor shown first.
    port : int
        TCP port (0: a free one).
    open_browser : bool
        Open the page in the user's browser.

    Returns
    -------
    panel.io.server.Server
        Running in a thread until stopped (``server.stop()``); its port is ``server.port``.
    """
    import panel as pn

    from geomotion.studio.fixed_base_page import fixed_base_page

    pn.extension(inline=True)
    port = port or free_port()
    return pn.serve(
        {
            "studio": lambda: pn.Tabs(
                ("locomotion", locomotion_page(system)),
                ("fixed base", fixed_base_page()),
            )
        },
        port=port,
        address="127.0.0.1",
        show=open_browser,
        threaded=True,
        title="geomotion studio",
        websocket_origin=[f"127.0.0.1:{port}", f"localhost:{port}"],
    )


def free_port() -> int:
    """A TCP port on 127.0.0.1 that is free now.

    Returns
    -------
    int
    """
    import socket

    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])
