"""The studio page: the tab's logic without a browser, and the served page (local, no CDN)."""

from __future__ import annotations

import re

import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.studio.locomotion_tab import LocomotionTab, readout_markdown

pytest.importorskip("panel")


@pytest.fixture()
def tab() -> LocomotionTab:
    return LocomotionTab("low-re-swimmer")


def test_a_drag_updates_the_curve_and_the_readout(tab) -> None:  # type: ignore[no-untyped-def]
    points = tab.points()
    xs, ys = list(points["x"]), list(points["y"])
    xs[0] += 0.2
    assert tab.drag(xs, ys)
    assert tab.points()["x"][0] == pytest.approx(xs[0])
    curve = tab.curve()
    assert curve["x"][0] == pytest.approx(xs[0]) and curve["x"][-1] == pytest.approx(xs[0])
    text = readout_markdown(tab.session)
    efficiency = tab.session.readout().efficiency
    assert f"{efficiency:.6g}" in text


def test_a_refused_drag_shows_the_message_and_keeps_the_points(tab) -> None:  # type: ignore[no-untyped-def]
    kept = tab.points()
    xs = list(kept["x"])
    xs[0] = 5.0
    assert not tab.drag(xs, kept["y"])
    assert "leaves the valid shape range" in tab.message
    assert tab.points() == kept


def test_switching_frame_and_direction_keeps_the_drawing(tab) -> None:  # type: ignore[no-untyped-def]
    kept = tab.points()
    tab.choose(frame="minimum-perturbation", direction="y")
    assert tab.session.connection.frame == "minimum-perturbation"
    assert tab.session.direction == "y" and tab.points() == kept and tab.message == ""
    heat = tab.heat_map()
    assert np.shape(heat["image"][0]) == (61, 61) and heat["limit"] > 0
    tab.choose(system="floating-snake")
    assert tab.session.system == "floating-snake" and tab.message == ""


def test_optimise_draws_the_optimum_beside_the_drawing(tab) -> None:  # type: ignore[no-untyped-def]
    tab.session.preset((0.0, 0.0), (-0.8, 0.8), count=8)
    tab.optimise()
    assert tab.optimum is not None and tab.optimum.success
    best = tab.optimum_curve()
    assert len(best["x"]) > 100 and best["x"] != tab.curve()["x"]


def _get_when_listening(url: str, wait: float = 30.0) -> tuple[str, int]:
    """The page at ``url`` once the server accepts connections (an HTTP error is not retried)."""
    import time
    import urllib.error

    end = time.monotonic() + wait
    while True:
        try:
            with urllib.request.urlopen(url, timeout=60) as page:
                return page.read().decode(), page.status
        except urllib.error.HTTPError:
            raise
        except OSError:
            if time.monotonic() > end:
                raise
            time.sleep(0.2)


def test_the_page_is_served_locally_without_a_cdn() -> None:
    from geomotion.studio.app import free_port, serve_studio

    port = free_port()
    server = serve_studio("low-re-swimmer", port=port, open_browser=False)
    try:
        html, status = _get_when_listening(f"http://127.0.0.1:{port}/studio")
    finally:
        server.stop()
    assert status == 200 and "bokeh" in html
    sources = re.findall(r'src="([^"]+)"', html)
    assert sources and all(not s.startswith(("http:", "https:", "//")) for s in sources)
    assert "cdn" not in html.lower()


def test_the_studio_command_refuses_a_bad_system_in_one_line() -> None:
    result = CliRunner().invoke(main, ["studio", "no-such-system", "--no-browser"])
    assert result.exit_code == 2
    assert result.output.startswith("error: ") and len(result.output.strip().splitlines()) == 1


def test_the_metric_ellipses_are_those_of_the_metric(tab) -> None:  # type: ignore[no-untyped-def]
    data = tab.ellipses()
    assert len(data["x"]) == 81
    k = 40  # the centre of the 9 × 9 lattice
    centre = np.array([[data["x"][k], data["y"][k]]])
    eigen = np.linalg.eigvalsh(tab.session.connection.metric(centre)[0])
    # {δr : δrᵀMδr = 1}: semi-axes 1/√λ, so the axis ratio is √(λ_max/λ_min)
    assert data["width"][k] / data["height"][k] == pytest.approx(np.sqrt(eigen[1] / eigen[0]))
    cell = (tab.session.connection.shape_range[1] - tab.session.connection.shape_range[0]) / 9
    assert max(data["width"]) == pytest.approx(0.9 * cell)  # the largest fills 90 % of a cell


