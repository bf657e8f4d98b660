"""The runtime switches of a controller (the host library's, the target program's and the Python
reference's): one per part of the law that `mrmgen simulate --without PART` can remove, held as the
status header's flag bits (mrmgen.status.FLAGS) that a compiled step reads."""

from __future__ import annotations

from typing import overload

from mrmgen.status import ALL_FLAGS, FLAGS, PARTS

ALL_ON = ALL_FLAGS


class _Switch:
    """A bool attribute kept as `_<name>`; setting it passes the change on (`_apply_flags`)."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.attr = "_" + name

    @overload
    def __get__(self, obj: None, owner: type) -> _Switch: ...
    @overload
    def __get__(self, obj: FlagSwitches, owner: type) -> bool: ...
    def __get__(self, obj: FlagSwitches | None, owner: type) -> _Switch | bool:
        return self if obj is None else getattr(obj, self.attr, True)

    def __set__(self, obj: FlagSwitches, on: bool) -> None:
        setattr(obj, self.attr, bool(on))
        obj._apply_flags()


def switches_off(without) -> dict[str, bool]:
    """{part: False} for each part named in `without` (mrmgen.status.PARTS), checked."""
    bad = [p for p in without if p not in PARTS]
    if bad:
        raise ValueError(f"without: unknown part {bad[0]!r}; the parts are {', '.join(PARTS)}")
    return {p: False for p in without}


class FlagSwitches:
    """The switches of a controller, as properties over `_<part>` (every part on unless set off);
    a subclass passes a change on in `_apply_flags`."""

    adaptation = _Switch()  # eq. (36): W2 adapts; off: W2 frozen
    intention = _Switch()  # eq. (15)-(22): the intention estimate; off: x_hd held at x0
    fuzzy = _Switch()  # eq. (35): the term W2^T S1; off: left out of the law
    idc = _Switch()  # eq. (2)-(3): the nominal coupling feed-forward L_i; off: left out
    jtf = _Switch()  # eq. (10): the joint torque feedback tau_c / beta in C_i; off: left out

    def set_switches(self, **on: bool) -> None:
        """Set several switches at once (one `_apply_flags`): `set_switches(fuzzy=False)`."""
        for part, value in on.items():
            if part not in PARTS:
                raise ValueError(f"no switch {part!r}; the switches are {', '.join(PARTS)}")
            object.__setattr__(self, "_" + part, bool(value))
        self._apply_flags()

    def _flags(self) -> int:
        """The switches as the header's flag bits."""
        return sum(FLAGS[flag] for part, flag in PARTS.items() if getattr(self, part))

    def _apply_flags(self) -> None:
        """Pass the switches on to the controller: nothing to do where every message carries them."""
