"""geomotion studio: design gaits and trajectories interactively (issue 14).

The studio is a thin layer over the public library. :mod:`~geomotion.studio.locomotion_session`
holds the state of the locomotion tab — a system, a body frame, a gait drawn as a closed smooth
curve through control points — and answers every readout through the library's own front
doors (``displacement``, ``shape_field``, ``optimize_gait``), so that the page shows exactly the
numbers the command line gives for the same gait. :mod:`~geomotion.studio.fixed_base_session`
does the same for the fixed-base tab (a mechanism, start/goal/via points, a cost: the plan
``geomotion plan`` computes). The web page binds to them.
"""

from __future__ import annotations

from geomotion.studio.fixed_base_session import FixedBaseSession
from geomotion.studio.locomotion_session import GaitReadout, LocomotionSession

__all__ = ["FixedBaseSession", "GaitReadout", "LocomotionSession"]
