"""Sphinx configuration of the geomotion documentation site (built offline by scripts/docs.sh)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
sys.path.insert(0, str(HERE.parent / "src"))
os.environ.setdefault("MPLBACKEND", "Agg")

import click  # noqa: E402

import geomotion  # noqa: E402
from geomotion.cli import main as _cli  # noqa: E402

# sphinx-click reads a group's ``commands`` dict, but geomotion's CommandGroup imports its
# commands lazily (on first lookup): look every one up once so the reference lists them all
with click.Context(_cli) as _ctx:
    for _name in _cli.list_commands(_ctx):
        _cli.get_command(_ctx, _name)

project = "geomotion"
author = "the geomotion authors"
copyright = "the geomotion authors"  # noqa: A001
release = geomotion.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
    "sphinx_click",
    "sphinx_gallery.gen_gallery",
    "myst_parser",
    "geomotion_notes",  # writes errata.rst and modelling_choices.rst from geomotion.studies.notes
    "geomotion_api",  # writes the API reference pages from the packages' __all__
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "tutorials"]  # the gallery sources; their pages are generated
templates_path = ["_templates"]

html_theme = "furo"
html_title = f"geomotion {release}"
html_static_path: list[str] = []

# offline: the pages' formulas are plain Unicode (no math role anywhere), so Sphinx never adds
# its MathJax script (a CDN asset) to a page

# autodoc, autosummary, numpydoc
autosummary_generate = True
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_typehints = "none"  # numpydoc's Parameters sections already give the types
autodoc_member_order = "bysource"
numpydoc_show_class_members = False  # class pages list their members through autodoc instead
numpydoc_class_members_toctree = False
numpydoc_validation_checks: set[str] = set()  # tests/api keeps the house docstring rules
numpydoc_xref_param_type = False

# sphinx-gallery: the tutorials execute during the build and keep their figures
sphinx_gallery_conf = {
    "examples_dirs": ["tutorials"],
    "gallery_dirs": ["tutorials_gallery"],
    "filename_pattern": r"/plot_",
    "ignore_pattern": r"__init__\.py",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "show_memory": False,
    "matplotlib_animations": False,
    "image_scrapers": ("geomotion_scraper", "matplotlib"),  # the library's figures, then pyplot's
    "abort_on_example_error": False,
    "only_warn_on_example_error": False,
    "reset_modules": ("matplotlib",),
    "capture_repr": ("_repr_html_", "__repr__"),
    "min_reported_time": 1,
    "write_computation_times": False,
}


def _escape_bars(app: object, ctx: object, lines: list[str]) -> None:
    """Show the click help's ``|g|`` (a norm) literally: reST reads ``|…|`` as a substitution."""
    lines[:] = [line.replace("|", r"\|") for line in lines]


def setup(app: object) -> None:
    """Connect the CLI reference's text hooks (the help is plain text, not reST)."""
    for part in ("description", "options", "arguments", "epilog"):
        app.connect(f"sphinx-click-process-{part}", _escape_bars)  # type: ignore[attr-defined]
