"""Metric surfaces in ℝ³ (fig. 4.12b): flat, sphere and bump oracles, pose, interpolation."""

import json

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from scipy.spatial.distance import pdist

from geomotion.errors import InvalidParameterError
from geomotion.locomotion.embedding import MetricSurface, _standard_pose, metric_surface
from geomotion.plots.locomotion.embedding import metric_surface_figure

RADIUS = 2.0


def _flat(n1=9, n2=13):
    axes = (np.linspace(-1.0, 1.0, n1), np.linspace(0.0, 3.0, n2))
    metric = np.broadcast_to(np.diag([4.0, 1.0]), (n1, n2, 2, 2))
    return axes, metric


def _sphere(count):
    """Round-sphere metric ``diag(R², R² sin²θ)`` on (θ, φ) ∈ [0.5, 2.6] × [−1.2, 1.2]."""
    theta, phi = np.linspace(0.5, 2.6, count), np.linspace(-1.2, 1.2, count)
    t = np.meshgrid(theta, phi, indexing="ij")[0]
    metric = np.zeros(t.shape + (2, 2))
    metric[..., 0, 0] = RADIUS**2
    metric[..., 1, 1] = (RADIUS * np.sin(t)) ** 2
    return (theta, phi), metric


def _fit_sphere(points):
    """Least-squares sphere ``|p − c| = r`` through ``points (N, 3)``: centre, radius, RMS error."""
    a = np.column_stack([2.0 * points, np.ones(len(points))])
    solution = np.linalg.lstsq(a, np.sum(points**2, axis=1), rcond=None)[0]
    centre = solution[:3]
    radius = np.sqrt(solution[3] + centre @ centre)
    error = np.sqrt(np.mean((np.linalg.norm(points - centre, axis=1) - radius) ** 2))
    return centre, radius, error


@pytest.fixture(scope="module")
def sphere_surface():
    return metric_surface(*_sphere(25))


def test_flat_metric_gives_a_plane_with_metric_distances():
    axes, metric = _flat()
    surface = metric_surface(axes, metric)
    assert surface.success
    p = surface.positions.reshape(-1, 3)
    np.testing.assert_allclose(surface.heights, 0.0, atol=1e-9)
    assert surface.distortion < 1e-9
    assert surface.flat_distortion > 0.2  # the grid itself is stretched 2:1
    alpha = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 2)
    metric_distance = pdist(alpha * np.array([2.0, 1.0]))  # √(Δαᵀ diag(4, 1) Δα)
    np.testing.assert_allclose(pdist(p), metric_distance, rtol=1e-9)
    # standard pose: centred, α1 along +x, α2 along +y (normal +z)
    expected = np.column_stack([2.0 * (alpha[:, 0] - 0.0), alpha[:, 1] - 1.5])
    np.testing.assert_allclose(p[:, :2], expected, atol=1e-9)


def test_round_sphere_metric_relaxes_onto_a_sphere_of_its_radius(sphere_surface):
    surface = sphere_surface
    assert surface.success
    points = surface.positions.reshape(-1, 3)
    centre, radius, error = _fit_sphere(points)
    assert radius == pytest.approx(RADIUS, rel=0.03)
    assert error < 0.01 * RADIUS
    assert surface.distortion < 0.05 * surface.flat_distortion
    # a dome, not a bowl: the sphere's centre lies below the surface, on the −z side
    assert centre[2] < -0.5 * RADIUS


def test_round_sphere_node_distances_are_its_chords(sphere_surface):
    """An independent route: 3-D distances between nodes against ``2R sin(γ/2)`` from (θ, φ)."""
    surface = sphere_surface
    theta, phi = (a[::4] for a in surface.axes)
    t, f = (g.ravel() for g in np.meshgrid(theta, phi, indexing="ij"))
    cosine = np.cos(t)[:, None] * np.cos(t) + np.outer(np.sin(t), np.sin(t)) * np.cos(
        f[:, None] - f
    )
    chord = RADIUS * np.sqrt(np.maximum(2.0 - 2.0 * cosine, 0.0))[np.triu_indices(len(t), 1)]
    error = pdist(surface.positions[::4, ::4].reshape(-1, 3)) / chord - 1.0
    assert np.max(np.abs(error)) < 0.05
    assert np.sqrt(np.mean(error**2)) < 0.015


def test_metric_of_a_bump_relaxes_onto_the_bump():
    """``M = I + ∇f ∇fᵀ`` of the graph of ``f``, curved both ways, gives back the graph."""
    x = np.linspace(-1.0, 1.0, 25)
    u, v = np.meshgrid(x, x, indexing="ij")
    f = 0.4 * np.exp(-(u**2 + v**2) / 0.25)
    gradient = np.stack([-8.0 * u * f, -8.0 * v * f], axis=-1)
    metric = np.eye(2) + gradient[..., :, None] * gradient[..., None, :]
    surface = metric_surface((x, x), metric)
    assert surface.success
    truth = np.stack([u, v, f], axis=-1).reshape(-1, 3)
    truth -= truth.mean(axis=0)
    error = np.linalg.norm(surface.positions.reshape(-1, 3) - truth, axis=1)
    assert np.sqrt(np.mean(error**2)) < 0.02  # 1 % of the span; the flat skirt droops a little
    assert np.max(error) < 0.06
    assert surface.heights[12, 12] - np.mean(surface.heights[[0, -1]]) == pytest.approx(
        0.4, rel=0.1
    )


