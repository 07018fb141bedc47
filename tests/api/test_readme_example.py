"""The README's Python API example runs as printed (so that it cannot rot)."""

import contextlib
import io
from pathlib import Path

README = Path(__file__).resolve().parents[2] / "README.md"


def _python_api_block() -> str:
    text = README.read_text(encoding="utf-8")
    section = text[text.index("## Python API") :]
    start = section.index("```python\n") + len("```python\n")
    return section[start : section.index("```", start)]


def test_readme_python_example_runs_and_prints_what_it_promises():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(_python_api_block(), "README.md", "exec"), {})
    text = out.getvalue()
    ratio = float(text.splitlines()[0])
    assert 0.55 < ratio < 0.65  # "≈ 0.60"
    assert "minitaur: torque plan" in text
    assert "impulse bounce" in text and "vaulting jump" in text and "SYNTHETIC" in text
