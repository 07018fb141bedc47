"""The resumable table of a sweep: one CSV file, locked, appended point by point.

:func:`geomotion.sweeps.run_sweep` keeps its results in a :class:`SweepTable`:

* **while the sweep runs** every finished point is appended to the CSV at once, as one line
  written by a single ``write`` call on a file opened for appending (a row is never half
  written by an interruption), and the file is fsync'd every :data:`SYNC_ROWS` rows or
  :data:`SYNC_SECONDS` seconds, and when the sweep stops for any reason. An interrupted or
  killed sweep therefore leaves a valid table of the points it finished, in the order they
  finished;
* **when the sweep completes** the table is rewritten atomically (a temporary file renamed over
  it, :func:`geomotion.outputs.atomic_write`) in grid order, with the columns in order of first
  appearance over the grid-ordered rows: an interrupted-then-resumed sweep gives the same bytes
  as an uninterrupted one (when every row has the same columns, as a jump sweep's do), whatever
  the executor and the order the points finished in;
* **one writer at a time**: a lock file ``<table>.lock`` next to the table is held with an
  operating-system lock (``fcntl.lockf``; ``msvcrt.locking`` on Windows) for the whole sweep.
  A second sweep on the same table is refused with one line naming the process that holds it. The
  operating system drops the lock when its process dies, however it dies, so the lock file a
  killed sweep leaves behind never blocks the next run (it is reused);
* **a damaged table is never reused**: :func:`read_rows` refuses binary data, a missing header,
  a truncated last row, missing or extra fields and malformed CSV, naming the row (the header is
  row 1, so rows are the file's line numbers).

The lock is a POSIX record lock (``fcntl.lockf``): it belongs to the sweep's own process, so
the local worker processes it forks do not hold it, and it works on NFS.

Cells are kept as the text they were written as, so a resumed row is written back byte for
byte; :func:`parse_cell` turns a cell into ``int``, ``float``, ``bool``, ``None`` or ``str``.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import re
import socket
import threading
import time
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from geomotion.errors import InvalidParameterError
from geomotion.outputs import atomic_write

__all__ = [
    "SYNC_ROWS",
    "SYNC_SECONDS",
    "SweepTable",
    "cell_text",
    "parse_cell",
    "read_rows",
    "table_row_error",
]

SYNC_ROWS = 64
"""Rows appended between two fsyncs of a running sweep's table."""

SYNC_SECONDS = 2.0
"""Seconds between two fsyncs of a running sweep's table (whichever comes first)."""

_BINARY = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")


def cell_text(value: Any) -> str:
    """The CSV text of one value of a sweep row (as :mod:`csv` writes it).

    Parameters
    ----------
    value : bool, int, float, str, None, or any JSON-serialisable value
        NumPy scalars are written as Python numbers, other objects as JSON.

    Returns
    -------
    str
        ``""`` for ``None``, ``"True"``/``"False"`` for booleans, ``repr`` of floats.
    """
    if value is None:
        return ""
    if isinstance(value, bool | np.bool_):
        return str(bool(value))
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        return str(float(value))
    if isinstance(value, str):
        return value
    return json.dumps(value, default=float)


def parse_cell(text: str) -> Any:
    """A CSV cell of a sweep table as a value: ``int``, ``float``, ``bool``, ``None`` or ``str``.

    Parameters
    ----------
    text : str
        The cell.

    Returns
    -------
    int, float, bool, None or str
        ``None`` for an empty cell.
    """
    if text in ("True", "False"):
        return text == "True"
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def table_row_error(path: str | os.PathLike[str], row: int, problem: str) -> InvalidParameterError:
    """The one-line error for a damaged row of a sweep table (it is not reused).

    Parameters
    ----------
    path : str or path-like
        The table.
    row : int
        The row's number in the file (the header is row 1).
    problem : str
        What is wrong with it.

    Returns
    -------
    InvalidParameterError
        To be raised.
    """
    return InvalidParameterError(
        f"{path}, row {row}: {problem}; a damaged table is not reused (repair or delete that "
        "row, or write the sweep to another file)"
    )


def _row_of(data: bytes, offset: int) -> int:
    return data[:offset].count(b"\n") + 1


def _text(path: Path, data: bytes) -> str:
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        byte = data[exc.start]
        raise table_row_error(
            path, _row_of(data, exc.start), f"binary data (byte 0x{byte:02x})"
        ) from None
    found = _BINARY.search(text)
    if found:
        offset = len(text[: found.start()].encode("utf-8"))
        byte = ord(found.group())
        raise table_row_error(path, _row_of(data, offset), f"binary data (byte 0x{byte:02x})")
    return text


