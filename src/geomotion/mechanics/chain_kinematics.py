"""Symbolic kinematics of a planar link chain (sympy): element poses and Jacobians.

The poses of :class:`~geomotion.mechanics.link_chain.LinkChain` written as sympy expressions
of the joint angles (eqs. 4.38–4.40 generalised; frames as in that module's docstring), for
its compiled evaluators. Its numbers for a batch of shapes come in closed form from
:mod:`geomotion.mechanics._planar_pfaffian`; this module (and sympy) loads only when an
evaluator must be generated.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sympy as sp

__all__ = ["chain_poses", "element_jacobian"]


def element_jacobian(position: sp.Matrix, angle: sp.Expr, shape: Sequence[sp.Symbol]) -> sp.Matrix:
    """``J_e`` of an element at ``(position, angle)`` in the body frame.

    Parameters
    ----------
    position : sympy.Matrix, shape=(2, 1)
        The element's position in the body frame, m.
    angle : sympy.Expr
        Its orientation, rad.
    shape : sequence of sympy.Symbol
        The shape variables ``r``.

    Returns
    -------
    sympy.Matrix, shape=(3, 3+n)
        ``ζ_e = J_e (ξ, ṙ)`` (eqs. 4.38–4.40 generalised).
    """
    c, s = sp.cos(angle), sp.sin(angle)
    rot_t = sp.Matrix([[c, s], [-s, c]])
    perp = sp.Matrix([-position[1], position[0]])
    top = rot_t.row_join(rot_t * perp).row_join(rot_t * position.jacobian(list(shape)))
    bottom = sp.Matrix([[0, 0, 1]]).row_join(sp.Matrix([[angle]]).jacobian(list(shape)))
    return top.col_join(bottom)


def _raw_poses(
    lengths: Sequence[float], alphas: Sequence[sp.Symbol]
) -> tuple[list[sp.Matrix], list[sp.Expr]]:
    """Link centres and orientations in the frame of link 1 (at its centre)."""
    angles: list[sp.Expr] = [sp.Integer(0)]
    for a in alphas:
        angles.append(angles[-1] + a)
    centres = [sp.zeros(2, 1)]
    for k in range(1, len(lengths)):
        prev, cur = lengths[k - 1] / 2, lengths[k] / 2
        step = sp.Matrix([sp.cos(angles[k - 1]), sp.sin(angles[k - 1])]) * prev
        step += sp.Matrix([sp.cos(angles[k]), sp.sin(angles[k])]) * cur
        centres.append(centres[-1] + step)
    return centres, angles


def _frame_pose(
    lengths: Sequence[float],
    masses: Sequence[float],
    frame: str,
    place: tuple[int, str | None] | None,
    centres: list[sp.Matrix],
    angles: list[sp.Expr],
) -> tuple[Any, Any]:
    """Origin and orientation of the body frame in the frame of link 1."""
    count = len(lengths)

    def end(k: int, which: str | None) -> tuple[Any, Any]:
        half = lengths[k] / 2
        direction = sp.Matrix([sp.cos(angles[k]), sp.sin(angles[k])])
        offset = {None: 0, "start": -half, "end": half}[which]
        return centres[k] + direction * offset, angles[k]

    if frame == "com":
        weights = list(masses)
        if sum(weights) <= 0:
            weights = list(lengths)
        total = sum(weights)
        centre = sum(
            (c * (m / total) for c, m in zip(centres, weights, strict=True)), sp.zeros(2, 1)
        )
        angle = sum(a * (w / sum(lengths)) for a, w in zip(angles, lengths, strict=True))
        return centre, angle
    if frame == "middle":
        if count % 2:
            return end(count // 2, None)
        left, right = count // 2 - 1, count // 2
        point, _ = end(left, "end")
        return point, (angles[left] + angles[right]) / 2
    if frame == "tail":
        return end(0, "start")
    if frame == "head":
        return end(count - 1, "end")
    assert place is not None  # a link:K[:start|end] frame, validated by the chain
    return end(*place)


def chain_poses(
    lengths: Sequence[float],
    masses: Sequence[float],
    frame: str,
    place: tuple[int, str | None] | None,
    alphas: Sequence[sp.Symbol],
) -> tuple[list[sp.Matrix], list[sp.Expr]]:
    """Link centres and orientations in the chosen body frame, as functions of the joints.

    Parameters
    ----------
    lengths, masses : sequence of float
        Per link, m and kg (massless links weigh by length in the ``com`` frame).
    frame : str
        ``com``, ``middle``, ``tail``, ``head`` or ``link:K[:start|end]``.
    place : (int, str or None) or None
        For a ``link:K`` frame, the 0-based link and ``"start"``, ``"end"`` or None.
    alphas : sequence of sympy.Symbol
        The joint angles ``α_1 … α_{N−1}``, rad.

    Returns
    -------
    positions : list of sympy.Matrix, each shape=(2, 1)
        Link centres in the body frame, m.
    angles : list of sympy.Expr
        Link orientations relative to the body frame, rad.
    """
    centres, angles = _raw_poses(lengths, alphas)
    origin, phi = _frame_pose(lengths, masses, frame, place, centres, angles)
    rot_t = sp.Matrix([[sp.cos(phi), sp.sin(phi)], [-sp.sin(phi), sp.cos(phi)]])
    return [rot_t * (c - origin) for c in centres], [a - phi for a in angles]
