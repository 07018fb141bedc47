"""Write the API reference pages from the public names (``__all__``) of geomotion's packages.

One page per package: the top level lists ``geomotion.__all__`` in an autosummary table (one
generated page per name); every other package is documented with ``automodule`` over its own
``__all__``. The pages go to ``docs/api`` (generated, ignored by git) before Sphinx reads them.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

__all__ = ["PACKAGES", "write_api", "setup"]

# the packages of the reference, in reading order, with one line on each
PACKAGES: list[tuple[str, str]] = [
    ("geomotion.robots", "Fixed-base robots from URDF files (Panda, UR5, your own)."),
    ("geomotion.mechanics", "Mechanisms from sympy bodies; locomotor chains, serpenoids, media."),
    ("geomotion.geometry", "Metric fields, Christoffel symbols, geodesics, ellipse fields."),
    ("geomotion.costs", "The costs of any fixed-base trajectory."),
    ("geomotion.planning", "Biased geodesics, baselines, ellipse grids, racetrack, tracking."),
    ("geomotion.locomotion", "Connections, curvature, frames, gaits, displacement, optimiser."),
    ("geomotion.impact", "The tethered puck: impulse model, energy ellipse, spring tether."),
    ("geomotion.jumping", "The jumping spider: phases, regimes, launch and sweeps."),
    ("geomotion.empirical", "Connections and power metrics fitted to data."),
]


def _documented_in(name: str, module: str) -> str | None:
    """The package page of :data:`PACKAGES` that documents top-level ``name``, if any."""
    package = ".".join(module.split(".")[:2])
    if package not in dict(PACKAGES):
        return None
    return package if name in importlib.import_module(package).__all__ else None


def _top_level() -> str:
    import geomotion as gm

    # names a package page documents link there (one description per object); the rest (the
    # systems, sweeps, trajectories, results and errors) get a page of their own
    linked, own = [], []
    for name in gm.__all__:
        if name in gm._SUBPACKAGES:
            continue
        package = _documented_in(name, gm._EXPORTS.get(name, "geomotion.errors"))
        if package is None:
            own.append(f"geomotion.{name}")
        else:
            linked.append(f"{package}.{name}")
    lines = [
        "``geomotion`` (top level)",
        "=========================",
        "",
        "``import geomotion as gm`` gives every chapter's front doors (``gm.__all__``). Most are",
        "documented in their package's page, linked from this table:",
        "",
        ".. autosummary::",
        "",
    ]
    lines += [f"   {name}" for name in linked]
    lines += [
        "",
        "The systems, sweeps, trajectories, the result protocol and the errors:",
        "",
        ".. autosummary::",
        "   :toctree: generated",
        "",
    ]
    lines += [f"   {name}" for name in own]
    return "\n".join(lines) + "\n"


def _package(module: str) -> str:
    importlib.import_module(module)  # fail early, with the import error, on a broken package
    title = f"``{module}``"
    return "\n".join([title, "=" * len(title), "", f".. automodule:: {module}", "   :members:", ""])


def _index() -> str:
    lines = [
        "API reference",
        "=============",
        "",
        "Generated from the numpydoc docstrings of the public names (``__all__``).",
        "",
        ".. toctree::",
        "   :maxdepth: 1",
        "",
        "   top_level",
    ]
    lines += [f"   {module.split('.')[-1]}" for module, _ in PACKAGES]
    lines += ["", ""]
    lines += [f"* :doc:`{module.split('.')[-1]}`: {text}" for module, text in PACKAGES]
    return "\n".join(lines) + "\n"


def write_api(folder: Path) -> None:
    """Write the reference pages into ``folder`` (files whose text is unchanged are kept)."""
    folder.mkdir(parents=True, exist_ok=True)
    pages = {"index.rst": _index(), "top_level.rst": _top_level()}
    pages.update({f"{m.split('.')[-1]}.rst": _package(m) for m, _ in PACKAGES})
    for name, text in pages.items():
        path = folder / name
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")


def _on_config(app: Any, config: Any) -> None:
    write_api(Path(app.srcdir) / "api")


def setup(app: Any) -> dict[str, Any]:
    """Register the generator with Sphinx."""
    app.connect("config-inited", _on_config)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