def _check_header(path: Path, header: list[str], required: Sequence[str]) -> None:
    missing = [name for name in required if name not in header]
    if missing or any(not name for name in header) or len(set(header)) != len(header):
        shown = ",".join(header)[:60]
        raise table_row_error(
            path, 1, f"no header naming the columns {', '.join(required)}, … (got {shown!r})"
        )


def read_rows(
    path: str | os.PathLike[str], required: Sequence[str] = ("key", "seed")
) -> tuple[list[str], list[tuple[int, dict[str, str]]]]:
    """The header and the rows of a sweep table, as text, after structural checks.

    Parameters
    ----------
    path : str or path-like
        A table written by :func:`geomotion.sweeps.run_sweep` (an empty file has no rows).
    required : sequence of str
        Columns the header must name.

    Returns
    -------
    header : list of str
        The column names.
    rows : list of (int, dict of str to str)
        Each row's number in the file (the header is row 1) and its cells by column.

    Raises
    ------
    InvalidParameterError
        Naming the row: binary data, no header, a truncated last row, missing or extra fields,
        an empty line, malformed CSV.
    """
    where = Path(path)
    data = where.read_bytes()
    if not data:
        return [], []
    text = _text(where, data)
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
    records: list[tuple[int, list[str]]] = []
    start = 1
    try:
        for record in reader:
            records.append((start, record))
            start = reader.line_num + 1
    except csv.Error as exc:
        raise table_row_error(where, start, f"malformed CSV ({exc})") from None
    header = records[0][1]
    _check_header(where, header, required)
    rows = []
    for number, record in records[1:]:
        last = number == records[-1][0]
        if last and not text.endswith("\n"):
            raise table_row_error(where, number, "truncated (the file ends inside this row)")
        if not record:
            raise table_row_error(where, number, "an empty line")
        if len(record) != len(header):
            kind = "missing" if len(record) < len(header) else "extra"
            raise table_row_error(
                where, number, f"{len(record)} fields, the header has {len(header)} ({kind} fields)"
            )
        rows.append((number, dict(zip(header, record, strict=True))))
    return header, rows


def _line(cells: Iterable[str]) -> str:
    buffer = io.StringIO()
    csv.writer(buffer).writerow(list(cells))
    return buffer.getvalue()


def _columns(rows: Iterable[Mapping[str, str]], start: Sequence[str] = ()) -> list[str]:
    columns = list(start)
    seen = set(columns)
    for row in rows:
        for key in row:
            if key not in seen:
                seen.add(key)
                columns.append(key)
    return columns


_HELD: set[str] = set()
"""Lock files held by this process (a POSIX lock does not exclude its own process)."""
_HELD_GUARD = threading.Lock()


def _try_lock(fd: int) -> bool:
    """Take an exclusive POSIX record lock (``fcntl.lockf``) on ``fd`` without waiting.

    A record lock belongs to this process alone: worker processes forked while it is held do
    not inherit it, and it goes when the process dies, however it dies.
    """
    try:
        import fcntl
    except ImportError:  # pragma: no cover - Windows
        import msvcrt

        try:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)  # type: ignore[attr-defined]
        except OSError:
            return False
        return True
    try:
        fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return False
    return True


