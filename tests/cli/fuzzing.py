"""Property-based fuzzing of the ``geomotion`` command line (issue 12).

Each case is a cheap, valid invocation of one command with one or two of its options (or its
SYSTEM argument) replaced by a hostile value drawn from a pool for the option's kind: numbers
(``nan``, ``1e308``, ``-1``, ``abc`` …), integers (``0``, ``10000000`` …), comma lists (``1,,2``
…), choices, output paths (``out.xyz``, a parent that is a file …), input files (binary, empty,
truncated archives, non-UTF-8 TOML …) and system names. :func:`run_case` classifies what the
command did:

* ``ok`` — exit 0, no non-finite number in its output, nothing but ``warning:`` (and a sweep's
  ``resuming:``) lines on stderr;
* ``refused`` — exit 2 with exactly one ``error: …`` line on stderr and nothing on stdout;

and everything else is a failure (``traceback``, ``exit-N``, ``noisy-error``, ``non-finite``,
``hang``). ``python tests/cli/fuzzing.py --examples 500 [--commands plan,gait]`` prints the
totals by outcome (``--out`` writes every failing case as JSON); ``tests/cli/test_fuzz.py`` runs
the same strategy in CI (``GEOMOTION_FUZZ_COMMANDS`` restricts both to some commands).
"""

from __future__ import annotations

import collections
import json
import os
import re
import signal
import sys
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

import click
import numpy as np
from click.testing import CliRunner
from hypothesis import strategies as st

from geomotion.cli import main

#: seconds a single case may run before it counts as a hang
CASE_TIMEOUT = float(os.environ.get("GEOMOTION_FUZZ_TIMEOUT", "60"))

GOOD = ("ok", "refused")


def _workspace() -> Path:
    root = Path(tempfile.mkdtemp(prefix="geomotion-fuzz-"))
    (root / "motion.csv").write_text("t,q1,q2\n0,0,0\n0.5,0.3,0.2\n1,0.6,0.4\n")
    (root / "gait.csv").write_text("a1,a2\n0,0\n0.5,0\n0.5,0.5\n0,0.5\n0,0\n")
    (root / "empty.csv").write_text("")
    (root / "blanks.csv").write_text("t,q1,q2\n0,,\n1,2\n")
    (root / "words.csv").write_text("t,q1,q2\nzero,one,two\n")
    (root / "binary.csv").write_bytes(bytes(range(256)) * 4)
    (root / "nonutf8.toml").write_bytes(b"[[links]]\nlength = 1.0\nname = '\xff\xfe'\n")
    (root / "garbage.toml").write_text("this is = not [ toml\n")
    (root / "negative.toml").write_text("[[links]]\nlength = -1.0\nmass = 1.0\n")
    (root / "nan.toml").write_text("[[links]]\nlength = nan\nmass = 1.0\n")
    (root / "empty.npz").write_bytes(b"")
    (root / "notzip.npz").write_bytes(b"PK\x03\x04 this is not really a zip archive")
    with zipfile.ZipFile(root / "wrong.npz", "w") as archive:
        archive.writestr("x.npy", b"nothing")
    np.savez(root / "arrays.npz", a=np.zeros(3))
    (root / "garbage.urdf").write_text("<robot><link name='a'>")
    (root / "empty.urdf").write_text("")
    (root / "nomass.urdf").write_text(
        "<robot name='r'><link name='base'/><link name='arm'><inertial><inertia ixx='1' "
        "iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link><joint name='j' "
        "type='revolute'><parent link='base'/><child link='arm'/><axis xyz='0 1 0'/>"
        "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>"
    )
    (root / "a_file").write_text("")
    (root / "a_folder").mkdir()
    return root


WORK = _workspace()

# one cheap, valid invocation per command (the fuzzer changes one or two of its options); not
# here: `report` (minutes) and `studio` (serves until Ctrl-C; its refusals are tested in
# tests/studio/test_page.py)
BASE: dict[str, list[str]] = {
    "systems": [],
    "plan": ["minitaur", "--start", "0.14,-0.24", "--goal", "-0.14,-0.24", "--knots", "20"],
    "geodesic": ["sphere", "--start-q", "-1.2,0.5", "--goal-q", "1.2,0.5"],
    "costs": ["two-link-arm", "--csv", str(WORK / "motion.csv")],
    "ellipses": ["sphere", "--kind", "metric", "--grid", "5"],
    "racetrack": ["--straight", "10", "--nodes", "40"],
    "track": [
        "minitaur",
        "--start",
        "0.14,-0.24",
        "--goal",
        "-0.14,-0.24",
        "--knots",
        "20",
        "--commands",
        "40",
    ],
    # a URDF robot (the double pendulum: no compile-heavy model) through the robot options
    "plan/robot": ["double-pendulum", "--start-q", "0,0", "--goal-q", "1,-1", "--knots", "12"],
    "ellipses/robot": ["solo-leg", "--kind", "everted", "--at-q", "0,0.8,-1.6"],
    "bounce": ["--tether-angle", "0", "--offset", "-90"],
    "bounce-sweep": ["--vary", "offset", "--points", "11"],
    "jump": ["--front-leg-angle", "60", "--stiffness", "10"],
    "jump-sweep": ["--front-leg-angle", "40:100:2", "--stiffness", "1:10:2", "--serial"],
    "connection": ["low-re-swimmer", "--shape", "0.3,-0.5"],
    "displacement": ["low-re-swimmer", "--gait", "circle", "--center", "0,0", "--amplitude", "1"],
    "field": ["low-re-swimmer", "--kind", "ccf", "--grid", "9"],
    "gait": ["low-re-swimmer", "--waypoints", "8", "--max-iterations", "30"],
    "pacing": ["low-re-swimmer", "--center", "0,0", "--amplitude", "1", "--nodes", "24"],
    "fit": ["--grid", "7"],
}

