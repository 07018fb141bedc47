"""Real robots by name (from the installed ``example-robot-data`` package) and by URDF path.

The URDFs are read where ``example-robot-data`` installed them (its cmeel prefix); none is
copied into geomotion. :func:`load_robot` resolves a name or a path, picks the chain from the
root link to the tip link, locks every other movable joint, and builds the :class:`Robot`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from geomotion.errors import InvalidParameterError, SpecificationError, UnknownSystemError
from geomotion.robots.model import STANDARD_GRAVITY_ROBOTS, Robot
from geomotion.robots.urdf import MOVABLE_KINDS, UrdfDescription
from geomotion.validation import finite_scalar

__all__ = ["ROBOTS", "RobotEntry", "example_robot_data_folder", "load_robot"]


@dataclass(frozen=True)
class RobotEntry:
    """A catalogue robot: where its URDF lies in example-robot-data and which chain it moves.

    Attributes
    ----------
    description : str
    urdf : str
        Path below example-robot-data's ``robots`` folder.
    tip : str
        End-effector link.
    dof : int
        Number of joints planned for (listed without loading the URDF).
    root : str or None
        Fixed base link (None: the URDF's root).
    locked : mapping of str to float
        Joints held fixed and their values (rad or m); joints off the root–tip path are
        locked at 0 anyway.
    home : tuple of float or None
        Reference posture for inverse kinematics (None: the middle of the limits).
    """

    description: str
    urdf: str
    tip: str
    dof: int
    root: str | None = None
    locked: Mapping[str, float] = field(default_factory=dict)
    home: tuple[float, ...] | None = None


ROBOTS: dict[str, RobotEntry] = {
    "panda": RobotEntry(
        "Franka Emika Panda, 7 arm joints (fingers locked closed), tip at the hand's TCP",
        "panda_description/urdf/panda.urdf",
        tip="panda_hand_tcp",
        dof=7,
        home=(0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785),
    ),
    "ur5": RobotEntry(
        "Universal Robots UR5, 6 joints, tip at tool0",
        "ur_description/urdf/ur5_robot.urdf",
        tip="tool0",
        dof=6,
        home=(0.0, -1.571, 1.571, -1.571, -1.571, 0.0),
    ),
    "ur3": RobotEntry(
        "Universal Robots UR3, 6 joints, tip at tool0",
        "ur_description/urdf/ur3_robot.urdf",
        tip="tool0",
        dof=6,
    ),
    "ur10": RobotEntry(
        "Universal Robots UR10, 6 joints, tip at tool0",
        "ur_description/urdf/ur10_robot.urdf",
        tip="tool0",
        dof=6,
    ),
    "z1": RobotEntry(
        "Unitree Z1 arm, 6 joints (gripper locked), tip at link06",
        "z1_description/urdf/z1.urdf",
        tip="link06",
        dof=6,
    ),
    "solo-leg": RobotEntry(
        "Solo-12 quadruped's front-left leg (HAA, HFE, KFE) with the body held fixed",
        "solo_description/robots/solo12.urdf",
        tip="FL_FOOT",
        dof=3,
        root="base_link",
    ),
    "double-pendulum": RobotEntry(
        "a two-link pendulum (2 revolute joints, no limits)",
        "double_pendulum_description/urdf/double_pendulum.urdf",
        tip="link2",
        dof=2,
    ),
}


def example_robot_data_folder() -> Path:
    """The ``robots`` folder of the installed example-robot-data package.

    Returns
    -------
    Path

    Raises
    ------
    InvalidParameterError
        The package is not installed (the message says how to install it).
    """
    from importlib import metadata

    try:
        dist = metadata.distribution("example-robot-data")
    except metadata.PackageNotFoundError:
        raise InvalidParameterError(
            "the robot catalogue needs example-robot-data: pip install 'geomotion[robots]' "
            "(or give the path of a .urdf file)"
        ) from None
    folder = Path(str(dist.locate_file("cmeel.prefix/share/example-robot-data/robots")))
    if not folder.is_dir():
        raise InvalidParameterError(f"example-robot-data is installed but {folder} is missing")
    return folder


def _description(path: str) -> UrdfDescription:
    """The parsed URDF, cached while the file is unchanged (its size and modification time)."""
    try:
        stat = Path(path).stat()
    except OSError:
        return UrdfDescription.from_file(path)  # raises the readable error
    return _parsed(path, stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=16)
def _parsed(path: str, _mtime_ns: int, _size: int) -> UrdfDescription:
    return UrdfDescription.from_file(path)


def _moving_joints(
    urdf: UrdfDescription,
    root: str,
    tip: str,
    joints: Sequence[str] | None,
    lock: Mapping[str, float],
) -> list[str]:
    """The coordinates: ``joints`` if given, else the movable joints from root to tip."""
    path = urdf.path(root, tip)
    for joint in path:
        if joint.kind in ("floating", "planar") and joint.name not in lock:
            raise SpecificationError(
                f"{urdf.source}: joint {joint.name!r} between {root!r} and {tip!r} is "
                f"{joint.kind}; geomotion plans for a fixed base: choose a root below it"
            )
    on_path = [j.name for j in path if j.kind in MOVABLE_KINDS]
    chosen = [name for name in (on_path if joints is None else joints) if name not in lock]
    for name in chosen:
        if name not in urdf.joints:
            raise InvalidParameterError(f"`joints`: {name!r} is not a joint of {urdf.source}")
        joint = urdf.joints[name]
        if joint.kind not in MOVABLE_KINDS:
            raise InvalidParameterError(f"`joints`: {name!r} is a {joint.kind} joint")
        if name not in on_path:
            raise InvalidParameterError(
                f"`joints`: {name!r} does not move the tip {tip!r} (not between {root!r} and it)"
            )
        if joint.mimic is not None:
            raise SpecificationError(
                f"{urdf.source}: joint {name!r} mimics {joint.mimic!r}; mimic joints are not "
                f"supported: lock it"
            )
    if len(set(chosen)) != len(chosen):
        raise InvalidParameterError("`joints` names a joint twice")
    if not chosen:
        raise InvalidParameterError(f"no movable joint left between {root!r} and {tip!r}")
    return chosen


def _checked_lock(urdf: UrdfDescription, lock: Mapping[str, float]) -> dict[str, float]:
    """``lock`` with names and values checked (within the joint's limits)."""
    values = {}
    for name, raw in lock.items():
        joint = urdf.joints.get(name)
        if joint is None:
            raise InvalidParameterError(f"`lock`: {name!r} is not a joint of {urdf.source}")
        if joint.kind not in (*MOVABLE_KINDS, "floating", "planar"):
            raise InvalidParameterError(f"`lock`: {name!r} is a {joint.kind} joint")
        value = finite_scalar(raw, f"lock {name}")
        if joint.kind in ("floating", "planar") and value:
            raise InvalidParameterError(f"`lock`: a {joint.kind} joint is locked at 0 only")
        if not joint.lower - 1e-12 <= value <= joint.upper + 1e-12:
            raise InvalidParameterError(
                f"`lock`: {name} = {value:g} is outside its limits [{joint.lower:g}, "
                f"{joint.upper:g}]"
            )
        values[name] = value
    return values


def load_robot(
    source: str | Path,
    *,
    tip: str | None = None,
    root: str | None = None,
    joints: Sequence[str] | None = None,
    lock: Mapping[str, float] | None = None,
    gravity: float = STANDARD_GRAVITY_ROBOTS,
    effort_weighted: bool = False,
) -> Robot:
    """A robot of :data:`ROBOTS` by name, or any fixed-base URDF by path.

    Parameters
    ----------
    source : str or Path
        A catalogue name (``panda``, ``ur5``, …) or the path of a ``.urdf`` file.
    tip : str, optional
        End-effector link (default: the catalogue's, or the last link of a URDF that is one
        chain).
    root : str, optional
        Link held fixed as the base (default: the catalogue's, or the URDF's root link). Joints
        above it are locked.
    joints : sequence of str, optional
        The joints to plan for, in coordinate order (default: every movable joint from root to
        tip, in tree order).
    lock : mapping of str to float, optional
        Joints to hold fixed and their values, rad or m (every other movable joint off the
        root–tip path is locked at 0).
    gravity : float
        m/s², acting along −z of the URDF's root frame (0: the inertial geometry only).
    effort_weighted : bool
        Weight torques by the URDF's effort limits (:class:`Robot`).

    Returns
    -------
    Robot

    Raises
    ------
    UnknownSystemError
        Neither a catalogue name nor a readable file.
    SpecificationError
        A malformed URDF, a mimic or floating joint on the chain, a joint moving no mass.
    InvalidParameterError
        A frame or joint name that does not exist (similar names listed), a lock value outside
        its limits.
    """
    name = str(source)
    entry = ROBOTS.get(name)
    home = None
    if entry is not None:
        path = example_robot_data_folder() / entry.urdf
        as_catalogued = tip is None and root is None and joints is None and not lock
        home = entry.home if as_catalogued else None  # the home pose is of the catalogue chain
        tip = tip if tip is not None else entry.tip
        root = root if root is not None else entry.root
        lock = {**entry.locked, **(lock or {})}
    elif name.endswith(".urdf") or Path(name).is_file():
        path = Path(name)
        if not path.is_file():
            raise UnknownSystemError(f"URDF file {name!r} does not exist")
        name = path.stem
    else:
        raise UnknownSystemError(
            f"unknown robot {name!r}; known robots: {', '.join(ROBOTS)} (or a .urdf file)"
        )
    urdf = _description(str(path))
    gravity = finite_scalar(gravity, "gravity")
    if not 0 <= gravity <= 100:
        raise InvalidParameterError(f"`gravity` must be in [0, 100] m/s², got {gravity:g}")
    locked = _checked_lock(urdf, dict(lock or {}))
    root = root if root is not None else urdf.root_link
    urdf.check_link(root, "root")
    tip = tip if tip is not None else urdf.default_tip()
    moving = _moving_joints(urdf, root, tip, joints, locked)
    return Robot(
        urdf,
        name=name,
        joints=moving,
        tip=tip,
        root=root,
        locked=locked,
        gravity=gravity,
        effort_weighted=effort_weighted,
        home=home,
    )
