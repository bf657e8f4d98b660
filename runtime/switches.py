"""The adaptation / intention switches of a compiled controller (the host library's and the
target program's), held as the status header's flag bits that its step reads."""

from __future__ import annotations

from mrmgen.status import FLAGS

ALL_ON = FLAGS["ADAPTATION"] | FLAGS["INTENTION"]


class FlagSwitches:
    """`adaptation` (eq. 28-29 weight updates) and `intention` (eq. 31-33 estimate) as properties
    over `_adaptation` / `_intention`; a subclass passes a change on in `_apply_flags`."""

    _adaptation: bool
    _intention: bool

    @property
    def adaptation(self) -> bool:
        return self._adaptation

    @adaptation.setter
    def adaptation(self, on: bool) -> None:
        self._adaptation = bool(on)
        self._apply_flags()

    @property
    def intention(self) -> bool:
        return self._intention

    @intention.setter
    def intention(self, on: bool) -> None:
        self._intention = bool(on)
        self._apply_flags()

    def _flags(self) -> int:
        """The switches as the header's flag bits."""
        return (FLAGS["ADAPTATION"] if self._adaptation else 0) | (FLAGS["INTENTION"] if self._intention else 0)

    def _apply_flags(self) -> None:
        """Pass the switches on to the controller: nothing to do where every message carries them."""