NUMBERS = [
    "nan",
    "inf",
    "-inf",
    "-1",
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e-320",
    "1e400",
    "abc",
    "",
    " ",
    "1,,2",
    "0x10",
    "99999999999999999999",
    "½",
    "1e5",
    "-1e5",
]
INTEGERS = [
    "0",
    "-1",
    "1",
    "2",
    "3",
    "1000000",
    "10000000",
    "99999999999999999999",
    "abc",
    "",
    "1.5",
    "nan",
]
LISTS = [
    "1,,2",
    ",",
    "",
    "nan,0",
    "inf,1",
    "1",
    "1,2,3",
    "1e308,1e308",
    "0,0",
    "abc",
    "1;2",
    "-1e308,1e308",
    "1,2,3,4,5,6,7,8",
    "0.14,-0.24",
    "10,10",
    "1e-320,0",
    "30:120:0",
    "30:120:-4",
    "1:1e308:3",
    "circle:0",
    "circle:nan",
    "circle:-3@1e308,0",
    "x=1",
    "=",
]
OUTPUTS = [
    "out.xyz",
    "",
    str(WORK / "a_file" / "x.png"),
    str(WORK / "a_folder"),
    str(WORK / "new" / "deeper" / "x.png"),
    str(WORK / "x.svg"),
    "/proc/geomotion-x.png",
    str(WORK / "table"),
]
INPUTS = [
    str(WORK / name)
    for name in (
        "missing.csv",
        "empty.csv",
        "blanks.csv",
        "words.csv",
        "binary.csv",
        "a_folder",
        "nonutf8.toml",
        "garbage.toml",
        "empty.npz",
    )
]
SYSTEMS = [
    "",
    "nope",
    "../../etc/passwd",
    "minitaur",
    "sphere",
    "low-re-swimmer",
    "contact-snake",
    "double-pendulum",
    "solo-leg",
    *(
        str(WORK / name)
        for name in (
            "nonutf8.toml",
            "garbage.toml",
            "negative.toml",
            "nan.toml",
            "empty.npz",
            "notzip.npz",
            "wrong.npz",
            "arrays.npz",
            "missing.toml",
            "binary.csv",
            "garbage.urdf",
            "empty.urdf",
            "nomass.urdf",
            "missing.urdf",
        )
    ),
]
WORDS = ["", "nope", "NaN", "x y", "\u00e9\u00e8", "-", "--json"]


def _command(name: str) -> click.Command:
    """The ``geomotion`` subcommand ``name`` (loaded on demand; ``plan/robot`` is ``plan``)."""
    command = main.get_command(click.Context(main), name.split("/")[0])
    assert command is not None, name
    return command


def _pool(param: click.Parameter) -> list[str] | None:
    """The hostile values for one parameter (None: the fuzzer leaves it alone)."""
    if isinstance(param, click.Argument):
        return SYSTEMS
    if not isinstance(param, click.Option) or param.name in ("help", "json", "as_json"):
        return None
    if param.is_flag:
        return ["<flag>"]
    kind = param.type
    if isinstance(kind, click.Choice):
        return [*WORDS, *(str(c).upper() for c in kind.choices)]
    if isinstance(kind, click.types.IntParamType):
        return INTEGERS
    if isinstance(kind, click.types.FloatParamType):
        return NUMBERS
    name = getattr(kind, "name", "")
    if name in ("file", "folder"):
        return OUTPUTS
    if isinstance(kind, click.Path):
        return INPUTS
    return LISTS + WORDS


def options(command: str) -> list[tuple[str, list[str]]]:
    """The fuzzable parameters of ``command``: (flag or ``"SYSTEM"``, its pool).

    Parameters
    ----------
    command : str
        A command name of ``geomotion``.

    Returns
    -------
    list of (str, list of str)
    """
    out = []
    for param in _command(command).params:
        pool = _pool(param)
        if pool is None:
            continue
        key = "SYSTEM" if isinstance(param, click.Argument) else param.opts[0]
        out.append((key, pool))
    return out


