"""Shared pieces of the ``geomotion`` commands: option parsers, output, error handling."""

from __future__ import annotations

import json
import math
import re
import sys
from collections.abc import Callable, Sequence
from functools import wraps
from pathlib import Path
from typing import Any, TypeVar

import click
import numpy as np

from geomotion.cli.errors import in_option_names
from geomotion.errors import GeomotionError, InvalidParameterError

__all__ = [
    "FIGURE_FILE",
    "OutputFile",
    "OutputFolder",
    "parse_vector",
    "parse_required",
    "parse_params",
    "emit",
    "echo_summary",
    "save_figure",
    "friendly",
    "load_system",
    "apply_options",
    "parse_shape_box",
    "parse_locomotor_params",
]


F = TypeVar("F", bound=Callable[..., Any])


class OutputFile(click.ParamType):
    """An output file option, checked when the command line is parsed (before any work).

    ``figure=True`` allows the suffixes matplotlib can write; ``suffixes`` restricts others.
    A bad path is a :class:`~geomotion.errors.InvalidParameterError` naming the option.
    """

    name = "file"

    def __init__(self, *, figure: bool = False, suffixes: Sequence[str] | None = None) -> None:
        self.figure = figure
        self.suffixes = tuple(suffixes) if suffixes is not None else None

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> str:
        """Check ``value`` as an output path (see :func:`geomotion.outputs.check_output_path`).

        Parameters
        ----------
        value : str
            The path as typed.
        param, ctx
            Click's option and context (the option's name goes into the message).

        Returns
        -------
        str
            ``value``, unchanged.
        """
        from geomotion.outputs import check_output_path, figure_formats

        what = param.opts[0] if param is not None and param.opts else "output"
        suffixes = figure_formats() if self.figure else self.suffixes
        check_output_path(str(value), what, suffixes=suffixes)
        return str(value)


class OutputFolder(click.ParamType):
    """An output folder option (created later); refused if it is a file or not writable."""

    name = "folder"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> str:
        """Check ``value`` as a folder that can be created or written into.

        Parameters
        ----------
        value : str
            The folder as typed.
        param, ctx
            Click's option and context.

        Returns
        -------
        str
            ``value``, unchanged.
        """
        from geomotion.outputs import check_output_path

        what = param.opts[0] if param is not None and param.opts else "output"
        text = str(value)
        if Path(text).is_dir():
            check_output_path(str(Path(text) / "index.html"), what)
        elif Path(text).exists():
            raise InvalidParameterError(f"{what} {text} is a file, not a folder")
        else:
            check_output_path(text, what)
        return text


#: the ``--plot`` option's type: a figure file in a format matplotlib writes
FIGURE_FILE = OutputFile(figure=True)


def parse_vector(text: str | None, what: str) -> np.ndarray | None:
    """``--opt X,Y,…`` as a float vector (None when absent); refuses non-finite numbers."""
    if text is None:
        return None
    parts = text.replace(" ", "").split(",")
    if any(part == "" for part in parts):
        raise InvalidParameterError(f"{what} has an empty field: {text!r}")
    try:
        values = [float(part) for part in parts]
    except ValueError as exc:
        raise InvalidParameterError(
            f"{what} must be comma-separated numbers, got {text!r}"
        ) from exc
    if not values or not all(math.isfinite(v) for v in values):
        raise InvalidParameterError(f"{what} must be finite numbers, got {text!r}")
    return np.array(values)


def parse_required(text: str | None, what: str) -> np.ndarray:
    """Like :func:`parse_vector`, but the option must be given."""
    value = parse_vector(text, what)
    if value is None:
        raise InvalidParameterError(f"{what} is required")
    return value


def parse_params(items: Sequence[str]) -> dict[str, float]:
    """``--param NAME=VALUE`` items as a dict of floats."""
    out: dict[str, float] = {}
    for item in items:
        if "=" not in item:
            raise InvalidParameterError(f"--param needs NAME=VALUE, got {item!r}")
        key, value = item.split("=", 1)
        try:
            out[key.strip()] = float(value)
        except ValueError as exc:
            raise InvalidParameterError(f"--param {key}: {value!r} is not a number") from exc
    return out


def emit(data: dict[str, Any]) -> None:
    """Print ``data`` as JSON; a non-finite number is an error, never printed."""
    try:
        text = json.dumps(data, allow_nan=False)
    except ValueError as exc:  # a NaN must never leave silently
        raise GeomotionError(f"result contains non-finite numbers: {exc}") from exc
    click.echo(text)


def echo_summary(result: Any) -> None:
    """Print ``result.summary()``; a result with a non-finite number is an error, never printed.

    Parameters
    ----------
    result : Result
        Any front door's result (``to_dict`` and ``summary``).
    """
    from geomotion.serialization import non_finite_paths

    bad = non_finite_paths(result.to_dict())
    text = result.summary()
    if bad or _NON_FINITE_WORD.search(text):
        where = ", ".join(bad[:3]) if bad else "the summary"
        raise GeomotionError(f"the result contains non-finite numbers ({where})")
    click.echo(text)


_NON_FINITE_WORD = re.compile(r"(?<![\w.])(nan|inf|-inf)(?![\w])", re.IGNORECASE)


def save_figure(fig: Any, path: str) -> None:
    """Write ``fig`` to ``path`` atomically (parent folders created; format from the suffix).

    Inside a command the file is written when the command has printed its result, so a figure
    that cannot be written (a full disk) never costs the result: the result is printed, then
    one error line follows.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The drawn figure.
    path : str
        Its file (already checked by :data:`FIGURE_FILE`).
    """
    from functools import partial

    from geomotion.outputs import write_figure

    ctx = click.get_current_context(silent=True)
    if ctx is None:
        write_figure(fig, path, dpi=150)
    else:
        ctx.call_on_close(partial(write_figure, fig, path, dpi=150))


def friendly(func: F) -> F:
    """Turn a :class:`GeomotionError` into one ``error: …`` line and exit status 2."""

    @wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except GeomotionError as exc:
            ctx = click.get_current_context(silent=True)
            message = in_option_names(" ".join(str(exc).split()), ctx.command if ctx else None)
            click.echo(f"error: {message}", err=True)
            sys.exit(2)

    return wrapper  # type: ignore[return-value]


def load_system(name: str, params: Sequence[str]) -> Any:
    """A fixed-base system by catalogue name or TOML path, with ``--param`` overrides."""
    from geomotion.systems import get_system

    return get_system(name, parse_params(params))


def apply_options(options: Sequence[Callable[[F], F]], func: F) -> F:
    """Apply click option decorators in the order they are listed."""
    for option in reversed(options):
        func = option(func)
    return func


def parse_locomotor_params(items: Sequence[str]) -> dict[str, float | str]:
    """``--param NAME=VALUE`` items of a locomotor (numbers, or words such as a contact mode)."""
    out: dict[str, float | str] = {}
    for item in items:
        if "=" not in item:
            raise InvalidParameterError(f"--param needs NAME=VALUE, got {item!r}")
        key, value = (part.strip() for part in item.split("=", 1))
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


def parse_shape_box(shape_range: str | None) -> tuple[float, float] | None:
    """``--range LO,HI`` as a pair, or ``None`` when not given."""
    span = parse_vector(shape_range, "--range")
    if span is not None and span.size != 2:
        raise InvalidParameterError(f"--range needs LO,HI, got {shape_range!r}")
    return None if span is None else (float(span[0]), float(span[-1]))
