"""A real ``geomotion jump-sweep`` interrupted by a real signal keeps every finished point.

Each test starts the command in a subprocess (slowed down by ``GEOMOTION_SWEEP_DELAY`` so that
the signal lands mid-run), stops it after a few rows, checks that the table holds exactly the
finished rows, valid, then resumes with the same command and checks that the table is, byte for
byte, the table of an uninterrupted run (and the JSON the same document).
"""

from __future__ import annotations

import json
import signal
import time

import psutil
import pytest
from click.testing import CliRunner
from tests.sweeps.helpers import JUMP, POINTS, data_rows, start, wait_for_rows

from geomotion.cli import main
from geomotion.sweeps import read_table


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted run: its table's bytes and its JSON."""
    table = tmp_path_factory.mktemp("reference") / "sweep.csv"
    result = CliRunner().invoke(main, [*JUMP, "--serial", "--out", str(table), "--json"])
    assert result.exit_code == 0, result.stderr
    assert result.stderr == ""  # no progress bar when stderr is not a terminal
    return table.read_bytes(), json.loads(result.stdout)


def _interrupted(table, reference):
    """The table a stopped sweep left: its rows are finished rows of the reference, whole."""
    kept = data_rows(table)
    assert 0 < kept < POINTS
    assert len(read_table(table)) == kept
    lines = reference[0].split(b"\r\n")
    assert table.read_bytes().split(b"\r\n")[0] == lines[0]  # the same header
    assert set(table.read_bytes().split(b"\r\n")[1:-1]) <= set(lines[1:])
    return kept


def _kept_line(kept, table):
    return f"{kept} of {POINTS} points are in {table}: run the same sweep again to resume"


def _resume(table, reference, kept, extra=()):
    result = CliRunner().invoke(main, [*JUMP, *extra, "--out", str(table), "--json"])
    assert result.exit_code == 0, result.stderr
    assert result.stderr == f"resuming: {kept} of {POINTS} done in {table}\n"
    assert table.read_bytes() == reference[0]
    assert json.loads(result.stdout) == reference[1]
    assert not table.with_name(table.name + ".lock").exists()


@pytest.mark.parametrize(
    ("name", "options"),
    [("SIGINT", ["--serial"]), ("SIGTERM", ["--workers", "2"])],
)
def test_a_signal_keeps_the_finished_rows_and_the_rerun_resumes(tmp_path, reference, name, options):
    table = tmp_path / "sweep.csv"
    sweep = start([*JUMP, *options, "--out", str(table)], delay=0.3)
    wait_for_rows(table, 2, sweep)
    sweep.send_signal(getattr(signal, name))
    out, err = sweep.communicate(timeout=60)
    assert sweep.returncode == 130 and out == ""
    kept = _interrupted(table, reference)
    assert err.splitlines() == [f"error: interrupted: {_kept_line(kept, table)}"]
    _resume(table, reference, kept, ["--workers", "2"] if name == "SIGINT" else ["--serial"])


def test_a_killed_sweep_leaves_its_rows_and_a_lock_that_does_not_block(tmp_path, reference):
    table = tmp_path / "sweep.csv"
    sweep = start([*JUMP, "--workers", "2", "--out", str(table)], delay=0.3)
    wait_for_rows(table, 2, sweep)
    workers = psutil.Process(sweep.pid).children()
    sweep.kill()
    sweep.communicate(timeout=60)
    assert table.with_name("sweep.csv.lock").exists()  # left behind by the killed process
    kept = _interrupted(table, reference)
    psutil.wait_procs(workers, timeout=10)  # orphaned workers notice and exit
    assert not any(w.is_running() and w.status() != psutil.STATUS_ZOMBIE for w in workers)
    _resume(table, reference, kept, ["--serial"])


#: long enough that the workers are still busy when one is killed (a jump point takes ≈ 6 ms, so
#: the 20-point sweep is done by the workers before the parent has kept its second row)
LONG = ["jump-sweep", "--front-leg-angle", "40:100:31", "--stiffness", "1:10:20"]
LONG_POINTS = 620


def test_a_killed_worker_stops_the_sweep_with_one_line_and_keeps_the_rows(tmp_path):
    expected = tmp_path / "reference.csv"
    done = CliRunner().invoke(main, [*LONG, "--serial", "--out", str(expected)])
    assert done.exit_code == 0, done.stderr
    table = tmp_path / "sweep.csv"
    sweep = start([*LONG, "--workers", "2", "--out", str(table)], delay=0.1)
    wait_for_rows(table, 2, sweep)
    psutil.Process(sweep.pid).children()[0].kill()
    out, err = sweep.communicate(timeout=120)
    assert sweep.returncode == 2 and out == ""
    kept = data_rows(table)
    assert 0 < kept < LONG_POINTS and len(read_table(table)) == kept
    message = "a worker process died (killed, or out of memory)"
    assert err.splitlines() == [
        f"error: {message}; {kept} of {LONG_POINTS} points are in {table}: run the same sweep "
        "again to resume"
    ]
    again = CliRunner().invoke(main, [*LONG, "--workers", "2", "--out", str(table)])
    assert again.exit_code == 0, again.stderr
    assert again.stderr == f"resuming: {kept} of {LONG_POINTS} done in {table}\n"
    assert table.read_bytes() == expected.read_bytes()


def test_a_second_writer_is_refused_naming_the_first(tmp_path, reference):
    table = tmp_path / "sweep.csv"
    first = start([*JUMP, "--serial", "--out", str(table)], delay=0.3)
    wait_for_rows(table, 1, first)
    second = CliRunner().invoke(main, [*JUMP, "--serial", "--out", str(table)])
    assert second.exit_code == 2 and second.stdout == ""
    [line] = second.stderr.splitlines()
    assert line.startswith(f"error: {table} is being written by another sweep (process {first.pid}")
    time.sleep(0.5)
    first.send_signal(signal.SIGINT)
    _, err = first.communicate(timeout=60)
    kept = _interrupted(table, reference)
    assert err.splitlines() == [f"error: interrupted: {_kept_line(kept, table)}"]
    _resume(table, reference, kept, ["--serial"])


def test_a_dask_run_and_its_resume_write_the_same_table(tmp_path, reference):
    distributed = pytest.importorskip("distributed")
    table = tmp_path / "sweep.csv"
    table.write_bytes(b"\r\n".join(reference[0].split(b"\r\n")[:6]) + b"\r\n")  # 5 rows done
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster:
        args = [*JUMP, "--scheduler", cluster.scheduler_address, "--out", str(table), "--json"]
        result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.stderr
    assert result.stderr == f"resuming: 5 of {POINTS} done in {table}\n"
    assert table.read_bytes() == reference[0]
    assert json.loads(result.stdout) == reference[1]
