"""Figures of shape-space fields: curvature maps, connection arrows, metric ellipses, bodies."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from matplotlib.collections import LineCollection, PolyCollection, QuadMesh
from matplotlib.figure import Figure
from matplotlib.quiver import Quiver

from geomotion.errors import InvalidParameterError
from geomotion.locomotion import (
    CircleGait,
    LocomotionModel,
    build_connection,
    shape_field,
    shape_grid,
)
from geomotion.plots.locomotion import (
    CCF_CMAP,
    field_figure,
    locomotor_field_figure,
    locomotor_figure,
    plot_ccf,
    plot_connection_field,
    plot_metric_ellipses,
    plot_shapes,
    shape_field_figure,
)
from geomotion.systems.locomotors import get_locomotor

GRID = 13


@pytest.fixture(scope="module")
def systems():
    out = {}
    for name in ("floating-snake", "low-re-swimmer", "serpenoid-low-re"):
        locomotor = get_locomotor(name)
        out[name] = (locomotor, build_connection(locomotor))
    return out


def _locomotor_figure(locomotor, connection, *, grid, gait_points=None, shapes=5):
    model = LocomotionModel(locomotor, connection)
    field = shape_field(model, "metric", "x", grid=grid, lattice=shapes)
    return locomotor_field_figure(locomotor, field, gait_points=gait_points)


def _axes():
    return Figure(figsize=(4, 4)).add_subplot()


def test_colormap_is_black_white_red():
    np.testing.assert_allclose(CCF_CMAP(0.5)[:3], (1.0, 1.0, 1.0), atol=1e-6)
    np.testing.assert_allclose(CCF_CMAP(0.0)[:3], (0.0, 0.0, 0.0), atol=1e-6)
    red = CCF_CMAP(1.0)
    assert red[0] > 0.8 and red[1] < 0.05 and red[2] < 0.05


def test_ccf_limits_are_symmetric_so_zero_is_white():
    axes, mesh = shape_grid([(-1.0, 1.0), (-2.0, 2.0)], 9)
    values = 0.3 * mesh[..., 0] + 0.1 * mesh[..., 1] + 0.05
    ax = _axes()
    quad = plot_ccf(ax, axes, values, label="D (m/rad²)")
    lo, hi = quad.get_clim()
    assert lo == pytest.approx(-hi) and hi == pytest.approx(np.max(np.abs(values)))
    np.testing.assert_allclose(quad.cmap(quad.norm(0.0))[:3], (1.0, 1.0, 1.0), atol=1e-6)
    assert ax.get_xlim() == (-1.0, 1.0) and ax.get_ylim() == (-2.0, 2.0)
    assert ax.get_aspect() == 1.0
    assert quad.get_label() == "D (m/rad²)"
    bar = ax.get_figure().axes[-1]
    assert bar.get_ylabel() == "D (m/rad²)"


def test_ccf_transposes_ij_grids():
    axes, mesh = shape_grid([(0.0, 1.0), (0.0, 3.0)], [4, 7])
    quad = plot_ccf(_axes(), axes, mesh[..., 0], label="D", colorbar=False)
    drawn = np.asarray(quad.get_array()).reshape(7, 4)  # rows along α2
    np.testing.assert_allclose(drawn[0], axes[0])


def test_zero_contour_drawn_only_where_the_sign_changes():
    axes, mesh = shape_grid([(-1.0, 1.0)] * 2, 21)
    ax = _axes()
    plot_ccf(ax, axes, mesh[..., 0] * mesh[..., 1], label="D", colorbar=False)
    assert any(isinstance(c, LineCollection) for c in ax.collections)
    # touching zero along a line (with round-off of both signs there) is not a level set
    touching = -((mesh[..., 0] - mesh[..., 1]) ** 2)
    touching[np.isclose(mesh[..., 0], mesh[..., 1])] = 1e-17
    ax = _axes()
    plot_ccf(ax, axes, touching, label="D", colorbar=False)
    assert not any(isinstance(c, LineCollection) for c in ax.collections)


def test_gait_overlay_has_a_direction_arrow():
    axes, mesh = shape_grid([(-1.0, 1.0)] * 2, 9)
    points = CircleGait((0.0, 0.0), 0.5).point(np.linspace(0.0, 1.0, 40, endpoint=False))
    ax = _axes()
    plot_ccf(ax, axes, mesh[..., 0], label="D", gait_points=points, colorbar=False)
    assert len(ax.lines) == 1 and len(ax.texts) == 1
    with pytest.raises(InvalidParameterError):
        plot_ccf(_axes(), axes, mesh[..., 0], label="D", gait_points=points[:, :1])


def test_ccf_rejects_values_off_the_grid():
    axes, _ = shape_grid([(-1.0, 1.0)] * 2, 9)
    with pytest.raises(InvalidParameterError):
        plot_ccf(_axes(), axes, np.zeros((9, 8)), label="D")


def test_connection_field_is_subsampled():
    axes, mesh = shape_grid([(-1.0, 1.0)] * 2, 41)
    ax = _axes()
    quiver = plot_connection_field(ax, axes, np.stack([-mesh[..., 1], mesh[..., 0]], axis=-1))
    assert isinstance(quiver, Quiver)
    assert quiver.N <= 15 * 15
    offsets = quiver.get_offsets()
    assert np.all(np.abs(offsets) < 1.0)  # interior points: no arrow on the frame
    xs = np.unique(offsets[:, 0].round(12))
    assert xs.size <= 15
    np.testing.assert_allclose(np.diff(xs), xs[1] - xs[0])  # evenly strided
    np.testing.assert_allclose(xs[0], -xs[-1])  # centred
    with pytest.raises(InvalidParameterError):
        plot_connection_field(ax, axes, mesh[..., :1])


def test_metric_ellipses_are_unit_circles_scaled_to_the_spacing():
    axes, mesh = shape_grid([(0.0, 2.0)] * 2, 3)
    centers = mesh.reshape(-1, 2)
    metric = np.broadcast_to(np.diag([1.0, 4.0]), (len(centers), 2, 2))
    ax = _axes()
    lc = plot_metric_ellipses(ax, centers, metric, fill=0.4)
    outline = lc.get_segments()[4] - centers[4]
    np.testing.assert_allclose(np.ptp(outline, axis=0), [0.8, 0.4], rtol=1e-3)
    with pytest.raises(InvalidParameterError):
        plot_metric_ellipses(ax, centers, metric[:3])


def test_shapes_span_the_requested_size(systems):
    snake, _ = systems["floating-snake"]
    ax = _axes()
    points = np.array([[0.0, 0.0], [1.0, -1.0]])
    added = plot_shapes(ax, snake, points, size=0.5)
    lines = [seg for c in added if isinstance(c, LineCollection) for seg in c.get_segments()]
    straight = np.concatenate(lines[:3])  # first shape: the straight body, the widest
    assert np.max(np.ptp(straight, axis=0)) == pytest.approx(0.5)
    np.testing.assert_allclose(
        0.5 * (straight.min(axis=0) + straight.max(axis=0)), [0.0, 0.0], atol=1e-12
    )
    with pytest.raises(InvalidParameterError):
        plot_shapes(ax, snake, points, size=0.0)


def test_swimmer_links_are_filled():
    swimmer = get_locomotor("high-re-swimmer")
    added = plot_shapes(_axes(), swimmer, np.zeros((1, 2)), size=1.0)
    assert any(isinstance(c, PolyCollection) for c in added)


def _panels(fig):
    panels = [ax for ax in fig.axes if ax.get_xlabel().startswith("α1")]
    bars = [ax for ax in fig.axes if ax not in panels]
    return panels, bars


@pytest.mark.parametrize("name", ["floating-snake", "low-re-swimmer"])
def test_locomotor_figure_layout(systems, name, tmp_path):
    locomotor, connection = systems[name]
    gait = CircleGait((0.0, 0.0), 1.0).point(np.linspace(0.0, 1.0, 64, endpoint=False))
    fig = _locomotor_figure(locomotor, connection, grid=GRID, gait_points=gait)
    panels, bars = _panels(fig)
    assert len(panels) == 4 and len(bars) == 3
    for ax in panels:
        assert ax.get_xlabel() == "α1 (rad)" and ax.get_ylabel() == "α2 (rad)"
    titles = [ax.get_title(loc="left") for ax in panels]
    assert [t[:3] for t in titles] == ["(a)", "(b)", "(c)", "(d)"]
    assert titles[3].endswith(f"{locomotor.metric_name} metric")
    labels = [bar.get_ylabel() for bar in bars]
    assert labels[0].endswith("(m/rad²)") and "D_{x}" in labels[0]
    assert labels[1].endswith("(m/rad²)") and "D_{y}" in labels[1]
    assert labels[2].endswith("(rad/rad²)") and "theta" in labels[2]
    for ax in panels[:3]:
        (quad,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
        lo, hi = quad.get_clim()
        assert lo == pytest.approx(-hi) and hi > 0
    assert name in fig.get_suptitle() and connection.frame in fig.get_suptitle()
    path = tmp_path / f"{name}.png"
    fig.savefig(path, dpi=60)
    assert path.stat().st_size > 10_000


def test_serpenoid_axes_are_curvature_amplitudes(systems):
    locomotor, connection = systems["serpenoid-low-re"]
    fig = _locomotor_figure(locomotor, connection, grid=GRID, shapes=3)
    panels, bars = _panels(fig)
    assert panels[0].get_xlabel() == "α1 (rad/m)" and panels[0].get_ylabel() == "α2 (rad/m)"
    assert bars[0].get_ylabel().endswith("(m/(rad/m)²)")
    assert panels[3].get_title(loc="left") == "(d) power metric"


@pytest.mark.parametrize("kind", ["ccf", "connection", "metric"])
def test_field_figure_kinds(systems, kind, tmp_path):
    locomotor, connection = systems["low-re-swimmer"]
    model = LocomotionModel(locomotor, connection)
    field = shape_field(model, kind, "y", grid=GRID, shape_range=(-1.5, 1.5))
    fig = shape_field_figure(locomotor, field)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "α1 (rad)" and ax.get_ylabel() == "α2 (rad)"
    assert ax.get_xlim() == (-1.5, 1.5)
    has_quiver = any(isinstance(c, Quiver) for c in ax.collections)
    assert has_quiver == (kind == "connection")
    assert len(fig.axes) == (1 if kind == "metric" else 2)
    path = tmp_path / f"{kind}.png"
    fig.savefig(path, dpi=60)
    assert path.stat().st_size > 5_000


def test_former_conveniences_warn_and_draw_what_the_pure_path_draws(systems):
    locomotor, connection = systems["low-re-swimmer"]
    with pytest.warns(DeprecationWarning, match="shape_field"):
        old = locomotor_figure(locomotor, connection, grid=GRID)
    new = _locomotor_figure(locomotor, connection, grid=GRID)
    assert [ax.get_title(loc="left") for ax in old.axes] == [
        ax.get_title(loc="left") for ax in new.axes
    ]
    with pytest.warns(DeprecationWarning, match="shape_field_figure"):
        field_figure(locomotor, connection, "ccf", "x", grid=GRID)


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_field_figure_rejects_bad_arguments(systems):
    locomotor, connection = systems["floating-snake"]
    with pytest.raises(InvalidParameterError, match="kind"):
        field_figure(locomotor, connection, "vorticity", "x", grid=GRID)
    with pytest.raises(InvalidParameterError, match="component"):
        field_figure(locomotor, connection, "ccf", "z", grid=GRID)
    with pytest.raises(InvalidParameterError):
        field_figure(locomotor, connection, "ccf", "x", grid=GRID, shape_range=(1.0, -1.0))


class _ThreeShapes:
    name, frame, kind = "four-link", "com", "viscous"
    shape_labels = ("α1", "α2", "α3")
    shape_range = (-1.0, 1.0)
    dim = 3


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_figures_need_two_shape_variables(systems):
    locomotor, _ = systems["low-re-swimmer"]
    with pytest.raises(InvalidParameterError, match="two shape variables"):
        locomotor_figure(locomotor, _ThreeShapes(), grid=GRID)
    with pytest.raises(InvalidParameterError, match="two shape variables"):
        field_figure(locomotor, _ThreeShapes(), "ccf", "x", grid=GRID)
