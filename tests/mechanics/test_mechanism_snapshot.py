"""Mechanism snapshots: a restored mechanism is the built one, bit for bit, and needs no sympy."""

from __future__ import annotations

import dataclasses
import json
import os
import pickle
import subprocess
import sys
from functools import partial
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from geomotion.mechanics import Mechanism
from geomotion.mechanics import mechanism_snapshot as snapshots
from geomotion.mechanics.mechanism_snapshot import (
    ConstraintBounds,
    RestoredMechanism,
    cached_mechanism,
    model_snapshot_folder,
    snapshot_key,
)
from geomotion.systems.catalogue import CATALOGUE


@pytest.fixture
def cache(tmp_path, monkeypatch):  # type: ignore[no-untyped-def]
    monkeypatch.setenv("GEOMOTION_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def _twins(name: str) -> tuple[Mechanism, Mechanism]:
    """The built mechanism (cold cache) and the one restored from its snapshot."""
    items = tuple(sorted(CATALOGUE[name].defaults.items()))
    build = partial(CATALOGUE[name].builder, dict(items))
    built = cached_mechanism(f"catalogue:{name}", items, build)
    restored = cached_mechanism(f"catalogue:{name}", items, build)
    assert not isinstance(built, RestoredMechanism)
    assert isinstance(restored, RestoredMechanism)
    return built, restored


def _points(mechanism: Mechanism, count: int = 7) -> np.ndarray:
    x0, x1, y0, y1 = mechanism.chart_range or (-1.0, 1.0, -1.0, 1.0)
    rng = np.random.default_rng(3)
    return np.column_stack([rng.uniform(x0, x1, count), rng.uniform(y0, y1, count)])


def _numbers(mechanism: Mechanism, q: np.ndarray) -> dict[str, np.ndarray]:
    """Every NumPy and CasADi evaluation a mechanism offers, at ``q`` of shape (k, 2)."""
    out = {
        "M": mechanism.metric(q),
        "dM": mechanism.metric_derivative(q),
        "B": np.asarray(mechanism.actuator(q)),
    }
    for name in ("elevation_of", "embed"):
        value = getattr(mechanism, name)(q)
        if value is not None:
            out[name] = value
    if mechanism.has_task_space:
        out["x"], out["Jx"] = mechanism.forward_kinematics(q), mechanism.task_jacobian(q)
    for i, (_, value) in enumerate(mechanism.constraint_values(q)):
        out[f"g{i}"] = value
    for i, line in enumerate(mechanism.linkage_points(q)):
        out[f"line{i}"] = line
    qs, qd, qdd = ca.SX.sym("q", 2), ca.SX.sym("qd", 2), ca.SX.sym("qdd", 2)
    symbolic = [
        mechanism.casadi_metric(qs),
        mechanism.casadi_generalized_force(qs, qd, qdd),
        mechanism.casadi_generalized_force(qs, qd, qdd, from_bodies=False),
        ca.SX(mechanism.casadi_actuator(qs)),
    ] + [g for g, _, _ in mechanism.casadi_constraints(qs)]
    if mechanism.has_task_space:
        symbolic.append(mechanism.casadi_task(qs))
    function = ca.Function("all", [qs, qd, qdd], symbolic)
    for k, point in enumerate(q):
        values = function(point, [0.3, -0.7], [1.1, 0.4])
        values = values if isinstance(values, (list, tuple)) else [values]
        for j, value in enumerate(values):
            out[f"casadi{j}@{k}"] = np.asarray(value)
    return out


@pytest.mark.parametrize("name", sorted(CATALOGUE))
def test_a_restored_mechanism_evaluates_to_the_same_bits(cache, name) -> None:  # type: ignore[no-untyped-def]
    built, restored = _twins(name)
    q = _points(built)
    a, b = _numbers(built, q), _numbers(restored, q)
    assert a.keys() == b.keys()
    for key in a:
        np.testing.assert_array_equal(a[key], b[key], err_msg=f"{name}: {key}")
    assert restored.summary() == built.summary()
    assert restored.dim == built.dim and restored.task_dim == built.task_dim
    assert restored.direct_joint_torques == built.direct_joint_torques
    assert [(c.name, c.lower, c.upper) for c in restored.path_constraints] == [
        (c.name, c.lower, c.upper) for c in built.path_constraints
    ]
    assert all(isinstance(c, ConstraintBounds) for c in restored.path_constraints)
    if built.inverse_kinematics is not None and built.has_task_space:
        target = built.forward_kinematics(q[0])
        try:
            expected = built.inverse_kinematics(target)
        except Exception as error:  # noqa: BLE001 (a point the chart does not reach)
            with pytest.raises(type(error)):
                restored.inverse_kinematics(target)
        else:
            np.testing.assert_array_equal(restored.inverse_kinematics(target), expected)


def test_a_restored_mechanism_builds_its_expressions_on_first_access(cache) -> None:  # type: ignore[no-untyped-def]
    built, restored = _twins("minitaur")
    assert "_symbolic" not in restored.__dict__
    assert restored.mass_matrix == built.mass_matrix
    assert restored.constraints[0].expression == built.constraints[0].expression
    assert [str(s) for s in restored.coordinates] == ["theta1", "theta2"]
    renamed = dataclasses.replace(restored, name="kite")
    q = _points(built)
    assert renamed.name == "kite"
    np.testing.assert_array_equal(renamed.metric(q), built.metric(q))


def test_missing_evaluators_are_generated_from_the_expressions(cache) -> None:  # type: ignore[no-untyped-def]
    built, _ = _twins("prismatic-leg")
    for file in (cache / "evaluators").glob("*.json"):
        file.unlink()
    items = tuple(sorted(CATALOGUE["prismatic-leg"].defaults.items()))
    build = partial(CATALOGUE["prismatic-leg"].builder, dict(items))
    restored = cached_mechanism("catalogue:prismatic-leg", items, build)
    assert isinstance(restored, RestoredMechanism) and "_symbolic" in restored.__dict__
    q = _points(built)
    np.testing.assert_array_equal(restored.metric_derivative(q), built.metric_derivative(q))


def test_a_bad_snapshot_is_ignored_and_written_again(cache) -> None:  # type: ignore[no-untyped-def]
    _twins("point-mass")
    (file,) = model_snapshot_folder().glob("*.pickle")
    file.write_bytes(b"not a pickle")
    items = tuple(sorted(CATALOGUE["point-mass"].defaults.items()))
    build = partial(CATALOGUE["point-mass"].builder, dict(items))
    again = cached_mechanism("catalogue:point-mass", items, build)
    assert not isinstance(again, RestoredMechanism)
    assert isinstance(pickle.loads(file.read_bytes()), dict)
    assert isinstance(cached_mechanism("catalogue:point-mass", items, build), RestoredMechanism)


def test_the_key_follows_label_parameters_and_code(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    key = snapshot_key("catalogue:minitaur", {"L1": 0.1, "L2": 0.2})
    assert key == snapshot_key("catalogue:minitaur", (("L2", 0.2), ("L1", 0.1)))
    assert key != snapshot_key("catalogue:minitaur", {"L1": 0.1, "L2": 0.2000000001})
    assert key != snapshot_key("catalogue:sphere", {"L1": 0.1, "L2": 0.2})
    monkeypatch.setattr(snapshots, "_code_fingerprint", lambda: "edited model code")
    assert key != snapshot_key("catalogue:minitaur", {"L1": 0.1, "L2": 0.2})


def test_an_unpicklable_part_or_the_cache_off_stores_nothing(cache, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    items = tuple(sorted(CATALOGUE["point-mass"].defaults.items()))

    def build() -> Mechanism:
        mechanism = CATALOGUE["point-mass"].builder(dict(items))
        mechanism.inverse_kinematics = lambda point: np.asarray(point, dtype=float)
        return mechanism

    for _ in range(2):
        assert not isinstance(cached_mechanism("closure", items, build), RestoredMechanism)
    assert not model_snapshot_folder().exists() or not list(model_snapshot_folder().iterdir())
    monkeypatch.setenv("GEOMOTION_EVALUATOR_CACHE", "0")
    plain = partial(CATALOGUE["point-mass"].builder, dict(items))
    for _ in range(2):
        assert not isinstance(cached_mechanism("off", items, plain), RestoredMechanism)
    assert not (cache / "models").exists() or not list((cache / "models").iterdir())


_PLAN = """
import sys
from geomotion.cli import main
sys.argv = ["geomotion", "plan", "minitaur", "--start", "0.1,-0.2", "--goal", "-0.1,-0.22",
            "--json"]
try:
    main()
finally:
    print("sympy" in sys.modules, file=sys.stderr)
"""


def test_a_warm_process_plans_without_sympy_and_reports_the_same_plan(tmp_path) -> None:  # type: ignore[no-untyped-def]
    env = {**os.environ, "GEOMOTION_CACHE": str(tmp_path / "cache"), "GEOMOTION_JIT": "0"}
    runs = [
        subprocess.run(
            [sys.executable, "-c", _PLAN], capture_output=True, text=True, env=env, timeout=300
        )
        for _ in range(2)
    ]
    for run in runs:
        assert run.returncode == 0, run.stderr
    assert [run.stderr.strip().splitlines()[-1] for run in runs] == ["True", "False"]
    cold, warm = (json.loads(run.stdout) for run in runs)
    for timing in ("solve_time_s", "build_time_s"):
        cold.pop(timing, None)
        warm.pop(timing, None)
    assert cold == warm
    assert list(Path(tmp_path / "cache" / "models").glob("*.pickle"))


_ARM = """
name = "my-arm"
tip_mass = 0.5
[[links]]
length = 0.4
mass = 1.2
com = 0.2
inertia = 0.016
[[links]]
length = 0.3
mass = 0.8
[bounds]
lower = [-3.0, -2.5]
upper = [3.0, 2.5]
"""


def test_a_toml_chain_is_restored_and_an_edited_one_is_built(cache, tmp_path) -> None:  # type: ignore[no-untyped-def]
    from geomotion.systems import load_system_file

    path = tmp_path / "my_arm.toml"
    path.write_text(_ARM, encoding="utf-8")
    built, restored = load_system_file(path), load_system_file(path)
    assert not isinstance(built, RestoredMechanism) and isinstance(restored, RestoredMechanism)
    q = _points(built)
    a, b = _numbers(built, q), _numbers(restored, q)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    longer = load_system_file(path, {"links.2.length": 0.35})
    assert not isinstance(longer, RestoredMechanism)
    assert not np.array_equal(longer.metric(q), built.metric(q))
    path.write_text(_ARM.replace("[3.0, 2.5]", "[3.0, 2.4]"), encoding="utf-8")
    edited = load_system_file(path)
    assert not isinstance(edited, RestoredMechanism)
    assert [c.upper for c in edited.path_constraints] == [3.0, 2.4]


def test_a_failed_write_leaves_no_temporary_file(cache, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    items = tuple(sorted(CATALOGUE["point-mass"].defaults.items()))
    build = partial(CATALOGUE["point-mass"].builder, dict(items))

    def full_disk(*args: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(snapshots.os, "replace", full_disk)
    assert not isinstance(cached_mechanism("full", items, build), RestoredMechanism)
    assert list(model_snapshot_folder().iterdir()) == []
