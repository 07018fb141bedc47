"""Size ceilings of the empirical fit's input files (``GEOMOTION_MAX_<NAME>`` raises each)."""

from __future__ import annotations

from pathlib import Path

from geomotion.limits import check_file_size

__all__ = ["MAX_CSV_BYTES", "MAX_FIT_DIM", "check_sample_file"]

#: largest sample file read (``GEOMOTION_MAX_CSV_BYTES``): 256 MiB, about 3 million samples;
#: the text and its parsed rows take about ten times that in memory
MAX_CSV_BYTES = 256 * 2**20
#: most shape variables a sample file may have (``GEOMOTION_MAX_FIT_DIM``): a grid of 4 points
#: per axis already has 4⁶ = 4096 nodes, and the fit's cost grows with nodes × samples
MAX_FIT_DIM = 6


def check_sample_file(file: Path, kind: str) -> None:
    """Refuse a sample file larger than :data:`MAX_CSV_BYTES` before reading it.

    Parameters
    ----------
    file : Path
        An existing file.
    kind : str
        ``"connection"`` or ``"power"``, for the message.
    """
    check_file_size(
        file,
        "CSV_BYTES",
        MAX_CSV_BYTES,
        f"the {kind} samples are read into memory whole",
    )
