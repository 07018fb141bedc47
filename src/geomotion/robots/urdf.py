"""Reading a URDF: its links, joints and limits, the chain a plan moves, locking the others.

Only the standard library parses the XML here (no dynamics): :class:`UrdfDescription` reads the
kinematic tree, checks what geomotion needs of it and writes the *reduced* URDF in which every
joint the plan does not move is ``fixed`` at its locked value. The dynamics library
(:mod:`geomotion.robots.model`) loads that reduced text, so it never sees a prismatic finger, a
mimic joint or a floating joint it would mishandle.

Locking a joint at value ``v`` composes its motion into its origin: ``T = T_origin · R(axis, v)``
(revolute, continuous) or ``T_origin · Trans(v · axis)`` (prismatic), written back as
``xyz``/``rpy`` with URDF's convention ``R = R_z(yaw) R_y(pitch) R_x(roll)``.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from geomotion._typing import FloatArray
from geomotion.errors import InvalidParameterError, SpecificationError

__all__ = ["UrdfJoint", "UrdfDescription", "MOVABLE_KINDS"]

MOVABLE_KINDS = ("revolute", "continuous", "prismatic")
_KINDS = (*MOVABLE_KINDS, "fixed", "floating", "planar")


@dataclass(frozen=True)
class UrdfJoint:
    """One joint of a URDF.

    Attributes
    ----------
    name, kind, parent, child : str
        ``kind`` is the URDF type (``revolute``, ``continuous``, ``prismatic``, ``fixed``, …).
    lower, upper : float
        Position limits, rad or m (``±inf`` for a continuous joint or none given).
    velocity, effort : float
        Velocity limit (rad/s or m/s) and effort limit (N·m or N); ``inf`` when not given.
    mimic : str or None
        The joint this one mimics.
    """

    name: str
    kind: str
    parent: str
    child: str
    lower: float
    upper: float
    velocity: float
    effort: float
    mimic: str | None


def _floats(text: str | None, count: int, default: float, what: str) -> FloatArray:
    """``count`` numbers from an XML attribute (``default`` each when absent)."""
    if text is None:
        return np.full(count, default)
    try:
        values = np.array([float(v) for v in text.split()], dtype=float)
    except ValueError:
        raise SpecificationError(f"{what}: {text!r} is not {count} numbers") from None
    if values.size != count or not np.all(np.isfinite(values)):
        raise SpecificationError(f"{what}: {text!r} is not {count} finite numbers")
    return values


def _limit(element: ET.Element | None, key: str, default: float, what: str) -> float:
    """One number of a ``<limit>`` element (``default`` when absent)."""
    if element is None or element.get(key) is None:
        return default
    return float(_floats(element.get(key), 1, default, f"{what} limit {key}")[0])


def _rotation_rpy(rpy: FloatArray) -> FloatArray:
    """``R = R_z(yaw) R_y(pitch) R_x(roll)`` (URDF's fixed-axis roll–pitch–yaw)."""
    (cr, cp, cy), (sr, sp, sy) = np.cos(rpy), np.sin(rpy)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _rpy_of(rotation: FloatArray) -> FloatArray:
    """Roll, pitch, yaw of a rotation matrix (inverse of :func:`_rotation_rpy`)."""
    pitch = math.atan2(-rotation[2, 0], math.hypot(rotation[0, 0], rotation[1, 0]))
    if math.hypot(rotation[0, 0], rotation[1, 0]) < 1e-12:  # gimbal lock: put it all in roll
        return np.array([math.atan2(-rotation[1, 2], rotation[1, 1]), pitch, 0.0])
    roll = math.atan2(rotation[2, 1], rotation[2, 2])
    yaw = math.atan2(rotation[1, 0], rotation[0, 0])
    return np.array([roll, pitch, yaw])


def _axis_rotation(axis: FloatArray, angle: float) -> FloatArray:
    """Rotation by ``angle`` about the unit vector ``axis`` (Rodrigues)."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


class UrdfDescription:
    """The kinematic tree of a URDF, with checks and the reduced text for a chosen chain.

    Parameters
    ----------
    text : str
        The URDF XML.
    source : str
        Where it came from (a path or a catalogue name), for messages.

    Raises
    ------
    SpecificationError
        Not XML, not a ``<robot>``, a joint without parent or child, an unknown joint type, a
        link with a malformed ``<inertial>``, or not a tree.
    """

    def __init__(self, text: str, source: str = "URDF") -> None:
        self.source = source
        try:
            self._root = ET.fromstring(text)
        except ET.ParseError as error:
            raise SpecificationError(f"{source} is not valid XML ({error})") from None
        if self._root.tag != "robot":
            raise SpecificationError(f"{source} is not a URDF: its root element is not <robot>")
        self.name = self._root.get("name", "robot")
        self.links: dict[str, ET.Element] = {}
        for link in self._root.findall("link"):
            name = link.get("name")
            if not name:
                raise SpecificationError(f"{source}: a <link> has no name")
            self.links[name] = link
            self._check_inertial(link, name)
        self.joints: dict[str, UrdfJoint] = {}
        self._elements: dict[str, ET.Element] = {}
        for element in self._root.findall("joint"):
            joint = self._read_joint(element)
            self.joints[joint.name] = joint
            self._elements[joint.name] = element
        self._parent_joint = {j.child: j for j in self.joints.values()}
        roots = [name for name in self.links if name not in self._parent_joint]
        if len(roots) != 1:
            raise SpecificationError(
                f"{source}: the links must form one tree, found roots {roots[:5]}"
            )
        self.root_link = roots[0]

    @classmethod
    def from_file(cls, path: str | Path) -> UrdfDescription:
        """Read a URDF file.

        Parameters
        ----------
        path : str or Path
            A ``.urdf`` file.

        Returns
        -------
        UrdfDescription
        """
        file = Path(path)
        try:
            text = file.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as error:
            raise SpecificationError(f"cannot read URDF {str(path)!r} ({error})") from None
        return cls(text, str(path))

    # --- reading --------------------------------------------------------------------------
    def _check_inertial(self, link: ET.Element, name: str) -> None:
        inertial = link.find("inertial")
        if inertial is None:
            return
        what = f"{self.source}: link {name!r}"
        mass = inertial.find("mass")
        tensor = inertial.find("inertia")
        if mass is None or tensor is None:
            raise SpecificationError(f"{what} has an <inertial> without <mass> or <inertia>")
        value = float(_floats(mass.get("value"), 1, math.nan, f"{what} mass")[0])
        if value < 0:
            raise SpecificationError(f"{what} has a negative mass ({value:g} kg)")
        keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
        entries = [float(_floats(tensor.get(k), 1, 0.0, f"{what} inertia {k}")[0]) for k in keys]
        ixx, ixy, ixz, iyy, iyz, izz = entries
        matrix = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        if np.linalg.eigvalsh(matrix).min() < -1e-12 * max(1.0, float(np.abs(matrix).max())):
            raise SpecificationError(f"{what} has an inertia tensor that is not positive")

    def _read_joint(self, element: ET.Element) -> UrdfJoint:
        name = element.get("name") or ""
        kind = element.get("type") or ""
        what = f"{self.source}: joint {name!r}"
        if not name:
            raise SpecificationError(f"{self.source}: a <joint> has no name")
        if kind not in _KINDS:
            known = ", ".join(_KINDS)
            raise SpecificationError(f"{what} has unknown type {kind!r} (URDF: {known})")
        parent, child = element.find("parent"), element.find("child")
        parent_link = None if parent is None else parent.get("link")
        child_link = None if child is None else child.get("link")
        if not parent_link or not child_link:
            raise SpecificationError(f"{what} needs a <parent link=…> and a <child link=…>")
        for link in (parent_link, child_link):
            if link not in self.links:
                raise SpecificationError(f"{what} names link {link!r}, which is not defined")
        limit = element.find("limit")
        bounded = kind in ("revolute", "prismatic")
        lower = _limit(limit, "lower", -math.inf, what) if bounded else -math.inf
        upper = _limit(limit, "upper", math.inf, what) if bounded else math.inf
        if bounded and limit is not None and lower > upper:
            raise SpecificationError(f"{what} has lower limit {lower:g} above upper {upper:g}")
        if lower == upper:  # exporters write lower = upper = 0 for "not given"
            lower, upper = -math.inf, math.inf
        velocity = _limit(limit, "velocity", math.inf, what)
        effort = _limit(limit, "effort", math.inf, what)
        mimic = element.find("mimic")
        return UrdfJoint(
            name=name,
            kind=kind,
            parent=parent_link,
            child=child_link,
            lower=lower,
            upper=upper,
            velocity=velocity if velocity > 0 else math.inf,  # 0: "not given", as for lower
            effort=effort if effort > 0 else math.inf,
            mimic=None if mimic is None else mimic.get("joint"),
        )

    # --- the chain ------------------------------------------------------------------------
    def path(self, root: str, tip: str) -> list[UrdfJoint]:
        """The joints from link ``root`` down to link ``tip``, in order.

        Parameters
        ----------
        root, tip : str
            Link names; ``root`` must be an ancestor of ``tip``.

        Returns
        -------
        list of UrdfJoint
        """
        for link, what in ((root, "root"), (tip, "tip")):
            self.check_link(link, what)
        chain: list[UrdfJoint] = []
        link = tip
        while link != root:
            joint = self._parent_joint.get(link)
            if joint is None:
                raise InvalidParameterError(
                    f"link {root!r} is not above link {tip!r} in {self.source}: choose a root "
                    f"on the way from {self.root_link!r} to the tip"
                )
            chain.append(joint)
            link = joint.parent
        return chain[::-1]

    def check_link(self, link: str, what: str) -> None:
        """Raise unless ``link`` is a link of the URDF (the message lists similar ones).

        Parameters
        ----------
        link : str
            A link name.
        what : str
            The argument's name in the message.
        """
        if link in self.links:
            return
        close = [name for name in self.links if link.lower() in name.lower()][:6]
        hint = f"; similar: {', '.join(close)}" if close else ""
        raise InvalidParameterError(
            f"`{what}` frame {link!r} is not a link of {self.source}{hint} "
            f"({len(self.links)} links, root {self.root_link!r})"
        )

    def leaves(self) -> list[str]:
        """Links without children (candidate tips).

        Returns
        -------
        list of str
        """
        parents = {j.parent for j in self.joints.values()}
        return [name for name in self.links if name not in parents]

    def default_tip(self) -> str:
        """The deepest link of a single chain of movable joints (refused for a branching tree).

        Returns
        -------
        str
        """
        tips: dict[tuple[str, ...], str] = {}
        for leaf in self.leaves():
            moving = tuple(j.name for j in self.path(self.root_link, leaf) if j.kind != "fixed")
            if moving:
                tips.setdefault(moving, leaf)
        chains = sorted(tips, key=len)
        if not chains:
            raise InvalidParameterError(f"{self.source} has no movable joint")
        longest = chains[-1]
        if any(set(c) - set(longest) for c in chains):
            raise InvalidParameterError(
                f"{self.source} branches: choose the end effector with `tip` (leaf links: "
                f"{', '.join(self.leaves()[:8])})"
            )
        return tips[longest]

    def reduced_text(self, moving: Sequence[str], locked: Mapping[str, float]) -> str:
        """The URDF with every joint not in ``moving`` fixed at its locked value.

        Parameters
        ----------
        moving : sequence of str
            Joints that stay movable.
        locked : mapping of str to float
            Values of locked joints (rad or m; 0 where not given); a mimic joint whose leader
            is locked follows it.

        Returns
        -------
        str
            URDF XML.
        """
        root = ET.fromstring(ET.tostring(self._root))
        for element in [*root.iter("inertial"), *root.findall("joint")]:
            if element.find("origin") is None:  # URDF's defaults, spelt out for adam
                ET.SubElement(element, "origin", {"xyz": "0 0 0", "rpy": "0 0 0"})
        for joint_element in root.findall("joint"):
            if joint_element.get("type") in MOVABLE_KINDS and joint_element.find("axis") is None:
                ET.SubElement(joint_element, "axis", {"xyz": "1 0 0"})
        elements = {e.get("name"): e for e in root.findall("joint")}
        for name, joint in self.joints.items():
            if name in moving or joint.kind == "fixed":
                continue
            value = float(locked.get(name, 0.0))
            if joint.mimic is not None and name not in locked:
                leader = self._elements[name].find("mimic")
                assert leader is not None
                factor = float(leader.get("multiplier", "1"))
                offset = float(leader.get("offset", "0"))
                value = factor * float(locked.get(joint.mimic, 0.0)) + offset
            self._fix(elements[name], joint, value)
        return ET.tostring(root, encoding="unicode")

    def _fix(self, element: ET.Element, joint: UrdfJoint, value: float) -> None:
        """Turn ``element`` into a fixed joint at ``value`` (the motion folded into its origin)."""
        origin = element.find("origin")
        what = f"{self.source}: joint {joint.name!r}"
        xyz = _floats(None if origin is None else origin.get("xyz"), 3, 0.0, f"{what} xyz")
        rpy = _floats(None if origin is None else origin.get("rpy"), 3, 0.0, f"{what} rpy")
        axis_el = element.find("axis")
        axis = _floats(None if axis_el is None else axis_el.get("xyz"), 3, 0.0, f"{what} axis")
        if axis_el is None:
            axis = np.array([1.0, 0.0, 0.0])  # URDF's default axis
        rotation = _rotation_rpy(rpy)
        if joint.kind in ("revolute", "continuous") and value:
            rotation = rotation @ _axis_rotation(axis / np.linalg.norm(axis), value)
        elif joint.kind == "prismatic" and value:
            xyz = xyz + rotation @ (value * axis / np.linalg.norm(axis))
        for child in list(element):
            if child.tag in ("origin", "axis", "limit", "mimic", "dynamics", "safety_controller"):
                element.remove(child)
        element.set("type", "fixed")
        new_origin = ET.SubElement(element, "origin")
        new_origin.set("xyz", " ".join(repr(float(v)) for v in xyz))
        new_origin.set("rpy", " ".join(repr(float(v)) for v in _rpy_of(rotation)))
