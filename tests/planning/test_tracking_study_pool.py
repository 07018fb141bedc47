"""The tracking study's plans, tracked side by side in worker processes, are the serial runs."""

from __future__ import annotations

import numpy as np
import pytest

from geomotion.studies import tracking as study


def _jobs() -> list[dict]:
    settings = [(0.9, 0.025, 0.0), (27.0, 0.41, 0.002)]
    return [
        {"name": name, "cost": cost, "knots": 30, "commands": 24, "settings": settings}
        for name, cost in study._PLANS.items()
    ]


def _fields(run) -> list:
    return [run.label, run.t, run.q, run.qdot, run.u, run.torque_squared, run.q_planned,
            run.joint_error_max, run.task_error_max, run.constraint_violation]  # fmt: skip


def test_pooled_runs_are_the_serial_runs(monkeypatch):
    pooled = study._track_plans(_jobs())
    monkeypatch.setattr(study.os, "sched_getaffinity", lambda pid: {0}, raising=False)
    serial = study._track_plans(_jobs())
    assert list(pooled) == list(serial) == list(study._PLANS)
    for name in study._PLANS:
        assert len(pooled[name]) == len(serial[name]) == 2
        for a, b in zip(pooled[name], serial[name], strict=True):
            for x, y in zip(_fields(a), _fields(b), strict=True):
                assert np.array_equal(x, y) if isinstance(x, np.ndarray) else x == y
    assert pooled["geodesic"][0].label == "geodesic"
    assert pooled["biased geodesic"][1].parameters["viscous_friction"] == [0.002, 0.002]


def test_a_failed_run_is_one_clear_error():
    from geomotion.errors import GeomotionError

    bad = [{**job, "commands": 1} for job in _jobs()]
    with pytest.raises(GeomotionError, match="commands"):
        study._track_plans(bad)
