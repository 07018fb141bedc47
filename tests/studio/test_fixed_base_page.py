"""The studio's fixed-base tab: its logic without a browser, and the page built by Panel."""

from __future__ import annotations

import numpy as np
import pytest

from geomotion.planning import PLAN_COSTS
from geomotion.studio.fixed_base_tab import (
    ANIMATION_FRAMES,
    LINK_INSTANTS,
    FixedBaseTab,
    comparison_markdown,
    plan_markdown,
)

pytest.importorskip("panel")


@pytest.fixture()
def tab() -> FixedBaseTab:
    return FixedBaseTab("minitaur")


def test_a_drag_re_plans_and_updates_every_readout(tab) -> None:  # type: ignore[no-untyped-def]
    before = tab.session.result.costs.torque_squared
    points = tab.points()
    assert points["role"] == ["start", "goal"]
    assert tab.drag([0.1, -0.05], [-0.2, -0.25])
    after = tab.session.result.costs.torque_squared
    assert after != pytest.approx(before, rel=1e-6)
    assert f"{after:.6g}" in plan_markdown(tab.session)
    table = comparison_markdown(tab.session, tab.plans)
    assert f"| **torque** | {after:.6g} |" in table
    for cost in PLAN_COSTS:
        assert f"{tab.plans[cost].costs.torque_squared:.6g}" in table
    path = tab.path()
    assert path["x"][-1] == pytest.approx(-0.05, abs=1e-9)
    assert path["y"][-1] == pytest.approx(-0.25, abs=1e-9)


def test_a_via_marker_between_start_and_goal_is_a_via_point(tab) -> None:  # type: ignore[no-untyped-def]
    assert tab.drag([0.1, 0.0, -0.1], [-0.2, -0.19, -0.22])
    assert tab.points()["role"] == ["start", "via 1", "goal"]
    assert len(tab.session.result.passage_times) == 3
    # a via marker deleted in the page (Backspace) removes the via point
    assert tab.drag([0.1, -0.1], [-0.2, -0.22]) and tab.session.via == []


def test_a_refused_drag_shows_the_message_and_keeps_the_plan(tab) -> None:  # type: ignore[no-untyped-def]
    kept, points = tab.session.result, tab.points()
    assert not tab.drag([0.1, 0.0], [-0.2, -0.05])
    assert "outside the reachable annulus" in tab.message
    assert tab.session.result is kept and tab.points() == points
    assert not tab.drag([0.1], [-0.2]) and "start and goal" in tab.message
    assert tab.drag([0.1, -0.1], [-0.2, -0.23]) and tab.message == ""


def test_links_are_drawn_at_instants_and_in_every_frame(tab) -> None:  # type: ignore[no-untyped-def]
    instants = tab.instants()
    assert len(instants["xs"]) == 2 * LINK_INSTANTS  # two sides of the kite per instant
    assert instants["t"][0] == 0.0 and instants["t"][-1] == pytest.approx(1.0)
    assert all(x[0] == 0.0 for x in instants["xs"])  # from the hip
    frames = tab.frames()
    assert len(frames) == ANIMATION_FRAMES
    task = tab.session.result.task
    for frame in (frames[0], frames[-1]):
        toe = (frame["tip"]["x"][0], frame["tip"]["y"][0])
        assert frame["links"]["xs"][0][-1] == pytest.approx(toe[0])
    np.testing.assert_allclose([frames[0]["tip"]["x"][0], frames[0]["tip"]["y"][0]], task[0])
    np.testing.assert_allclose([frames[-1]["tip"]["x"][0], frames[-1]["tip"]["y"][0]], task[-1])


def test_the_efforts_are_labelled_with_the_system_s_units() -> None:
    tab = FixedBaseTab("prismatic-leg")
    assert tab.effort_labels() == ["joint effort 1 (N·m)", "joint effort 2 (N)"]
    efforts = tab.efforts()
    u = np.column_stack([efforts["u1"], efforts["u2"]])
    np.testing.assert_allclose(efforts["u_sq"], np.sum(u**2, axis=1))
    np.testing.assert_allclose(u[0], tab.session.result.tau[0], rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("kind", ["metric", "everted"])
def test_the_ellipses_are_the_library_field_scaled_to_the_lattice(tab, kind) -> None:  # type: ignore[no-untyped-def]
    data = tab.ellipses(kind)
    field = tab.session.ellipses(kind).field
    ratio = np.asarray(data["width"]) / np.asarray(data["height"])
    np.testing.assert_allclose(ratio, np.ravel(field.semi_major / field.semi_minor))
    spacing = tab.session.ellipses(kind).spacing
    assert max(data["width"]) == pytest.approx(0.9 * spacing)


def test_the_gimbal_is_drawn_in_its_joint_chart() -> None:
    tab = FixedBaseTab("gimbal")
    assert tab.axis_labels() == ("yaw (rad)", "pitch (rad)")
    assert tab.instants()["xs"] == []
    x0, x1, y0, y1 = tab.window()
    assert x0 < -np.pi < np.pi < x1 and y0 < -1.4 < 1.4 < y1


def test_switching_system_cost_and_duration(tab) -> None:  # type: ignore[no-untyped-def]
    assert tab.choose(cost="geodesic", duration=0.8)
    assert tab.session.result.cost == "geodesic" and tab.session.result.duration == 0.8
    assert not tab.choose(duration=0.0) and "duration" in tab.message
    assert tab.session.result.duration == 0.8
    assert tab.choose(system="two-link-arm") and tab.session.mechanism.name == "two-link-arm"
    assert tab.session.cost == "geodesic"
    assert not tab.choose(system="no-such-system") and "unknown system" in tab.message
    assert tab.session.mechanism.name == "two-link-arm"


def test_the_page_builds_with_its_named_models() -> None:
    from geomotion.studio.fixed_base_page import fixed_base_page

    layout = fixed_base_page("minitaur")
    model = layout.get_root()
    names = {m.name for m in model.references() if getattr(m, "name", None)}
    assert {"plan-points", "plan-figure", "plan-ellipses"} <= names


def test_the_served_studio_with_both_tabs_needs_no_cdn() -> None:
    import re

    from tests.studio.test_page import _get_when_listening

    from geomotion.studio.app import free_port, serve_studio

    port = free_port()
    server = serve_studio("low-re-swimmer", port=port, open_browser=False)
    try:
        html, status = _get_when_listening(f"http://127.0.0.1:{port}/studio")
    finally:
        server.stop()
    assert status == 200
    sources = re.findall(r'src="([^"]+)"', html)
    assert sources and all(not s.startswith(("http:", "https:", "//")) for s in sources)
    assert "cdn" not in html.lower()


def test_the_table_can_follow_the_plan(tab) -> None:  # type: ignore[no-untyped-def]
    # the page shows the plan first and solves the other costs on the next tick
    assert tab.drag([0.1, -0.06], [-0.2, -0.24], compare=False)
    assert list(tab.plans) == ["torque"] and tab.plans["torque"] is tab.session.result
    assert list(tab.compare()) == list(PLAN_COSTS) and tab.plans["torque"] is tab.session.result
