"""The adaptation / intention switches of a compiled controller (the host library's and the
target program's), held as the status header's flag bits that its step reads."""

from __future__ import annotations

from typing import overload

from mrmgen.status import FLAGS

ALL_ON = FLAGS["ADAPTATION"] | FLAGS["INTENTION"]


class _Switch:
    """A bool attribute kept as `_<name>`; setting it passes the change on (`_apply_flags`)."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.attr = "_" + name

    @overload
    def __get__(self, obj: None, owner: type) -> _Switch: ...
    @overload
    def __get__(self, obj: FlagSwitches, owner: type) -> bool: ...
    def __get__(self, obj: FlagSwitches | None, owner: type) -> _Switch | bool:
        return self if obj is None else getattr(obj, self.attr)

    def __set__(self, obj: FlagSwitches, on: bool) -> None:
        setattr(obj, self.attr, bool(on))
        obj._apply_flags()


class FlagSwitches:
    """The two switches of a compiled controller, as properties over `_adaptation` / `_intention`;
    a subclass passes a change on in `_apply_flags`."""

    adaptation = _Switch()  # eq. 28-29 weight updates on/off
    intention = _Switch()  # eq. 31-33 intention estimate on/off
    _adaptation: bool
    _intention: bool

    def _flags(self) -> int:
        """The switches as the header's flag bits."""
        return (FLAGS["ADAPTATION"] if self._adaptation else 0) | (FLAGS["INTENTION"] if self._intention else 0)

    def _apply_flags(self) -> None:
        """Pass the switches on to the controller: nothing to do where every message carries them."""
