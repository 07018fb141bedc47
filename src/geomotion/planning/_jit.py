"""Compiling the planner's node functions to machine code, cached on disk.

The C source CasADi generates for a function is compiled once (``$CC``, default ``gcc``) into a
shared library under :func:`jit_folder`. A library is named either after the SHA-256 of its
source and flags, or — when the system states a model key (a URDF robot) — after that key, so
that a later process loads it without building the symbolic function at all (for the Panda's
torque cost that skips 3 s of differentiation). Long functions are first cut into parts of a few
thousand statements (:mod:`geomotion.planning._c_split`: the same operations in the same order,
so the same bits), which makes compiling them linear in their length: the Panda's node Hessian
(100 000 statements) compiled at ``-Og`` in 40–80 s as one function and in 12 s cut. Large
sources (over 0.5 MB of C) are compiled with ``-Og``, as fast here as ``-O2`` (8–10 ms for 196
node Hessians) in half the compile time; small ones with ``-O2``.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import warnings
from collections.abc import Callable, Iterator
from pathlib import Path

import casadi as ca

from geomotion.planning._c_split import split_long_functions

__all__ = [
    "compiled",
    "compiled_by_key",
    "compiler_available",
    "jit_folder",
    "jit_wanted",
    "stop_compilers",
]

_LARGE_SOURCE = 500_000  # characters of C above which -Og replaces -O2


def jit_folder() -> Path:
    """Where compiled functions are cached: ``$GEOMOTION_JIT_CACHE`` or the user cache.

    Returns
    -------
    Path
    """
    folder = os.environ.get("GEOMOTION_JIT_CACHE")
    if folder:
        return Path(folder)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "geomotion" / "jit"


def compiler_available() -> bool:
    """Whether the C compiler (``$CC``, default ``gcc``) is on the path.

    Returns
    -------
    bool
    """
    import shutil

    return shutil.which(os.environ.get("CC", "gcc")) is not None


def jit_wanted(prefers: bool) -> bool:
    """Whether to compile: ``$GEOMOTION_JIT`` when set (1/true/yes/on), else ``prefers``.

    Either way only when a C compiler is available to build what is not cached yet.

    Parameters
    ----------
    prefers : bool
        The caller's default (a large function evaluated often).

    Returns
    -------
    bool
    """
    setting = os.environ.get("GEOMOTION_JIT", "").strip().lower()
    wanted = setting in ("1", "true", "yes", "on") if setting else prefers
    return wanted and compiler_available()


def _generated(fn: ca.Function, differentiable: bool) -> str:
    """The C source CasADi writes for ``fn`` (and its first derivatives), as written."""
    generator = ca.CodeGenerator(f"{fn.name()}.c")
    generator.add(fn)
    if differentiable:
        generator.add(fn.forward(1))
        generator.add(fn.reverse(1))
    return str(generator.dump())


def _source(fn: ca.Function, differentiable: bool) -> str:
    """The C source compiled for ``fn``: :func:`_generated`, long functions cut in parts."""
    return split_long_functions(_generated(fn, differentiable))


def _flags(source: str) -> list[str]:
    return ["-Og" if len(source) > _LARGE_SOURCE else "-O2", "-shared", "-fPIC"]


#: compilers running now: process group → its scratch folder (or None)
_RUNNING: dict[int, Path | None] = {}


def stop_compilers() -> None:
    """Kill every compiler process group this process is running, and remove their scratch.

    For a process about to end without unwinding: a pool worker stopped by SIGTERM (see
    :func:`_run_compiler`) or one whose parent died
    (:func:`~geomotion.sweep_executors.init_local_worker`).
    """
    for group, scratch in list(_RUNNING.items()):
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(group, signal.SIGKILL)
        if scratch is not None:
            shutil.rmtree(scratch, ignore_errors=True)


@contextlib.contextmanager
def _stopped_with_this_process() -> Iterator[None]:
    """While a compiler runs, a SIGTERM that would end this process at once kills it first.

    A local pool worker keeps SIGTERM's default action (it stops at once, even inside C code);
    it would leave the compiler's group compiling and its scratch folder in the JIT cache.
    Elsewhere (another handler installed, or not the main thread) nothing changes.
    """
    if (
        threading.current_thread() is not threading.main_thread()
        or signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL
    ):
        yield
        return

    def stop(signum: int, frame: object) -> None:
        stop_compilers()
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        os.kill(os.getpid(), signal.SIGTERM)  # and end as SIGTERM would have

    signal.signal(signal.SIGTERM, stop)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _run_compiler(command: list[str], timeout: float = 900.0, scratch: Path | None = None) -> None:
    """Run the compiler in its own process group; on any exit but its own, kill the group.

    gcc runs ``cc1`` and ``as`` as children: killing gcc alone (what ``subprocess.run`` does on
    an exception, a timeout or a stopped report worker's ``SystemExit``) would leave them
    compiling. A SIGTERM that ends the process at once kills the group and removes ``scratch``
    first (:func:`_stopped_with_this_process`). Raises ``CalledProcessError`` on failure,
    ``TimeoutExpired`` after ``timeout``.
    """
    with _stopped_with_this_process():
        process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True
        )
        _RUNNING[process.pid] = scratch
        try:
            output, errors = process.communicate(timeout=timeout)
        except BaseException:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait()
            raise
        finally:
            _RUNNING.pop(process.pid, None)
    if process.returncode:
        raise subprocess.CalledProcessError(process.returncode, command, output, errors)


def _build(source: str, name: str, library: Path) -> bool:
    """Compile ``source`` into ``library`` (atomically); False with a warning on failure."""
    compiler = os.environ.get("CC", "gcc")
    try:
        library.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=library.parent) as tmp:
            c_file = Path(tmp) / f"{name}.c"
            c_file.write_text(source)
            built = Path(tmp) / "library.so"
            command = [compiler, *_flags(source), str(c_file), "-o", str(built), "-lm"]
            _run_compiler(command, scratch=Path(tmp))
            os.replace(built, library)  # concurrent plans never see a partial file
    except (OSError, subprocess.SubprocessError) as error:
        warnings.warn(
            f"could not compile {name} ({error}); interpreting it instead",
            RuntimeWarning,
            stacklevel=3,
        )
        return False
    return True


def compiled(fn: ca.Function, jit: bool, differentiable: bool = False) -> ca.Function:
    """``fn`` itself, or with ``jit`` the same function compiled to machine code.

    The library is named after the SHA-256 of the source, compiler and flags. The compiled
    function evaluates like the interpreted one, some 10–20× faster. CasADi cannot
    differentiate compiled code: ``differentiable`` compiles the first-order forward and reverse
    derivatives along (CasADi finds them by name). If compiling fails the interpreted function
    is used, with a warning.

    Parameters
    ----------
    fn : casadi.Function
    jit : bool
        Compile (else return ``fn``).
    differentiable : bool
        Compile the first-order derivatives along.

    Returns
    -------
    casadi.Function
    """
    if not jit:
        return fn
    source = _source(fn, differentiable)
    compiler = os.environ.get("CC", "gcc")
    digest = hashlib.sha256("\0".join([source, compiler, *_flags(source)]).encode())
    library = jit_folder() / f"{fn.name()}_{digest.hexdigest()[:24]}.so"
    if library.exists() or _build(source, fn.name(), library):
        return ca.external(fn.name(), str(library))
    return fn


def compiled_by_key(
    name: str, key: str, build: Callable[[], ca.Function], differentiable: bool = False
) -> ca.Function:
    """The compiled function named ``name`` of the model ``key``, built only on a miss.

    Parameters
    ----------
    name : str
        The function's name (as ``build()`` names it).
    key : str
        Identity of the model and of everything the function depends on.
    build : callable
        ``() -> casadi.Function``, called only when no library exists for ``key``.
    differentiable : bool
        Compile the first-order derivatives along.

    Returns
    -------
    casadi.Function
        The compiled function (or, if compiling fails, the interpreted one).
    """
    compiler = os.environ.get("CC", "gcc")
    digest = hashlib.sha256(f"{key}\0{compiler}\0{differentiable}".encode()).hexdigest()[:24]
    library = jit_folder() / f"{name}_model_{digest}.so"
    if library.exists():
        return ca.external(name, str(library))
    fn = build()
    if _build(_source(fn, differentiable), name, library):
        return ca.external(name, str(library))
    return fn
