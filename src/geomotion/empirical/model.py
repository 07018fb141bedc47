"""The fitted system of ch. 7: :class:`EmpiricalFit`, its connection, and its file format.

:class:`EmpiricalFit` holds a connection and a power metric fitted on a shape grid
(:mod:`geomotion.empirical.fit`), turns them into a
:class:`~geomotion.locomotion.TabulatedConnection` and saves / loads them (JSON or NPZ, see
:meth:`EmpiricalFit.save`).
"""

from __future__ import annotations

import json
import os
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SpecificationError
from geomotion.limits import check_file_size
from geomotion.locomotion.connection import TabulatedConnection
from geomotion.results import ClosedForm, format_summary

__all__ = ["FIT_FORMAT", "MAX_FIT_FILE_BYTES", "EmpiricalFit"]

#: the ``format`` tag of a saved fit
FIT_FORMAT = "geomotion-empirical-fit"
#: largest fit file :meth:`EmpiricalFit.load` reads (``GEOMOTION_MAX_FIT_FILE_BYTES``): 512 MiB,
#: far above the 1000 × 1000 grid of ``--grid 1000`` (about 100 MB as JSON)
MAX_FIT_FILE_BYTES = 512 * 2**20
_VERSION = 1


@dataclass(frozen=True, eq=False)
class EmpiricalFit(ClosedForm):
    """A connection and power metric fitted on a shape grid from test motions.

    Attributes
    ----------
    axes : tuple of ndarray
        Grid axes, one per shape variable ('ij' indexing).
    connection : ndarray, shape=grid + (3, n)
        Fitted A, rows x, y, θ (``ξ = −A α̇``).
    metric : ndarray, shape=grid + (n, n)
        Fitted power metric M_p (``P² = α̇ᵀ M_p α̇``), or the identity where
        ``metric_source == "identity"`` (no power data).
    connection_samples, power_samples : int
        Samples used.
    connection_residual_rms : tuple of float
        RMS of ``ξ − (−A(α) α̇)`` (x, y, θ) over the samples inside the grid, A interpolated.
    power_residual_rms : float or None
        RMS of ``P − √(dαᵀ M_p(α) dα)/dt`` over the power samples inside the grid.
    metric_clipped_nodes : int
        Nodes whose fitted metric needed its eigenvalues raised to be positive definite.
    bandwidth : tuple of float
        Kernel width per axis.
    degree : int
        Local polynomial degree.
    metric_source : str
        ``"power"`` (fitted) or ``"identity"``.
    comments : tuple of str
        Provenance: the comment lines of the data (e.g. ``SYNTHETIC ...``).
    """

    axes: tuple[FloatArray, ...]
    connection: FloatArray
    metric: FloatArray
    connection_samples: int
    power_samples: int
    connection_residual_rms: tuple[float, ...]
    power_residual_rms: float | None
    metric_clipped_nodes: int
    bandwidth: tuple[float, ...]
    degree: int
    metric_source: str = "power"
    comments: tuple[str, ...] = field(default=())

    @property
    def dim(self) -> int:
        """Number of shape variables."""
        return len(self.axes)

    @property
    def synthetic(self) -> bool:
        """Whether the data say they are synthetic (a comment line starting ``SYNTHETIC``)."""
        return any(c.upper().startswith("SYNTHETIC") for c in self.comments)

    def connection_field(self, name: str = "empirical") -> TabulatedConnection:
        """The fit as a connection (kind viscous, frame "empirical").

        Parameters
        ----------
        name : str
            The connection's name.

        Returns
        -------
        TabulatedConnection
            With ``provenance["empirical"]`` holding :meth:`scalars`.
        """
        summary = self.scalars()
        return TabulatedConnection(
            self.axes,
            self.connection,
            self.metric,
            name=name,
            frame="empirical",
            kind="viscous",
            shape_labels=tuple(f"α{k + 1}" for k in range(self.dim)),
            provenance={"empirical": summary},
        )

    @property
    def message(self) -> str:
        """How the fit was obtained.

        Returns
        -------
        str
        """
        return f"local polynomial least squares (degree {self.degree}) on the shape grid"

    def summary(self) -> str:
        """A few lines: grid, samples and residuals.

        Returns
        -------
        str
        """
        return format_summary("EmpiricalFit", self.scalars())

    def scalars(self) -> dict[str, Any]:
        """The scalars of :meth:`to_dict` (no grids): the ``fit --json`` document.

        Returns
        -------
        dict
            ``grid``, ``shape_range``, sample counts, residuals, bandwidth, degree,
            ``metric_source``, ``synthetic``, ``comments``.
        """
        return {
            "grid": [len(a) for a in self.axes],
            "shape_range": [[float(a[0]), float(a[-1])] for a in self.axes],
            "connection_samples": self.connection_samples,
            "power_samples": self.power_samples,
            "connection_residual_rms": list(self.connection_residual_rms),
            "power_residual_rms": self.power_residual_rms,
            "metric_clipped_nodes": self.metric_clipped_nodes,
            "bandwidth": list(self.bandwidth),
            "degree": self.degree,
            "metric_source": self.metric_source,
            "synthetic": self.synthetic,
            "comments": list(self.comments),
        }

    def to_dict(self) -> dict[str, Any]:
        """Everything as plain lists and numbers (the JSON file's content).

        Returns
        -------
        dict
        """
        return {
            "format": FIT_FORMAT,
            "version": _VERSION,
            **self.scalars(),
            "axes": [a.tolist() for a in self.axes],
            "connection": self.connection.tolist(),
            "metric": self.metric.tolist(),
        }

    def save(self, path: str | Path) -> Path:
        """Write the fit to ``path``: ``.npz`` → NumPy archive, anything else → JSON.

        The JSON file is :meth:`to_dict` (``format: "geomotion-empirical-fit"``, ``version``,
        ``axes`` as lists, ``connection`` nested ``grid × 3 × n``, ``metric`` nested
        ``grid × n × n``, and the scalars). The NPZ archive holds arrays ``axis0, axis1, ...``,
        ``connection``, ``metric`` and ``meta``, a JSON string of the scalars.

        Parameters
        ----------
        path : str or Path
            The file.

        Returns
        -------
        Path
            ``path``.

        Raises
        ------
        InvalidParameterError
            If the fit holds a non-finite number (nothing is written).
        OSError
            If the file cannot be written; an existing file is then left as it was (the fit is
            written to a temporary file in the same folder and renamed over ``path``).
        """
        from geomotion.outputs import atomic_write

        where = self.non_finite()
        if where:
            raise InvalidParameterError(
                f"the fit contains non-finite numbers ({', '.join(where)}); it was not saved"
            )
        file = Path(path)
        if file.suffix.lower() == ".npz":
            meta = {"format": FIT_FORMAT, "version": _VERSION, **self.scalars()}
            arrays: dict[str, Any] = {f"axis{k}": a for k, a in enumerate(self.axes)}
            arrays.update(
                connection=self.connection, metric=self.metric, meta=np.array(json.dumps(meta))
            )
            with atomic_write(file, "wb") as handle:
                np.savez_compressed(handle, **arrays)
        else:
            with atomic_write(file) as handle:
                handle.write(json.dumps(self.to_dict()))
        return file

    def non_finite(self) -> list[str]:
        """The parts of the fit that hold a NaN or an infinity (none for a usable fit).

        Returns
        -------
        list of str
            Names among ``axes``, ``connection``, ``metric``, ``bandwidth`` and the residuals.
        """
        parts: dict[str, Any] = {
            "axes": np.concatenate([np.ravel(a) for a in self.axes]) if self.axes else [],
            "connection": self.connection,
            "metric": self.metric,
            "bandwidth": self.bandwidth,
            "connection_residual_rms": self.connection_residual_rms,
            "power_residual_rms": []
            if self.power_residual_rms is None
            else [self.power_residual_rms],
        }
        return [
            name
            for name, values in parts.items()
            if not np.all(np.isfinite(np.asarray(values, dtype=float)))
        ]

    @classmethod
    def load(cls, path: str | Path) -> EmpiricalFit:
        """Read a file written by :meth:`save` (format by suffix, as there).

        Parameters
        ----------
        path : str or Path
            A ``.npz`` or ``.json`` file written by :meth:`save`.

        Returns
        -------
        EmpiricalFit
            The fit as saved.

        Raises
        ------
        SpecificationError
            If the file is missing, unreadable or not an empirical fit.
        """
        if not isinstance(path, str | os.PathLike):
            raise InvalidParameterError(f"`path` must be a file name, got {type(path).__name__}")
        file = Path(path)
        if not file.is_file():
            raise SpecificationError(f"empirical fit file {str(file)!r} does not exist")
        check_file_size(
            file,
            "FIT_FILE_BYTES",
            MAX_FIT_FILE_BYTES,
            "a fit file is read into memory whole",
        )
        try:
            if file.suffix.lower() == ".npz":
                with np.load(file, allow_pickle=False) as data:
                    meta = json.loads(str(data["meta"])) if "meta" in data.files else None
                    if isinstance(meta, dict) and meta.get("format") == FIT_FORMAT:
                        count = len(meta["grid"])
                        axes = [data[f"axis{k}"] for k in range(count)]
                        connection, metric = data["connection"], data["metric"]
            else:
                meta = json.loads(file.read_text(encoding="utf-8"))
        except _UNREADABLE as exc:
            raise SpecificationError(
                f"empirical fit file {file.name} is not readable "
                f"({_why_unreadable(exc)}): {type(exc).__name__} {exc}"
            ) from None
        if not isinstance(meta, dict) or meta.get("format") != FIT_FORMAT:
            raise SpecificationError(f"{file.name} is not a geomotion empirical fit file")
        if file.suffix.lower() != ".npz":
            try:
                axes, connection, metric = meta["axes"], meta["connection"], meta["metric"]
            except KeyError as exc:
                raise SpecificationError(
                    f"empirical fit file {file.name} is malformed: no {exc}"
                ) from None
        try:
            fit = cls(
                axes=tuple(np.asarray(a, dtype=float) for a in axes),
                connection=np.asarray(connection, dtype=float),
                metric=np.asarray(metric, dtype=float),
                connection_samples=int(meta["connection_samples"]),
                power_samples=int(meta["power_samples"]),
                connection_residual_rms=tuple(float(v) for v in meta["connection_residual_rms"]),
                power_residual_rms=(
                    None
                    if meta["power_residual_rms"] is None
                    else float(meta["power_residual_rms"])
                ),
                metric_clipped_nodes=int(meta["metric_clipped_nodes"]),
                bandwidth=tuple(float(v) for v in meta["bandwidth"]),
                degree=int(meta["degree"]),
                metric_source=str(meta["metric_source"]),
                comments=tuple(str(c) for c in meta["comments"]),
            )
            where = fit.non_finite()
            if not where:
                fit.connection_field()
        except (KeyError, TypeError, ValueError, IndexError, OverflowError) as exc:
            raise SpecificationError(
                f"empirical fit file {file.name} is malformed: {type(exc).__name__} {exc}"
            ) from None
        if where:
            raise SpecificationError(
                f"empirical fit file {file.name} contains non-finite numbers "
                f"({', '.join(where)}); refit the data"
            )
        return fit


#: what reading a damaged file raises: an empty archive is an ``EOFError``, a truncated one a
#: ``BadZipFile`` or ``zlib.error``, text that is not UTF-8 or JSON a ``ValueError``
_UNREADABLE = (
    OSError,
    ValueError,
    KeyError,
    TypeError,
    IndexError,
    EOFError,
    zipfile.BadZipFile,
    zlib.error,
)


def _why_unreadable(exc: BaseException) -> str:
    if isinstance(exc, EOFError):
        return "empty or truncated"
    if isinstance(exc, zipfile.BadZipFile | zlib.error):
        return "not a complete NumPy archive"
    if isinstance(exc, UnicodeDecodeError):
        return "not UTF-8 text"
    return "damaged or not a fit"
