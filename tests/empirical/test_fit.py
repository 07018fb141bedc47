"""Empirical connection and power-metric fits against a known model (serpenoid-low-re)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from geomotion.empirical import (
    CONNECTION_COLUMNS,
    POWER_COLUMNS,
    ConnectionSamples,
    EmpiricalFit,
    PowerSamples,
    fit_connection,
    fit_from_csv,
    fit_power_metric,
    fit_samples,
    read_connection_csv,
    read_power_csv,
    shipped_dataset,
    synthetic_samples,
    write_connection_csv,
    write_power_csv,
)
from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.locomotion import (
    TabulatedConnection,
    build_connection,
    constraint_curvature,
    shape_grid,
)
from geomotion.systems.locomotors import get_locomotor


def rel(a, b):
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


@pytest.fixture(scope="module")
def truth():
    return build_connection(get_locomotor("serpenoid-low-re"))


@pytest.fixture(scope="module")
def grid(truth):
    axes, mesh = shape_grid([(-6.0, 6.0)] * 2, 15)
    return axes, mesh, truth.values(mesh)


@pytest.fixture(scope="module")
def noisy(truth, grid):
    _, mesh, _ = grid
    return synthetic_samples(truth, shapes=mesh, per_shape=4, noise=0.02, jitter=0.2, seed=1)


def test_fit_recovers_known_model(grid, noisy):
    axes, _, values = grid
    fit = fit_samples(*noisy, axes=axes)
    assert rel(fit.connection, values.connection) < 0.02
    assert rel(fit.metric, values.metric) < 0.025
    for c in range(3):  # every row of A, not just the dominant θ row
        assert rel(fit.connection[..., c, :], values.connection[..., c, :]) < 0.05
    assert fit.metric_clipped_nodes == 0
    assert fit.connection_samples == fit.power_samples == 15 * 15 * 4
    assert fit.metric_source == "power" and fit.degree == 1
    assert np.allclose(fit.bandwidth, 12 / 14)
    # residuals are of the order of the injected noise
    xi = noisy[0].body_velocity
    assert np.all(np.array(fit.connection_residual_rms) < 0.05 * np.sqrt(np.mean(xi**2, axis=0)))
    assert fit.power_residual_rms is not None
    assert fit.power_residual_rms < 0.03 * np.sqrt(np.mean(noisy[1].power ** 2))


def test_noise_free_recovery_is_near_exact(truth, grid):
    axes, mesh, values = grid
    samples, power = synthetic_samples(truth, shapes=mesh, per_shape=4, noise=0.0, jitter=0.2)
    h = 0.5 * 12 / 14
    assert rel(fit_connection(samples, axes, h, degree=2), values.connection) < 1e-3
    assert rel(fit_power_metric(power, axes, h, degree=2)[0], values.metric) < 1e-3
    # local-linear default: only the O(h²) smoothing bias remains
    assert rel(fit_connection(samples, axes), values.connection) < 0.015
    assert rel(fit_power_metric(power, axes)[0], values.metric) < 0.015


def test_on_node_degree_zero_is_eq_7_6_pseudo_inverse(truth, grid):
    """Samples on the nodes, a narrow kernel and degree 0: exactly eq. 7.6 (columns a, c, b)."""
    axes, mesh, values = grid
    samples, power = synthetic_samples(truth, shapes=mesh, per_shape=5, noise=0.0, seed=3)
    a = fit_connection(samples, axes, 1e-3, degree=0)
    m, clipped = fit_power_metric(power, axes, 1e-3, degree=0)
    assert clipped == 0
    assert np.allclose(a, values.connection, rtol=1e-8, atol=1e-12)
    assert np.allclose(m, values.metric, rtol=1e-8, atol=1e-14)
    # the printed eq. 7.6 at one node, with the unknowns in column order (a, c, b)
    node = mesh[3, 9]
    at = np.all(power.shape == node, axis=1)
    d = power.change[at]
    design = np.stack([d[:, 0] ** 2, d[:, 0] * d[:, 1], d[:, 1] ** 2], axis=-1)
    a_, c_, b_ = np.linalg.pinv(design) @ power.energy_squared[at]
    assert np.allclose(m[3, 9], [[a_, c_ / 2], [c_ / 2, b_]], rtol=1e-8)


def test_error_drops_as_samples_grow(truth):
    axes, mesh = shape_grid([(-6.0, 6.0)] * 2, 11)
    values = truth.values(mesh)
    errors = []
    for per in (3, 6, 12):
        samples, power = synthetic_samples(
            truth, shapes=mesh, per_shape=per, noise=0.05, jitter=0.3, seed=2
        )
        errors.append(
            (
                rel(fit_connection(samples, axes, degree=2), values.connection),
                rel(fit_power_metric(power, axes, degree=2)[0], values.metric),
            )
        )
    errors_ = np.array(errors)
    assert np.all(errors_[1:] < 0.9 * errors_[:-1]), errors_


def test_curvature_of_fit_matches_truth_in_interior(truth, grid, noisy):
    axes, _, _ = grid
    _, inner = shape_grid([(-4.5, 4.5)] * 2, 21)
    expected = constraint_curvature(truth.values(inner))[..., 0]
    field = fit_samples(*noisy, axes=axes).connection_field()
    got = constraint_curvature(field.values(inner))[..., 0]
    error = np.linalg.norm(got - expected, axis=(0, 1)) / np.linalg.norm(expected, axis=(0, 1))
    assert error[0] < 0.08 and error[1] < 0.08 and error[2] < 0.25, error
    # sign and location of the extremes agree
    assert np.corrcoef(got.reshape(-1, 3).T, expected.reshape(-1, 3).T).diagonal(3).min() > 0.95


def test_connection_field_and_save_load(tmp_path, grid, noisy):
    axes, mesh, _ = grid
    fit = fit_samples(*noisy, axes=axes)
    field = fit.connection_field()
    assert isinstance(field, TabulatedConnection)
    assert (field.kind, field.frame, field.name) == ("viscous", "empirical", "empirical")
    assert field.shape_labels == ("α1", "α2")
    assert field.shape_range == (-6.0, 6.0)
    assert field.provenance["empirical"]["synthetic"] is True
    assert fit.connection_field("snake").name == "snake"
    json.dumps(fit.to_dict())
    for name in ("fit.json", "fit.npz"):
        path = fit.save(tmp_path / name)
        back = EmpiricalFit.load(path)
        assert np.array_equal(back.connection, fit.connection)
        assert np.array_equal(back.metric, fit.metric)
        assert all(np.array_equal(a, b) for a, b in zip(back.axes, fit.axes, strict=True))
        assert back.scalars() == fit.scalars()
        v0 = field.values(mesh[2:5, 3:6]).connection_derivative
        v1 = back.connection_field().values(mesh[2:5, 3:6]).connection_derivative
        assert np.allclose(v0, v1)


def test_load_rejects_bad_files(tmp_path, grid, noisy):
    with pytest.raises(SpecificationError, match="does not exist"):
        EmpiricalFit.load(tmp_path / "missing.json")
    (tmp_path / "other.json").write_text(json.dumps({"format": "something-else"}))
    with pytest.raises(SpecificationError, match="not a geomotion empirical fit"):
        EmpiricalFit.load(tmp_path / "other.json")
    (tmp_path / "garbled.json").write_text("{not json")
    with pytest.raises(SpecificationError, match="not readable"):
        EmpiricalFit.load(tmp_path / "garbled.json")
    data = fit_samples(*noisy, axes=grid[0]).to_dict()
    data["connection"] = data["connection"][:3]
    (tmp_path / "short.json").write_text(json.dumps(data))
    with pytest.raises(SpecificationError, match="malformed"):
        EmpiricalFit.load(tmp_path / "short.json")


def test_fit_without_power_uses_identity_metric(noisy):
    fit = fit_samples(noisy[0], grid=8)
    assert fit.metric_source == "identity" and fit.power_samples == 0
    assert fit.power_residual_rms is None
    assert np.allclose(fit.metric, np.eye(2))
    # default grid: the bounding box of the sample shapes
    assert fit.axes[0][0] == noisy[0].shape[:, 0].min()
    assert fit.axes[1][-1] == noisy[0].shape[:, 1].max()


def test_metric_is_made_positive_definite(grid):
    axes, mesh, _ = grid
    rng = np.random.default_rng(0)
    shapes = np.repeat(mesh.reshape(-1, 2), 4, axis=0)
    change = 0.05 * rng.normal(size=shapes.shape)
    flat = np.diag([1.0, 1e-9])  # nearly singular: the floor must lift the small eigenvalue
    energy = np.einsum("si,ij,sj->s", change, flat, change)
    power = PowerSamples(shapes, change, np.full(len(shapes), 0.1), np.sqrt(energy) / 0.1)
    metric, clipped = fit_power_metric(power, axes)
    assert clipped == 15 * 15
    eig = np.linalg.eigvalsh(metric)
    assert np.all(eig[..., 0] >= 1e-3 * np.median(eig[..., 1]) * (1 - 1e-9))
    assert np.allclose(metric[..., 0, 0], 1.0, rtol=1e-6)


def test_too_few_samples(truth, grid):
    axes, mesh, _ = grid
    samples, power = synthetic_samples(truth, shapes=mesh[:2, :2], per_shape=1)
    with pytest.raises(InvalidParameterError, match="needs at least 6 samples"):
        fit_connection(samples, axes)
    with pytest.raises(InvalidParameterError, match="needs at least 9 samples"):
        fit_power_metric(power, axes)
    with pytest.raises(InvalidParameterError, match="needs at least 2 samples"):
        fit_connection(
            ConnectionSamples(samples.shape[:1], samples.velocity[:1], samples.body_velocity[:1]),
            axes,
            degree=0,
        )
    # enough samples in total, but all in one corner: the far nodes cannot be fitted
    samples, power = synthetic_samples(truth, shapes=mesh[:3, :3], per_shape=6)
    with pytest.raises(InvalidParameterError, match="too few samples near the node"):
        fit_connection(samples, axes)
    with pytest.raises(InvalidParameterError, match="too few samples near the node"):
        fit_power_metric(power, axes)


def test_bad_arguments(noisy, grid):
    axes = grid[0]
    with pytest.raises(InvalidParameterError, match="bandwidth"):
        fit_connection(noisy[0], axes, -1.0)
    with pytest.raises(InvalidParameterError, match="degree"):
        fit_connection(noisy[0], axes, degree=3)
    with pytest.raises(InvalidParameterError, match="one grid axis per shape"):
        fit_connection(noisy[0], axes[:1])
    with pytest.raises(InvalidParameterError, match="grid must be"):
        fit_samples(noisy[0], grid=3)
    with pytest.raises(InvalidParameterError, match="shape_range"):
        fit_samples(noisy[0], shape_range=(1.0, 2.0, 3.0))
    with pytest.raises(InvalidParameterError, match="lo < hi"):
        fit_samples(noisy[0], shape_range=(2.0, 1.0))
    with pytest.raises(InvalidParameterError, match="per_shape"):
        synthetic_samples(object(), shapes=[[0.0, 0.0]], per_shape=0)
    with pytest.raises(InvalidParameterError, match="noise"):
        synthetic_samples(object(), shapes=[[0.0, 0.0]], noise=-0.1)


def test_synthetic_samples_are_seeded_and_labelled(truth):
    a = synthetic_samples(truth, shapes=[[1.0, 2.0], [0.0, -1.0]], per_shape=3, seed=5)
    b = synthetic_samples(truth, shapes=[[1.0, 2.0], [0.0, -1.0]], per_shape=3, seed=5)
    assert np.array_equal(a[0].body_velocity, b[0].body_velocity)
    assert np.array_equal(a[1].power, b[1].power)
    assert len(a[0]) == len(a[1]) == 6
    assert np.allclose(np.linalg.norm(a[1].change, axis=1), 0.05)
    assert np.allclose(a[1].change, a[0].velocity * a[1].dt[:, None])
    assert a[0].comments[0].startswith("SYNTHETIC data generated by geomotion from serpenoid")


# --------------------------------------------------------------------------------------------
# CSV


def test_csv_round_trip(tmp_path, noisy):
    samples, power = noisy
    path = write_connection_csv(samples, tmp_path / "c.csv", comments=["hello", "two"])
    back = read_connection_csv(path)
    assert back.comments == ("hello", "two")
    assert np.allclose(back.shape, samples.shape, rtol=1e-8, atol=0)
    assert np.allclose(back.velocity, samples.velocity, rtol=1e-8, atol=0)
    assert np.allclose(back.body_velocity, samples.body_velocity, rtol=1e-8, atol=1e-300)
    path = write_power_csv(power, tmp_path / "p.csv")
    back_p = read_power_csv(path)
    assert back_p.comments == power.comments
    for name in ("shape", "change", "dt", "power"):
        assert np.allclose(getattr(back_p, name), getattr(power, name), rtol=1e-8, atol=0)
    lines = path.read_text().splitlines()
    assert lines[len(power.comments)] == ",".join(POWER_COLUMNS)


def test_csv_columns_any_order_extra_ignored_comments_anywhere(tmp_path):
    text = (
        "# a comment\n"
        "xi_theta,note,alpha2,alpha1,dalpha2,dalpha1,xi_y,xi_x\n"
        "0.3,9,2,1,0.2,0.1,0.02,0.01\n"
        "\n"
        "# another\n"
        "0.6, 9, 4, 3, 0.4, 0.3, 0.04, 0.03\n"
    )
    (tmp_path / "c.csv").write_text(text)
    samples = read_connection_csv(tmp_path / "c.csv")
    assert np.array_equal(samples.shape, [[1, 2], [3, 4]])
    assert np.array_equal(samples.velocity, [[0.1, 0.2], [0.3, 0.4]])
    assert np.array_equal(samples.body_velocity, [[0.01, 0.02, 0.3], [0.03, 0.04, 0.6]])
    assert samples.comments == ("a comment", "another")
    assert list(CONNECTION_COLUMNS) == [c.strip() for c in CONNECTION_COLUMNS]


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("alpha1,alpha2,dalpha1,dalpha2,xi_x\n1,2,3,4,5\n", "missing column.*xi_y, xi_theta"),
        ("alpha1,dalpha1,dalpha2,xi_x,xi_y,xi_theta\n1,2,3,4,5,6\n", "missing column.*alpha2"),
        ("1,2,3,4,5,6,7\n", "needs a header row"),
        ("", "no header row"),
        (",".join(CONNECTION_COLUMNS) + "\n", "no samples"),
        (",".join(CONNECTION_COLUMNS) + "\n1,2,3,4,5,6,x\n", "line 2: not a number"),
        (",".join(CONNECTION_COLUMNS) + "\n1,2,3,4,5,6,nan\n", "line 2: not finite"),
        (",".join(CONNECTION_COLUMNS) + "\n1,2,3,4,5,6\n", "line 2: 6 values for 7"),
        ("alpha1,alpha1,alpha2\n1,2,3\n", "duplicate columns"),
    ],
)
def test_bad_connection_csv(tmp_path, text, match):
    (tmp_path / "bad.csv").write_text(text)
    with pytest.raises(InvalidParameterError, match=match):
        read_connection_csv(tmp_path / "bad.csv")


@pytest.mark.parametrize(
    ("row", "match"),
    [("1,2,0.1,0.1,0,1", "dt must be > 0"), ("1,2,0.1,0.1,0.1,-1", "power must be ≥ 0")],
)
def test_bad_power_csv(tmp_path, row, match):
    (tmp_path / "bad.csv").write_text(",".join(POWER_COLUMNS) + "\n" + row + "\n")
    with pytest.raises(InvalidParameterError, match=match):
        read_power_csv(tmp_path / "bad.csv")
    (tmp_path / "short.csv").write_text("alpha1,alpha2,dalpha1,dalpha2,power\n1,2,3,4,5\n")
    with pytest.raises(InvalidParameterError, match="missing column.*dt"):
        read_power_csv(tmp_path / "short.csv")


def test_missing_csv_file(tmp_path):
    with pytest.raises(InvalidParameterError, match="does not exist"):
        read_connection_csv(tmp_path / "nope.csv")
    with pytest.raises(InvalidParameterError, match="does not exist"):
        fit_from_csv(tmp_path / "nope.csv")


def test_three_shape_variables_round_trip(tmp_path):
    rng = np.random.default_rng(1)
    samples = ConnectionSamples(
        rng.normal(size=(5, 3)), rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    )
    back = read_connection_csv(write_connection_csv(samples, tmp_path / "c3.csv"))
    assert back.dim == 3 and np.allclose(back.velocity, samples.velocity)


# --------------------------------------------------------------------------------------------
# shipped data


def test_shipped_datasets_are_labelled_and_fit(truth):
    connection_csv, power_csv = shipped_dataset("connection"), shipped_dataset("power")
    for path in (connection_csv, power_csv):
        first = path.read_text(encoding="utf-8").splitlines()[0]
        assert first.startswith("# SYNTHETIC data generated by geomotion from serpenoid-low-re")
    assert connection_csv.stat().st_size + power_csv.stat().st_size < 300_000
    fit = fit_from_csv(connection_csv, power_csv)
    assert fit.synthetic
    assert fit.comments[0].startswith("SYNTHETIC")
    assert fit.axes[0][0] == -6.0 and fit.axes[1][-1] == 6.0 and len(fit.axes[0]) == 15
    mesh = np.stack(np.meshgrid(*fit.axes, indexing="ij"), axis=-1)
    values = truth.values(mesh)
    assert rel(fit.connection, values.connection) < 0.02
    assert rel(fit.metric, values.metric) < 0.025
    assert fit.connection_field().provenance["empirical"]["synthetic"]
    with pytest.raises(InvalidParameterError, match="'connection' or 'power'"):
        shipped_dataset("other")
