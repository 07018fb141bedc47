"""The report's background figure renderer: the same files as rendering in place, and robust."""

from __future__ import annotations

import os
import signal

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from geomotion.report_figures import FigureRenderer, render_figure  # noqa: E402


def _figure(seed: int):  # type: ignore[no-untyped-def]
    fig, ax = plt.subplots(figsize=(4, 3), layout="constrained")
    rng = np.random.default_rng(seed)
    mesh = ax.pcolormesh(rng.normal(size=(20, 30)))
    fig.colorbar(mesh, ax=ax, label="value [1]")
    ax.plot(rng.normal(size=50).cumsum(), color="k", label="walk")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend()
    return fig


def test_background_rendering_writes_the_same_bytes_as_rendering_in_place(tmp_path):
    here, there = tmp_path / "here", tmp_path / "there"
    here.mkdir()
    there.mkdir()
    expected = {f"f{k}": render_figure(_figure(k), here, f"f{k}", ("svg",)) for k in range(3)}
    plt.close("all")
    with FigureRenderer(there, ("svg",)) as renderer:
        for k in range(3):
            renderer.submit(f"f{k}", _figure(k))
        got = renderer.results()
    assert got == expected
    for k in range(3):
        assert (there / f"f{k}.png").read_bytes() == expected[f"f{k}"]
        assert (there / f"f{k}.svg").stat().st_size > 1000
    assert plt.get_fignums() == []  # every submitted figure is closed in this process


def test_a_figure_that_cannot_be_pickled_is_rendered_in_place(tmp_path):
    fig = _figure(1)
    fig.unpicklable = lambda: None  # a lambda attribute: pickling fails
    with FigureRenderer(tmp_path) as renderer:
        renderer.submit("odd", fig)
        got = renderer.results()
    assert got["odd"] == (tmp_path / "odd.png").read_bytes()
    assert got["odd"].startswith(b"\x89PNG")


def test_a_dead_worker_costs_only_time(tmp_path):
    with FigureRenderer(tmp_path) as renderer:
        renderer.submit("first", _figure(2))
        renderer.results()
        pool = renderer._pool
        assert pool is not None
        for pid in list(pool._processes):  # the worker dies (e.g. killed for memory)
            os.kill(pid, signal.SIGKILL)
        renderer.submit("second", _figure(3))
        got = renderer.results()
    assert set(got) == {"first", "second"}
    assert (tmp_path / "second.png").read_bytes() == got["second"]


@pytest.mark.parametrize("background", [True, False])
def test_both_modes_close_their_worker(tmp_path, background):
    renderer = FigureRenderer(tmp_path, background=background)
    renderer.submit("one", _figure(4))
    assert set(renderer.results()) == {"one"}
    renderer.close()
    assert renderer._pool is None


def test_the_main_process_renders_the_tail_the_worker_has_not_started(tmp_path):
    here, there = tmp_path / "here", tmp_path / "there"
    here.mkdir()
    there.mkdir()
    expected = {f"f{k}": render_figure(_figure(k), here, f"f{k}") for k in range(8)}
    plt.close("all")
    with FigureRenderer(there) as renderer:
        renderer.submit("f0", _figure(0))
        renderer._pending["f0"][0].result()  # the worker is up and has rendered the first
        for k in range(1, 8):
            renderer.submit(f"f{k}", _figure(k))
        futures = {name: future for name, (future, _) in renderer._pending.items()}
        got = renderer.results()
        claims = renderer._claims
    assert got == expected
    mine = set(renderer.rendered_here)
    assert mine and mine != set(expected)  # both processes rendered some
    assert "f7" in mine and "f0" not in mine  # the worker from the front, this one from the back
    for name, future in futures.items():  # each figure rendered by exactly one of them
        assert (future.result() is None) == (name in mine)
    assert claims is not None and not os.path.exists(claims)
