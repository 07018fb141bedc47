"""A sweep that fails keeps its finished rows: a failing point, a full disk, a dead scheduler."""

from __future__ import annotations

import resource
import signal
import threading
import time

import pytest
from tests.sweeps.helpers import (
    JUMP,
    data_rows,
    failing_at_three,
    noisy_square,
    slow_square,
    start,
    wider_for_odd,
)

from geomotion.sweep_table import SweepTable
from geomotion.sweeps import SweepError, grid, read_table, run_sweep


@pytest.mark.parametrize("executor", ["serial", "process"])
def test_a_failing_point_stops_the_sweep_and_keeps_the_rows_done(tmp_path, executor):
    table = tmp_path / "t.csv"
    configs = grid(a=[1, 2, 3, 4, 5])
    with pytest.raises(SweepError) as caught:
        run_sweep(failing_at_three, configs, executor=executor, workers=2, out=table,
                  progress=False)  # fmt: skip
    rows = read_table(table)
    kept = len(rows)
    assert str(caught.value) == (
        f"point 3 of 5 (a=3) failed: a = 3 is not allowed here; {kept} of 5 points are in "
        f"{table}: run the same sweep again to resume"
    )
    assert {r["a"] for r in rows} <= {1, 2, 4, 5} and {1, 2} <= {r["a"] for r in rows}
    expected = run_sweep(noisy_square, configs, executor="serial", progress=False)
    assert all(r == expected[r["a"] - 1] for r in rows)  # the same rows as a clean run
    assert not (tmp_path / "t.csv.lock").exists()


def test_without_a_table_the_message_says_nothing_is_kept():
    with pytest.raises(SweepError, match="2 of 4 points were finished but are not kept"):
        run_sweep(failing_at_three, grid(a=[1, 2, 3, 4]), executor="serial", progress=False)


def test_rows_with_more_columns_widen_the_table_and_resume(tmp_path):
    configs = grid(a=[1, 2, 3, 4])
    whole = tmp_path / "whole.csv"
    run_sweep(wider_for_odd, configs, seed=5, executor="serial", progress=False, out=whole)
    assert whole.read_text().splitlines()[0] == "key,seed,a,y,noise,odd"
    assert [r["odd"] for r in read_table(whole)] == [True, None, True, None]
    part = tmp_path / "part.csv"
    run_sweep(wider_for_odd, configs[:1], seed=5, executor="serial", progress=False, out=part)
    run_sweep(wider_for_odd, configs, seed=5, executor="serial", progress=False, out=part)
    assert part.read_bytes() == whole.read_bytes()


def _limit_file_size():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails with EFBIG
    resource.setrlimit(resource.RLIMIT_FSIZE, (6000, 6000))


def test_a_table_that_cannot_grow_stops_the_sweep_with_whole_rows(tmp_path):
    table = tmp_path / "sweep.csv"
    sweep = start([*JUMP, "--serial", "--out", str(table)], preexec_fn=_limit_file_size)
    out, err = sweep.communicate(timeout=120)
    assert sweep.returncode == 2 and out == ""
    kept = data_rows(table)
    assert 0 < kept < 20 and len(read_table(table)) == kept
    assert err.splitlines() == [
        f"error: cannot write to {table}: File too large; {kept} of 20 points are in {table}: "
        "run the same sweep again to resume"
    ]
    assert table.read_bytes().endswith(b"\r\n")  # the row that did not fit was taken back


def test_a_table_is_written_by_one_sweep_at_a_time_in_a_process_too(tmp_path):
    table = tmp_path / "t.csv"
    with SweepTable(table):
        assert (tmp_path / "t.csv.lock").read_text().startswith("process ")
        with pytest.raises(Exception, match="being written by another sweep of this process"):
            run_sweep(noisy_square, grid(a=[1]), executor="serial", progress=False, out=table)
    run_sweep(noisy_square, grid(a=[1]), executor="serial", progress=False, out=table)
    assert not (tmp_path / "t.csv.lock").exists()


def test_a_dask_scheduler_that_dies_leaves_the_rows_done_and_one_clear_error(tmp_path):
    distributed = pytest.importorskip("distributed")
    configs = grid(a=list(range(40)))
    table = tmp_path / "t.csv"
    cluster = distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
    )

    def close_after_a_few_rows():
        deadline = time.monotonic() + 30
        while data_rows(table) < 3 and time.monotonic() < deadline:
            time.sleep(0.01)
        cluster.close()

    closer = threading.Thread(target=close_after_a_few_rows)
    closer.start()
    try:
        with pytest.raises(SweepError) as caught:
            run_sweep(slow_square, configs, seed=2, executor=cluster.scheduler_address,
                      out=table, progress=False)  # fmt: skip
    finally:
        closer.join()
        cluster.close()
    kept = data_rows(table)
    assert 3 <= kept < 40
    assert str(caught.value) == (
        f"lost the Dask scheduler (CancelledError); {kept} of 40 points are in {table}: run the "
        "same sweep again to resume"
    )
    reference = tmp_path / "reference.csv"
    run_sweep(noisy_square, configs, seed=2, executor="serial", progress=False, out=reference)
    run_sweep(noisy_square, configs, seed=2, executor="serial", progress=False, out=table)
    assert table.read_bytes() == reference.read_bytes()
