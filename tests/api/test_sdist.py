"""The source distribution carries what it needs to build and test on its own."""

import subprocess
import sys
import tarfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_sdist_has_the_tests_constraints_scripts_and_data(tmp_path):
    pytest.importorskip("build")
    subprocess.run(
        [sys.executable, "-m", "build", "--sdist", "--outdir", str(tmp_path), str(ROOT)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    (archive,) = tmp_path.glob("geomotion-*.tar.gz")
    with tarfile.open(archive) as sdist:
        names = {name.split("/", 1)[1] for name in sdist.getnames() if "/" in name}
    for needed in (
        "constraints.txt",
        "LICENSE",
        "CHANGELOG.md",
        "scripts/test.sh",
        "scripts/bootstrap.sh",
        ".ci/run",
        "tests/conftest.py",
        "tests/robots/test_robot_model.py",
        "src/geomotion/data/synthetic_snake_connection.csv",
        "src/geomotion/py.typed",
        "docs/conf.py",
        "docs/tutorials/plot_08_urdf_robots.py",
        "scripts/docs.sh",
    ):
        assert needed in names, needed
    assert not any("__pycache__" in name for name in names)
    assert not any(name.startswith(("docs/_build/", "docs/tutorials_gallery/")) for name in names)
