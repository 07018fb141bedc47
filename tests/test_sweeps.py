import numpy as np
import pytest

from geomotion.errors import InvalidParameterError
from geomotion.sweeps import grid, parse_range, read_table, run_sweep

CALLS = []


def noisy_square(config, seed):
    rng = np.random.default_rng(seed)
    return {
        "a": config["a"],
        "b": config["b"],
        "y": config["a"] ** 2 + config["b"],
        "noise": float(rng.random()),
    }


def test_grid_is_the_cartesian_product():
    configs = grid(a=[1, 2, 3], b=[0.5, 1.5])
    assert len(configs) == 6 and configs[1] == {"a": 1, "b": 1.5}


def test_serial_and_process_pool_agree():
    configs = grid(a=np.arange(5.0), b=[0.0, 1.0])
    serial = run_sweep(noisy_square, configs, seed=3, executor="serial", progress=False)
    pooled = run_sweep(noisy_square, configs, seed=3, executor="process", workers=2, progress=False)
    assert serial == pooled
    assert [r["y"] for r in serial] == [c["a"] ** 2 + c["b"] for c in configs]
    other = run_sweep(noisy_square, configs, seed=4, executor="serial", progress=False)
    assert [r["noise"] for r in other] != [r["noise"] for r in serial]


def test_dask_local_cluster_agrees_with_serial():
    distributed = pytest.importorskip("distributed")
    configs = grid(a=[0.0, 1.0, 2.0], b=[1.0])
    serial = run_sweep(noisy_square, configs, seed=1, executor="serial", progress=False)
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = run_sweep(noisy_square, configs, seed=1, executor=client, progress=False)
    assert remote == serial


def test_resume_skips_finished_points(tmp_path):
    out = tmp_path / "sweep.csv"
    first = run_sweep(
        noisy_square,
        grid(a=[1.0, 2.0], b=[0.0]),
        seed=0,
        executor="serial",
        out=out,
        progress=False,
    )
    table = read_table(out)
    assert [row["y"] for row in table] == [r["y"] for r in first]
    calls = []

    def counting(config, seed):
        calls.append(config["a"])
        return noisy_square(config, seed)

    again = run_sweep(
        counting,
        grid(a=[1.0, 2.0, 3.0], b=[0.0]),
        seed=0,
        executor="serial",
        out=out,
        progress=False,
    )
    assert calls == [3.0]
    assert [r["y"] for r in again] == [1.0, 4.0, 9.0]


def test_unreachable_scheduler_is_a_clear_error():
    with pytest.raises(InvalidParameterError, match="cannot reach the Dask scheduler"):
        run_sweep(
            noisy_square,
            grid(a=[1.0], b=[0.0]),
            executor="tcp://127.0.0.1:9",
            progress=False,
            connect_timeout=2.0,
        )


def test_parse_range():
    np.testing.assert_allclose(parse_range("0:90:4", "x"), [0, 30, 60, 90])
    assert parse_range("5", "x").tolist() == [5.0]
    with pytest.raises(InvalidParameterError):
        parse_range("1:2", "x")


def test_dask_gets_points_in_chunks_with_the_same_rows_and_the_failing_point_named():
    distributed = pytest.importorskip("distributed")
    from tests.sweeps.helpers import failing_at_three

    from geomotion.sweeps import SweepError

    configs = grid(a=[float(k) for k in range(1, 41)], b=[1.0])  # 40 points: chunks of 2
    serial = run_sweep(noisy_square, configs, seed=3, executor="serial", progress=False)
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = run_sweep(noisy_square, configs, seed=3, executor=client, progress=False)
        with pytest.raises(SweepError, match=r"^point 3 of 40 \(a=3, b=1\) failed: a = 3"):
            run_sweep(failing_at_three, configs, executor=client, progress=False)
    assert remote == serial


def test_a_cancelled_future_that_its_executor_never_acknowledges_still_completes():
    """Dask's ClientExecutor leaves a cancelled future unacknowledged when its task had just
    finished; ``as_completed`` then waits for it forever (the sweep hung)."""
    import threading
    from concurrent.futures import Future

    from geomotion.sweep_executors import _completed

    first, second, third = Future(), Future(), Future()
    first.set_result(1)
    out: list[Future] = []

    def drain():
        for future in _completed([first, second, third], lambda: True):
            out.append(future)
            if future is first:
                second.cancel()  # CANCELLED, never CANCELLED_AND_NOTIFIED
                third.set_result(3)

    worker = threading.Thread(target=drain, daemon=True)
    worker.start()
    worker.join(timeout=10)
    assert not worker.is_alive()
    assert out[0] is first and set(out) == {first, second, third}
