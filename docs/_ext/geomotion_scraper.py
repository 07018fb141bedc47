"""A sphinx-gallery image scraper for the figures geomotion's plot functions return.

The library draws on ``matplotlib.figure.Figure`` objects that pyplot does not manage (so a
plot function never opens a window or leaks a figure), which sphinx-gallery's own matplotlib
scraper cannot see. After each code block this scraper saves every such figure the example
holds in a variable (``fig = plot_plan(...)``), or an axes' figure, that it has not saved
before. It runs before the matplotlib scraper, which saves (and closes) pyplot's figures.
"""

from __future__ import annotations

from typing import Any

__all__ = ["returned_figures"]  # sphinx-gallery finds it through _get_sg_image_scraper

_SEEN: dict[str, set[int]] = {}


def _figures(namespace: dict[str, Any]) -> list[Any]:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    found = []
    for value in namespace.values():
        if isinstance(value, Axes):
            value = value.figure
        if isinstance(value, Figure) and value not in found:
            found.append(value)
    return found


def returned_figures(block: Any, block_vars: dict[str, Any], gallery_conf: dict[str, Any]) -> str:
    """Save the new figures of the example's namespace; return their reST."""
    import matplotlib.pyplot as plt
    from sphinx_gallery.scrapers import figure_rst

    seen = _SEEN.setdefault(block_vars["src_file"], set())
    if block_vars.get("image_path_iterator") is None:
        return ""
    seen.update(id(plt.figure(n)) for n in plt.get_fignums())  # the matplotlib scraper's
    paths = []
    for fig in _figures(block_vars["example_globals"]):
        if id(fig) in seen:
            continue
        seen.add(id(fig))
        path = next(block_vars["image_path_iterator"])
        fig.savefig(path, dpi=100)
        paths.append(path)
    return figure_rst(paths, gallery_conf["src_dir"])


def _get_sg_image_scraper() -> Any:
    """The scraper, for ``image_scrapers = ("geomotion_scraper", …)`` (a picklable setting)."""
    return returned_figures
