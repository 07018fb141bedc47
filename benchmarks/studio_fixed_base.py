"""Studio benchmark: the fixed-base tab's re-solve latency when a dragged goal is released.

Run with ``python benchmarks/studio_fixed_base.py [--systems a,b] [--repeats N]``. For each
system it moves the goal ``N`` times (small steps around its default goal) through
:meth:`geomotion.studio.fixed_base_tab.FixedBaseTab.drag` — what the page does on release — and
prints the median and worst time until the new plan is shown (the plan of the chosen cost,
:func:`geomotion.planning.plan`, and the figure data: path, links at five instants, efforts and
the animation's frames), the median time of that plan alone, and the time until the
side-by-side table is complete (the three other costs' plans, which the page solves on the next
tick, after the plan is drawn). With ``--browser`` it also serves the tab and measures, in
chromium (Playwright), the time from a release of the goal marker (its point data set in the
page, as the point-draw tool sends it) until the new path is in the page.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from geomotion.studio.fixed_base_tab import FixedBaseTab


def _figure_data(tab: FixedBaseTab) -> None:
    """Everything the page's refresh asks of the tab after a re-solve."""
    tab.points()
    tab.path()
    tab.instants()
    tab.efforts()
    tab.frames()


def _time_releases(tab: FixedBaseTab, repeats: int) -> dict[str, list[float]]:
    """Times (s) of ``repeats`` releases of the goal a little way from where it starts."""
    session = tab.session
    base = session.goal.copy()
    span = np.ptp(session.waypoints(), axis=0).max()
    times: dict[str, list[float]] = {"plan": [], "shown": [], "table": []}
    for k in range(repeats):
        goal = base + 0.05 * span * np.array([np.cos(k + 1.0), np.sin(k + 1.0)])
        xs, ys = [session.start[0], goal[0]], [session.start[1], goal[1]]
        t0 = time.perf_counter()
        if not tab.drag(xs, ys, compare=False):
            raise SystemExit(f"{session.system}: {tab.message}")
        _figure_data(tab)
        times["shown"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        tab.compare()
        times["table"].append(times["shown"][-1] + time.perf_counter() - t0)
        t0 = time.perf_counter()
        session.plan()
        times["plan"].append(time.perf_counter() - t0)
    return times


def _browser_releases(name: str, repeats: int) -> list[float]:
    """Seconds from a goal release in chromium until the page holds the new path."""
    import shutil

    import panel as pn
    from playwright.sync_api import sync_playwright

    from geomotion.studio.app import free_port
    from geomotion.studio.fixed_base_page import fixed_base_page

    pn.extension(inline=True)
    port = free_port()
    origin = [f"127.0.0.1:{port}"]
    server = pn.serve(
        {"tab": lambda: fixed_base_page(name)},
        port=port, address="127.0.0.1", show=False, threaded=True, websocket_origin=origin,
    )  # fmt: skip
    release = """([x, y]) => {
        const src = Bokeh.documents[0].get_model_by_name('plan-points').data_source;
        const xs = Array.from(src.data.x), ys = Array.from(src.data.y);
        xs[xs.length - 1] = x; ys[ys.length - 1] = y;
        src.data = {...src.data, x: xs, y: ys};
    }"""
    path_end = "() => Bokeh.documents[0].get_model_by_name('plan-path').data_source.data.x.at(-1)"
    times = []
    try:
        with sync_playwright() as play:
            chromium = shutil.which("chromium") or shutil.which("chromium-browser")
            browser = play.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
            page = browser.new_page(viewport={"width": 1400, "height": 900})
            page.goto(f"http://127.0.0.1:{port}/tab")
            page.locator("tr", has_text="joint-spline").first.wait_for(timeout=120_000)
            points = page.evaluate(
                "() => Bokeh.documents[0].get_model_by_name('plan-points').data_source.data"
            )
            base = np.array([points["x"][-1], points["y"][-1]])
            span = float(np.ptp(np.array([points["x"], points["y"]]), axis=1).max())
            for k in range(repeats):
                goal = base + 0.05 * span * np.array([np.cos(k + 1.0), np.sin(k + 1.0)])
                t0 = time.perf_counter()
                page.evaluate(release, goal.tolist())
                while abs(page.evaluate(path_end) - goal[0]) > 1e-9:
                    time.sleep(0.005)
                times.append(time.perf_counter() - t0)
                page.locator("tr", has_text="joint-spline").first.wait_for(timeout=60_000)
            browser.close()
    finally:
        server.stop()
    return times


def main() -> None:
    """Print the latency table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--systems", default="minitaur,two-link-arm")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--browser", action="store_true", help="also time releases in chromium")
    args = parser.parse_args()
    print(
        "| system | plan alone, median (ms) | plan shown, median (ms) | worst (ms) | "
        "table complete, median (ms) |"
    )
    print("|---|---|---|---|---|")
    for name in args.systems.split(","):
        tab = FixedBaseTab(name)  # warm-up: the mechanism built, every cost's NLP built once
        times = _time_releases(tab, args.repeats)
        print(
            f"| {name} | {1e3 * np.median(times['plan']):.0f} | "
            f"{1e3 * np.median(times['shown']):.0f} | {1e3 * max(times['shown']):.0f} | "
            f"{1e3 * np.median(times['table']):.0f} |",
            flush=True,
        )
    if args.browser:
        print("\n| system | release → path in the page, median (ms) | worst (ms) |")
        print("|---|---|---|")
        for name in args.systems.split(","):
            times = _browser_releases(name, args.repeats)
            print(
                f"| {name} | {1e3 * np.median(times):.0f} | {1e3 * max(times):.0f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
