"""The ``success``/``message`` half of the result protocol for closed-form results."""

from __future__ import annotations

from typing import ClassVar

__all__ = ["ClosedForm"]


class ClosedForm:
    """A result computed in closed form (or one that raises on failure): always successful.

    Subclasses set ``_how``, the sentence :attr:`message` returns.
    """

    _how: ClassVar[str] = "closed form"

    @property
    def success(self) -> bool:
        """Always True: the computation raises instead of failing.

        Returns
        -------
        bool
        """
        return True

    @property
    def message(self) -> str:
        """How the result was obtained.

        Returns
        -------
        str
        """
        return self._how
