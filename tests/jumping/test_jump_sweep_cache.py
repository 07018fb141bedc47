"""The chapter-6 studies' shared jump sweeps give exactly the rows and sections of plain sweeps.

``geomotion.studies.jumping._cache`` keeps every simulated jump, reuses a front-leg jump that
started unsupported as its own hypothetical twin, runs the missing jumps on a process pool, and
the flatness study skips the starts that cannot vault. Each is compared here with the reference:
``jump_sweep_point`` for every configuration, serially, with nothing kept.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import geomotion.jumping as gj
from geomotion.studies import jumping as studies
from geomotion.studies.jumping import _cache, _common, flatness
from geomotion.studies.section import Section

CONFIGS: list[dict[str, Any]] = [
    {"stiffness_ratio": 5.0, "front_leg_angle_deg": 30.0},  # vault
    {"stiffness_ratio": 5.0, "front_leg_angle_deg": 130.0},  # unsupported start
    {"stiffness_ratio": 0.1, "front_leg_angle_deg": 20.0},  # soft: falls
    {"stiffness_ratio": 1000.0, "front_leg_angle_deg": 95.0, "hypothetical": False},
    {"stiffness_ratio": 1000.0, "front_leg_angle_deg": 60.0, "hypothetical": False},
    {"stiffness_ratio": 1000.0, "front_leg_angle_deg": 60.0},  # the row above, with its twin
    {"stiffness_ratio": 3.0, "front_leg_angle_deg": 45.0, "front_leg_length": 0.3},
    {"stiffness_ratio": 3.0, "front_leg_angle_deg": 45.0, "front_leg": False},
    {"stiffness_ratio": 5.0, "front_leg_angle_deg": 30.0},  # a repeat
]


def _reference(configs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [gj.jump_sweep_point(dict(c), 0) for c in configs]


@pytest.fixture
def cold(monkeypatch) -> Iterator[None]:
    """No jump kept before or after the test."""
    _cache.clear_jump_cache()
    yield
    _cache.clear_jump_cache()


def test_rows_are_the_sweep_points_rows(cold):
    want = _reference(CONFIGS)
    assert _cache.shared_sweep(CONFIGS) == want  # computed
    kept = _cache.jump_cache_size()
    assert kept < 2 * len(CONFIGS)  # a repeat, a row kept once for both, unsupported twins
    assert _cache.shared_sweep(CONFIGS) == want  # read back
    assert _cache.jump_cache_size() == kept
    assert [list(r) for r in _cache.shared_sweep(CONFIGS)] == [list(r) for r in want]  # order


def test_a_twin_is_added_to_a_row_kept_without_one(cold):
    config = {"stiffness_ratio": 2.0, "front_leg_angle_deg": 50.0}
    assert _cache.shared_sweep([{**config, "hypothetical": False}]) == _reference(
        [{**config, "hypothetical": False}]
    )
    assert _cache.shared_sweep([config]) == _reference([config])


def test_rows_from_the_pool_are_the_serial_ones(cold, monkeypatch):
    monkeypatch.setattr(_cache, "_workers", lambda: 2)
    monkeypatch.setattr(_cache, "MIN_POOL_POINTS", 1)
    monkeypatch.setattr(_cache, "CHUNK", 2)
    configs = [
        {"stiffness_ratio": r, "front_leg_angle_deg": a}
        for r in (0.3, 30.0)
        for a in (20.0, 70.0, 110.0, 160.0)
    ]
    assert _cache.shared_sweep(configs) == _reference(configs)


def test_vault_starts_are_the_simulated_first_phases(cold):
    configs = [c for c in CONFIGS if c.get("front_leg", True)]
    half = len(configs) // 2
    _cache.shared_sweep(configs[:half])  # some answered from kept rows, some from the test
    starts = _cache.vault_starts(configs)
    rows = _reference(configs)
    assert starts == [r["phase_sequence"].startswith("vaulting") for r in rows]
    assert all(s for s, r in zip(starts, rows, strict=True) if r["jump_type"] == "vaulting")
    assert any(starts) and not all(starts)


def test_table_rows_are_the_direct_simulations(cold):
    # The regime and flatness tables read their jumps from the sweep rows (they were direct
    # simulations of Jumper.from_stiffness_ratio): the same jumper, so the same numbers.
    for rho, alpha in ((0.5, 15.0), (100.0, 60.0), (5.0, 105.0), (1000.0, 95.0)):
        (row,) = _cache.shared_sweep([{"stiffness_ratio": rho, "front_leg_angle_deg": alpha}])
        j = gj.Jumper.from_stiffness_ratio(rho, front_leg_angle=math.radians(alpha))
        res, hyp = gj.simulate_jump(j), gj.simulate_jump(j, front_leg=False)
        assert row["jump_type"] == res.jump_type
        assert row["launch_angle_deg"] == res.launch_angle_deg
        assert row["aim_angle_deg"] == res.aim_angle_deg
        assert row["takeoff_speed"] == res.takeoff_speed and row["distance"] == res.distance
        assert row["hypothetical_launch_angle_deg"] == hyp.launch_angle_deg


def _plain_sweep(configs):
    """The studies' sweep before: every row simulated again, serially."""
    return _reference(list(configs))


def _everything(section: Section) -> dict[str, Any]:
    numbers = {k: v for k, v in section.numbers.items() if k != "runtime_s"}
    tables = [(t.title, list(t.header), [list(r) for r in t.rows]) for t in section.tables]
    data = []
    for item in section.figures:
        for ax in item.figure.axes:
            data += [np.asarray(line.get_xydata()).tolist() for line in ax.get_lines()]
            for c in ax.collections:
                values = c.get_array()
                data += [np.asarray(c.get_offsets()).tolist()]
                data += [None if values is None else np.asarray(values).tolist()]
            data += [np.asarray(image.get_array()).tolist() for image in ax.get_images()]
        plt.close(item.figure)
    return {"numbers": numbers, "tables": tables, "paragraphs": section.paragraphs,
            "claims": [c.to_dict() for c in section.claims], "lines": data}  # fmt: skip


def _vault_filter_off(configs):
    return np.arange(len(configs)), list(configs)


@pytest.mark.parametrize("name", ["jump_regimes_study", "vaulting_region_study",
                                  "flatness_claim_study"])  # fmt: skip
def test_quick_sections_are_those_of_plain_sweeps(name, cold, monkeypatch):
    study = getattr(studies, name)
    for other in ("jump_regimes_study", "vaulting_region_study"):  # warm: another study's jumps
        if other != name:
            for item in getattr(studies, other)(quick=True).figures:
                plt.close(item.figure)
    assert _cache.jump_cache_size() > 0
    warm = _everything(study(quick=True))
    monkeypatch.setattr(_common, "shared_sweep", _plain_sweep)
    monkeypatch.setattr(flatness, "_starting_vaults", _vault_filter_off)
    plain = _everything(study(quick=True))
    assert repr(warm) == repr(plain)  # repr: NaN equals NaN