class SweepTable:
    """The CSV file of one running sweep: locked, appended row by row, canonicalised at the end.

    Use it as a context manager: entering takes the lock (refusing if another sweep holds it),
    leaving fsyncs the rows appended and releases the lock.

    Parameters
    ----------
    path : str or path-like
        The table; missing parent folders are created. The lock is ``<path>.lock``.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self.lock_path = self.path.with_name(self.path.name + ".lock")
        self.header: list[str] = []
        self.rows: list[dict[str, str]] = []
        self._lock: int | None = None
        self._held = ""
        self._fd: int | None = None
        self._unsynced = 0
        self._synced_at = time.monotonic()

    def __enter__(self) -> SweepTable:
        """Take the lock.

        Returns
        -------
        SweepTable
            ``self``.
        """
        self._acquire()
        return self

    def __exit__(self, *exc: object) -> None:
        """Fsync what was appended, close the table and release the lock.

        Parameters
        ----------
        *exc : object
            The exception being raised, if any (it propagates).
        """
        try:
            self.sync()
        finally:
            self._close()
            self._release()

    def _acquire(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        name = os.path.realpath(self.lock_path)
        with _HELD_GUARD:
            if name in _HELD:
                raise InvalidParameterError(
                    f"{self.path} is being written by another sweep of this process; wait for "
                    "it to finish or write to another file"
                )
            _HELD.add(name)
        try:
            self._lock_file()
        except BaseException:
            with _HELD_GUARD:
                _HELD.discard(name)
            raise
        self._held = name

    def _lock_file(self) -> None:
        while True:
            try:
                fd = os.open(self.lock_path, os.O_RDWR | os.O_CREAT, 0o644)
            except OSError as exc:
                raise InvalidParameterError(
                    f"cannot create the lock file {self.lock_path}: {exc.strerror}"
                ) from None
            if not _try_lock(fd):
                holder = os.read(fd, 200).decode("utf-8", "replace").strip() or "unknown process"
                os.close(fd)
                raise InvalidParameterError(
                    f"{self.path} is being written by another sweep ({holder}, lock "
                    f"{self.lock_path.name}); wait for it to finish or write to another file"
                )
            with contextlib.suppress(FileNotFoundError):
                if os.path.samestat(os.fstat(fd), os.stat(self.lock_path)):
                    break  # the file we locked is still the lock file
            os.close(fd)  # another sweep released and removed it meanwhile: start again
        stamp = time.strftime("%Y-%m-%d %H:%M:%S")
        os.ftruncate(fd, 0)
        os.write(fd, f"process {os.getpid()} on {socket.gethostname()} since {stamp}\n".encode())
        self._lock = fd

    def _release(self) -> None:
        if self._lock is None:
            return
        with contextlib.suppress(OSError):
            os.unlink(self.lock_path)  # while still locked: nobody else can be holding it
        os.close(self._lock)
        self._lock = None
        with _HELD_GUARD:
            _HELD.discard(self._held)

    def load(self, required: Sequence[str] = ("key", "seed")) -> list[tuple[int, dict[str, str]]]:
        """Read the rows already in the table (none if it does not exist yet).

        Parameters
        ----------
        required : sequence of str
            Columns the header must name.

        Returns
        -------
        list of (int, dict of str to str)
            As :func:`read_rows`; they become the table's first rows.
        """
        if not self.path.exists():
            return []
        try:
            self.header, rows = read_rows(self.path, required)
        except OSError as exc:
            raise InvalidParameterError(
                f"cannot read the table {self.path}: {exc.strerror or exc}"
            ) from None
        self.rows = [cells for _, cells in rows]
        return rows

    def append(self, row: Mapping[str, Any]) -> dict[str, str]:
        """Append one finished point (written at once; fsync'd in batches).

        Parameters
        ----------
        row : mapping
            Column name to value (:func:`cell_text` gives its text).

        Returns
        -------
        dict of str to str
            The row's cells as written.
        """
        cells = {key: cell_text(value) for key, value in row.items()}
        self.rows.append(cells)
        try:
            if self.header and set(cells) <= set(self.header):
                if self._fd is None:
                    self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)
                self._write(_line(cells.get(name, "") for name in self.header).encode("utf-8"))
            else:  # the first row, or new columns: rewrite the table with the wider header
                self._close()
                self._rewrite(self.rows, _columns([cells], self.header))
                self.header = _columns([cells], self.header)
        except BaseException:
            self.rows.pop()
            raise
        self._unsynced += 1
        if self._unsynced >= SYNC_ROWS or time.monotonic() - self._synced_at >= SYNC_SECONDS:
            self.sync()
        return cells

    def _write(self, data: bytes) -> None:
        assert self._fd is not None
        size = os.fstat(self._fd).st_size
        try:
            done = 0
            while done < len(data):
                done += os.write(self._fd, data[done:])
        except OSError:
            with contextlib.suppress(OSError):
                os.ftruncate(self._fd, size)  # never leave a partial row behind
            raise

    def sync(self) -> None:
        """Fsync the rows appended so far."""
        if self._fd is not None and self._unsynced:
            os.fsync(self._fd)
        self._unsynced = 0
        self._synced_at = time.monotonic()

    def _close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def _rewrite(self, rows: Sequence[Mapping[str, str]], header: Sequence[str]) -> None:
        with atomic_write(self.path, "w") as handle:
            handle.write(_line(header))
            for cells in rows:
                handle.write(_line(cells.get(name, "") for name in header))

    def finish(self, rows: Sequence[Mapping[str, str]]) -> None:
        """Rewrite the table atomically with ``rows`` in this order (the completed sweep).

        Parameters
        ----------
        rows : sequence of mapping of str to str
            Every row's cells, in grid order; the columns are ordered by first appearance.
        """
        self._close()
        self.header = _columns(rows)
        self.rows = [dict(cells) for cells in rows]
        self._rewrite(self.rows, self.header)
        self._unsynced = 0
