"""The studio's fixed-base tab as a Panel layout (Bokeh figures bound to a FixedBaseTab).

The task-plane (or joint-chart) figure carries the draggable start, via and goal markers (a
point-draw tool on the scatter named ``plan-points``; a via marker selected and deleted with
Backspace is a removed via point), the planned path, the links at a few instants and the metric
or everted ellipse field as a layer; beside it the actuator efforts over time, the plan's
readout and every cost's plan side by side, the equivalent ``geomotion plan`` command and an
animation of the links (a player stepping through precomputed frames). The plan is re-solved
when a drag is released (the point-draw tool sends its data at the end of the drag); a refused
edit shows the library's message in an alert and puts the markers back.
"""

from __future__ import annotations

from typing import Any

from geomotion.errors import GeomotionError
from geomotion.studio.fixed_base_tab import (
    ANIMATION_FRAMES,
    FixedBaseTab,
    comparison_markdown,
    plan_markdown,
)
from geomotion.studio.glyphs import legend_below

__all__ = ["fixed_base_page"]

#: the plan figure's frame: its larger side, px (the other follows the data's aspect)
FRAME_SIDE = 560
#: smallest side of that frame, px
FRAME_MIN = 330
#: colours of the two effort profiles
EFFORT_COLOURS = ("#1f77b4", "#ff7f0e")


def _fit_ranges(fig: Any, window: tuple[float, float, float, float]) -> None:
    """Ranges and frame size of the plan figure for ``window`` at equal aspect."""
    x0, x1, y0, y1 = window
    dx, dy = x1 - x0, y1 - y0
    if dx >= dy:
        width, height = FRAME_SIDE, max(FRAME_MIN, round(FRAME_SIDE * dy / dx))
    else:
        width, height = max(FRAME_MIN, round(FRAME_SIDE * dx / dy)), FRAME_SIDE
    # widen the shorter span so that a unit is as long on both axes
    per_px = max(dx / width, dy / height)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    fig.x_range.start, fig.x_range.end = cx - per_px * width / 2, cx + per_px * width / 2
    fig.y_range.start, fig.y_range.end = cy - per_px * height / 2, cy + per_px * height / 2
    fig.frame_width, fig.frame_height = width, height


