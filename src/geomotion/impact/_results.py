"""The result protocol for the impact package's results that are evaluated, never solved."""

from __future__ import annotations

from geomotion.results import ClosedForm, ResultMixin

__all__ = ["Evaluated"]


class Evaluated(ClosedForm, ResultMixin):
    """A result computed by a closed form or a completed simulation (failures raise instead).

    ``success`` is always true; ``message`` is the class's ``_how`` (override the property for
    a message that depends on the result); ``to_dict``/``summary`` come from
    :class:`~geomotion.results.ResultMixin`.
    """
