"""What a simulated spider jump returns (§6.4–6.5): phases, the sampled trajectory, the result.

Every class here satisfies the result protocol of :mod:`geomotion.results` (``success``,
``message``, ``to_dict()``, ``summary()``). :class:`JumpResult` is what
:func:`geomotion.jumping.simulate_jump` returns; :class:`JumpReport` wraps it with the jumper's
parameters as the ``geomotion jump`` command prints them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import NDArray

from geomotion._typing import FloatArray
from geomotion.jumping.model import Jumper
from geomotion.results import ResultMixin
from geomotion.serialization import dataclass_dict

__all__ = [
    "PHASE_NAMES",
    "JumpReport",
    "JumpResult",
    "JumpTrajectory",
    "Phase",
]

IntArray = NDArray[np.int64]

PHASE_NAMES = ("vaulting", "unsupported", "pivoting", "flight")
"""Phase names; :attr:`JumpTrajectory.phase` holds their indices."""

#: Exit events that hand the jump over to a further phase (the others end it on the ground).
_TRANSITIONS = ("front_liftoff", "rear_extension")


@dataclass(frozen=True)
class Phase(ResultMixin):
    """One stance phase of a jump.

    Attributes
    ----------
    name : str
        One of ``"vaulting"``, ``"unsupported"``, ``"pivoting"``.
    start, end, duration : float
        s.
    exit_event : str
        ``"front_liftoff"`` (``C = 0``), ``"rear_extension"`` (``ℓ = L₁ + L₂``),
        ``"ground_contact"`` (body at ``y = 0``), ``"knee_folded"`` (``1 + cos α₂ = 10⁻⁶``) or
        ``"turning_point"`` (``φ̇ = 0``).
    exit_residual : float
        The exit condition evaluated at the recorded transition state: ``C`` in N, ``ℓ − (L₁ +
        L₂)`` in m, ``y`` in m, ``1 + cos α₂ − 10⁻⁶``, or ``φ̇`` in rad/s (zero up to the event
        locator's tolerance).
    """

    name: str
    start: float
    end: float
    duration: float
    exit_event: str
    exit_residual: float

    @property
    def success(self) -> bool:
        """Whether the phase ended in a lift-off or an extension (not a fall or a turn back)."""
        return self.exit_event in _TRANSITIONS

    @property
    def message(self) -> str:
        """How the phase ended, in words."""
        return f"{self.name} ended by {self.exit_event} at t = {self.end:.6g} s"

    def summary(self) -> str:
        """One line: name, duration in ms and the exit event.

        Returns
        -------
        str
            For example ``"vaulting 10.80 ms (front_liftoff)"``.
        """
        return f"{self.name} {self.duration * 1e3:.2f} ms ({self.exit_event})"


@dataclass(frozen=True)
class JumpTrajectory:
    """Sampled body motion and ground reactions through every phase, flight included.

    Transition instants appear twice (end of one phase, start of the next).

    Attributes
    ----------
    t : ndarray, shape=(n,)
        Time from release, s.
    position, velocity : ndarray, shape=(n, 2)
        Body position (rear foot's start at the origin) and velocity, m and m/s.
    phase : ndarray of int, shape=(n,)
        Index into :data:`PHASE_NAMES`.
    front_reaction, rear_reaction : ndarray, shape=(n, 2)
        Ground force on each foot, ``(friction, normal)``, N (zero once the foot has lifted).
    knee_angle : ndarray, shape=(n,)
        ``α₂``, rad (0 once the rear leg is straight).
    spring_energy, energy : ndarray, shape=(n,)
        Energy in the spring and the total ``½ m |v|² + m g y + V``, J.
    """

    t: FloatArray
    position: FloatArray
    velocity: FloatArray
    phase: IntArray
    front_reaction: FloatArray
    rear_reaction: FloatArray
    knee_angle: FloatArray
    spring_energy: FloatArray
    energy: FloatArray

    @property
    def success(self) -> bool:
        """Whether every sample is finite."""
        return bool(
            all(np.all(np.isfinite(np.asarray(getattr(self, n)))) for n in ("t", "position"))
        )

    @property
    def message(self) -> str:
        """How many samples over how long, in words."""
        return f"{len(self.t)} samples over {float(self.t[-1] - self.t[0]):.6g} s"

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe document (arrays as nested lists, phases by name, last).

        Returns
        -------
        dict
            The array fields in order, then ``phase`` as a list of :data:`PHASE_NAMES`.
        """
        return dataclass_dict(
            self, exclude=("phase",), extra={"phase": [PHASE_NAMES[int(i)] for i in self.phase]}
        )

    def summary(self) -> str:
        """One line: the sample count, the time span and the phases present.

        Returns
        -------
        str
            ``"trajectory: <n> samples over <T> s (<phases>)"``.
        """
        present = [PHASE_NAMES[int(i)] for i in sorted(set(self.phase.tolist()))]
        return f"trajectory: {self.message} ({', '.join(present)})"


@dataclass(frozen=True)
class JumpResult:
    """A simulated jump and its outcomes (§6.4–6.5).

    Attributes
    ----------
    jumper : Jumper
        Parameters and starting configuration used.
    front_leg : bool
        ``False`` for the hypothetical unsupported jump (front leg removed).
    success : bool
        ``False`` when the jumper did not take off (``jump_type`` ``"fall"`` or
        ``"no_takeoff"``); the take-off fields then describe the state where the simulation
        stopped (no flight: ``flight_time = 0``, landing there).
    message : str
    jump_type : str
        ``"vaulting"``, ``"unsupported"``, ``"aiming"``, ``"fall"`` or ``"no_takeoff"`` (see
        :mod:`geomotion.jumping.regimes`).
    initial_front_reaction : float
        The initial-reaction test, corrected eq. (6.2), N (> 0 predicts a vault; reported for the
        hypothetical jump too).
    aim_angle : float
        ``β``, direction of the spring's initial line of action (the aiming jump's launch), rad.
    launch_angle : float
        Direction of the take-off velocity above the horizontal, rad.
    takeoff_time : float
        Release to take-off (sum of the phase durations), s.
    takeoff_speed : float
        m/s.
    takeoff_velocity, takeoff_body_position : ndarray, shape=(2,)
        m/s and m.
    initial_body_position, front_foot_position : ndarray, shape=(2,)
        m (the rear foot is the origin).
    apex_height : float
        Highest body height above the ground over the jump, m (the flight's closed-form apex, or
        the highest trajectory sample if the body was higher before take-off).
    apex_position : ndarray, shape=(2,)
        Where it is reached, m.
    distance : float
        Horizontal distance from the body's start to where it lands (reaches ``y = 0``), m.
    landing_position : ndarray, shape=(2,)
        m.
    flight_time : float
        Take-off to landing, s.
    spring_energy : float
        Energy stored in the spring at release, ``½ k α₂₀²``, J.
    takeoff_kinetic_energy : float
        J.
    phases : tuple of Phase
        Stance phases in order (flight excluded); durations sum to ``takeoff_time``.
    trajectory : JumpTrajectory
    """

    jumper: Jumper
    front_leg: bool
    success: bool
    message: str
    jump_type: str
    initial_front_reaction: float
    aim_angle: float
    launch_angle: float
    takeoff_time: float
    takeoff_speed: float
    takeoff_velocity: FloatArray
    takeoff_body_position: FloatArray
    initial_body_position: FloatArray
    front_foot_position: FloatArray
    apex_height: float
    apex_position: FloatArray
    distance: float
    landing_position: FloatArray
    flight_time: float
    spring_energy: float
    takeoff_kinetic_energy: float
    phases: tuple[Phase, ...]
    trajectory: JumpTrajectory

    @property
    def launch_angle_deg(self) -> float:
        """Launch angle in degrees."""
        return math.degrees(self.launch_angle)

    @property
    def aim_angle_deg(self) -> float:
        """Aim angle in degrees."""
        return math.degrees(self.aim_angle)

    @property
    def phase_sequence(self) -> tuple[str, ...]:
        """Names of the stance phases in order."""
        return tuple(p.name for p in self.phases)

    def _document(self, extra: dict[str, Any]) -> dict[str, Any]:
        """The jumper, the scalar and vector fields, the angles in degrees, then ``extra``."""
        angles = {"launch_angle_deg": self.launch_angle_deg, "aim_angle_deg": self.aim_angle_deg}
        return dataclass_dict(self, exclude=("phases", "trajectory"), extra=angles | extra)

    def to_dict(self, *, include_trajectory: bool = True) -> dict[str, Any]:
        """JSON-safe document: scalars as floats, vectors as lists, the jumper nested.

        Parameters
        ----------
        include_trajectory : bool
            Include the sampled :class:`JumpTrajectory` (default) or leave it out.

        Returns
        -------
        dict
            ``jumper``, the fields in order, ``launch_angle_deg``, ``aim_angle_deg``,
            ``phases`` (each :meth:`Phase.to_dict`) and ``trajectory``.
        """
        extra: dict[str, Any] = {"phases": [p.to_dict() for p in self.phases]}
        if include_trajectory:
            extra["trajectory"] = self.trajectory
        return self._document(extra)

    def summary(self) -> str:
        """The ``geomotion jump`` text: outcome and take-off in one line, then the phases.

        Returns
        -------
        str
            Two lines; angles in degrees, speed in m/s, lengths in m, durations in ms.
        """
        head = (
            f"{self.jump_type} jump: launch {self.launch_angle_deg:.2f}° "
            f"(aim {self.aim_angle_deg:.2f}°), take-off {self.takeoff_speed:.3f} m/s, "
            f"apex {self.apex_height:.3f} m, distance {self.distance:.3f} m"
        )
        phases = ", ".join(f"{p.name} {p.duration * 1e3:.2f} ms" for p in self.phases)
        return f"{head}\n  phases: {phases}"


@dataclass(frozen=True)
class JumpReport:
    """One jump as the ``geomotion jump`` command reports it: the result and the body's data.

    Attributes
    ----------
    result : JumpResult
        The simulated jump.
    """

    result: JumpResult

    @cached_property
    def vaulting_boundary(self) -> float | None:
        """The vault/aim boundary ``α₁*`` of the jumper's geometry, rad (``None``: none).

        :func:`geomotion.jumping.vault_aim_boundary` of :attr:`JumpResult.jumper`: starts with
        ``α₁ < α₁*`` (every other parameter held) vault, the others lift the front foot at once
        (unsupported; aiming as ``ρ → ∞``). A property of the jumper with its front leg, so the
        hypothetical jump (``--no-front-leg``) reports it too, as it does
        ``initial_front_reaction``. ``None`` where every admissible ``α₁`` vaults.
        """
        from geomotion.jumping.regimes import vault_aim_boundary

        return vault_aim_boundary(self.result.jumper)

    @property
    def vaulting_boundary_deg(self) -> float | None:
        """:attr:`vaulting_boundary` in degrees (``None``: none)."""
        boundary = self.vaulting_boundary
        return None if boundary is None else math.degrees(boundary)

    @property
    def success(self) -> bool:
        """Whether the jumper took off (:attr:`JumpResult.success`)."""
        return self.result.success

    @property
    def message(self) -> str:
        """:attr:`JumpResult.message`."""
        return self.result.message

    def to_dict(self) -> dict[str, Any]:
        """The ``jump --json`` document.

        Returns
        -------
        dict
            :meth:`JumpResult.to_dict` without the trajectory, each phase as ``name`` and
            ``duration`` (s), then ``mass`` (kg), ``g`` (m/s²), ``lengths`` (``L1``, ``L2``,
            ``L3``, m), ``vaulting_boundary`` (rad, ``null`` where every admissible ``α₁``
            vaults) and ``vaulting_boundary_deg``.
        """
        jumper = self.result.jumper
        l1, l2, l3 = jumper.lengths
        return self.result._document(
            {
                "phases": [{"name": p.name, "duration": p.duration} for p in self.result.phases],
                "mass": jumper.mass,
                "g": jumper.gravity,
                "lengths": {"L1": l1, "L2": l2, "L3": l3},
                "vaulting_boundary": self.vaulting_boundary,
                "vaulting_boundary_deg": self.vaulting_boundary_deg,
            }
        )

    def summary(self) -> str:
        """The ``geomotion jump`` text: :meth:`JumpResult.summary`, then the boundary ``α₁*``.

        Returns
        -------
        str
            Three lines; the last gives ``α₁*`` in degrees and the side this start is on.
        """
        boundary = self.vaulting_boundary
        if boundary is None:
            line = "  vault/aim boundary: none (every admissible α1 vaults)"
        else:
            side = "vaults" if self.result.jumper.front_leg_angle < boundary else "aims"
            line = (
                f"  vault/aim boundary: α1* = {math.degrees(boundary):.2f}° (starts with α1 "
                "below it vault; "
                f"this start {side} by the initial-reaction test)"
            )
        return f"{self.result.summary()}\n{line}"
