"""Every catalogue system opens in its studio tab, and what the tab draws is consistent.

Locomotors: the animation's pose after one cycle is the readout's exact displacement (two
independent integrations of the same gait), the heat map and ellipses are finite. Fixed-base
mechanisms: the plan runs from the start marker to the goal marker and the animation starts and
ends there.
"""

from __future__ import annotations

import numpy as np
import pytest

from geomotion.systems.catalogue import CATALOGUE
from geomotion.systems.locomotors import LOCOMOTORS

pytest.importorskip("panel")


@pytest.mark.parametrize("name", list(LOCOMOTORS))
def test_every_locomotor_opens_and_its_animation_ends_at_the_readout(name: str) -> None:
    from geomotion.studio.locomotion_tab import LocomotionTab

    tab = LocomotionTab(name)
    readout = tab.session.readout()
    motion = tab.motion()
    np.testing.assert_allclose(motion.cycle_poses[1], readout.exact, rtol=1e-7, atol=1e-10)
    assert np.isfinite(tab.heat_map()["limit"]) and all(
        np.all(np.isfinite(v)) for v in tab.ellipses().values()
    )


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_every_mechanism_opens_and_its_plan_joins_the_markers(name: str) -> None:
    from geomotion.studio.fixed_base_tab import FixedBaseTab

    tab = FixedBaseTab(name)
    session = tab.session
    assert session.result.success, session.result.message
    path = tab.path()
    ends = np.array([[path["x"][0], path["y"][0]], [path["x"][-1], path["y"][-1]]])
    np.testing.assert_allclose(ends, [session.start, session.goal], atol=1e-7)
    frames = tab.frames()
    first, last = frames[0]["tip"], frames[-1]["tip"]
    np.testing.assert_allclose([first["x"][0], first["y"][0]], session.start, atol=1e-7)
    np.testing.assert_allclose([last["x"][0], last["y"][0]], session.goal, atol=1e-7)
