"""The geomotion command runs BLAS on one thread unless told otherwise (geomotion.blas)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from geomotion.blas import limit_blas_threads
from geomotion.errors import InvalidParameterError

_PROBE = """
from click.testing import CliRunner
from geomotion.cli import main
result = CliRunner().invoke(main, ["connection", "low-re-swimmer", "--shape", "0.1,0.2"])
from threadpoolctl import threadpool_info
print(result.exit_code, sorted({i["num_threads"] for i in threadpool_info()}))
"""


def _threads(**env: str) -> str:
    clean = {
        k: v
        for k, v in os.environ.items()
        if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
        and k != "GEOMOTION_BLAS_THREADS"
    }
    run = subprocess.run(
        [sys.executable, "-c", _PROBE],
        capture_output=True,
        text=True,
        env={**clean, **env},
        timeout=120,
        check=True,
    )
    return run.stdout.strip()


def test_a_command_runs_blas_on_one_thread_by_default() -> None:
    assert _threads() == "0 [1]"


def test_the_count_can_be_raised_and_a_users_own_setting_is_kept() -> None:
    assert _threads(GEOMOTION_BLAS_THREADS="2") == "0 [2]"
    assert _threads(OPENBLAS_NUM_THREADS="2", OMP_NUM_THREADS="2", MKL_NUM_THREADS="2") == "0 [2]"


def test_a_bad_count_is_one_error_line() -> None:
    run = subprocess.run(
        [sys.executable, "-m", "geomotion", "systems"],
        capture_output=True,
        text=True,
        env={**os.environ, "GEOMOTION_BLAS_THREADS": "many"},
        timeout=120,
    )
    assert run.returncode == 2 and run.stderr.strip().startswith("error: GEOMOTION_BLAS_THREADS")
    assert len(run.stderr.strip().splitlines()) == 1
    with pytest.raises(InvalidParameterError, match="threads"):
        limit_blas_threads(0)


def test_a_front_door_runs_its_small_matrix_work_on_one_blas_thread(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from threadpoolctl import threadpool_info, threadpool_limits

    from geomotion.locomotion import CircleGait, displacement
    from geomotion.locomotion.models import locomotion_model

    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.delenv("GEOMOTION_BLAS_THREADS", raising=False)
    connection = locomotion_model("low-re-swimmer").connection
    seen: set[int] = set()

    class Spy:
        def __getattr__(self, name):  # type: ignore[no-untyped-def]
            return getattr(connection, name)

        def values(self, r):  # type: ignore[no-untyped-def]
            seen.update(i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas")
            return connection.values(r)

    with threadpool_limits(limits=2, user_api="blas"):
        displacement(Spy(), CircleGait([0.0, 0.0], 1.0))
        after = {i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"}
    assert seen == {1} and after == {2}
