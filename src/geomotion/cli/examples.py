"""One or two examples for every command, shown at the end of its ``--help``.

Kept in one table so that ``tests/cli/test_examples.py`` can check that each example parses
against its command (the options exist and their values are valid).
"""

from __future__ import annotations

__all__ = ["EXAMPLES", "examples_epilog"]

EXAMPLES: dict[str, tuple[str, ...]] = {
    "bounce": (
        "geomotion bounce --tether-angle 0 --offset -90 --json",
        "geomotion bounce --model spring --stiffness-ratio 20 --plot bounce.png",
    ),
    "bounce-sweep": (
        "geomotion bounce-sweep --vary offset --start -90 --stop 90 --points 37 --plot sweep.png",
        "geomotion bounce-sweep --vary inertia-ratio --start 0.1 --stop 1 --json",
    ),
    "connection": (
        "geomotion connection low-re-swimmer --shape 0.3,-0.5 --json",
        "geomotion connection floating-snake --shape 0.3,-0.5 --frame com",
    ),
    "costs": (
        "geomotion plan minitaur --start 0.1,-0.2 --goal -0.1,-0.22 --out plan.csv",
        "geomotion costs minitaur --csv plan.csv --at-rest --json",
    ),
    "displacement": (
        "geomotion displacement high-re-swimmer --center 0,0 --amplitude 1 --clockwise --json",
        "geomotion displacement low-re-swimmer --gait csv --csv gait.csv --motion-cycles 3 --json",
    ),
    "ellipses": (
        "geomotion ellipses minitaur --kind everted --space task --plot everted.png",
        "geomotion ellipses two-link-arm --grid 9 --json",
        "geomotion ellipses ur5 --kind everted --at-q 0,-1.571,1.571,-1.571,-1.571,0 --json",
    ),
    "field": (
        "geomotion field high-re-swimmer-coupled --kind ccf --component x --plot ccf_x.png",
        "geomotion field floating-snake --kind connection --component theta --grid 31 --json",
    ),
    "fit": (
        "geomotion fit --out snake_fit.npz --plot fit.png   # the shipped synthetic data",
        "geomotion fit --connection-data conn.csv --metric-data power.csv --out my_fit.npz",
    ),
    "gait": (
        "geomotion gait low-re-swimmer --objective efficiency --direction x --json",
        "geomotion gait floating-snake --direction theta --cost inertial --plot turn.png",
    ),
    "geodesic": (
        "geomotion geodesic two-link-arm --start-q 0,0 --goal-q 1,1 --json",
        "geomotion geodesic gimbal --start-q 0,0 --velocity 1,0.5 --duration 2",
    ),
    "jump": (
        "geomotion jump --front-leg-angle 60 --stiffness 10 --json",
        "geomotion jump --no-front-leg --plot jump.png",
    ),
    "jump-sweep": (
        "geomotion jump-sweep --front-leg-angle 30:120:10 --stiffness 0.5:50:8 --out sweep.csv",
        "geomotion jump-sweep --serial --plot regimes.png",
    ),
    "pacing": (
        "geomotion pacing serpenoid-low-re --center 0,0 --amplitude 4 --clockwise --cost inertial",
        "geomotion pacing low-re-swimmer --center 0,0 --amplitude 1 --plot pacing.png --json",
    ),
    "plan": (
        "geomotion plan minitaur --start 0.1,-0.2 --goal -0.1,-0.22 --json",
        "geomotion plan two-link-arm --start-q 0,0 --goal-q 1,1 --cost geodesic --out plan.csv",
        "geomotion plan panda --start 0.307,0,0.487 --goal 0.4,0.3,0.3 --plot panda.png",
    ),
    "racetrack": (
        "geomotion racetrack --json",
        "geomotion racetrack --cost squared --lap-time 8 --plot racetrack.png",
    ),
    "report": (
        "geomotion report --out report",
        "geomotion report --quick --out smoke --no-progress",
    ),
    "studio": (
        "geomotion studio",
        "geomotion studio minitaur --port 5006 --no-browser",
    ),
    "systems": (
        "geomotion systems",
        "geomotion systems my_chain.toml --json",
    ),
    "track": (
        "geomotion track minitaur --start 0.1,-0.2 --goal -0.1,-0.22 --kp 50 --kd 5 --json",
        "geomotion track two-link-arm --start-q 0,0 --goal-q 1,1 --out tracked.csv",
    ),
}


def examples_epilog(name: str) -> str | None:
    """The ``--help`` epilog of command ``name``: its examples, one per line.

    Parameters
    ----------
    name : str
        A command name.

    Returns
    -------
    str or None
        ``None`` for a command without examples.
    """
    lines = EXAMPLES.get(name)
    if not lines:
        return None
    return "Examples:\n\n\b\n" + "\n".join(f"  {line}" for line in lines)
