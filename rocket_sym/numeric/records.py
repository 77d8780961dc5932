"""The JSON form that the result records of ``assess`` share: their fields, in order.

Examples
--------
>>> from dataclasses import dataclass
>>> @dataclass(frozen=True)
... class Check(FieldsToDict):
...     id: str
...     assumptions: tuple
>>> Check("burnout", (7,)).to_dict()
{'id': 'burnout', 'assumptions': [7]}
"""

from __future__ import annotations

from dataclasses import fields

__all__ = ["FieldsToDict"]


class FieldsToDict:
    """Mixin of a dataclass whose JSON form is each of its fields by name, a tuple written as a list."""

    def to_dict(self) -> dict:
        """Plain dict for JSON."""
        return {f.name: (list(value) if isinstance(value := getattr(self, f.name), tuple) else value)
                for f in fields(self)}
