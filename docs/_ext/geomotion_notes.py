"""Write the errata and modelling-choices pages from ``geomotion.studies.notes``.

The report shows the same lists, so the site cannot drift from it: the pages are regenerated on
every build (into ``docs/_generated``, which git ignores) before Sphinx reads its sources.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

__all__ = ["rst_text", "write_notes", "setup"]

_SPECIAL = re.compile(r"([\\*`|_\[\]<>])")


def rst_text(text: str) -> str:
    """Escape ``text`` so reStructuredText shows it literally (no markup is inferred)."""
    return _SPECIAL.sub(r"\\\1", text)


def _page(title: str, intro: str, entries: list[tuple[str, str]]) -> str:
    lines = [title, "=" * len(title), "", intro, ""]
    for name, text in entries:
        heading = rst_text(name)
        lines += [heading, "-" * len(heading), "", rst_text(text), ""]
    return "\n".join(lines)


def write_notes(folder: Path) -> list[Path]:
    """Write ``errata.rst`` and ``modelling_choices.rst`` into ``folder``; return their paths."""
    from geomotion.studies.notes import ERRATA, MODELLING_CHOICES

    folder.mkdir(parents=True, exist_ok=True)
    pages = {
        "errata.rst": _page(
            "Errata",
            "Corrections to the dissertation's printed equations and values, as the report lists "
            "them (generated from ``geomotion.studies.notes.ERRATA``).",
            ERRATA,
        ),
        "modelling_choices.rst": _page(
            "Modelling choices",
            "Conventions and choices the dissertation leaves open, as the report lists them "
            "(generated from ``geomotion.studies.notes.MODELLING_CHOICES``).",
            MODELLING_CHOICES,
        ),
    }
    written = []
    for name, text in pages.items():
        path = folder / name
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")  # untouched files keep Sphinx's cache valid
        written.append(path)
    return written


def _on_config(app: Any, config: Any) -> None:
    write_notes(Path(app.srcdir) / "_generated")


def setup(app: Any) -> dict[str, Any]:
    """Register the generator with Sphinx."""
    app.connect("config-inited", _on_config)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
