"""Every named system geomotion knows, as one listing (``geomotion systems``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["SystemInfo", "SystemListing", "list_systems"]


@dataclass(frozen=True)
class SystemInfo:
    """One named system: its description and default parameters (SI units, angles in rad).

    ``kind`` is ``"mechanism"`` (fixed base: ``plan``, ``geodesic``, …), ``"robot"`` (a
    URDF robot, the same commands), ``"locomotor"``
    (moving base: ``connection``, ``gait``, …), ``"puck"`` (``bounce``) or ``"jumper"``
    (``jump``); ``frame`` is a locomotor's default body frame.
    """

    name: str
    description: str
    parameters: dict[str, float | str]
    kind: str
    frame: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON row of ``geomotion systems --json`` (``locomotor``/``frame`` for locomotors).

        Returns
        -------
        dict
        """
        row: dict[str, Any] = {
            "name": self.name,
            "description": self.description,
            "parameters": dict(self.parameters),
        }
        if self.kind == "locomotor":
            row["locomotor"] = True
            row["frame"] = self.frame
        if self.kind == "robot":
            row["robot"] = True
        return row


@dataclass(frozen=True)
class SystemListing:
    """The catalogue: fixed-base mechanisms, the puck, the jumper, then the locomotors."""

    systems: list[SystemInfo] = field(default_factory=list)
    success: bool = True
    message: str = "catalogue"

    def to_dict(self) -> dict[str, Any]:
        """``{"systems": [row, …]}``, the document of ``geomotion systems --json``.

        Returns
        -------
        dict
        """
        return {"systems": [s.to_dict() for s in self.systems]}

    def summary(self) -> str:
        """One line per system with its parameters.

        Returns
        -------
        str
        """
        lines = []
        for s in self.systems:
            params = ", ".join(
                f"{k}={v}" if isinstance(v, str) else f"{k}={v:g}" for k, v in s.parameters.items()
            )
            lines.append(f"{s.name:<24} {s.description}  [{params}]")
        lines.append(
            "(or the path of a .toml file describing a planar serial chain or a locomotor, or of "
            "a .urdf file)"
        )
        return "\n".join(lines)


def list_systems() -> SystemListing:
    """Every catalogue system with its default parameters.

    Returns
    -------
    SystemListing
        Mechanisms (:data:`~geomotion.systems.CATALOGUE`), the tethered puck of ch. 5 and the
        spider jumper of ch. 6 with their defaults, then the locomotors
        (:data:`~geomotion.systems.LOCOMOTORS`).
    """
    from geomotion.impact import Puck
    from geomotion.jumping import Jumper
    from geomotion.systems.catalogue import CATALOGUE
    from geomotion.systems.locomotors import LOCOMOTORS

    rows = [
        SystemInfo(e.name, e.description, {k: float(v) for k, v in e.defaults.items()}, "mechanism")
        for e in CATALOGUE.values()
    ]
    from geomotion.robots.catalogue import ROBOTS

    for name, robot in ROBOTS.items():
        rows.append(
            SystemInfo(
                name,
                f"{robot.description} (URDF robot from example-robot-data)",
                {"gravity": 9.81, "joints": float(robot.dof)},
                "robot",
            )
        )
    puck = Puck()
    rows.append(
        SystemInfo(
            "puck",
            "tethered puck for impact studies (ch. 5; `geomotion bounce`)",
            {"radius": puck.radius, "mass": puck.mass, "inertia_ratio": puck.inertia_ratio},
            "puck",
        )
    )
    jumper = Jumper()
    rows.append(
        SystemInfo(
            "spider-jumper",
            "jumping-spider model for vault/aim studies (ch. 6; `geomotion jump`)",
            {
                "mass": jumper.mass,
                "L1": jumper.rear_lower_length,
                "L2": jumper.rear_upper_length,
                "L3": float(jumper.front_leg_length or 0.0),
                "knee_angle": jumper.knee_angle,
                "stiffness_ratio": jumper.stiffness_ratio,
            },
            "jumper",
        )
    )
    for entry in LOCOMOTORS.values():
        rows.append(
            SystemInfo(
                entry.name,
                entry.description + f" (locomotor; frame {entry.frame})",
                {k: (v if isinstance(v, str) else float(v)) for k, v in entry.defaults.items()},
                "locomotor",
                entry.frame,
            )
        )
    return SystemListing(rows)
