"""Safe output files: checked before the work starts, written whole or not at all.

Every file geomotion writes (figures, fits, sweep tables, reports) goes through this module:

* :func:`check_output_path` is called *before* a long computation and refuses a path that could
  not be written afterwards: an empty name, a directory, a parent that is a file, a folder that
  is not writable (read-only file systems included), an unknown figure format;
* :func:`atomic_write` and :func:`write_figure` write to a temporary file in the target's folder
  and rename it over the target, so an interruption or a full disk never leaves a partial or
  invalid file behind (``os.replace`` is atomic on POSIX and Windows); missing parent folders
  are created the same way for every command.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO, Any

from geomotion.errors import InvalidParameterError

__all__ = [
    "atomic_write",
    "check_output_path",
    "figure_formats",
    "write_figure",
]


def figure_formats() -> tuple[str, ...]:
    """The file suffixes matplotlib can write a figure to (``.png``, ``.pdf``, ``.svg``, …).

    Returns
    -------
    tuple of str
        Lower-case suffixes with the dot, sorted.
    """
    from matplotlib.backend_bases import FigureCanvasBase

    return tuple(sorted(f".{name}" for name in FigureCanvasBase.get_supported_filetypes()))


def check_output_path(
    path: str | os.PathLike[str],
    what: str,
    *,
    suffixes: Iterable[str] | None = None,
) -> Path:
    """Refuse an output path that could not be written; nothing is created.

    Parameters
    ----------
    path : str or path-like
        The file to be written later.
    what : str
        How the user named it, for the message (``"--plot"``, ``"out"``).
    suffixes : iterable of str, optional
        Allowed suffixes (with the dot, any case); default any.

    Returns
    -------
    Path
        ``path`` as a :class:`~pathlib.Path`.

    Raises
    ------
    InvalidParameterError
        Naming ``what`` and the reason: empty, a directory, an unknown suffix, a parent that is
        a file, or a folder (or existing file) that cannot be written.
    """
    text = os.fspath(path)
    if not text.strip():
        raise InvalidParameterError(f"{what} needs a file name, got an empty one")
    if "\x00" in text:
        raise InvalidParameterError(f"{what}: a file name cannot contain a NUL byte")
    target = Path(text)
    if target.is_dir():
        raise InvalidParameterError(f"{what} {text} is a folder, not a file")
    if suffixes is not None:
        allowed = tuple(s.lower() for s in suffixes)
        if target.suffix.lower() not in allowed:
            shown = ", ".join(s.lstrip(".") for s in allowed)
            got = f"'{target.suffix}'" if target.suffix else "no suffix"
            raise InvalidParameterError(
                f"{what} {text}: unknown format ({got}); use one of {shown}"
            )
    folder = _first_existing_ancestor(target.parent)
    if not folder.is_dir():
        raise InvalidParameterError(f"{what} {text}: {folder} is a file, not a folder")
    if not os.access(folder, os.W_OK | os.X_OK) or not _can_create_in(folder):
        raise InvalidParameterError(f"{what} {text}: cannot write in folder {folder}")
    if target.exists() and not os.access(target, os.W_OK):
        raise InvalidParameterError(f"{what} {text}: the file exists and is read-only")
    return target


def _can_create_in(folder: Path) -> bool:
    """Whether a file can really be created in ``folder`` (``os.access`` trusts root and /proc)."""
    try:
        fd, probe = tempfile.mkstemp(prefix=".geomotion-probe-", dir=folder)
    except OSError:
        return False
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(probe)
    return True


def _first_existing_ancestor(folder: Path) -> Path:
    probe = folder if str(folder) else Path(".")
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    return probe


@contextlib.contextmanager
def atomic_write(
    path: str | os.PathLike[str], mode: str = "w", *, encoding: str | None = "utf-8"
) -> Iterator[IO[Any]]:
    """Open a temporary file next to ``path``; on success it replaces ``path`` atomically.

    Parameters
    ----------
    path : str or path-like
        The final file; missing parent folders are created.
    mode : {'w', 'wb'}
        Text or binary.
    encoding : str or None
        Text encoding (ignored for ``'wb'``).

    Yields
    ------
    file object
        Write to it; it is flushed and fsync'd before the rename. On an exception (or
        Ctrl-C) the temporary file is removed and ``path`` is left as it was.
    """
    if mode not in ("w", "wb"):
        raise InvalidParameterError(f"atomic_write mode must be 'w' or 'wb', got {mode!r}")
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, temp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".part", dir=target.parent)
    try:
        os.chmod(temp, _file_mode(target))  # mkstemp makes 0600; give the usual permissions
        kwargs: dict[str, Any] = {} if mode == "wb" else {"encoding": encoding, "newline": ""}
        with os.fdopen(fd, mode, **kwargs) as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temp)
        raise


def _file_mode(target: Path) -> int:
    """The existing file's permissions, or those a new file gets (0666 less the umask)."""
    try:
        return target.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def write_figure(fig: Any, path: str | os.PathLike[str], *, dpi: int = 150) -> Path:
    """Save a Matplotlib figure atomically, in the format its suffix names.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or path-like
        The file (``.png``, ``.pdf``, ``.svg``, …; see :func:`figure_formats`).
    dpi : int
        Resolution of raster formats.

    Returns
    -------
    Path
        ``path``.
    """
    target = check_output_path(path, "figure", suffixes=figure_formats())
    with atomic_write(target, "wb") as handle:
        fig.savefig(handle, format=target.suffix.lstrip(".").lower(), dpi=dpi, bbox_inches="tight")
    return target
