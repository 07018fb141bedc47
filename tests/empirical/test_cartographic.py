"""Cartographic reparameterisation: flat metrics, pullback metrics, distortion reduction."""

from __future__ import annotations

import json

import numpy as np
import pytest

from geomotion.empirical import cartographic_map, fit_from_csv, shipped_dataset, spring_network
from geomotion.errors import InvalidParameterError
from geomotion.locomotion import build_connection, shape_grid
from geomotion.systems.locomotors import get_locomotor


def procrustes(p, q):
    """RMS distance between point sets after the best rotation + translation of p onto q."""
    pc, qc = p - p.mean(0), q - q.mean(0)
    u, _, vt = np.linalg.svd(pc.T @ qc)
    rotation = u @ vt
    return float(np.sqrt(np.mean(np.sum((pc @ rotation - qc) ** 2, axis=-1)))), rotation


def test_spring_network_counts():
    edges = spring_network((4, 5))
    assert len(edges) == 3 * 5 + 4 * 4 + 2 * 3 * 4
    assert len(spring_network((4, 5), diagonals=False)) == 3 * 5 + 4 * 4


@pytest.mark.parametrize("diagonal", [(4.0, 4.0), (4.0, 1.0)])
def test_flat_metric_is_left_linear(diagonal):
    axes, mesh = shape_grid([(-2.0, 2.0), (-1.0, 3.0)], (9, 11))
    metric = np.broadcast_to(np.diag(diagonal), mesh.shape[:-1] + (2, 2))
    result = cartographic_map(axes, metric)
    centre = mesh[4, 5]
    expected = (mesh - centre) * np.sqrt(diagonal)
    assert result.success
    assert np.allclose(result.positions, expected, atol=1e-9)
    assert result.distortion_after < 1e-9
    if diagonal[0] == diagonal[1]:
        assert result.distortion_before < 1e-12
        assert np.isclose(result.scale, 2.0)
        assert np.allclose(result.normalized_positions, mesh)
    else:
        assert result.distortion_before > 0.1
    assert np.allclose(result.mapped_metric(), np.eye(2), atol=1e-9)


def test_pullback_metric_recovers_the_map():
    axes, mesh = shape_grid([(-2.0, 2.0)] * 2, 15)
    a2 = mesh[..., 1]
    jac = np.zeros(mesh.shape[:-1] + (2, 2))
    jac[..., 0, 0] = jac[..., 1, 1] = 1.0
    jac[..., 0, 1] = 0.4 * a2
    metric = np.swapaxes(jac, -1, -2) @ jac
    result = cartographic_map(axes, metric)
    phi = np.stack([mesh[..., 0] + 0.2 * a2**2, a2], axis=-1)
    error, rotation = procrustes(result.positions.reshape(-1, 2), phi.reshape(-1, 2))
    assert np.linalg.det(rotation) > 0  # a rigid motion, no reflection
    assert error < 1e-3 * np.ptp(phi[..., 0])
    assert result.distortion_before > 0.1
    assert result.distortion_after < 1e-6
    mapped = np.linalg.eigvalsh(result.mapped_metric()[2:-2, 2:-2])
    assert np.allclose(mapped, 1.0, atol=0.02)


def test_reduces_distortion_of_serpenoid_and_shipped_fit():
    truth = build_connection(get_locomotor("serpenoid-low-re"))
    axes, mesh = shape_grid([(-6.0, 6.0)] * 2, 15)
    result = cartographic_map(axes, truth.values(mesh).metric)
    assert result.success
    assert result.distortion_after < 0.6 * result.distortion_before
    fit = fit_from_csv(shipped_dataset("connection"), shipped_dataset("power"))
    fitted = cartographic_map(fit.axes, fit.metric)
    assert fitted.success
    assert fitted.distortion_after < 0.6 * fitted.distortion_before
    assert abs(fitted.distortion_after - result.distortion_after) < 0.02
    json.dumps(fitted.to_dict())
    # the map of the fit is close to that of the true metric
    error, _ = procrustes(fitted.positions.reshape(-1, 2), result.positions.reshape(-1, 2))
    assert error < 0.02 * np.ptp(result.positions[..., 0])


def test_bad_inputs():
    axes, mesh = shape_grid([(-1.0, 1.0)] * 2, 5)
    eye = np.broadcast_to(np.eye(2), (5, 5, 2, 2))
    with pytest.raises(InvalidParameterError, match="two shape variables"):
        cartographic_map(axes + axes[:1], eye)
    with pytest.raises(InvalidParameterError, match="metric must be"):
        cartographic_map(axes, eye[:4])
    with pytest.raises(InvalidParameterError, match="positive definite"):
        cartographic_map(axes, -eye)
    with pytest.raises(InvalidParameterError, match="grid axis 1"):
        cartographic_map((axes[0][::-1], axes[1]), eye)


def test_map_points_hits_the_relaxed_nodes():
    axes = (np.linspace(-1, 1, 7), np.linspace(-2, 2, 9))
    metric = np.broadcast_to(np.diag([4.0, 1.0]), (7, 9, 2, 2)).copy()
    chart = cartographic_map(axes, metric)
    nodes = np.array([[axes[0][1], axes[1][2]], [axes[0][5], axes[1][7]]])
    expected = chart.normalized_positions[[1, 5], [2, 7]]
    np.testing.assert_allclose(chart.map_points(nodes), expected, atol=1e-12)
