"""A small immutable record base: dataclasses cost several milliseconds of start-up
(they import inspect), and every shell call of dtcalc pays for start-up."""

from __future__ import annotations

from typing import ClassVar


class Record:
    """Immutable fields named in ``_fields``; repr, equality and hashing from them."""

    __slots__ = ()
    _fields: tuple[str, ...] = ()
    _defaults: ClassVar[dict] = {}

    def __init__(self, *args, **kwargs):
        """Fields by position or name, in the order of ``_fields``; missing ones from ``_defaults``."""
        fields = self._fields
        if not args and len(kwargs) == len(fields):  # every field by name (as most records are made): at once
            try:
                values = {name: kwargs[name] for name in fields}
            except KeyError:
                pass  # (a name that is no field: said below)
            else:
                self._init(**values)
                return
        if len(args) > len(self._fields):
            raise TypeError(f"{type(self).__name__} takes {len(self._fields)} fields, got {len(args)}")
        values = dict(zip(self._fields, args, strict=False))
        for name, value in kwargs.items():
            if name not in self._fields or name in values:
                raise TypeError(f"{type(self).__name__}: unexpected or repeated field {name!r}")
            values[name] = value
        for name in self._fields:
            if name not in values:
                if name not in self._defaults:
                    raise TypeError(f"{type(self).__name__}: missing field {name!r}")
                values[name] = self._defaults[name]
        self._init(**values)

    def _init(self, **values) -> None:
        for name, value in values.items():
            object.__setattr__(self, name, value)

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __repr__(self) -> str:
        args = ", ".join(f"{name}={getattr(self, name)!r}" for name in self._fields)
        return f"{type(self).__name__}({args})"

    def __eq__(self, other) -> bool:
        if type(self) is not type(other):
            return NotImplemented
        return all(getattr(self, name) == getattr(other, name) for name in self._fields)

    def __hash__(self) -> int:
        return hash((type(self), *(getattr(self, name) for name in self._fields)))

    def __reduce__(self):
        """For pickle (a worker process is handed records so): the values it holds, set again as made."""
        state = dict(getattr(self, "__dict__", {}))
        for cls in type(self).__mro__:
            for name in getattr(cls, "__slots__", ()):
                if name not in state and hasattr(self, name):
                    state[name] = getattr(self, name)
        return _restored, (type(self), state)


def _restored(cls, state: dict):
    """The record of ``cls`` holding ``state`` (what :meth:`Record.__reduce__` gave)."""
    record = object.__new__(cls)
    for name, value in state.items():
        object.__setattr__(record, name, value)
    return record