def _plan_figure(tab: FixedBaseTab, sources: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    """The plan figure (path, links, ellipses, draggable markers) and its handles."""
    from bokeh.models import PointDrawTool, Range1d
    from bokeh.plotting import figure

    fig = figure(
        x_range=Range1d(start=0.0, end=1.0),
        y_range=Range1d(start=0.0, end=1.0),
        tools="pan,wheel_zoom,reset,save",
        frame_width=FRAME_SIDE,
        frame_height=FRAME_SIDE,
        name="plan-figure",
    )
    handles: dict[str, Any] = {}
    handles["ellipses"] = fig.ellipse(
        x="x",
        y="y",
        width="width",
        height="height",
        angle="angle",
        source=sources["ellipses"],
        fill_color="#9ecae1",
        fill_alpha=0.25,
        line_color="#6b8fb3",
        line_width=1.0,
        legend_label="ellipse field",
        name="plan-ellipses",
    )
    fig.multi_line(
        "xs",
        "ys",
        source=sources["instants"],
        line_color="#555555",
        line_alpha="alpha",
        line_width=2.5,
        legend_label="links at 5 instants",
    )
    fig.line(
        "x", "y", source=sources["path"], line_width=3, color="#d62728", legend_label="plan",
        name="plan-path",
    )  # fmt: skip
    fig.multi_line(
        "xs", "ys", source=sources["frame_links"], line_color="black", line_width=4.5,
        legend_label="animation", name="animation-links",
    )  # fmt: skip
    fig.scatter("x", "y", source=sources["frame_tip"], size=9, color="black", marker="circle")
    markers = fig.scatter(
        "x",
        "y",
        source=sources["points"],
        size=15,
        color="color",
        line_color="black",
        marker="square",
        legend_label="start · via · goal (drag)",
        name="plan-points",
    )
    draw = PointDrawTool(renderers=[markers], add=False)  # type: ignore[list-item]
    fig.add_tools(draw)
    fig.toolbar.active_drag = draw
    legend_below(fig, ncols=3)  # outside the frame: never over a marker
    return fig, handles


def _effort_figure(tab: FixedBaseTab, sources: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    """The effort profiles u_i(t) with a marker of the animation's instant."""
    from bokeh.models.annotations import Legend, LegendItem, Span
    from bokeh.plotting import figure

    fig = figure(width=620, height=290, tools="pan,wheel_zoom,reset,save", toolbar_location="above")
    fig.xaxis.axis_label = "time (s)"
    items = []
    for i, colour in enumerate(EFFORT_COLOURS):
        line = fig.line("t", f"u{i + 1}", source=sources["efforts"], line_width=2.5, color=colour)
        items.append(LegendItem(label=tab.effort_labels()[i], renderers=[line]))  # type: ignore[list-item]
    legend = Legend(items=items, location="top_right", label_text_font_size="9pt")
    fig.add_layout(legend)
    now = Span(location=0.0, dimension="height", line_color="#999999", line_dash="dashed")
    fig.add_layout(now)
    return fig, {"legend": items, "now": now}


def _relabel(tab: FixedBaseTab, plan_fig: Any, effort_fig: Any, handles: dict[str, Any]) -> None:
    """Titles, axis labels and legend entries of the tab's system, cost and space."""
    s = tab.session
    xl, yl = tab.axis_labels()
    plan_fig.xaxis.axis_label, plan_fig.yaxis.axis_label = xl, yl
    where = "task plane" if s.space == "task" else "joint chart"
    plan_fig.title.text = f"{s.mechanism.name}: {s.cost} plan in the {where}"
    for item, label in zip(handles["legend"], tab.effort_labels(), strict=True):
        item.label = {"value": label}
    units = sorted(set(s.mechanism.effort_units or ["N·m"]))
    effort_fig.yaxis.axis_label = f"{s.mechanism.effort_label} ({', '.join(units)})"
    effort_fig.title.text = f"actuator efforts: ∫‖u‖² dt = {s.result.costs.torque_squared:.6g}"


def _sources(tab: FixedBaseTab) -> dict[str, Any]:
    from bokeh.models import ColumnDataSource

    return {
        "points": ColumnDataSource(tab.points()),
        "path": ColumnDataSource(tab.path()),
        "instants": ColumnDataSource(tab.instants()),
        "ellipses": ColumnDataSource(tab.ellipses("everted")),
        "frame_links": ColumnDataSource({"xs": [], "ys": []}),
        "frame_tip": ColumnDataSource({"x": [], "y": []}),
        "efforts": ColumnDataSource(tab.efforts()),
    }


def _widgets(tab: FixedBaseTab, system: str) -> dict[str, Any]:
    """The tab's widgets: system, TOML path, cost, duration, ellipse layer, via, player."""
    import panel as pn

    from geomotion.planning import PLAN_COSTS
    from geomotion.systems import CATALOGUE

    return {
        "system": pn.widgets.Select(
            label="system", options=list(CATALOGUE), width=150,
            value=system if system in CATALOGUE else None,
        ),
        "toml": pn.widgets.TextInput(label="or a TOML chain (path)", width=200),
        "cost": pn.widgets.Select(label="cost", options=list(PLAN_COSTS), value=tab.session.cost,
                                  width=130),
        "duration": pn.widgets.FloatInput(label="duration T (s)", value=tab.session.duration,
                                          step=0.1, width=110),
        "field": pn.widgets.RadioButtonGroup(label="ellipses", options=["off", "metric", "everted"],
                                             value="everted"),
        "add": pn.widgets.Button(label="add via point", color="primary", width=120),
        "remove": pn.widgets.Button(label="remove via point", width=130),
        "player": pn.widgets.Player(label="animation", start=0, end=ANIMATION_FRAMES - 1, value=0,
                                    interval=60, loop_policy="loop", width=560),
    }  # fmt: skip


def _next_tick(callback: Any) -> None:
    """Run ``callback`` on the server's next tick (after this change is sent), or now."""
    import panel as pn

    document = pn.state.curdoc
    if document is None or document.session_context is None:
        callback()
    else:
        document.add_next_tick_callback(callback)


def _layout(
    plan_fig: Any,
    effort_fig: Any,
    w: dict[str, Any],
    alert: Any,
    readout: Any,
    table: Any,
    command: Any,
) -> Any:
    """The tab: the plan figure, player and command left; widgets, efforts and tables right."""
    import panel as pn

    controls = pn.Column(
        pn.Row(w["system"], w["toml"], w["cost"], w["duration"]),
        pn.Row(pn.pane.Markdown("ellipses:", width=60), w["field"], w["add"], w["remove"]),
        alert,
        effort_fig,
        pn.Row(readout, pn.pane.Markdown(
            "drag the squares (start, via, goal); select a via point and press Backspace to "
            "delete it. The plan is re-solved on release.", width=300)),
        table,
    )  # fmt: skip
    left = pn.Column(pn.pane.Bokeh(plan_fig), w["player"], command)
    return pn.Row(left, controls)


def fixed_base_page(system: str = "minitaur") -> Any:
    """The fixed-base tab as a Panel layout (one per browser session).

    Parameters
    ----------
    system : str
        The mechanism shown first (catalogue name or TOML chain path).

    Returns
    -------
    panel.viewable.Viewable
    """
    import panel as pn

    tab = FixedBaseTab(system)
    sources = _sources(tab)
    plan_fig, plan_handles = _plan_figure(tab, sources)
    effort_fig, effort_handles = _effort_figure(tab, sources)
    frames: list[dict[str, Any]] = []
    w = _widgets(tab, system)
    alert = pn.pane.Alert("", alert_type="danger", visible=False, width=620)
    readout = pn.pane.Markdown("", width=300, name="plan-readout")
    table = pn.pane.Markdown("", width=620, name="cost-table")
    command = pn.pane.Markdown("", width=640)

    def show_frame(index: int) -> None:
        if not frames:
            return
        frame = frames[min(max(int(index), 0), len(frames) - 1)]
        sources["frame_links"].data = {k: frame["links"][k] for k in ("xs", "ys")}
        sources["frame_tip"].data = frame["tip"]
        effort_handles["now"].location = frame["t"]

    def show_field() -> None:
        kind = w["field"].value
        empty: dict[str, list[float]] = {k: [] for k in ("x", "y", "width", "height", "angle")}
        try:  # an empty layer rather than a hidden one: BokehJS fails drawing the legend of
            # an ellipse glyph it has never painted
            sources["ellipses"].data = empty if kind == "off" else tab.ellipses(kind)
        except GeomotionError as exc:
            sources["ellipses"].data = empty
            tab.message = str(exc)
        what = {"metric": "metric (unit-energy velocity)", "everted": "everted (unit-effort)"}
        plan_fig.legend.items[0].label = {"value": f"{what.get(kind, 'no')} ellipses"}

    def refresh(new_system: bool = False) -> None:
        sources["points"].data = tab.points()
        sources["path"].data = tab.path()
        sources["instants"].data = tab.instants()
        sources["efforts"].data = tab.efforts()
        frames[:] = tab.frames()
        show_frame(w["player"].value)
        if new_system:
            _fit_ranges(plan_fig, tab.window())
            show_field()
        _relabel(tab, plan_fig, effort_fig, effort_handles)
        readout.object = plan_markdown(tab.session)
        table.object = comparison_markdown(tab.session, tab.plans)
        alert.object, alert.visible = tab.message, bool(tab.message)
        command.object = f"equivalent command:\n```\n{tab.session.cli_command()}\n```"
        w["cost"].value, w["duration"].value = tab.session.cost, tab.session.duration

    def on_points(attr: str, old: Any, new: Any) -> None:
        shown = tab.points()
        if list(new.get("x", [])) == shown["x"] and list(new.get("y", [])) == shown["y"]:
            return
        taken = tab.drag(new.get("x", []), new.get("y", []), compare=False)
        refresh()
        if taken:  # the plan is shown first; the other costs' plans follow on the next tick
            table.object += "\n\n*the other costs: solving…*"
            _next_tick(compare_costs)

    def compare_costs() -> None:
        tab.compare()
        table.object = comparison_markdown(tab.session, tab.plans)

    def on_choice(event: Any) -> None:
        if event.obj is w["system"] or event.obj is w["toml"]:
            if not event.new:
                return
            taken = tab.choose(system=event.new)
            refresh(new_system=taken)
            return
        cost, duration = w["cost"].value, w["duration"].value
        if cost == tab.session.cost and duration == tab.session.duration:
            return  # the widgets put back to the session's values
        tab.choose(cost=cost, duration=duration)
        refresh()

    def on_via(event: Any) -> None:
        (tab.add_via if event.obj is w["add"] else tab.remove_via)()
        refresh()

    sources["points"].on_change("data", on_points)
    for key in ("system", "toml", "cost", "duration"):
        w[key].param.watch(on_choice, "value")
    w["add"].on_click(on_via)
    w["remove"].on_click(on_via)

    def on_field(event: Any) -> None:
        show_field()
        refresh()

    w["field"].param.watch(on_field, "value")
    w["player"].param.watch(lambda event: show_frame(event.new), "value")
    refresh(new_system=True)
    return _layout(plan_fig, effort_fig, w, alert, readout, table, command)