def test_presets_and_an_uploaded_csv_replace_the_drawing(tab, tmp_path) -> None:  # type: ignore[no-untyped-def]
    from geomotion.studio.locomotion_tab import GAIT_PRESETS

    for name in GAIT_PRESETS:
        assert tab.preset(name) and tab.message == ""
    lo, hi = tab.session.connection.shape_range
    a, b, tilt = GAIT_PRESETS["diagonal ellipse"]
    centred = tab.session.points - 0.5 * (lo + hi)
    radii = np.hypot(*centred.T) / (0.5 * (hi - lo))
    assert radii.max() == pytest.approx(a) and radii.min() == pytest.approx(b, rel=0.05)
    assert not tab.preset("square") and "preset" in tab.message
    csv = "r1,r2\n0.5,0\n0,0.5\n-0.5,0\n0,-0.5\n0.5,0\n"
    assert tab.load_csv(csv.encode())
    np.testing.assert_allclose(tab.session.points, [[0.5, 0], [0, 0.5], [-0.5, 0], [0, -0.5]])
    kept = tab.session.points.copy()
    assert not tab.load_csv(b"r1,r2\n0.5,0\n0,0.5\n")  # not closed: the library's message
    assert tab.message and np.array_equal(tab.session.points, kept)


def test_the_animation_is_the_librarys_motion_of_the_drawn_gait_and_the_optimum(tab) -> None:  # type: ignore[no-untyped-def]
    from geomotion.errors import InvalidParameterError
    from geomotion.locomotion.motion import body_motion
    from geomotion.locomotion.reconstruction import displacement

    motion = tab.motion("drawn gait")
    expected = body_motion(tab.session.model, tab.session.gait(), cycles=3)
    np.testing.assert_array_equal(motion.poses, expected.poses)
    np.testing.assert_allclose(
        motion.cycle_poses[1],
        displacement(tab.session.connection, tab.session.gait()).exact,
        rtol=1e-8,
        atol=1e-12,
    )
    tab.optimum = None
    with pytest.raises(InvalidParameterError, match="no optimum"):
        tab.motion("optimum")
    with pytest.raises(InvalidParameterError, match="animate"):
        tab.motion("both")


VISCOUS_CHAIN = """\
name = "studio-eel"
[locomotor]
medium = "viscous"
[[links]]
length = 0.8
[[links]]
length = 1.0
[[links]]
length = 1.2
"""


def test_a_toml_locomotor_and_a_saved_fit_work_in_the_tab(tmp_path) -> None:
    from geomotion.locomotion.reconstruction import displacement

    chain = tmp_path / "eel.toml"
    chain.write_text(VISCOUS_CHAIN)
    saved = tmp_path / "snake.npz"
    fitted = CliRunner().invoke(main, ["fit", "--grid", "11", "--out", str(saved)])
    assert fitted.exit_code == 0, fitted.output
    for system in (str(chain), str(saved)):
        tab = LocomotionTab(system)
        assert tab.drag(*(tab.session.points * 0.9).T) and tab.message == ""
        expected = displacement(tab.session.connection, tab.session.gait(), waypoints=64)
        np.testing.assert_array_equal(tab.session.readout().exact, expected.exact)
        assert np.isfinite(tab.heat_map()["limit"])
        motion = tab.motion()
        assert motion.to_scale is (system == str(chain))
        assert "geomotion displacement " + system in tab.session.cli_command()


def test_the_studio_opens_the_tab_of_the_system_it_is_given(tmp_path) -> None:
    from geomotion.errors import GeomotionError, UnknownSystemError
    from geomotion.studio.app import studio_tab

    assert studio_tab("minitaur") == "fixed base" and studio_tab("gimbal") == "fixed base"
    assert studio_tab("low-re-swimmer") == "locomotion"
    chain = tmp_path / "eel.toml"
    chain.write_text(VISCOUS_CHAIN)
    assert studio_tab(str(chain)) == "locomotion"
    with pytest.raises(UnknownSystemError, match="the studio shows the locomotors"):
        studio_tab("puck-and-spider")
    arm = tmp_path / "arm3.toml"
    arm.write_text(
        'name = "arm3"\n' + "".join("[[links]]\nlength = 1.0\nmass = 1.0\n" for _ in range(3))
    )
    with pytest.raises(GeomotionError, match="two-coordinate"):
        studio_tab(str(arm))
