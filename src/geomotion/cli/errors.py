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
import re
import signal
import sys
import warnings
from collections.abc import Mapping, Sequence
from typing import Any, NoReturn

import click

from geomotion.errors import GeomotionError

__all__ = ["CommandGroup", "command_summary", "in_option_names", "one_line"]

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


def in_option_names(message: str, command: click.Command | None) -> str:
    """``message`` with each ```python_name``` of an option of ``command`` as its ``--flag``.

    The library names its arguments as Python spells them (```upper```); on the command line the
    user typed ``--upper``.

    Parameters
    ----------
    message : str
        A library error message.
    command : click.Command or None
        The command that was running (``None``: the message is returned as it is).

    Returns
    -------
    str
    """
    if command is None:
        return message
    flags = {
        p.name: max(p.opts, key=len)
        for p in command.params
        if isinstance(p, click.Option) and p.name and p.opts
    }
    return re.sub(r"`([A-Za-z_][A-Za-z0-9_]*)`", lambda m: flags.get(m[1], m[0]), message)


def command_summary(command: click.Command) -> str:
    """A command's whole one-line summary: the first line of its help.

    Parameters
    ----------
    command : click.Command
        Any command.

    Returns
    -------
    str
        Its ``short_help`` if set, else the first line of its help (not cut at ``(ch. 5).``
        as click's own short help is).
    """
    if command.short_help:
        return command.short_help
    lines = (command.help or "").strip().splitlines()
    return lines[0].strip() if lines else ""


def _fail(message: str, status: int) -> NoReturn:
    click.echo(f"error: {one_line(message)}", err=True)
    sys.exit(status)


def _terminate(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


class CommandGroup(click.Group):
    """A :class:`click.Group` whose commands fail with one ``error:`` line, loaded on demand.

    Parameters
    ----------
    *args
        As :class:`click.Group`.
    lazy_commands : mapping, optional
        ``name → (module, attribute, summary)``: commands imported only when run (or asked for
        their help), so that ``geomotion --help`` and each command load only their own chapter;
        the group's help lists them with ``summary`` (tests keep it equal to the command's own).
    **kwargs
        As :class:`click.Group`.
    """

    def __init__(
        self,
        *args: Any,
        lazy_commands: Mapping[str, tuple[str, str, str]] | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(*args, **kwargs)
        self.lazy_commands = dict(lazy_commands or {})

    def list_commands(self, ctx: click.Context) -> list[str]:
        """Every command's name, loaded or not, sorted.

        Parameters
        ----------
        ctx : click.Context
            The group's context.

        Returns
        -------
        list of str
        """
        return sorted(set(super().list_commands(ctx)) | set(self.lazy_commands))

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        """The command ``cmd_name``, importing its module on first use.

        Parameters
        ----------
        ctx : click.Context
            The group's context.
        cmd_name : str
            The command's name.

        Returns
        -------
        click.Command or None
        """
        if cmd_name not in self.commands and cmd_name in self.lazy_commands:
            import importlib

            module, attribute, _ = self.lazy_commands[cmd_name]
            self.add_command(getattr(importlib.import_module(module), attribute), cmd_name)
        command = super().get_command(ctx, cmd_name)
        if command is not None and command.epilog is None:
            from geomotion.cli.examples import examples_epilog

            command.epilog = examples_epilog(cmd_name)  # the examples end its --help
        return command

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        """The command list, with the summaries of commands not yet loaded.

        Parameters
        ----------
        ctx : click.Context
            The group's context.
        formatter : click.HelpFormatter
            Where the help is written.
        """
        rows = []
        for name in self.list_commands(ctx):
            loaded = self.commands.get(name)
            if loaded is not None:
                if loaded.hidden:
                    continue
                rows.append((name, command_summary(loaded)))
            else:
                rows.append((name, self.lazy_commands[name][2]))
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)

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

    def resolve_command(
        self, ctx: click.Context, args: list[str]
    ) -> tuple[str | None, click.Command | None, list[str]]:
        """As :meth:`click.Group.resolve_command`, remembering the command for error messages.

        Parameters
        ----------
        ctx : click.Context
            The group's context.
        args : list of str
            The remaining command-line arguments.

        Returns
        -------
        tuple
            The command's name, the command and its arguments.
        """
        name, command, rest = super().resolve_command(ctx, args)
        self._command = command
        return name, command, rest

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
            _fail(in_option_names(str(exc), getattr(self, "_command", None)), 2)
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
