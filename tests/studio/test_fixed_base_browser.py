"""The studio's fixed-base tab in a real browser: Playwright driving Debian's chromium.

The Minitaur's goal marker is dragged with the mouse (pixel positions from the figure's frame
and scales, as BokehJS lays them out); on release the page re-solves and shows ∫‖u‖² dt, which
must be what ``geomotion plan minitaur --start … --goal … --json`` prints for the dropped points
(the command run in a subprocess). The tab's screenshot goes to ``docs/studio_fixed_base.png``
when asked (``GEOMOTION_STUDIO_SCREENSHOT_FIXED=path``).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time

import pytest

pytest.importorskip("panel")
sync_api = pytest.importorskip("playwright.sync_api")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="no chromium (scripts/bootstrap.sh installs it)"
)

#: the plan readout's row of ∫‖u‖² dt (not the cost table's header)
TORQUE_ROW = re.compile(r"^\s*∫‖u‖² dt \(")


@pytest.fixture(scope="module")
def page():  # type: ignore[no-untyped-def]
    from geomotion.studio.app import free_port, serve_studio

    port = free_port()
    server = serve_studio("low-re-swimmer", port=port, open_browser=False)
    with sync_api.sync_playwright() as play:
        browser = play.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        tab = browser.new_page(viewport={"width": 1400, "height": 900})
        tab.goto(f"http://127.0.0.1:{port}/studio")
        tab.wait_for_selector("canvas", timeout=60_000)
        tab.get_by_text("fixed base", exact=True).first.click()
        tab.locator("tr", has_text="joint-spline").first.wait_for(timeout=60_000)
        yield tab
        browser.close()
    server.stop()


def _shown_torque(page) -> float:  # type: ignore[no-untyped-def]
    """∫‖u‖² dt in the plan readout (NaN while the table is re-rendered)."""
    try:
        row = page.locator("tr", has_text=TORQUE_ROW).first.inner_text(timeout=2_000)
        return float(row.split()[-1])
    except (IndexError, ValueError, sync_api.Error):
        return float("nan")


def _points(page) -> dict:  # type: ignore[no-untyped-def, type-arg]
    return page.evaluate(  # type: ignore[no-any-return]
        """() => {
            const src = Bokeh.documents[0].get_model_by_name('plan-points').data_source;
            return {x: Array.from(src.data.x), y: Array.from(src.data.y)};
        }"""
    )


def _pixel(page, x: float, y: float) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """Page coordinates (px) of the data point (x, y) in the plan figure."""
    px = page.evaluate(
        """([x, y]) => {
            const fig = Bokeh.documents[0].get_model_by_name('plan-figure');
            const view = Bokeh.index.find_one(fig);
            const box = view.el.getBoundingClientRect();
            return [box.left + view.frame.x_scale.compute(x),
                    box.top + view.frame.y_scale.compute(y)];
        }""",
        [x, y],
    )
    return float(px[0]), float(px[1])


def _wait(condition, timeout: float = 60.0) -> None:  # type: ignore[no-untyped-def]
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError("the page did not update in time")
        time.sleep(0.2)


def _cli_torque(start: list[float], goal: list[float]) -> float:
    """``geomotion plan minitaur --start … --goal … --json``'s ∫‖u‖² dt, in a subprocess."""
    words = [sys.executable, "-m", "geomotion", "plan", "minitaur"]
    words += ["--start", ",".join(repr(v) for v in start), "--goal", ",".join(map(repr, goal))]
    done = subprocess.run([*words, "--json"], capture_output=True, text=True, check=True)
    return float(json.loads(done.stdout)["torque_squared"])


