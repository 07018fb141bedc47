"""``field --kind connection``: help, JSON and figure agree on the sign of A (issue 13).

The JSON holds the row of ``+A`` (``ξ = −A ṙ``) and says so in ``sign``; the figure draws ``−A``
(the shape velocities that give a positive body velocity) and labels it so.
"""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from click.testing import CliRunner

from geomotion.cli import main
from geomotion.locomotion.fields import shape_field
from geomotion.locomotion.models import locomotion_model

COMPONENTS = {"x": 0, "y": 1, "theta": 2}


@pytest.mark.parametrize("component", list(COMPONENTS))
def test_json_values_are_plus_a_and_say_so(component: str) -> None:
    out = CliRunner().invoke(
        main,
        ["field", "floating-snake", "--kind", "connection", "--component", component,
         "--grid", "5", "--json"],
    )  # fmt: skip
    assert out.exit_code == 0, out.output
    data = json.loads(out.output)
    assert data["sign"] == "+A" and list(data)[-1] == "sign"
    model = locomotion_model("floating-snake")
    mesh = np.stack(np.meshgrid(*map(np.array, data["axes"]), indexing="ij"), axis=-1)
    plus_a = model.connection.values(mesh).connection[..., COMPONENTS[component], :]
    np.testing.assert_allclose(np.array(data["values"]), plus_a, rtol=1e-12, atol=1e-15)
    assert np.abs(plus_a).max() > 0.05  # a sign error could not hide in zeros


def test_other_kinds_keep_their_document() -> None:
    out = CliRunner().invoke(main, ["field", "floating-snake", "--grid", "3", "--json"])
    assert out.exit_code == 0, out.output
    assert "sign" not in json.loads(out.output)


def test_help_text_and_figure_name_the_same_signs() -> None:
    helptext = CliRunner().invoke(main, ["field", "--help"]).output
    flat = " ".join(helptext.split())
    assert "+A^c" in flat and "arrows are −A^c" in flat and "(−A row)" not in flat
    text = (
        CliRunner()
        .invoke(
            main,
            ["field", "floating-snake", "--kind", "connection", "--component", "x", "--grid", "3"],
        )
        .output
    )
    assert "values are +A^x (ξ = −A ṙ); the figure's arrows are −A^x" in text
    from geomotion.plots.locomotion import shape_field_figure

    model = locomotion_model("floating-snake")
    result = shape_field(model, "connection", "x", grid=5)
    fig = shape_field_figure(model.body, result)
    try:
        titles = " ".join(ax.get_title(loc="left") for ax in fig.axes)
        assert "$-A^{x}$" in titles
        # and the arrows drawn are −A^x (those a sign slip would flip)
        from matplotlib.quiver import Quiver

        arrows = [c for ax in fig.axes for c in ax.collections if isinstance(c, Quiver)]
        assert len(arrows) == 1
        quiver = arrows[0]
        at = np.stack([np.ravel(quiver.X), np.ravel(quiver.Y)], axis=-1)
        minus_a = -model.connection.values(at).connection[:, 0, :]
        drawn = np.stack([np.ravel(quiver.U), np.ravel(quiver.V)], axis=-1)
        moving = np.linalg.norm(minus_a, axis=-1) > 1e-9  # the straight shape has A^x = 0
        assert moving.sum() >= 8
        drawn, minus_a = drawn[moving], minus_a[moving]
        cosine = np.sum(drawn * minus_a, axis=-1) / (
            np.linalg.norm(drawn, axis=-1) * np.linalg.norm(minus_a, axis=-1)
        )
        np.testing.assert_allclose(cosine, 1.0, atol=1e-9)  # same direction as −A at each arrow
    finally:
        plt.close(fig)
