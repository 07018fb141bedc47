"""One version string: the package, its metadata, the CLI and the changelog agree."""

from __future__ import annotations

import importlib.metadata
from pathlib import Path

from click.testing import CliRunner

import geomotion as gm
from geomotion.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_the_version_is_the_same_everywhere() -> None:
    assert importlib.metadata.version("geomotion") == gm.__version__
    assert gm.__version__ in CliRunner().invoke(main, ["--version"]).output
    changelog = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    assert f"## {gm.__version__} " in changelog


def test_the_licence_is_declared_and_shipped() -> None:
    meta = importlib.metadata.metadata("geomotion")
    assert meta["License-Expression"] == "MIT"
    assert (ROOT / "LICENSE").read_text(encoding="utf-8").startswith("MIT License")
