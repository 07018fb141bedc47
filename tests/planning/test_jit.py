"""Compiled node functions: cut long functions (_c_split), cached libraries (_jit)."""

import casadi as ca
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from geomotion.planning._c_split import split_long_functions
from geomotion.planning._jit import (
    _build,
    _generated,
    _source,
    compiled,
    compiled_by_key,
    compiler_available,
)

pytestmark = pytest.mark.skipif(not compiler_available(), reason="no C compiler")


def _random_function(seed: int, size: int = 60) -> ca.Function:
    """An SX function whose scalars CasADi reuses (many short-lived temporaries)."""
    rng = np.random.default_rng(seed)
    x = ca.SX.sym("x", 4)
    values = [x[i] for i in range(4)]
    for _ in range(size):
        a, b = (values[int(i)] for i in rng.integers(0, len(values), 2))
        op = int(rng.integers(0, 5))
        values.append([a + b, a * b, ca.sin(a) - b, a / (1.5 + ca.cos(b)), ca.sqrt(1 + a * a)][op])
    outputs = [values[int(i)] for i in rng.integers(len(values) // 2, len(values), 5)]
    return ca.Function("random_fn", [x], [ca.vertcat(*outputs), sum(values[4:])])


def _compile(source: str, tmp_path, name: str) -> ca.Function:
    library = tmp_path / f"{name}.so"
    assert _build(source, "random_fn", library)
    return ca.external("random_fn", str(library))


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 10_000), size=st.integers(1, 40))
def test_a_cut_function_computes_the_same_bits_as_the_whole_one(tmp_path_factory, seed, size):
    tmp_path = tmp_path_factory.mktemp("cut")
    fn = _random_function(seed)
    whole = _generated(fn, differentiable=False)
    cut = split_long_functions(whole, size)
    assert cut != whole and "_part1(" in cut
    x = np.random.default_rng(seed).uniform(-2, 2, 4)
    expected = [np.asarray(v) for v in fn(x)]
    for name, source in (("whole", whole), ("cut", cut)):
        got = [np.asarray(v) for v in _compile(source, tmp_path, name)(x)]
        for g, e in zip(got, expected, strict=True):
            np.testing.assert_allclose(g, e, rtol=1e-14, atol=1e-14)
    compiled_whole = _compile(whole, tmp_path, "whole")(x)
    compiled_cut = _compile(cut, tmp_path, "cut")(x)
    for g, e in zip(compiled_cut, compiled_whole, strict=True):
        assert np.array_equal(np.asarray(g), np.asarray(e))  # the same operations in order


def test_short_and_non_straight_line_functions_are_left_alone():
    fn = _random_function(1, size=10)
    source = _generated(fn, differentiable=False)
    assert split_long_functions(source, 10_000) == source
    x = ca.MX.sym("x", 4)
    mx = ca.Function("mx_fn", [x], [fn(x)[0] * 2, ca.mtimes(ca.MX.ones(3, 4), x)])
    mx_source = _generated(mx, differentiable=False)
    cut = split_long_functions(mx_source, 5)  # fn inside is cut; the MX caller is not
    assert "casadi_f0_part" in cut or "casadi_f1_part" in cut
    assert cut.count("static int casadi_f") == mx_source.count("static int casadi_f")


def test_compiled_functions_match_the_interpreter_and_differentiate(tmp_path, monkeypatch):
    monkeypatch.setenv("GEOMOTION_JIT_CACHE", str(tmp_path))
    fn = _random_function(7, size=200)
    fast = compiled(fn, jit=True, differentiable=True)
    assert fast.class_name() == "External" and len(list(tmp_path.glob("*.so"))) == 1
    x = np.random.default_rng(3).uniform(-1, 1, 4)
    np.testing.assert_allclose(np.asarray(fast(x)[0]), np.asarray(fn(x)[0]), rtol=1e-14)
    xs = ca.MX.sym("x", 4)
    jac = ca.Function("j", [xs], [ca.jacobian(fast(xs)[0], xs)])
    ref = ca.Function("r", [xs], [ca.jacobian(fn(xs)[0], xs)])
    np.testing.assert_allclose(np.asarray(jac(x)), np.asarray(ref(x)), rtol=1e-12, atol=1e-14)
    assert compiled(fn, jit=False) is fn
    assert "_part" in _source(_random_function(7, size=3000), differentiable=False)


def test_a_library_by_key_is_built_once(tmp_path, monkeypatch):
    monkeypatch.setenv("GEOMOTION_JIT_CACHE", str(tmp_path))
    builds = []

    def build() -> ca.Function:
        builds.append(1)
        return _random_function(11)

    first = compiled_by_key("random_fn", "model-a", build)
    again = compiled_by_key("random_fn", "model-a", build)
    other = compiled_by_key("random_fn", "model-b", build)
    assert len(builds) == 2 and first.class_name() == other.class_name() == "External"
    x = np.linspace(-1, 1, 4)
    assert np.array_equal(np.asarray(first(x)[0]), np.asarray(again(x)[0]))


def test_a_stopped_compile_leaves_no_compiler_process_behind(tmp_path):
    import os
    import subprocess
    import time

    from geomotion.planning._jit import _run_compiler

    pid_file = tmp_path / "grandchild.pid"
    script = f"sleep 300 & echo $! > {pid_file}; wait"  # a driver whose child compiles on
    with pytest.raises(subprocess.TimeoutExpired):
        _run_compiler(["sh", "-c", script], timeout=1.0)
    grandchild = int(pid_file.read_text())
    deadline = time.monotonic() + 10
    while os.path.exists(f"/proc/{grandchild}") and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not os.path.exists(f"/proc/{grandchild}")
    with pytest.raises(subprocess.CalledProcessError):
        _run_compiler(["sh", "-c", "exit 3"])


def _compile_forever(pid_file: str, scratch: str) -> None:
    """A pool worker's compile that never ends (in a forked child with SIGTERM's default)."""
    import signal
    from pathlib import Path

    from geomotion.planning._jit import _run_compiler

    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    script = f"sleep 300 & echo $! > {pid_file}; wait"
    _run_compiler(["sh", "-c", script], scratch=Path(scratch))


def test_a_worker_stopped_by_sigterm_kills_its_compiler_and_removes_its_scratch(tmp_path):
    import multiprocessing
    import os
    import signal
    import time

    pid_file, scratch = tmp_path / "grandchild.pid", tmp_path / "scratch"
    scratch.mkdir()
    (scratch / "node.c").write_text("int x;")
    child = multiprocessing.get_context("fork").Process(
        target=_compile_forever, args=(str(pid_file), str(scratch))
    )
    child.start()
    deadline = time.monotonic() + 30
    while not (pid_file.exists() and pid_file.read_text().strip()):
        assert time.monotonic() < deadline and child.is_alive()
        time.sleep(0.02)
    grandchild = int(pid_file.read_text())
    try:
        os.kill(child.pid, signal.SIGTERM)
        child.join(timeout=10)
        assert child.exitcode == -signal.SIGTERM  # it still ends as SIGTERM ends it
        deadline = time.monotonic() + 10
        while os.path.exists(f"/proc/{grandchild}") and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not os.path.exists(f"/proc/{grandchild}")
        assert not scratch.exists()
    finally:
        if os.path.exists(f"/proc/{grandchild}"):
            os.kill(grandchild, signal.SIGKILL)
