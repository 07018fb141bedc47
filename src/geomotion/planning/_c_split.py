"""Long straight-line C functions cut into parts, so that compiling them takes linear time.

CasADi writes an SX function as one C function of straight-line code over local scalars
(``a0123=...;``); the node Hessian of a 7-joint arm is 100 000 such statements over 3 000
scalars. gcc's register allocation grows faster than linearly in the size of a function: that
one function took 40–80 s at ``-Og`` (and ``-O1``, ``-O2`` longer), while its first tenth
compiles in under a second. :func:`split_long_functions` rewrites each such function as a
sequence of parts of a few thousand statements: every part is its own function (not inlined)
with its own locals; a scalar that a later part reads travels between parts through one array.
The statements, their order and their operations are unchanged, so the results are bit for bit
those of the uncut function (IEEE arithmetic, no contraction on x86-64's baseline); only
scalars that cross a boundary cost a store and a load.

A function is cut only when every line of its body is a declaration of scalars, an assignment
to a scalar, an output write or the final ``return 0;`` — the shape CasADi gives SX functions.
Anything else (MX functions, calls, loops) is left as it is.
"""

from __future__ import annotations

import re

__all__ = ["PART_STATEMENTS", "split_long_functions"]

#: statements per part (the Panda's node Hessian: 12 s at -Og in parts of 1000, 18 s in 3000)
PART_STATEMENTS = 1000

_HEADER = re.compile(
    r"^static int (casadi_f\d+)\(const casadi_real\*\* arg, casadi_real\*\* res, "
    r"casadi_int\* iw, casadi_real\* w, int mem\) \{$"
)
_DECLARATION = re.compile(r"^  casadi_real a\d+(, a\d+)*;$")
_ASSIGNMENT = re.compile(r"^  (a\d+)=(.*);$")
_OUTPUT = re.compile(r"^  if \(res\[\d+\]!=0\) res\[\d+\]\[\d+\]=(a\d+);$")
_SCALAR = re.compile(r"\ba\d+\b")


def _statements(body: list[str]) -> list[tuple[str, set[str], str | None]] | None:
    """``(line, scalars read, scalar written)`` of each statement; None if not straight-line."""
    if not body or body[-1] != "  return 0;":
        return None
    out: list[tuple[str, set[str], str | None]] = []
    for line in body[:-1]:
        if _DECLARATION.match(line):
            continue
        assignment = _ASSIGNMENT.match(line)
        if assignment:
            out.append((line, set(_SCALAR.findall(assignment.group(2))), assignment.group(1)))
            continue
        output = _OUTPUT.match(line)
        if output is None:
            return None
        out.append((line, {output.group(1)}, None))
    return out


def _in_order(scalars: set[str]) -> list[str]:
    """Scalar names (``a0123``) by their number."""
    return sorted(scalars, key=lambda s: int(s[1:]))


def _cut(name: str, statements: list[tuple[str, set[str], str | None]], size: int) -> list[str]:
    """The parts of one function and the function itself calling them in order."""
    parts = [statements[i : i + size] for i in range(0, len(statements), size)]
    reads: list[set[str]] = []
    writes: list[set[str]] = []
    for part in parts:
        read: set[str] = set()
        written: set[str] = set()
        for _line, used, target in part:
            read |= used - written  # read before this part writes it
            if target is not None:
                written.add(target)
        reads.append(read)
        writes.append(written)
    live_out: list[set[str]] = [set() for _ in parts]
    for k in range(len(parts) - 2, -1, -1):  # backward liveness, part by part
        live_out[k] = reads[k + 1] | (live_out[k + 1] - writes[k + 1])
    crossing = _in_order(set().union(*reads))
    slot = {scalar: i for i, scalar in enumerate(crossing)}
    lines: list[str] = []
    for k, part in enumerate(parts):
        local = _in_order(reads[k] | writes[k])
        lines.append(
            f"static __attribute__((noinline)) void {name}_part{k}(const casadi_real** arg, "
            "casadi_real** res, casadi_real* v) {"
        )
        lines += [
            f"  casadi_real {', '.join(local[i : i + 12])};" for i in range(0, len(local), 12)
        ]
        lines += [f"  {s}=v[{slot[s]}];" for s in _in_order(reads[k])]
        lines += [line for line, _used, _target in part]
        stored = _in_order(writes[k] & live_out[k])
        lines += [f"  v[{slot[s]}]={s};" for s in stored]
        lines.append("}")
        lines.append("")
    lines.append(
        f"static int {name}(const casadi_real** arg, casadi_real** res, casadi_int* iw, "
        "casadi_real* w, int mem) {"
    )
    lines.append(f"  casadi_real v[{max(len(crossing), 1)}];")
    lines += [f"  {name}_part{k}(arg, res, v);" for k in range(len(parts))]
    lines.append("  return 0;")
    return lines


def split_long_functions(source: str, size: int = PART_STATEMENTS) -> str:
    """``source`` with every straight-line function of more than ``size`` statements cut.

    Parameters
    ----------
    source : str
        C source as CasADi's code generator writes it.
    size : int
        Statements per part.

    Returns
    -------
    str
        The same source where nothing is long enough (or shaped) to cut.
    """
    lines = source.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        header = _HEADER.match(lines[i])
        if header is None:
            out.append(lines[i])
            i += 1
            continue
        end = lines.index("}", i + 1)
        statements = _statements(lines[i + 1 : end])
        if statements is None or len(statements) <= size:
            out.extend(lines[i:end])
        else:
            out.extend(_cut(header.group(1), statements, size))
        i = end
    return "\n".join(out)
