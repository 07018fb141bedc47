"""The report's figures rendered to PNG in a background process, beside the next study.

Rendering a figure (``savefig`` at 130 dpi with a tight bounding box) takes 0.3–1 s on this
machine, some 30 s for the report's 41 figures — time the main process would otherwise spend
before it starts the next study. :class:`FigureRenderer` pickles each finished figure (≈ 20 ms),
closes it, and lets one worker process render and write it (PNG, and the vector formats asked
for) while the main process computes on. The bytes are identical to rendering in place (a
pickled figure is the same figure; tested).

Once the studies are done (:meth:`FigureRenderer.results`), the main process no longer waits
idle for the worker's queue: it renders the figures the worker has not started, last first,
while the worker works from the front. Each figure is *claimed* before it is rendered, by
creating a file named after it (``O_EXCL``) in a private folder, so exactly one of the two
renders it; no future is cancelled.

The worker ignores Ctrl-C (:func:`~geomotion.sweep_executors.init_local_worker`): an
interrupted report still gets every figure of the studies it finished. Where no worker can be
started or a figure cannot be pickled, that figure is rendered in the main process.
"""

from __future__ import annotations

import io
import os
import pickle
import shutil
import tempfile
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from geomotion.outputs import atomic_write

__all__ = ["FIGURE_DPI", "FigureRenderer", "render_figure"]

#: resolution of the report's PNG figures, dots per inch
FIGURE_DPI = 130


def render_figure(figure: Any, folder: Path, name: str, vector: tuple[str, ...] = ()) -> bytes:
    """Write ``folder/NAME.png`` (and ``NAME.<kind>`` for each vector format); return the PNG.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
    folder : Path
        The report's ``figures`` folder (it exists).
    name : str
        File stem.
    vector : tuple of {'pdf', 'svg'}
        Vector formats written beside the PNG.

    Returns
    -------
    bytes
        The PNG file's content.
    """
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=FIGURE_DPI, bbox_inches="tight")
    data = buffer.getvalue()
    with atomic_write(folder / f"{name}.png", "wb") as handle:
        handle.write(data)
    for kind in vector:
        with atomic_write(folder / f"{name}.{kind}", "wb") as handle:
            figure.savefig(handle, format=kind, bbox_inches="tight")
    return data


def _claim(claims: str | None, name: str) -> bool:
    """Whether this process may render ``name``: True once, for the first that asks."""
    if claims is None:
        return True
    try:
        os.close(os.open(os.path.join(claims, name), os.O_CREAT | os.O_EXCL | os.O_WRONLY))
    except FileExistsError:
        return False
    except OSError:
        return True  # the folder is gone (the renderer closed): nobody else renders it
    return True


def _render_pickled(
    pickled: bytes, folder: str, name: str, vector: tuple[str, ...], claims: str | None = None
) -> bytes | None:
    """The worker's side of :meth:`FigureRenderer.submit`; None if the figure was claimed."""
    if not _claim(claims, name):
        return None  # the main process renders it
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure = pickle.loads(pickled)  # noqa: S301 (our own figure, from our own process)
    try:
        return render_figure(figure, Path(folder), name, vector)
    finally:
        plt.close(figure)


class FigureRenderer:
    """Render figures in one background process; collect their PNGs by name.

    Parameters
    ----------
    folder : Path
        Where the files go (it exists).
    vector : tuple of {'pdf', 'svg'}
        Vector formats written beside each PNG.
    background : bool
        Use a worker process (else every figure is rendered at :meth:`submit`).
    """

    def __init__(self, folder: Path, vector: tuple[str, ...] = (), background: bool = True):
        self.folder, self.vector = folder, tuple(vector)
        self._done: dict[str, bytes] = {}
        self._pending: dict[str, tuple[Future[bytes | None], bytes]] = {}
        self._pool: ProcessPoolExecutor | None = None
        self._claims: str | None = None
        #: names of the figures this process rendered (the rest the worker did)
        self.rendered_here: list[str] = []
        if background:
            from geomotion.sweep_executors import init_local_worker

            try:
                self._claims = tempfile.mkdtemp(prefix="geomotion-figures-")
                self._pool = ProcessPoolExecutor(
                    max_workers=1, initializer=init_local_worker, initargs=(os.getpid(),)
                )
            except (OSError, ValueError):
                self._pool = None

    def submit(self, name: str, figure: Any) -> None:
        """Render ``figure`` as ``name`` (in the background when possible) and close it.

        Parameters
        ----------
        name : str
            File stem, unique in the report.
        figure : matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        try:
            if self._pool is not None:
                try:
                    pickled = pickle.dumps(figure)
                    future = self._pool.submit(
                        _render_pickled, pickled, str(self.folder), name, self.vector, self._claims
                    )
                    self._pending[name] = (future, pickled)
                    return
                except (pickle.PicklingError, TypeError, AttributeError, BrokenProcessPool):
                    pass  # rendered here instead
            self._done[name] = render_figure(figure, self.folder, name, self.vector)
            self.rendered_here.append(name)
        finally:
            plt.close(figure)

    def results(self) -> dict[str, bytes]:
        """Wait for every submitted figure; the PNG of each by name.

        Meanwhile this process renders, last first, the figures the worker has not started
        (module docstring); a figure whose worker died is rendered here from its pickle.

        Returns
        -------
        dict of str to bytes
        """
        for name in reversed(list(self._pending)):
            future, pickled = self._pending[name]
            if not future.done() and _claim(self._claims, name):
                self._render_here(name, pickled)
        for name, (future, pickled) in list(self._pending.items()):
            if name not in self._done:
                try:
                    data = future.result()
                except BrokenProcessPool:
                    data = None
                if data is None:  # its worker died before it (a claim needs no retry here)
                    self._render_here(name, pickled)
                else:
                    self._done[name] = data
            del self._pending[name]
        return dict(self._done)

    def _render_here(self, name: str, pickled: bytes) -> None:
        data = _render_pickled(pickled, str(self.folder), name, self.vector)
        assert data is not None  # no claims folder given: always rendered
        self._done[name] = data
        self.rendered_here.append(name)

    def close(self) -> None:
        """Stop the worker (after the figures submitted so far are written)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None
        if self._claims is not None:
            shutil.rmtree(self._claims, ignore_errors=True)
            self._claims = None

    def __enter__(self) -> FigureRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
