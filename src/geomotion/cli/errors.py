"""How the ``geomotion`` command fails: one ``error: …`` line, never a traceback.

:class:`CommandGroup` runs every command inside one handler:

* usage errors (a bad option value, a missing argument) and :class:`GeomotionError` print one
  line and exit with status 2;
* ``MemoryError`` and numerical overflow print one line naming the likely cause (status 2);
* Ctrl-C (and SIGTERM, turned into the same) prints ``error: interrupted`` (status 130);
* anything else is a bug: one line naming the exception, status 1, and the traceback only
  with ``GEOMOTION_DEBUG=1``;
* Python warnings raised while a command runs are collected; after a success each distinct
  one is printed as one ``warning: …`` line, after a failure only the error line is.
"""

from __future__ import annotations

import os
import signal
import sys
import warnings
from collections.abc import Sequence
from typing import Any, NoReturn

import click

from geomotion.errors import GeomotionError

__all__ = ["CommandGroup", "one_line"]

#: environment variable that lets an unexpected exception show its traceback
DEBUG_VARIABLE = "GEOMOTION_DEBUG"


def one_line(text: str) -> str:
    """``text`` with its whitespace (newlines included) collapsed to single spaces.

    Parameters
    ----------
    text : str
        A message.

    Returns
    -------
    str
    """
    return " ".join(str(text).split())


def _fail(message: str, status: int) -> NoReturn:
    click.echo(f"error: {one_line(message)}", err=True)
    sys.exit(status)


def _terminate(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


class CommandGroup(click.Group):
    """A :class:`click.Group` whose commands fail with one ``error:`` line."""

    def main(  # type: ignore[override]
        self,
        args: Sequence[str] | None = None,
        prog_name: str | None = None,
        complete_var: str | None = None,
        standalone_mode: bool = True,
        **extra: Any,
    ) -> Any:
        """Run the command line; see the module docstring for how failures are reported.

        Parameters
        ----------
        args, prog_name, complete_var, standalone_mode, **extra
            As :meth:`click.Command.main`; ``standalone_mode`` is handled here.

        Returns
        -------
        Any
            Only when ``standalone_mode`` is false: the command's return value.
        """
        previous = signal.getsignal(signal.SIGTERM)
        in_main_thread = _in_main_thread()
        if in_main_thread:
            signal.signal(signal.SIGTERM, _terminate)
        try:
            with warnings.catch_warnings(record=True) as caught:
                status = self._run(args, prog_name, complete_var, **extra)
            _report_warnings(caught)
        finally:
            if in_main_thread:
                signal.signal(signal.SIGTERM, previous)
        if not standalone_mode:
            return status
        sys.exit(status if isinstance(status, int) else 0)

    def _run(self, args: Any, prog_name: Any, complete_var: Any, **extra: Any) -> Any:
        try:
            return super().main(args, prog_name, complete_var, standalone_mode=False, **extra)
        except click.UsageError as exc:
            hint = f" (see '{exc.ctx.command_path} --help')" if exc.ctx is not None else ""
            _fail(exc.format_message() + hint, 2)
        except click.ClickException as exc:
            _fail(exc.format_message(), exc.exit_code or 2)
        except (click.Abort, KeyboardInterrupt):
            _fail("interrupted", 130)
        except GeomotionError as exc:
            _fail(str(exc), 2)
        except MemoryError:
            _fail(
                "out of memory: the problem is too large for this machine (reduce the grid, "
                "knots or nodes)",
                2,
            )
        except (OverflowError, FloatingPointError) as exc:
            _fail(f"numerical overflow ({exc}): an input is too large for the computation", 2)
        except BrokenPipeError:
            sys.stderr.close()  # the reader went away (e.g. `| head`): nothing to report
            sys.exit(0)
        except OSError as exc:  # a file that could not be read or written
            where = f": {exc.filename}" if exc.filename else ""
            _fail(f"{exc.strerror or exc}{where}", 2)
        except Exception as exc:
            if os.environ.get(DEBUG_VARIABLE):
                raise
            _fail(
                f"internal error, please report it: {type(exc).__name__}: {exc} "
                f"(set {DEBUG_VARIABLE}=1 for the traceback)",
                1,
            )


def _in_main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _report_warnings(caught: list[warnings.WarningMessage]) -> None:
    seen: set[str] = set()
    for item in caught:
        text = one_line(f"{item.category.__name__}: {item.message}")
        if text not in seen:
            seen.add(text)
            click.echo(f"warning: {text}", err=True)
