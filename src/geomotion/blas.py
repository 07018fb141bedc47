"""One BLAS thread per process by default: small matrices on a busy machine.

geomotion's hot loops are many small dense products and solves (a link chain's Pfaffian, a
serpenoid's quadrature, the coupled-flow panels, the gait optimizer's Jacobians). Multithreaded
OpenBLAS splits each of them across the cores and spin-waits for its helper threads; when the
other cores are busy, that waiting dominates (measured: a serpenoid readout 4× slower with two
threads than with one on a loaded 2-core machine, ``benchmarks/blas_threads.py``). The
``geomotion`` command, its sweep workers and the studio server therefore run BLAS with
:data:`DEFAULT_BLAS_THREADS` thread(s) unless ``GEOMOTION_BLAS_THREADS`` says otherwise; a user
who has set ``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` / ``MKL_NUM_THREADS`` (and not
``GEOMOTION_BLAS_THREADS``) keeps that setting. A Python program calls
:func:`limit_blas_threads` itself if it wants the same.
"""

from __future__ import annotations

import functools
import os
import sys
from collections.abc import Callable
from typing import Any, TypeVar

from geomotion.errors import InvalidParameterError

__all__ = [
    "BLAS_THREADS_VARIABLE",
    "DEFAULT_BLAS_THREADS",
    "limit_blas_threads",
    "small_matrix_kernel",
]

#: environment variable that sets geomotion's BLAS thread count
BLAS_THREADS_VARIABLE = "GEOMOTION_BLAS_THREADS"
#: BLAS threads per process unless told otherwise
DEFAULT_BLAS_THREADS = 1
#: the variables the BLAS libraries read when they load
_LIBRARY_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")

F = TypeVar("F", bound=Callable[..., Any])


def limit_blas_threads(threads: int | None = None) -> int | None:
    """Limit this process (and the processes it starts) to ``threads`` BLAS threads.

    Before NumPy loads, the libraries' own environment variables are set; after, the loaded
    libraries are limited through threadpoolctl. Without ``threads`` and
    ``GEOMOTION_BLAS_THREADS``, a user's own ``OPENBLAS_NUM_THREADS`` (or ``OMP_…``,
    ``MKL_…``) is left to decide.

    Parameters
    ----------
    threads : int, optional
        Thread count ≥ 1 (default ``GEOMOTION_BLAS_THREADS`` or :data:`DEFAULT_BLAS_THREADS`).

    Returns
    -------
    int or None
        The count applied (``None`` when the user's own setting was left in place).
    """
    own = [name for name in _LIBRARY_VARIABLES if name in os.environ]
    if threads is None and BLAS_THREADS_VARIABLE not in os.environ and own:
        return None
    if threads is None:
        text = os.environ.get(BLAS_THREADS_VARIABLE, str(DEFAULT_BLAS_THREADS))
        try:
            threads = int(text)
        except ValueError:
            raise InvalidParameterError(
                f"{BLAS_THREADS_VARIABLE} must be a whole number of threads ≥ 1, got {text!r}"
            ) from None
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise InvalidParameterError(f"`threads` must be a whole number ≥ 1, got {threads!r}")
    for name in _LIBRARY_VARIABLES:
        os.environ[name] = str(threads)
    if "numpy" in sys.modules:
        from threadpoolctl import threadpool_limits

        threadpool_limits(limits=threads, user_api="blas")
    return threads


def _configured() -> int | None:
    """The thread count geomotion should use, or ``None`` to leave the user's setting alone."""
    if BLAS_THREADS_VARIABLE not in os.environ and any(n in os.environ for n in _LIBRARY_VARIABLES):
        return None
    try:
        count = int(os.environ.get(BLAS_THREADS_VARIABLE, str(DEFAULT_BLAS_THREADS)))
    except ValueError:
        return None  # the command line reports a bad value; a library call is not refused
    return count if count >= 1 else None


@functools.lru_cache(maxsize=1)
def _controller() -> Any:
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


def small_matrix_kernel(func: F) -> F:
    """Run ``func`` with geomotion's BLAS thread count (one unless configured otherwise).

    For the library's front doors whose work is many small matrix products (tabulations,
    fields, reconstruction, the gait optimizer): called from Python they get the same
    protection as the command line, for about 12 µs per call (a cached threadpoolctl
    controller); the previous limits are restored on return.

    Parameters
    ----------
    func : callable
        The front door.

    Returns
    -------
    callable
        ``func`` wrapped.
    """

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        count = _configured()
        if count is None:
            return func(*args, **kwargs)
        with _controller().limit(limits=count, user_api="blas"):
            return func(*args, **kwargs)

    return wrapper  # type: ignore[return-value]
