"""The studio's background job: work off the event loop, thinned progress, stop requests."""

from __future__ import annotations

import threading
import time

import pytest

from geomotion.studio.background import PROGRESS_INTERVAL, BackgroundJob, JobStopped


def _collector():  # type: ignore[no-untyped-def]
    """A schedule that runs callbacks at once (in the worker), and what they saw."""
    seen: list[object] = []
    return seen, (lambda fn: fn())


def test_the_result_and_thinned_progress_reach_the_page() -> None:
    seen, schedule = _collector()
    job = BackgroundJob(schedule)
    finished = threading.Event()

    elapsed = []

    def work(report):  # type: ignore[no-untyped-def]
        t0 = time.monotonic()
        for k in range(50):
            report(k)
            time.sleep(0.01)
        elapsed.append(time.monotonic() - t0)
        return "answer"

    def done(result, error):  # type: ignore[no-untyped-def]
        seen.append(("done", result, error))
        finished.set()

    assert job.start(work, done, lambda k: seen.append(k))
    assert not job.start(work, done)  # one at a time
    assert finished.wait(10)
    progress = [s for s in seen if isinstance(s, int)]
    assert progress[0] == 0 and 1 < len(progress) <= elapsed[0] / PROGRESS_INTERVAL + 2
    assert seen[-1] == ("done", "answer", None)
    job.join(5)
    assert not job.busy


def test_stop_ends_the_work_at_its_next_report_and_errors_are_handed_over() -> None:
    seen, schedule = _collector()
    job = BackgroundJob(schedule)
    started, finished = threading.Event(), threading.Event()

    def endless(report):  # type: ignore[no-untyped-def]
        started.set()
        while True:
            report()
            time.sleep(0.005)

    job.start(endless, lambda r, e: (seen.append(e), finished.set()))
    assert started.wait(5)
    job.stop()
    assert finished.wait(5) and isinstance(seen[-1], JobStopped)

    finished.clear()

    def broken(report):  # type: ignore[no-untyped-def]
        raise ValueError("bad input")

    job.join(5)
    job.start(broken, lambda r, e: (seen.append(e), finished.set()))
    assert finished.wait(5)
    with pytest.raises(ValueError, match="bad input"):
        raise seen[-1]  # type: ignore[misc]
