"""The studio in a real browser: Playwright driving Debian's chromium (issue 14).

A change of the control points made in the page (through BokehJS, as the point-draw tool makes
it) reaches the server, and the readout the page then shows is the library's number for that
gait. The page's screenshot goes to ``report/studio_locomotion.png`` when asked
(``GEOMOTION_STUDIO_SCREENSHOT=path``).
"""

from __future__ import annotations

import os
import shutil

import numpy as np
import pytest

from geomotion.studio import LocomotionSession

pytest.importorskip("panel")
sync_api = pytest.importorskip("playwright.sync_api")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="no chromium (scripts/bootstrap.sh installs it)"
)


@pytest.fixture(scope="module")
def page():  # type: ignore[no-untyped-def]
    from geomotion.studio.app import free_port, serve_studio

    port = free_port()
    server = serve_studio("low-re-swimmer", port=port, open_browser=False)
    with sync_api.sync_playwright() as play:
        browser = play.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        tab = browser.new_page(viewport={"width": 1250, "height": 760})
        tab.goto(f"http://127.0.0.1:{port}/studio")
        tab.wait_for_selector("canvas", timeout=60_000)
        tab.locator("tr", has_text="efficiency").first.wait_for(timeout=60_000)
        yield tab
        browser.close()
    server.stop()


def _efficiency_shown(page) -> float:  # type: ignore[no-untyped-def]
    """The efficiency in the page's readout table (Playwright's locators enter shadow roots)."""
    row = page.locator("tr", has_text="efficiency").first.inner_text()
    words = row.split()
    try:
        return float(words[-1])
    except (IndexError, ValueError):  # the table is being re-rendered
        return float("nan")


def _wait(condition, timeout: float = 30.0) -> None:  # type: ignore[no-untyped-def]
    import time

    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError("the page did not update in time")
        time.sleep(0.2)


def test_moving_a_point_in_the_page_shows_the_librarys_readout(page) -> None:  # type: ignore[no-untyped-def]
    before = _efficiency_shown(page)
    moved = page.evaluate(
        """() => {
            const doc = Bokeh.documents[0];
            const src = doc.get_model_by_name('control-points').data_source;
            const x = Array.from(src.data.x), y = Array.from(src.data.y);
            x[0] = x[0] + 0.3; y[0] = y[0] - 0.1;
            src.data = {x: x, y: y};
            return [x, y];
        }"""
    )
    session = LocomotionSession("low-re-swimmer")
    session.set_points(np.column_stack(moved))
    expected = session.readout().efficiency
    assert expected != pytest.approx(before, rel=1e-5)
    # the page shows the library's value for the moved gait (to the 6 digits it prints)
    _wait(lambda: abs(_efficiency_shown(page) - expected) <= 1e-5 * abs(expected))
    shot = os.environ.get("GEOMOTION_STUDIO_SCREENSHOT")
    if shot:
        page.screenshot(path=shot)


def test_a_point_outside_the_bounds_shows_the_message_in_the_page(page) -> None:  # type: ignore[no-untyped-def]
    page.evaluate(
        """() => {
            const src = Bokeh.documents[0].get_model_by_name('control-points').data_source;
            const x = Array.from(src.data.x), y = Array.from(src.data.y);
            x[1] = 9.0;
            src.data = {x: x, y: y};
        }"""
    )
    page.get_by_text("leaves the valid shape range").first.wait_for(timeout=30_000)


def test_the_metric_ellipse_layer_is_toggled_from_the_page(page) -> None:  # type: ignore[no-untyped-def]
    visible = "() => Bokeh.documents[0].get_model_by_name('metric-ellipses').visible"
    assert page.evaluate(visible) is False
    page.locator("input[type=checkbox]").first.check()
    _wait(lambda: page.evaluate(visible) is True)
