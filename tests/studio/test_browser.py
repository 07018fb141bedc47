"""The studio's locomotion tab in a real browser: Playwright driving Debian's chromium (issue 14).

A control point dragged with the mouse reaches the server, and the readout the page then shows
is the library's number for that gait; the frame switch, the optimiser, the animation and the
CSV export work from the page, and the exported file read back through ``geomotion
displacement`` gives the numbers the page showed. The page's screenshot is written when asked
(``GEOMOTION_STUDIO_SCREENSHOT=path``).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest

from geomotion.studio import LocomotionSession

pytest.importorskip("panel")
sync_api = pytest.importorskip("playwright.sync_api")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="no chromium (scripts/bootstrap.sh installs it)"
)

#: where control point ``k`` is on the page, px (BokehJS's own scales of the shape figure)
_POINT_ON_PAGE = """(k) => {
    const doc = Bokeh.documents[0];
    const view = Bokeh.index.find_one(doc.get_model_by_name('shape-space'));
    const src = doc.get_model_by_name('control-points').data_source;
    const box = view.canvas_view.el.getBoundingClientRect();
    return [box.left + view.frame.x_scale.compute(src.data.x[k]),
            box.top + view.frame.y_scale.compute(src.data.y[k])];
}"""
_FRAME_SELECT = "select:has(option[value='minimum-perturbation'])"
_POINTS = """() => {
    const src = Bokeh.documents[0].get_model_by_name('control-points').data_source;
    return [Array.from(src.data.x), Array.from(src.data.y)];
}"""


@pytest.fixture(scope="module")
def page():  # type: ignore[no-untyped-def]
    from geomotion.studio.app import free_port, serve_studio

    port = free_port()
    server = serve_studio("low-re-swimmer", port=port, open_browser=False)
    with sync_api.sync_playwright() as play:
        browser = play.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        tab = browser.new_page(viewport={"width": 1400, "height": 1000}, accept_downloads=True)
        tab.goto(f"http://127.0.0.1:{port}/studio")
        tab.wait_for_selector("canvas", timeout=60_000)
        tab.locator("tr", has_text="efficiency").first.wait_for(timeout=60_000)
        yield tab
        browser.close()
    server.stop()


def _row(page, label: str) -> list[str]:  # type: ignore[no-untyped-def]
    """The words of the readout row ``label`` (Playwright's locators enter shadow roots)."""
    return str(page.locator("tr", has_text=label).first.inner_text()).split()


def _efficiency_shown(page) -> float:  # type: ignore[no-untyped-def]
    try:
        return float(_row(page, "efficiency")[-1])
    except (IndexError, ValueError):  # the table is being re-rendered
        return float("nan")


def _wait(condition, timeout: float = 60.0) -> None:  # type: ignore[no-untyped-def]
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError("the page did not update in time")
        time.sleep(0.2)


def _close(shown: float, expected: float) -> bool:
    """Equal to the six significant digits the page prints."""
    return abs(shown - expected) <= 1e-5 * abs(expected)


def _session_for(page, frame: str | None = None) -> LocomotionSession:  # type: ignore[no-untyped-def]
    session = LocomotionSession("low-re-swimmer", frame=frame)
    session.set_points(np.column_stack(page.evaluate(_POINTS)))
    return session


def test_dragging_a_point_with_the_mouse_shows_the_librarys_readout(page) -> None:  # type: ignore[no-untyped-def]
    before_points = page.evaluate(_POINTS)
    before = _efficiency_shown(page)
    x, y = page.evaluate(_POINT_ON_PAGE, 0)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 30, y + 25, steps=10)
    page.mouse.up()
    _wait(lambda: page.evaluate(_POINTS)[0][0] != before_points[0][0])
    moved = page.evaluate(_POINTS)
    assert moved[0][0] > before_points[0][0] and moved[1][0] < before_points[1][0]  # right, down
    expected = _session_for(page).readout().efficiency
    assert not _close(before, expected)
    _wait(lambda: _close(_efficiency_shown(page), expected))


