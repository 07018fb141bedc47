"""The HTML report: runs the dissertation's studies and writes one self-contained page.

Each chapter's studies module lists its studies (``STUDIES``, each a
:class:`~geomotion.studies.section.Study`); :func:`geomotion.studies.all_studies` gathers them
in chapter order. Figures are embedded in ``index.html`` (base64 PNG) and also written beside it
under ``figures/``; every study's key numbers go to ``report.json``.
"""

from __future__ import annotations

import base64
import html
import io
import json
import logging
import time
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from tqdm import tqdm

from geomotion.studies import all_studies
from geomotion.studies.notes import ERRATA, MODELLING_CHOICES
from geomotion.studies.section import Section, Study

__all__ = ["build_report", "render_html"]

log = logging.getLogger(__name__)


def _format(value: Any) -> str:
    if isinstance(value, bool) or value is None:
        return html.escape(str(value))
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        v = float(value)
        if v == 0:
            return "0"
        if 1e-3 <= abs(v) < 1e5:
            return f"{v:.6g}"
        return f"{v:.4e}"
    return html.escape(str(value))


def _png(fig: Any) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=130, bbox_inches="tight")
    return buffer.getvalue()


_STYLE = """
body { font-family: -apple-system, 'Segoe UI', Helvetica, Arial, sans-serif; margin: 0 auto;
       max-width: 1100px; padding: 1.5em 2em; color: #222; line-height: 1.5; }
h1 { border-bottom: 2px solid #345; padding-bottom: .3em; }
h2 { margin-top: 2.2em; border-bottom: 1px solid #ccc; }
h3 { color: #345; }
table { border-collapse: collapse; margin: .8em 0 1.2em; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: .3em .7em; text-align: right; }
th { background: #eef2f6; } td:first-child, th:first-child { text-align: left; }
figure { margin: 1.2em 0; } figure img { max-width: 100%; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #444; margin-top: .4em; }
.toc li { margin: .15em 0; } .meta { color: #666; font-size: 0.9em; }
.note { background: #f7f7f2; border-left: 4px solid #bb9; padding: .5em 1em; }
"""


def render_html(sections: list[tuple[str, Section, float]], figures: dict[str, bytes]) -> str:
    """The report page for ``(chapter, section, seconds)`` triples and encoded figures."""
    out = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        "<title>geomotion report</title>",
        f"<style>{_STYLE}</style></head><body>",
        "<h1>geomotion — reproduction of the dissertation's analyses</h1>",
        f"<p class='meta'>Generated {time.strftime('%Y-%m-%d %H:%M')} by geomotion. All numbers "
        "are SI (angles in rad unless marked).</p>",
        "<h2>Contents</h2><ol class='toc'>",
    ]
    for i, (_chapter, section, _sec) in enumerate(sections):
        out.append(f"<li><a href='#s{i}'>{html.escape(section.title)}</a></li>")
    out.append("<li><a href='#choices'>Modelling choices</a></li>")
    out.append("<li><a href='#errata'>Errata</a></li></ol>")
    chapter_shown = None
    for i, (chapter, section, seconds) in enumerate(sections):
        if chapter != chapter_shown:
            out.append(f"<h2>{html.escape(chapter)}</h2>")
            chapter_shown = chapter
        out.append(f"<h3 id='s{i}'>{html.escape(section.title)}</h3>")
        out.append(f"<p class='meta'>computed in {seconds:.1f} s</p>")
        for paragraph in section.paragraphs:
            out.append(f"<p>{paragraph}</p>")
        for table in section.tables:
            out.append(f"<table><caption>{html.escape(table.title)}</caption><tr>")
            out.extend(f"<th>{html.escape(str(h))}</th>" for h in table.header)
            out.append("</tr>")
            for row in table.rows:
                out.append("<tr>" + "".join(f"<td>{_format(c)}</td>" for c in row) + "</tr>")
            out.append("</table>")
        for item in section.figures:
            data = base64.b64encode(figures[item.name]).decode("ascii")
            out.append(
                f"<figure><img alt='{html.escape(item.name)}' src='data:image/png;base64,{data}'>"
                f"<figcaption><b>{html.escape(item.name)}.</b> {html.escape(item.caption)}"
                "</figcaption></figure>"
            )
    out.append("<h2 id='choices'>Modelling choices</h2><ul>")
    out.extend(f"<li><b>{html.escape(k)}.</b> {html.escape(v)}</li>" for k, v in MODELLING_CHOICES)
    out.append("</ul><h2 id='errata'>Errata</h2><ul>")
    out.extend(f"<li><b>{html.escape(k)}.</b> {html.escape(v)}</li>" for k, v in ERRATA)
    out.append("</ul></body></html>")
    return "\n".join(out)


def build_report(
    out_dir: Path,
    quick: bool = False,
    progress: bool = True,
    studies: list[Study] | None = None,
) -> tuple[Path, dict[str, Any]]:
    """Run the studies and write ``index.html``, ``figures/*.png`` and ``report.json``.

    Parameters
    ----------
    out_dir : Path
    quick : bool
        Lower resolutions (a smoke test of the whole pipeline).
    progress : bool
        Show a tqdm progress bar on stderr.
    studies : list of Study, optional
        Defaults to :func:`geomotion.studies.all_studies`.

    Returns
    -------
    (Path, dict)
        The written ``index.html`` and the numbers of every section.
    """
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    entries = all_studies() if studies is None else studies
    out_dir.mkdir(parents=True, exist_ok=True)
    fig_dir = out_dir / "figures"
    fig_dir.mkdir(exist_ok=True)
    done: list[tuple[str, Section, float]] = []
    figures: dict[str, bytes] = {}
    numbers: dict[str, Any] = {}
    bar = tqdm(entries, desc="geomotion report", unit="study", disable=not progress)
    for entry in bar:
        bar.set_postfix_str(entry.name)
        start = time.perf_counter()
        section = entry.run(quick=quick)
        seconds = time.perf_counter() - start
        for item in section.figures:
            data = _png(item.figure)
            figures[item.name] = data
            (fig_dir / f"{item.name}.png").write_bytes(data)
            plt.close(item.figure)
        done.append((entry.chapter, section, seconds))
        numbers[section.title] = {**section.numbers, "seconds": seconds}
        log.info("%s done in %.1f s", section.title, seconds)
    index = out_dir / "index.html"
    index.write_text(render_html(done, figures), encoding="utf-8")
    (out_dir / "report.json").write_text(json.dumps(numbers, indent=2, allow_nan=False))
    return index, numbers