def test_sphere_radius_converges_with_resolution(sphere_surface):
    coarse = metric_surface(*_sphere(13))
    errors = [
        abs(_fit_sphere(s.positions.reshape(-1, 3))[1] - RADIUS) for s in (coarse, sphere_surface)
    ]
    assert errors[1] < 0.6 * errors[0]
    assert sphere_surface.distortion < coarse.distortion


def test_at_interpolates_node_positions_exactly_and_bilinearly_between():
    axes, metric = _sphere(9)
    surface = metric_surface(axes, metric)
    mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    np.testing.assert_array_equal(surface.at(mesh), surface.positions)
    p = surface.positions
    middle = 0.5 * (mesh[2, 3] + mesh[3, 4])
    corners = 0.25 * (p[2, 3] + p[3, 3] + p[2, 4] + p[3, 4])
    np.testing.assert_allclose(surface.at(middle), corners, atol=1e-14)
    edge = np.array([axes[0][-1], axes[1][0]])
    np.testing.assert_allclose(surface.at(edge), p[-1, 0], atol=1e-14)
    with pytest.raises(InvalidParameterError, match="range"):
        surface.at([axes[0][0] - 0.1, 0.0])
    with pytest.raises(InvalidParameterError, match=r"\(\.\.\., 2\)"):
        surface.at([0.0, 0.0, 0.0])


def test_pose_is_independent_of_rigid_motion_and_reflection():
    """Curved (dome) and saddle shapes, moved and mirrored, come back to one pose."""
    axes = (np.linspace(-1, 1, 11), np.linspace(-1, 1, 9))
    u, v = np.meshgrid(*axes, indexing="ij")
    weights = 1.0 + 0.2 * u**2
    rng = np.random.default_rng(3)
    shapes = (-0.4 * (u**2 + v**2), 0.3 * (u**2 - 0.5 * v**2), 0.2 * u * v + 0.05 * u**3)
    for k, z in enumerate(shapes):
        surface = np.stack([1.5 * u, v + 0.1 * u**2, z], axis=-1)
        reference = _standard_pose(surface, axes, weights)
        if k == 0:  # a dome, not a bowl
            assert reference[5, 4, 2] > np.max(reference[[0, -1], :, 2]) + 0.2
        for _ in range(4):
            q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
            moved = surface @ q.T + rng.normal(size=3)
            for copy in (moved, -moved):
                np.testing.assert_allclose(
                    _standard_pose(copy, axes, weights), reference, atol=1e-12
                )


def test_result_serialises():
    surface = metric_surface(*_flat(4, 5))
    assert isinstance(surface, MetricSurface)
    data = json.loads(json.dumps(surface.to_dict()))
    assert np.asarray(data["positions"]).shape == (4, 5, 3)
    assert data["success"] is True
    np.testing.assert_allclose(surface.local_scale, np.sqrt(2.0))
    np.testing.assert_allclose(
        surface.normals(), np.broadcast_to([0, 0, 1.0], (4, 5, 3)), atol=1e-12
    )


@pytest.mark.parametrize(
    ("change", "match"),
    [
        (lambda a, m: ((a[0], a[1]), m[:, :-1]), "shape"),
        (lambda a, m: ((a[0][:2], a[1]), m[:2]), "≥ 3"),
        (lambda a, m: ((a[0][::-1], a[1]), m), "increasing"),
        (lambda a, m: ((a[0],), m), "two shape variables"),
        (lambda a, m: (a, np.where(np.arange(2) == 0, np.nan, m)), "finite"),
        (lambda a, m: (a, m * np.array([[1.0, 1.0], [1.0, -1.0]])), "positive definite"),
        (lambda a, m: (a, m + np.array([[0.0, 0.5], [0.0, 0.0]])), "symmetric"),
    ],
)
def test_bad_input_raises(change, match):
    axes, metric = _flat(5, 6)
    with pytest.raises(InvalidParameterError, match=match):
        metric_surface(*change(axes, np.array(metric)))


@pytest.mark.parametrize(
    "options", [{"bending": 0.0}, {"bending": np.nan}, {"tolerance": 0.0}, {"max_iterations": 0}]
)
def test_bad_options_raise(options):
    with pytest.raises(InvalidParameterError):
        metric_surface(*_flat(5, 6), **options)


def test_figure_has_surface_shape_space_colour_bar_and_legend():
    surface = metric_surface(*_sphere(9))
    t = np.linspace(0.0, 2.0 * np.pi, 41)
    loop = np.column_stack([1.55 + 0.5 * np.cos(t), 0.5 * np.sin(t)])
    fig = metric_surface_figure(surface, [("loop", loop)], "sphere", shape_labels=("θ", "φ"))
    three, flat, bar = fig.axes
    assert three.name == "3d" and flat.name == "rectilinear"
    assert "det M" in bar.get_ylabel()
    assert "loop" in [t.get_text() for t in fig.legends[0].get_texts()]
    assert "metric units" in three.get_zlabel()
    ratio = np.asarray(three.get_box_aspect())
    extent = np.ptp(surface.positions.reshape(-1, 3), axis=0)
    np.testing.assert_allclose(ratio / ratio[0], extent / extent[0], rtol=0.02)  # true proportions
    fig.canvas.draw()
    # a flat surface (constant colour, no relief) draws too
    metric_surface_figure(metric_surface(*_flat(5, 6)), [], "flat").canvas.draw()
    with pytest.raises(InvalidParameterError, match="gait 0"):
        metric_surface_figure(surface, [("off", [[0.0, 0.0], [1.0, 0.0]])], "sphere")
