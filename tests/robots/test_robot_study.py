"""The report's URDF section in its quick form: the UR5's plans, claims, table and figure."""

import pytest

pytest.importorskip("adam")

from geomotion.studies.robots import robot_arms_study  # noqa: E402


def test_quick_robot_section_reproduces_its_claims_on_the_ur5():
    section = robot_arms_study(quick=True)
    assert [c.verdict for c in section.claims] == ["reproduced", "reproduced"]
    assert "of a UR5 motion" in section.claims[-1].statement
    (table,) = section.tables
    labels = [row[0] for row in table.rows]
    assert labels == ["biased geodesic", "joint-space quintic"]
    biased, quintic = table.rows
    assert biased[1] < quintic[1]  # ∫‖τ‖² with gravity
    assert biased[5] <= 1.05  # within the URDF speed limits (2001 samples)
    assert [f.name for f in section.figures] == ["fig_robot_ur5"]
