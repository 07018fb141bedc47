"""The documentation site builds offline with no warnings, and every tutorial shows a figure."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("sphinx")
pytest.importorskip("sphinx_gallery")
pytest.importorskip("furo")
pytest.importorskip("sphinx_click")
pytest.importorskip("numpydoc")
pytest.importorskip("myst_parser")

DOCS = Path(__file__).resolve().parents[2] / "docs"
TUTORIALS = sorted(p.stem for p in (DOCS / "tutorials").glob("plot_*.py"))
EXTERNAL = re.compile(r"<(?:script|link|img)[^>]+(?:src|href)=\"https?://")


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("html")
    env = dict(os.environ, MPLBACKEND="Agg")
    src = str(DOCS.parent / "src")
    env["PYTHONPATH"] = os.pathsep.join([src, env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html", "-q"]
    cmd += ["-d", str(out / ".doctrees"), str(DOCS), str(out)]
    run = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-4000:]
    return out


@pytest.mark.slow
def test_every_tutorial_page_has_a_figure(site: Path) -> None:
    assert len(TUTORIALS) >= 9
    for name in TUTORIALS:
        page = site / "tutorials_gallery" / f"{name}.html"
        assert page.exists(), name
        images = re.findall(r"<img[^>]+src=\"([^\"]+sphx_glr_[^\"]+\.png)\"", page.read_text())
        assert images, f"{name} shows no figure"
        for src in images:
            assert (page.parent / src).resolve().exists(), src


@pytest.mark.slow
def test_reference_pages_and_no_external_assets(site: Path) -> None:
    cli = (site / "cli.html").read_text()
    for command in ("plan", "gait", "bounce", "jump", "fit", "report", "studio", "systems"):
        assert f'id="geomotion-{command}"' in cli, command
    pages = ("api/top_level", "api/robots", "_generated/errata", "_generated/modelling_choices")
    for page in pages:
        assert (site / f"{page}.html").exists(), page
    for page in site.rglob("*.html"):
        assert not EXTERNAL.search(page.read_text()), f"{page} loads an asset from the network"
