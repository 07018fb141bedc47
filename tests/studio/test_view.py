"""The locomotion page's callbacks without a browser: long work, progress, stop, animation."""

from __future__ import annotations

import pytest

pytest.importorskip("panel")

from geomotion.studio.locomotion_view import _LocomotionView  # noqa: E402


@pytest.fixture()
def view() -> _LocomotionView:
    return _LocomotionView("low-re-swimmer")


def test_optimise_runs_off_the_loop_reports_progress_and_shows_the_optimum(view) -> None:  # type: ignore[no-untyped-def]
    statuses: list[str] = []
    view.status.param.watch(lambda event: statuses.append(event.new), "object")
    view._on_optimise(None)
    assert view.job.busy and view.system.disabled and not view.stop.disabled
    view.job.join(120)
    assert any("iteration" in s for s in statuses)  # progress reached the page
    assert view.status.object == "optimum found" and not view.system.disabled
    assert f"{view.tab.optimum.efficiency:.6g}" in view.best.object
    assert view.sources["best"].data["x"]  # the optimum is drawn


def test_stop_ends_an_optimisation_and_keeps_the_drawing(view) -> None:  # type: ignore[no-untyped-def]
    before = view.tab.points()
    view.method.value = "soap-bubble"
    view._on_optimise(None)
    view.job.stop()
    view.job.join(60)
    assert "stopped" in view.status.object and view.tab.optimum is None
    assert view.tab.points() == before


def test_a_frame_switch_is_built_in_the_background_and_redraws_the_field(view) -> None:  # type: ignore[no-untyped-def]
    old = view.sources["heat"].data["image"][0].copy()
    view.frame.value = "minimum-perturbation"
    view.job.join(120)
    assert view.tab.session.connection.frame == "minimum-perturbation"
    assert "minimum-perturbation" in view.fig.title.text
    assert (view.sources["heat"].data["image"][0] != old).any()


def test_animate_loads_every_frame_and_the_player_steps_through_them(view) -> None:  # type: ignore[no-untyped-def]
    view._on_animate(None)
    view.job.join(60)
    assert len(view.frames) == 3 * 48 + 1 and view.player.end == len(view.frames) - 1
    view.player.value = 10
    assert view.world_sources["body"].data == view.frames[10]["body"]
    assert len(view.world_sources["trace"].data["x"]) == 11
    view._edited(view.tab.drag(*(view.tab.session.points * 0.9).T))
    assert "press animate" in view.world.title.text


def test_a_slow_readout_is_computed_off_the_loop_and_coalesced() -> None:
    from geomotion.studio.locomotion_tab import readout_markdown

    slow = _LocomotionView("serpenoid-low-re")
    assert slow._readout_seconds > 0.0
    slow._readout_seconds = 1.0  # as measured on a slow system: the next readouts go off the loop
    points = slow.tab.session.points
    slow._edited(slow.tab.drag(*(points * 0.95).T))
    assert slow.readouts.busy and slow.readout.object.startswith("*updating…*")
    slow._edited(slow.tab.drag(*(points * 0.9).T))  # arrives while the first is computed
    slow.readouts.join(60)  # the first, whose done starts the coalesced second
    slow.readouts.join(60)
    assert slow.readout.object == readout_markdown(slow.tab.session)  # the latest drawing's