def test_a_point_outside_the_bounds_shows_the_message_in_the_page(page) -> None:  # type: ignore[no-untyped-def]
    kept = page.evaluate(_POINTS)
    page.evaluate(
        """() => {
            const src = Bokeh.documents[0].get_model_by_name('control-points').data_source;
            const x = Array.from(src.data.x), y = Array.from(src.data.y);
            x[1] = 9.0;
            src.data = {x: x, y: y};
        }"""
    )
    page.get_by_text("leaves the valid shape range").first.wait_for(timeout=30_000)
    _wait(lambda: page.evaluate(_POINTS) == kept)  # the session's points are put back


def test_the_metric_ellipse_layer_is_toggled_from_the_page(page) -> None:  # type: ignore[no-untyped-def]
    visible = "() => Bokeh.documents[0].get_model_by_name('metric-ellipses').visible"
    assert page.evaluate(visible) is False
    page.locator("input[type=checkbox]").first.check()
    _wait(lambda: page.evaluate(visible) is True)


def test_switching_to_the_minimum_perturbation_frame_shows_its_readout(page) -> None:  # type: ignore[no-untyped-def]
    page.locator(_FRAME_SELECT).select_option("minimum-perturbation")
    expected = _session_for(page, "minimum-perturbation").readout()
    title = "() => Bokeh.documents[0].get_model_by_name('shape-space').title.text"
    _wait(lambda: "minimum-perturbation" in page.evaluate(title))
    _wait(lambda: _close(float(_row(page, "exact displacement")[5]), expected.exact[0]))
    page.locator(_FRAME_SELECT).select_option("own")
    _wait(lambda: "minimum-perturbation" not in page.evaluate(title))


def test_optimise_shows_progress_then_the_optimum_and_its_numbers(page) -> None:  # type: ignore[no-untyped-def]
    session = _session_for(page)
    page.get_by_role("button", name="optimise").click()
    page.get_by_text("optimum found").first.wait_for(timeout=120_000)
    best = page.evaluate(
        "() => Bokeh.documents[0].get_model_by_name('shape-space').renderers"
        ".filter(r => r.data_source && r.data_source.data.x && r.data_source.data.x.length)"
        ".length"
    )
    assert best >= 4  # heat map aside: bounds, drawn gait, optimum, control points
    expected = session.optimise()
    shown = page.locator("div", has_text="efficiency").filter(has_text="optimum").last.inner_text()
    assert f"{expected.efficiency:.6g}" in shown


def test_the_animation_plays_the_body_and_its_trace(page) -> None:  # type: ignore[no-untyped-def]
    body = "() => Bokeh.documents[0].get_model_by_name('world').renderers[3].data_source.data.xs"
    page.get_by_role("button", name="animate").click()
    _wait(lambda: len(page.evaluate(body)) > 0)
    first = page.evaluate(body)
    page.locator("button.play:visible").first.click()
    _wait(lambda: page.evaluate(body) != first, timeout=30)
    time.sleep(1.5)  # a stretch of trace
    page.locator("button.pause:visible").first.click()
    shot = os.environ.get("GEOMOTION_STUDIO_SCREENSHOT")
    if shot:  # the drawn gait, its optimum and the animation
        page.screenshot(path=shot, full_page=True)


def test_the_exported_csv_read_back_by_the_cli_gives_the_pages_numbers(page, tmp_path) -> None:  # type: ignore[no-untyped-def]
    with page.expect_download(timeout=60_000) as download:
        page.get_by_text("export CSV").first.click()
    path = tmp_path / "gait.csv"
    download.value.save_as(path)
    shown = _row(page, "exact displacement")
    command = page.locator("pre", has_text="geomotion displacement").first.inner_text().split()
    assert command[:3] == ["geomotion", "displacement", "low-re-swimmer"]
    args = [str(path) if word == "gait.csv" else word for word in command[2:]]
    run = subprocess.run(
        [sys.executable, "-m", "geomotion", "displacement", *args],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    exact = json.loads(run.stdout)["exact"]
    assert _close(float(shown[5]), exact[0]) and _close(float(shown[7]), exact[1])
