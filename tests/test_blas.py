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