def test_dragging_the_minitaur_goal_shows_the_cli_s_torque(page) -> None:  # type: ignore[no-untyped-def]
    before = _shown_torque(page)
    points = _points(page)
    goal = (points["x"][-1], points["y"][-1])
    grab = _pixel(page, *goal)
    drop = _pixel(page, -0.05, -0.25)
    page.mouse.move(*grab)
    page.mouse.down()
    for k in range(1, 11):
        page.mouse.move(
            grab[0] + k * (drop[0] - grab[0]) / 10, grab[1] + k * (drop[1] - grab[1]) / 10
        )
    page.mouse.up()
    # the marker moved where it was dropped (to a pixel), and the plan was re-solved
    _wait(lambda: abs(_points(page)["x"][-1] - (-0.05)) < 2e-3)
    _wait(lambda: abs(_shown_torque(page) - before) > 1e-6 * before)
    moved = _points(page)
    start = [moved["x"][0], moved["y"][0]]
    dropped = [moved["x"][-1], moved["y"][-1]]
    expected = _cli_torque(start, dropped)
    assert expected != pytest.approx(before, rel=1e-4)
    # the page shows the command line's value, to the 6 digits it prints
    _wait(lambda: float(f"{_shown_torque(page):.6g}") == float(f"{expected:.6g}"))
    # and the side-by-side table, once the other costs are solved, has it in the torque row
    page.locator("tr", has_text="joint-spline").first.wait_for(timeout=60_000)
    cost_row = page.locator("tr", has_text=re.compile(r"^\s*torque\s")).first.inner_text()
    assert f"{expected:.6g}" in cost_row
    shot = os.environ.get("GEOMOTION_STUDIO_SCREENSHOT_FIXED")
    if shot:
        page.screenshot(path=shot)


def test_an_unreachable_goal_shows_the_message_and_puts_the_marker_back(page) -> None:  # type: ignore[no-untyped-def]
    kept = _points(page)
    page.evaluate(
        """() => {
            const src = Bokeh.documents[0].get_model_by_name('plan-points').data_source;
            const x = Array.from(src.data.x), y = Array.from(src.data.y);
            x[x.length - 1] = 0.0; y[y.length - 1] = -0.05;
            src.data = {...src.data, x: x, y: y};
        }"""
    )
    page.get_by_text("outside the reachable annulus").first.wait_for(timeout=30_000)
    _wait(lambda: _points(page) == kept)


def _data(page, name: str, column: str) -> list:  # type: ignore[no-untyped-def, type-arg]
    script = "([n, c]) => Array.from(Bokeh.documents[0].get_model_by_name(n).data_source.data[c])"
    return page.evaluate(script, [name, column])  # type: ignore[no-any-return]


def test_the_animation_plays_the_links_along_the_plan(page) -> None:  # type: ignore[no-untyped-def]
    first = json.dumps(_data(page, "animation-links", "xs"))
    page.locator("button.play:visible").first.click()
    try:
        _wait(lambda: json.dumps(_data(page, "animation-links", "xs")) != first, timeout=30)
    finally:
        page.locator("button.pause:visible").first.click()


def test_the_ellipse_layer_switches_between_metric_everted_and_off(page) -> None:  # type: ignore[no-untyped-def]
    everted = _data(page, "plan-ellipses", "width")
    assert everted
    page.get_by_role("button", name="metric", exact=True).click()
    _wait(lambda: _data(page, "plan-ellipses", "width") not in ([], everted))
    page.get_by_role("button", name="off", exact=True).click()
    _wait(lambda: _data(page, "plan-ellipses", "width") == [])
    page.get_by_role("button", name="everted", exact=True).click()
    _wait(lambda: _data(page, "plan-ellipses", "width") == everted)


def test_a_via_point_is_added_from_the_button(page) -> None:  # type: ignore[no-untyped-def]
    page.get_by_role("button", name="add via point").click()
    _wait(lambda: len(_points(page)["x"]) == 3)
    page.locator("tr", has_text=re.compile(r"passage times \(s\)\s+0, \S+, 1")).first.wait_for()
    page.get_by_role("button", name="remove via point").click()
    _wait(lambda: len(_points(page)["x"]) == 2)
