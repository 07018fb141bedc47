"""The locomotion tab's page: Bokeh figures and Panel widgets bound to a :class:`LocomotionTab`.

The shape-space figure shows the constraint-curvature heat map of the chosen direction, the
shape bounds, the metric-ellipse layer (a toggle) and the drawn gait through draggable control
points (drag; tap to add; select and Backspace to delete). Every edit updates the readout with
the library's numbers. Building a model (a tabulation, the minimum-perturbation frame) and
optimising run in a :class:`~geomotion.studio.background.BackgroundJob` with a progress bar;
the optimum is drawn beside the drawing with its numbers. Exports: a CSV readable by
``geomotion displacement --gait csv``, JSON, and the equivalent command line. Nothing here
computes physics.
"""

from __future__ import annotations

import io
import json
from typing import Any

from geomotion.studio.background import BackgroundJob, JobStopped
from geomotion.studio.glyphs import legend_below
from geomotion.studio.locomotion_tab import GAIT_PRESETS, LocomotionTab, readout_markdown

__all__ = ["LIVE_READOUT_SECONDS", "locomotion_page", "readout_markdown_pending"]


def readout_markdown_pending(text: str) -> str:
    """A readout table marked as being updated (its numbers are those of the previous drawing).

    Parameters
    ----------
    text : str
        The readout shown now.

    Returns
    -------
    str
    """
    note = "*updating…*"
    return text if text.startswith(note) else f"{note}\n\n{text}"


#: readouts slower than this, s, are computed in the background (the three-link systems are
#: well under it; the low-Re serpenoid and the contact snake above)
LIVE_READOUT_SECONDS = 0.15
#: widths of the figure and of the control column, px
_FIGURE_WIDTH = 620
_CONTROLS_WIDTH = 430


