"""NumPy evaluators cached on disk: the same numbers cold, warm and off; a bad file is harmless."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

_PROBE = """
import sys
import numpy as np
import sympy
calls = []
original = sympy.lambdify
def counting(*args, **kwargs):
    if kwargs.get("modules") == "numpy":  # NumPy evaluators (not a snapshot's CasADi function)
        calls.append(1)
    return original(*args, **kwargs)
sympy.lambdify = counting
from geomotion.systems import get_system
from geomotion.locomotion.models import locomotion_model
m = get_system("minitaur")
q = np.array([-0.3, -2.0])
c = locomotion_model("low-re-swimmer").connection
v = c.values(np.array([0.3, -0.4]))
np.savez(sys.argv[1], M=m.metric(q), dM=m.metric_derivative(q), A=v.connection,
         dA=v.connection_derivative)
print(len(calls))
"""


def _run(cache: Path, out: Path, **env: str) -> int:
    run = subprocess.run(
        [sys.executable, "-c", _PROBE, str(out)],
        capture_output=True,
        text=True,
        env={**os.environ, "GEOMOTION_CACHE": str(cache), **env},
        timeout=300,
        check=True,
    )
    return int(run.stdout.strip().splitlines()[-1])


def _same(a: Path, b: Path) -> bool:
    x, y = np.load(a), np.load(b)
    return all(np.array_equal(x[k], y[k]) for k in x.files)


def test_a_second_process_loads_the_evaluators_and_gets_the_same_numbers(tmp_path) -> None:  # type: ignore[no-untyped-def]
    cache = tmp_path / "cache"
    cold = _run(cache, tmp_path / "cold.npz")
    files = list((cache / "evaluators").glob("*.json"))
    assert cold > 10 and files
    warm = _run(cache, tmp_path / "warm.npz")
    assert warm < cold / 4  # only what cannot be cached is generated again
    off = _run(tmp_path / "unused", tmp_path / "off.npz", GEOMOTION_EVALUATOR_CACHE="0")
    assert off >= cold - 1 and not (tmp_path / "unused").exists()  # -1: the namespace probe
    assert _same(tmp_path / "cold.npz", tmp_path / "warm.npz")
    assert _same(tmp_path / "cold.npz", tmp_path / "off.npz")


def test_a_corrupt_or_foreign_cache_file_is_ignored_and_written_again(tmp_path) -> None:  # type: ignore[no-untyped-def]
    cache = tmp_path / "cache"
    _run(cache, tmp_path / "cold.npz")
    files = sorted((cache / "evaluators").glob("*.json"))
    files[0].write_text("{not json")
    files[1].write_text(json.dumps({"key": "another", "sources": ["raise SystemExit"]}))
    truncated = json.loads(files[2].read_text())
    truncated["sources"] = truncated["sources"][:0]
    files[2].write_text(json.dumps(truncated))  # its own key, but no functions in it
    _run(cache, tmp_path / "again.npz")
    assert _same(tmp_path / "cold.npz", tmp_path / "again.npz")
    assert json.loads(files[0].read_text())["key"] == files[0].stem


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_a_read_only_cache_folder_costs_only_time(tmp_path) -> None:  # type: ignore[no-untyped-def]
    cache = tmp_path / "cache"
    (cache / "evaluators").mkdir(parents=True)
    (cache / "evaluators").chmod(0o500)
    try:
        _run(cache, tmp_path / "ro.npz")
    finally:
        (cache / "evaluators").chmod(0o700)


def test_cached_evaluators_load_with_their_recorded_globals_alone(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import sympy as sp

    from geomotion.mechanics import evaluator_cache
    from geomotion.mechanics.symbolic import CompiledArray

    monkeypatch.setenv("GEOMOTION_CACHE", str(tmp_path))
    x, y = sp.symbols("x y", real=True)
    expression = sp.Matrix(
        [
            sp.Abs(x) * sp.sqrt(1 + y**2),
            sp.atan2(y, x) + sp.Heaviside(x - 0.5),
            sp.Piecewise((x**2, x > 0), (sp.cos(y), True)),
            sp.re(sp.exp(sp.I * x)),
        ]
    )
    generated = CompiledArray((x, y), expression)
    stored = json.loads(next(tmp_path.joinpath("evaluators").glob("*.json")).read_text())
    assert set(stored["globals"]) >= {"sqrt", "arctan2"}  # and how to rebuild each
    # a second load must not build sympy's lambdify namespace (that imports NumPy's extras)
    monkeypatch.setattr(evaluator_cache, "_NAMESPACE", None)
    monkeypatch.setattr(evaluator_cache, "_namespace", lambda: pytest.fail("namespace built"))
    loaded = evaluator_cache.load_functions(generated.key)
    assert loaded is not None and len(loaded) == 4
    points = np.random.default_rng(1).normal(size=(50, 2))
    for fn, entry in zip(loaded, generated._numpy, strict=True):
        np.testing.assert_array_equal(
            fn(points[:, 0], points[:, 1]), entry(points[:, 0], points[:, 1])
        )
