"""The result protocol for the impact package's results that are evaluated, never solved."""

from __future__ import annotations

from typing import ClassVar

from geomotion.results import ResultMixin

__all__ = ["Evaluated"]


class Evaluated(ResultMixin):
    """A result computed by a closed form or a completed simulation (failures raise instead).

    ``success`` is always true; ``message`` is the class's ``_how`` (override the property for
    a message that depends on the result).
    """

    _how: ClassVar[str] = "closed form"

    @property
    def success(self) -> bool:
        """Always true: a failure raises instead of returning."""
        return True

    @property
    def message(self) -> str:
        """How the result was obtained."""
        return self._how
