"""Studies marked ``alongside`` run in a worker process beside the others (report_alongside)."""

import json
import os
import time
from pathlib import Path

import pytest
from matplotlib.figure import Figure

from geomotion.report import build_report
from geomotion.report_alongside import AlongsideStudies
from geomotion.studies.section import CHAPTERS, FigureItem, Section, Study

FLAGS = "GEOMOTION_TEST_ALONGSIDE_FLAGS"


def _flag(name: str) -> Path:
    return Path(os.environ[FLAGS]) / name


def _wait_for(path: Path, seconds: float = 60.0) -> bool:
    deadline = time.monotonic() + seconds
    while not path.exists():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return True


def _section(title: str, **numbers: float) -> Section:
    figure = Figure(figsize=(2, 2))
    figure.add_subplot().plot([0, 1], [0, 1])
    item = FigureItem(f"fig_{title.replace(' ', '_')}", figure, title)
    return Section(title, [title], figures=[item], numbers={"pid": float(os.getpid()), **numbers})


def beside(quick: bool = False) -> Section:
    """Waits until the main process's last study has started: proves they overlap."""
    overlapped = _wait_for(_flag("main-started"))
    return _section("beside", overlapped=float(overlapped))


def main_study(quick: bool = False) -> Section:
    _flag("main-started").touch()
    return _section("main")


def first(quick: bool = False) -> Section:
    return _section("first")


def quick_beside(quick: bool = False) -> Section:
    section = _section("quick beside")
    _flag("beside-done").touch()
    return section


def interrupted_once_beside_is_done(quick: bool = False) -> Section:
    _wait_for(_flag("beside-done"))
    time.sleep(1.0)  # its result reaches the main process
    raise KeyboardInterrupt


def interrupted(quick: bool = False) -> Section:
    raise KeyboardInterrupt


def never_finishes(quick: bool = False) -> Section:
    time.sleep(300)
    raise AssertionError("not stopped")


def dies_in_a_worker(quick: bool = False) -> Section:
    if os.getpid() != int(os.environ["GEOMOTION_TEST_PARENT"]):
        os._exit(1)
    return _section("survivor")


def fails(quick: bool = False) -> Section:
    raise ValueError("the study's own error")


@pytest.fixture
def flags(tmp_path, monkeypatch):
    folder = tmp_path / "flags"
    folder.mkdir()
    monkeypatch.setenv(FLAGS, str(folder))
    monkeypatch.setenv("GEOMOTION_TEST_PARENT", str(os.getpid()))
    return folder


def test_an_alongside_study_runs_in_another_process_at_the_same_time(tmp_path, flags):
    studies = [
        Study(CHAPTERS[0], first),
        Study(CHAPTERS[1], beside, alongside=True),
        Study(CHAPTERS[2], main_study),
    ]
    index, numbers = build_report(tmp_path / "r", progress=False, studies=studies)
    assert list(numbers) == ["first", "beside", "main"]  # chapter order, not finishing order
    assert numbers["beside"]["overlapped"] == 1.0
    assert numbers["beside"]["pid"] != os.getpid() and numbers["main"]["pid"] == os.getpid()
    assert numbers["beside"]["seconds"] > 0
    page = index.read_text()
    assert page.index("first") < page.index("beside") < page.index("main")
    assert (tmp_path / "r" / "figures" / "fig_beside.png").read_bytes().startswith(b"\x89PNG")


def test_without_background_studies_it_runs_here_after_the_others(tmp_path, flags):
    studies = [Study(CHAPTERS[1], beside, alongside=True), Study(CHAPTERS[2], main_study)]
    _index, numbers = build_report(
        tmp_path / "r", progress=False, studies=studies, background_studies=False
    )
    assert list(numbers) == ["beside", "main"]
    assert numbers["beside"]["pid"] == os.getpid() and numbers["beside"]["overlapped"] == 1.0


def test_ctrl_c_keeps_a_finished_alongside_study(tmp_path, flags):
    studies = [
        Study(CHAPTERS[0], quick_beside, alongside=True),
        Study(CHAPTERS[1], interrupted_once_beside_is_done),
        Study(CHAPTERS[2], first),
    ]
    with pytest.raises(KeyboardInterrupt, match="interrupted after 1 of 3 studies"):
        build_report(tmp_path / "r", progress=False, studies=studies)
    assert list(json.loads((tmp_path / "r" / "report.json").read_text())) == ["quick beside"]
    assert (tmp_path / "r" / "figures" / "fig_quick_beside.png").exists()


def test_ctrl_c_stops_an_alongside_study_that_has_not_finished(tmp_path, flags):
    studies = [
        Study(CHAPTERS[0], first),
        Study(CHAPTERS[1], never_finishes, alongside=True),
        Study(CHAPTERS[2], interrupted),
    ]
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt, match="interrupted after 1 of 3 studies"):
        build_report(tmp_path / "r", progress=False, studies=studies)
    assert time.monotonic() - start < 60  # the worker was stopped, not waited for
    assert list(json.loads((tmp_path / "r" / "report.json").read_text())) == ["first"]


def test_a_study_whose_worker_died_runs_in_the_main_process(flags):
    with AlongsideStudies([Study(CHAPTERS[0], dies_in_a_worker, alongside=True)], False) as runs:
        [(_study, section, _seconds)] = runs.collect(wait=True)
        assert runs.pending == 0
    assert section.title == "survivor" and section.numbers["pid"] == os.getpid()


def test_an_alongside_study_s_error_is_the_report_s_error(tmp_path, flags):
    studies = [Study(CHAPTERS[0], first), Study(CHAPTERS[1], fails, alongside=True)]
    with pytest.raises(ValueError, match="the study's own error"):
        build_report(tmp_path / "r", progress=False, studies=studies)


def compiles_for_long(quick: bool = False) -> Section:
    """Waits on a child process, as a study compiling with gcc does."""
    import subprocess

    pid_file = _flag("child.pid")
    subprocess.run(["sh", "-c", f"echo $$ > {pid_file}.part && mv {pid_file}.part {pid_file} "
                    "&& exec sleep 300"], check=True)  # fmt: skip
    raise AssertionError("not stopped")


def interrupted_once_the_child_runs(quick: bool = False) -> Section:
    _wait_for(_flag("child.pid"))
    raise KeyboardInterrupt


def test_ctrl_c_stops_what_an_alongside_study_was_waiting_for(tmp_path, flags):
    studies = [
        Study(CHAPTERS[0], compiles_for_long, alongside=True),
        Study(CHAPTERS[1], interrupted_once_the_child_runs),
    ]
    with pytest.raises(KeyboardInterrupt, match="interrupted after 0 of 2 studies"):
        build_report(tmp_path / "r", progress=False, studies=studies)
    child = int(_flag("child.pid").read_text())
    deadline = time.monotonic() + 10
    while os.path.exists(f"/proc/{child}") and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not os.path.exists(f"/proc/{child}")  # killed and reaped, not orphaned
