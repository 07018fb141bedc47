"""The HTML report: runs the dissertation's studies and writes one self-contained page.

Each chapter's studies module lists its studies (``STUDIES``, each a
:class:`~geomotion.studies.section.Study`); :func:`geomotion.studies.all_studies` gathers them
in chapter order. Figures are embedded in ``index.html`` (base64 PNG) and also written beside it
under ``figures/``; every study's key numbers go to ``report.json``.
"""

from __future__ import annotations

import base64
import html
import json
import logging
import time
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from tqdm import tqdm

from geomotion.outputs import atomic_write
from geomotion.report_alongside import AlongsideStudies, run_study
from geomotion.report_figures import FigureRenderer
from geomotion.studies import all_studies
from geomotion.studies.notes import ERRATA, MODELLING_CHOICES
from geomotion.studies.section import Claim, Section, Study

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
.toc { list-style: none; padding-left: 1em; } .toc li { margin: .15em 0; }
.meta { color: #666; font-size: 0.9em; }
.incomplete { background: #fff3cd; border: 1px solid #e0b84c; padding: .5em .8em; }
.note { background: #f7f7f2; border-left: 4px solid #bb9; padding: .5em 1em; }
.reproduced { color: #1a7f37; } .reproduced-with-correction { color: #9a6700; }
.not-reproduced { color: #cf222e; font-weight: bold; }
"""


def render_html(
    sections: list[tuple[str, Section, float]],
    figures: dict[str, bytes],
    *,
    incomplete: str = "",
) -> str:
    """The report page.

    Parameters
    ----------
    sections : list of (str, Section, float)
        ``(chapter, section, seconds)`` in report order.
    figures : dict of str to bytes
        PNG data of every figure, keyed by its file stem.
    incomplete : str, optional
        Why the report stops early (e.g. it was interrupted); shown at the top of the page.

    Returns
    -------
    str
        A self-contained HTML page: contents, the scorecard of every checked dissertation claim,
        the sections by chapter, the modelling choices and the errata.
    """
    out = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        "<title>geomotion report</title>",
        f"<style>{_STYLE}</style></head><body>",
        "<h1>geomotion — reproduction of the dissertation's analyses</h1>",
        f"<p class='meta'>Generated {time.strftime('%Y-%m-%d %H:%M')} by geomotion. All numbers "
        "are SI (angles in rad unless marked).</p>",
        *(
            [f"<p class='incomplete'><b>Incomplete:</b> {html.escape(incomplete)}</p>"]
            if incomplete
            else []
        ),
        "<h2>Contents</h2><ul class='toc'>",
        "<li><a href='#scorecard'>Scorecard</a></li>",
    ]
    for i, (_chapter, section, _sec) in enumerate(sections):  # numbered as their headings
        out.append(f"<li>{i + 1}. <a href='#s{i}'>{html.escape(section.title)}</a></li>")
    out.append("<li><a href='#choices'>Modelling choices</a></li>")
    out.append("<li><a href='#errata'>Errata</a></li></ul>")
    out.extend(_scorecard(sections))
    chapter_shown = None
    for i, (chapter, section, seconds) in enumerate(sections):
        if chapter != chapter_shown:
            out.append(f"<h2>{html.escape(chapter)}</h2>")
            chapter_shown = chapter
        out.extend(_section(i, section, seconds, figures))
    out.append("<h2 id='choices'>Modelling choices</h2><ul>")
    out.extend(f"<li><b>{html.escape(k)}.</b> {html.escape(v)}</li>" for k, v in MODELLING_CHOICES)
    out.append("</ul><h2 id='errata'>Errata</h2><ul>")
    out.extend(f"<li><b>{html.escape(k)}.</b> {html.escape(v)}</li>" for k, v in ERRATA)
    out.append("</ul></body></html>")
    return "\n".join(out)


def _table(title: str, header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    """An HTML table whose cells are already HTML."""
    out = [f"<table><caption>{html.escape(title)}</caption><tr>"]
    out.extend(f"<th>{html.escape(str(h))}</th>" for h in header)
    out.append("</tr>")
    out.extend("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in rows)
    out.append("</table>")
    return out


def _claim_row(claim: Claim, link: str | None = None) -> list[str]:
    verdict = f"<span class='{claim.verdict.replace(' ', '-')}'>{html.escape(claim.verdict)}</span>"
    row = [
        html.escape(claim.statement),
        link or html.escape(claim.source),
        _format(claim.dissertation),
        _format(claim.ours),
        verdict,
    ]
    return [*row, html.escape(claim.note)]


_CLAIM_HEADER = ("claim", "where", "dissertation", "geomotion", "verdict", "note")


def _scorecard(sections: list[tuple[str, Section, float]]) -> list[str]:
    """Every section's claims in one table, each linking to its section."""
    rows = []
    for i, (_chapter, section, _sec) in enumerate(sections):
        for claim in section.claims:
            link = f"<a href='#s{i}'>{html.escape(claim.source)}</a>"
            rows.append(_claim_row(claim, link))
    counts = Counter(c.verdict for _ch, s, _t in sections for c in s.claims)
    tally = ", ".join(f"{n} {verdict}" for verdict, n in sorted(counts.items())) or "none yet"
    return [
        "<h2 id='scorecard'>Scorecard</h2>",
        f"<p>Every dissertation claim the report checks, with the verdict its section computes "
        f"({tally}).</p>",
        *_table("Dissertation claims and their verdicts", _CLAIM_HEADER, rows),
    ]


def _section(index: int, section: Section, seconds: float, figures: dict[str, bytes]) -> list[str]:
    """One section: title, timing, paragraphs, claims, tables, figures."""
    out = [
        f"<h3 id='s{index}'>{index + 1}. {html.escape(section.title)}</h3>",
        f"<p class='meta'>computed in {seconds:.1f} s</p>",
    ]
    out.extend(f"<p>{paragraph}</p>" for paragraph in section.paragraphs)
    if section.claims:
        rows = [_claim_row(c) for c in section.claims]
        out.extend(_table("Claims checked in this section", _CLAIM_HEADER, rows))
    for table in section.tables:
        cells = [[_format(c) for c in row] for row in table.rows]
        out.extend(_table(table.title, table.header, cells))
    for item in section.figures:
        data = base64.b64encode(figures[item.name]).decode("ascii")
        out.append(
            f"<figure><img alt='{html.escape(item.name)}' src='data:image/png;base64,{data}'>"
            f"<figcaption><b>{html.escape(item.name)}.</b> {html.escape(item.caption)}"
            "</figcaption></figure>"
        )
    out.append("<p class='meta'><a href='#'>back to the contents</a></p>")
    return out


def build_report(
    out_dir: Path,
    quick: bool = False,
    progress: bool = True,
    studies: list[Study] | None = None,
    vector: tuple[str, ...] = (),
    background_figures: bool = True,
    background_studies: bool = True,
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
    vector : tuple of {'pdf', 'svg'}
        Also write every figure in these vector formats beside its PNG (``figures/NAME.svg``).
    background_figures : bool
        Render the figures in a worker process while the next study runs
        (:mod:`geomotion.report_figures`; the same bytes either way).
    background_studies : bool
        Run the ``alongside`` studies in a worker process from the start, beside the others
        (:mod:`geomotion.report_alongside`; else each runs in this process, after the others).

    Returns
    -------
    (Path, dict)
        The written ``index.html`` and the numbers of every section.
    """
    matplotlib.use("Agg")

    entries = all_studies() if studies is None else studies
    out_dir.mkdir(parents=True, exist_ok=True)
    fig_dir = out_dir / "figures"
    fig_dir.mkdir(exist_ok=True)
    finished: dict[int, tuple[Section, float]] = {}  # by the study's place in ``entries``
    places = {id(entry): i for i, entry in enumerate(entries)}
    incomplete = ""
    with (  # the worker forks before any other thread (the bar's monitor) exists
        AlongsideStudies(
            [e for e in entries if e.alongside], quick, background_studies
        ) as alongside,
        FigureRenderer(fig_dir, vector, background=background_figures) as renderer,
    ):
        bar = tqdm(total=len(entries), desc="geomotion report", unit="study", disable=not progress)

        def finish(entry: Study, section: Section, seconds: float) -> None:
            for item in section.figures:
                renderer.submit(item.name, item.figure)  # written while the next study runs
            finished[places[id(entry)]] = (section, seconds)
            bar.update()
            log.info("%s done in %.1f s", section.title, seconds)

        try:
            for entry in entries:
                for done_beside in alongside.collect():
                    finish(*done_beside)
                if entry.alongside:
                    continue
                bar.set_postfix_str(entry.name)
                finish(entry, *run_study(entry, quick))
            bar.set_postfix_str(", ".join(e.name for e in entries if e.alongside))
            for done_beside in alongside.collect(wait=True):
                finish(*done_beside)
        except KeyboardInterrupt:  # keep what is done: write the report of the finished studies
            for done_beside in alongside.collect():
                finish(*done_beside)
            incomplete = f"interrupted after {len(finished)} of {len(entries)} studies"
        bar.close()
        figures = renderer.results()
    done = [(entries[i].chapter, *finished[i]) for i in sorted(finished)]
    numbers: dict[str, Any] = {
        section.title: {
            **section.numbers,
            "claims": [c.to_dict() for c in section.claims],
            "seconds": seconds,
        }
        for _chapter, section, seconds in done
    }
    index = out_dir / "index.html"
    with atomic_write(index) as handle:
        handle.write(render_html(done, figures, incomplete=incomplete))
    with atomic_write(out_dir / "report.json") as handle:
        handle.write(json.dumps(numbers, indent=2, allow_nan=False))
    if incomplete:
        raise KeyboardInterrupt(incomplete)
    return index, numbers