def cases() -> st.SearchStrategy[tuple[str, tuple[tuple[str, str], ...], bool]]:
    """Hypothesis strategy of (command, ((option, hostile value), …), with ``--json``).

    Returns
    -------
    SearchStrategy
    """

    def for_command(command: str) -> st.SearchStrategy:
        choices = options(command)
        picks = st.lists(st.sampled_from(range(len(choices))), min_size=1, max_size=2, unique=True)
        changes = picks.flatmap(
            lambda idx: st.tuples(
                *(st.tuples(st.just(choices[i][0]), st.sampled_from(choices[i][1])) for i in idx)
            )
        )
        return st.tuples(st.just(command), changes, st.booleans())

    chosen = os.environ.get("GEOMOTION_FUZZ_COMMANDS", "")
    wanted = {c.strip() for c in chosen.split(",") if c.strip()} or set(BASE)
    fuzzable = [c for c in BASE if c in wanted and options(c)]
    return st.sampled_from(fuzzable).flatmap(for_command)


def argv(command: str, changes: tuple[tuple[str, str], ...], as_json: bool) -> list[str]:
    """The command line of a case: the base invocation with ``changes`` applied.

    Parameters
    ----------
    command : str
        A command name.
    changes : tuple of (str, str)
        (option or ``"SYSTEM"``, value); ``"<flag>"`` toggles a flag on.
    as_json : bool
        Whether to add ``--json``.

    Returns
    -------
    list of str
    """
    args = list(BASE[command])
    takes_system = any(isinstance(p, click.Argument) for p in _command(command).params)
    for key, value in changes:
        if key == "SYSTEM":
            if takes_system:
                args[:1] = [value]
            continue
        if key in args:  # replace the base value
            at = args.index(key)
            del args[at : at + 2]
        args += [key] if value == "<flag>" else [key, value]
    return [command.split("/")[0], *args, *(["--json"] if as_json else [])]


@dataclass(frozen=True)
class Outcome:
    """What one case did."""

    kind: str
    args: tuple[str, ...]
    detail: str = ""


class _Hang(BaseException):
    """Raised by the alarm: not an ``Exception``, so nothing in the command can swallow it."""


_NON_FINITE = re.compile(r"(?<![\w.])(nan|inf|-inf|infinity|NaN|Infinity)(?![\w])", re.I)


def run_case(args: list[str]) -> Outcome:
    """Run one command line in-process and classify the result (see the module docstring).

    Parameters
    ----------
    args : list of str
        The command line after ``geomotion``.

    Returns
    -------
    Outcome
    """

    def alarm(signum: int, frame: object) -> None:
        raise _Hang

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, CASE_TIMEOUT)
    cwd = os.getcwd()
    os.chdir(WORK)
    try:
        result = CliRunner().invoke(main, args, catch_exceptions=True)
    except _Hang:
        return Outcome("hang", tuple(args), f"> {CASE_TIMEOUT:g} s")
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        os.chdir(cwd)
    out, err, code = result.stdout, result.stderr, result.exit_code
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        return Outcome("traceback", tuple(args), repr(result.exception)[:300])
    lines = [line for line in err.strip("\n").split("\n") if line]
    if code == 0:
        if any(not line.startswith(("warning: ", "resuming: ")) for line in lines):
            return Outcome("noisy-success", tuple(args), err[-300:])
        if _NON_FINITE.search(out):
            return Outcome("non-finite", tuple(args), out[:300])
        return Outcome("ok", tuple(args))
    if code == 2:
        if len(lines) == 1 and lines[0].startswith("error: ") and not out.strip():
            return Outcome("refused", tuple(args))
        return Outcome("noisy-error", tuple(args), (out[-200:] + " | " + err[-300:]).strip())
    return Outcome(f"exit-{code}", tuple(args), err[-300:])


def _inventory(examples: int, seed: int) -> dict[str, object]:
    import hypothesis
    from hypothesis import HealthCheck, Phase, given, settings

    outcomes: list[Outcome] = []

    def body(case: tuple[str, tuple[tuple[str, str], ...], bool]) -> None:
        outcome = run_case(argv(*case))
        outcomes.append(outcome)
        print(outcome.kind, " ".join(outcome.args), file=sys.stderr, flush=True)

    collect = settings(
        max_examples=examples,
        database=None,
        deadline=None,
        derandomize=not seed,
        phases=[Phase.generate],
        suppress_health_check=list(HealthCheck),
    )(given(cases())(body))
    if seed:
        collect = hypothesis.seed(seed)(collect)
    collect()
    counts = collections.Counter(o.kind for o in outcomes)
    failures = [o for o in outcomes if o.kind not in GOOD]
    return {
        "cases": len(outcomes),
        "by_outcome": dict(counts),
        "failures": [{"kind": o.kind, "args": list(o.args), "detail": o.detail} for o in failures],
    }


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", help="write the inventory as JSON")
    parser.add_argument("--commands", default="", help="only these commands (comma-separated)")
    ns = parser.parse_args()
    if ns.commands:
        os.environ["GEOMOTION_FUZZ_COMMANDS"] = ns.commands
    report = _inventory(ns.examples, ns.seed)
    text = json.dumps(report, indent=1)
    if ns.out:
        Path(ns.out).write_text(text)
    print(json.dumps({k: report[k] for k in ("cases", "by_outcome")}))
