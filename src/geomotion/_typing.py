"""Type aliases shared by every module (one definition, imported everywhere)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["FloatArray"]

FloatArray = NDArray[np.float64]
"""A float64 array; shapes are stated in each docstring (``shape=(..., n)``)."""