def _shape_figure(tab: LocomotionTab) -> tuple[Any, dict[str, Any]]:
    """The shape-space figure of a tab and its data sources."""
    from bokeh.models import ColumnDataSource, LinearColorMapper, PointDrawTool, Range1d
    from bokeh.models.annotations import ColorBar
    from bokeh.palettes import RdBu11, interp_palette
    from bokeh.plotting import figure

    heat = tab.heat_map()
    sources: dict[str, Any] = {
        "heat": ColumnDataSource({k: v for k, v in heat.items() if k != "limit"}),
        "bounds": ColumnDataSource(tab.bounds()),
        "curve": ColumnDataSource(tab.curve()),
        "best": ColumnDataSource(tab.optimum_curve()),
        "points": ColumnDataSource(tab.points()),
        "ellipses": ColumnDataSource(tab.ellipses()),
    }
    mapper = LinearColorMapper(
        palette=list(reversed(interp_palette(RdBu11, 256))), low=-heat["limit"], high=heat["limit"]
    )
    sources["mapper"] = mapper
    fig = figure(
        width=_FIGURE_WIDTH,
        height=560,
        x_range=Range1d(start=0.0, end=1.0),
        y_range=Range1d(start=0.0, end=1.0),
        tools="pan,wheel_zoom,reset,save",
        title="constraint curvature",
        name="shape-space",
    )
    fig.image(  # type: ignore[call-arg]
        "image", x="x", y="y", dw="dw", dh="dh", source=sources["heat"], color_mapper=mapper
    )
    sources["colorbar"] = ColorBar(color_mapper=mapper, title="D")
    fig.add_layout(sources["colorbar"], "right")
    fig.line(
        "x",
        "y",
        source=sources["bounds"],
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
        visible=False,  # no legend entry: BokehJS 3.9 fails drawing one for a hidden ellipse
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
    legend_below(fig)
    _label(fig, sources, tab)
    return fig, sources


def _label(fig: Any, sources: dict[str, Any], tab: LocomotionTab) -> None:
    """Title, axis labels, ranges and colour-bar title for the tab's current system."""
    from geomotion.plots.locomotion.primitives import shape_unit

    conn = tab.session.connection
    lo, hi = conn.shape_range
    unit = shape_unit(tab.session.model.body)
    pad = 0.05 * (hi - lo)
    fig.x_range.start, fig.x_range.end = lo - pad, hi + pad
    fig.y_range.start, fig.y_range.end = lo - pad, hi + pad
    fig.title.text = f"{conn.name} ({conn.frame}): constraint curvature D_{tab.session.direction}"
    fig.xaxis.axis_label = f"{conn.shape_labels[0]} ({unit})"
    fig.yaxis.axis_label = f"{conn.shape_labels[1]} ({unit})"
    per = "rad" if tab.session.direction == "theta" else "m"
    sources["colorbar"].title = f"D_{tab.session.direction} ({per} per {unit}²)"


def _world_figure() -> tuple[Any, dict[str, Any]]:
    """The world figure of the animation (empty until a motion is computed) and its sources."""
    from bokeh.models import ColumnDataSource, Range1d
    from bokeh.plotting import figure

    sources = {
        "path": ColumnDataSource({"x": [], "y": []}),
        "trace": ColumnDataSource({"x": [], "y": []}),
        "ends": ColumnDataSource({"x": [], "y": [], "cycle": []}),
        "body": ColumnDataSource({"xs": [], "ys": []}),
        "axes": ColumnDataSource({"xs": [], "ys": [], "axis": [], "colour": []}),
    }
    fig = figure(
        width=_FIGURE_WIDTH,
        height=380,
        x_range=Range1d(start=-1.0, end=1.0),
        y_range=Range1d(start=-1.0, end=1.0),
        match_aspect=True,
        tools="pan,wheel_zoom,reset,save",
        title="the body in the world (press animate)",
        name="world",
    )
    fig.xaxis.axis_label = "x (m)"
    fig.yaxis.axis_label = "y (m)"
    fig.line(
        "x",
        "y",
        source=sources["path"],
        color="#bbbbbb",
        line_dash="dashed",
        legend_label="path of the body frame",
    )
    fig.line("x", "y", source=sources["trace"], color="black", line_width=2, legend_label="trace")
    fig.scatter("x", "y", source=sources["ends"], color="black", size=6, legend_label="cycle ends")
    fig.multi_line(
        "xs", "ys", source=sources["body"], line_width=4, color="#1f77b4", legend_label="body"
    )
    fig.multi_line(
        "xs",
        "ys",
        source=sources["axes"],
        color="colour",
        line_width=3,
        legend_label="body frame (x red, y green)",
    )
    legend_below(fig)
    return fig, sources


class _LocomotionView:
    """The widgets of one browser session's locomotion tab and their callbacks."""

    def __init__(self, system: str) -> None:
        import panel as pn

        from geomotion.systems.locomotors import LOCOMOTORS

        self.tab = LocomotionTab(system)
        self.fig, self.sources = _shape_figure(self.tab)
        self.doc = pn.state.curdoc  # the page's document: updates from the worker go to it
        self.job = BackgroundJob(self._schedule)
        self.readouts = BackgroundJob(self._schedule)  # slow systems: readouts off the loop
        self._readout_seconds = 0.0  # how long the last readout took
        self._stale = False  # an edit arrived while a readout was being computed
        w = _CONTROLS_WIDTH
        self.readout = pn.pane.Markdown(readout_markdown(self.tab.session), width=w)
        self.alert = pn.pane.Alert("", alert_type="danger", visible=False, width=w)
        self.command = pn.pane.Markdown("", width=w)
        systems = list(LOCOMOTORS) + ([] if system in LOCOMOTORS else [system])
        self.system = pn.widgets.Select(
            label="system", options=systems, value=system, width=w // 2 - 10
        )
        self.frame = pn.widgets.Select(
            label="body frame", options=["own", "minimum-perturbation"], width=w // 2 - 10
        )
        self.direction = pn.widgets.Select(
            label="direction", options=["x", "y", "theta"], width=w // 2 - 10
        )
        self.cost = pn.widgets.Select(
            label="cost", options=["pathlength", "inertial"], width=w // 2 - 10
        )
        self.ellipses = pn.widgets.Checkbox(label="metric ellipses", value=False)
        self.preset = pn.widgets.Select(label="preset", options=list(GAIT_PRESETS), width=150)
        self.use_preset = pn.widgets.Button(label="start from preset", width=130)
        self.upload = pn.widgets.FileInput(accept=".csv", width=w - 20)
        self.method = pn.widgets.Select(
            label="optimizer", options=["nlp", "soap-bubble"], width=w // 2 - 10
        )
        self.objective = pn.widgets.Select(
            label="objective", options=["efficiency", "displacement", "stokes"], width=w // 2 - 10
        )
        self.optimise = pn.widgets.Button(label="optimise", color="primary", width=130)
        self.stop = pn.widgets.Button(label="stop", color="warning", width=80, disabled=True)
        self.bar = pn.indicators.Progress(value=-1, active=False, width=w - 20, visible=False)
        self.status = pn.pane.Markdown("", width=w, name="job-status")
        self.best = pn.pane.Markdown("", width=w, name="optimum-readout")
        self.world, self.world_sources = _world_figure()
        self.frames: list[dict[str, Any]] = []
        self.animate_which = pn.widgets.Select(
            label="animate", options=["drawn gait", "optimum"], width=130
        )
        self.animate = pn.widgets.Button(label="animate", width=100)
        self.player = pn.widgets.Player(
            start=0, end=1, value=0, loop_policy="loop", interval=40, width=_FIGURE_WIDTH - 240
        )
        self._bind()
        self.refresh()

    # --- wiring --------------------------------------------------------------------------

    def _schedule(self, fn: Any) -> None:
        """Run ``fn`` on this page's event loop (from any thread; at once without a server)."""
        if self.doc is None or self.doc.session_context is None:
            fn()
        else:
            self.doc.add_next_tick_callback(fn)

    def _bind(self) -> None:
        self.sources["points"].on_change("data", self._on_points)
        for widget in (self.system, self.frame, self.direction, self.cost):
            widget.param.watch(self._on_choice, "value")
        self.optimise.on_click(self._on_optimise)
        self.stop.on_click(lambda event: self.job.stop())
        self.use_preset.on_click(lambda event: self._edited(self.tab.preset(self.preset.value)))

        self.upload.param.watch(self._on_upload, "value")
        self.ellipses.param.watch(self._on_ellipses, "value")
        self.animate.on_click(self._on_animate)
        self.player.param.watch(self._on_frame, "value")

    def _on_ellipses(self, event: Any) -> None:
        self.sources["ellipse_layer"].visible = bool(event.new)

    def _on_points(self, attr: str, old: Any, new: Any) -> None:
        here = self.tab.points()
        if list(new.get("x", [])) == here["x"] and list(new.get("y", [])) == here["y"]:
            return
        self._edited(self.tab.drag(new["x"], new["y"]))

    def _on_upload(self, event: Any) -> None:
        if event.new:
            self._edited(self.tab.load_csv(event.new))

    def _edited(self, taken: bool) -> None:
        """After an edit of the gait (taken, or refused with the message set)."""
        if taken and self.frames and self.animate_which.value == "drawn gait":
            self.world.title.text = "the drawn gait changed: press animate to see it move"
        self.refresh()

    # --- long work -----------------------------------------------------------------------

    def _busy(self, what: str) -> None:
        self.bar.visible, self.bar.active, self.bar.value = True, True, -1
        self.status.object = what
        for widget in self._choices():
            widget.disabled = True

    def _idle(self) -> None:
        self.bar.visible, self.bar.active = False, False
        self.stop.disabled = True
        for widget in self._choices():
            widget.disabled = False

    def _choices(self) -> tuple[Any, ...]:
        """The widgets that start long work or change the model: idle while a job runs."""
        return (
            self.system,
            self.frame,
            self.direction,
            self.cost,
            self.optimise,
            self.animate,
            self.preset,
            self.use_preset,
            self.upload,
        )

    def _on_choice(self, event: Any) -> None:
        choice = {
            "system": self.system.value,
            "frame": self.frame.value,
            "direction": self.direction.value,
            "cost": self.cost.value,
        }

        def work(report: Any) -> Any:
            if not self.tab.choose(**choice, progress=report):
                return None
            return self.tab.heat_map(), self.tab.ellipses()

        def progress(what: str, done: int, total: int) -> None:
            self.bar.max, self.bar.value = max(total, 1), done
            self.status.object = f"{what}: {done} of {total} (cached once built)"

        def done(result: Any, error: BaseException | None) -> None:
            self._idle()
            self.status.object = "" if error is None else f"stopped: {error}"
            if result is not None:
                self._redraw_field(*result)
            self.refresh()

        if self.job.busy:  # the widgets are disabled meanwhile; a programmatic change waits
            return
        self._busy(f"building {choice['system']} ({choice['frame']} frame)…")
        self.job.start(work, done, progress)

    def _redraw_field(self, heat: dict[str, Any], ellipses: dict[str, Any]) -> None:
        self.sources["heat"].data = {k: v for k, v in heat.items() if k != "limit"}
        self.sources["mapper"].low, self.sources["mapper"].high = -heat["limit"], heat["limit"]
        self.sources["ellipses"].data = ellipses
        self.sources["bounds"].data = self.tab.bounds()
        _label(self.fig, self.sources, self.tab)

    def _on_optimise(self, event: Any) -> None:
        method, objective = self.method.value, self.objective.value

        def work(report: Any) -> Any:
            self.tab.optimise(method, objective, progress=report)
            return self.tab.optimum

        def progress(step: Any) -> None:
            self.status.object = f"optimising ({method}): {step.summary()}"

        def done(result: Any, error: BaseException | None) -> None:
            self._idle()
            if isinstance(error, JobStopped):
                self.status.object = "optimisation stopped; the drawing is unchanged"
            elif error is not None:
                self.status.object = f"optimisation failed: {error}"
            else:
                self.status.object = "optimum found" if result is not None else ""
            self.best.object = (
                "" if result is None else "**optimum**  \n" + result.summary().replace("\n", "  \n")
            )
            self.refresh()

        if self.job.busy:
            return
        self._busy(f"optimising ({method}, {objective})…")
        self.stop.disabled = False
        self.job.start(work, done, progress)

    def _on_animate(self, event: Any) -> None:
        which = self.animate_which.value

        def work(report: Any) -> Any:
            from geomotion.studio.animation import animation_data

            return animation_data(self.tab.motion(which))

        def done(result: Any, error: BaseException | None) -> None:
            self._idle()
            self.status.object = "" if error is None else str(error)
            if result is not None:
                self._show_motion(result, which)

        if self.job.busy:
            return
        self._busy(f"reconstructing the motion of the {which}…")
        self.job.start(work, done)

    def _show_motion(self, data: dict[str, Any], which: str) -> None:
        """Load a computed motion into the world figure and the player."""
        self.frames = data["frames"]
        extent = data["extent"]
        self.world.x_range.start, self.world.x_range.end = extent["x_range"]
        self.world.y_range.start, self.world.y_range.end = extent["y_range"]
        self.world_sources["path"].data = data["path"]
        self.world_sources["ends"].data = data["cycle_ends"]
        self.player.end = len(self.frames) - 1
        scale = "" if data["to_scale"] else " (a fitted model: body not to scale)"
        self.world.title.text = f"the {which} in the world{scale}"
        self.player.value = 0
        self._on_frame(None)

    def _on_frame(self, event: Any) -> None:
        if not self.frames:
            return
        frame = self.frames[min(int(self.player.value), len(self.frames) - 1)]
        for key in ("body", "trace", "axes"):
            self.world_sources[key].data = frame[key]
        self.world.title.text = self.world.title.text.split(":")[0] + f": {frame['caption']}"

    # --- drawing -------------------------------------------------------------------------

    def refresh(self) -> None:
        """Redraw the gait, the readout, the message and the command line."""
        self.sources["points"].data = self.tab.points()
        self.sources["curve"].data = self.tab.curve()
        self.sources["best"].data = self.tab.optimum_curve()
        self._update_readout()
        self.alert.object, self.alert.visible = self.tab.message, bool(self.tab.message)
        self.command.object = f"```\n{self.tab.session.cli_command()}\n```"

    def _update_readout(self) -> None:
        """The readout of the drawn gait: at once when it is fast, else in the background.

        A readout slower than :data:`LIVE_READOUT_SECONDS` (the serpenoids) is computed off the
        event loop so that dragging stays smooth; edits made meanwhile are coalesced into one
        more readout of the latest drawing.
        """
        import time

        if self._readout_seconds <= LIVE_READOUT_SECONDS and not self.readouts.busy:
            start = time.perf_counter()
            self.readout.object = readout_markdown(self.tab.session)
            self._readout_seconds = time.perf_counter() - start
            return
        if self.readouts.busy:
            self._stale = True
            return
        self._stale = False

        def work(report: Any) -> tuple[str, float]:
            start = time.perf_counter()
            text = readout_markdown(self.tab.session)
            return text, time.perf_counter() - start

        def done(result: Any, error: BaseException | None) -> None:
            if result is not None:
                self.readout.object, self._readout_seconds = result
            if self._stale:
                self._update_readout()

        self.readout.object = readout_markdown_pending(self.readout.object)
        self.readouts.start(work, done)

    def layout(self) -> Any:
        """The tab's Panel layout.

        Returns
        -------
        panel.layout.Row
        """
        import panel as pn

        csv_download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(self.tab.session.export_csv()),
            filename="gait.csv",
            label="export CSV",
        )
        json_download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(json.dumps(self.tab.session.export_json())),
            filename="gait.json",
            label="export JSON",
        )
        controls = pn.Column(
            pn.Row(self.system, self.frame),
            pn.Row(self.direction, self.cost),
            self.ellipses,
            self.readout,
            self.alert,
            pn.Row(self.preset, self.use_preset),
            pn.pane.Markdown("load a gait CSV (as `displacement --gait csv` reads):"),
            self.upload,
            pn.Row(self.method, self.objective),
            pn.Row(self.optimise, self.stop),
            self.bar,
            self.status,
            self.best,
            pn.Row(csv_download, json_download),
            self.command,
            width=_CONTROLS_WIDTH + 10,
        )
        animation = pn.Column(
            pn.pane.Bokeh(self.world), pn.Row(self.animate_which, self.animate, self.player)
        )
        return pn.Row(pn.Column(pn.pane.Bokeh(self.fig), animation), controls)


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
    return _LocomotionView(system).layout()
