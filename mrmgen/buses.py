"""The buses the module firmware's messages can travel on, as data, and the bus time of a period.

A bus is one `Bus` below: its bit rates and the cost of a frame in bits. The code that computes
the budget reads these fields and never branches on a bus's name; docs/bus.md gives the frame
formats they come from. `bus_budget` is the computation the design stage and `generate` use:
the bytes and frames of every message of a period (mrmgen.messages), the bus time they take
(the sum over frames of their bits at their bit rates) and the lowest sample period that holds
them. It counts worst cases (every stuff bit CAN can insert) and nothing but the bus: the nodes'
computation and the latency come on top (docs/bus.md, "Latency").

Dependency-free but for mrmgen.messages, so that the option table can name the kinds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from mrmgen.messages import MAX_MODULES, Message, cycle_messages

if TYPE_CHECKING:
    from mrmgen.config import Chain

TIMEOUT_PERIODS = 5  # bus.timeout_s = 0: this many sample periods (and the firmware's default)


@dataclass(frozen=True)
class Bus:
    """One bus: bit rates and what a frame costs beside its payload (docs/bus.md)."""

    name: str
    description: str  # what `mrmgen buses` says
    bitrate: float  # bit/s of the data phase: the default of bus.bitrate (inf: no time)
    nominal_bitrate: float | None  # bit/s of the arbitration phase (CAN FD); None: the data rate
    max_payload: int  # data bytes per frame
    payload_sizes: tuple[int, ...] = ()  # the lengths a frame can have (CAN FD's DLC); (): any
    min_payload: int = 0  # a shorter payload is padded to this (Ethernet's 64-byte frame)
    nominal_bits: int = 0  # per frame at the nominal rate, their worst-case stuff bits included
    data_bits: tuple[tuple[int, int], ...] = ((1 << 30, 0),)  # (up to payload, fixed bits) at the data rate
    stuffed_bits: int = 0  # fixed bits stuffed together with the payload (CAN: SOF to CRC)
    stuffing: bool = False  # worst-case bit stuffing: a stuff bit after every 4 of the stuffed bits
    message_bytes: int = 0  # per message within a frame (EtherCAT: a datagram's header and counter)
    packs: bool = False  # one frame carries the messages of a phase (EtherCAT); else a message has its own


BUSES: dict[str, Bus] = {
    b.name: b
    for b in (
        Bus("ideal", "no overhead and no time: the layout's reference", math.inf, None, 1 << 30, packs=True),
        # CAN 2.0A (ISO 11898-1), 11-bit identifier: SOF, id, RTR, IDE, r0, DLC, data, CRC,
        # delimiters, ACK, EOF and the 3-bit intermission: 47 + 8 s bits, of which the 34 + 8 s from
        # SOF to the CRC may be stuffed (Davis et al. 2007): 55 to 135 bits for 0 to 8 bytes
        Bus("can", "CAN 2.0A, 8 data bytes per frame", 1e6, None, 8, nominal_bits=47, stuffed_bits=34, stuffing=True),
        # CAN FD (ISO 11898-1:2015) with bit-rate switch: SOF to BRS (17 bits, 4 stuff bits at worst)
        # and CRC delimiter to intermission (13) at the nominal rate; ESI and DLC (5), the stuff count
        # (4 + 1 fixed stuff bit) and the CRC (17 bits + 5 fixed stuff bits up to 16 bytes, 21 + 6
        # above) at the data rate, the payload and ESI/DLC dynamically stuffed
        Bus(
            "can-fd",
            "CAN FD, 64 data bytes per frame, 1 Mbit/s arbitration, 5 Mbit/s data",
            5e6,
            1e6,
            64,
            payload_sizes=(0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64),
            nominal_bits=34,
            data_bits=((16, 32), (64, 37)),
            stuffed_bits=5,
            stuffing=True,
        ),
        # EtherCAT: one Ethernet frame per phase through every module: preamble and SFD (8 bytes),
        # MAC header (14), EtherCAT header (2), FCS (4) and the inter-frame gap (12); per message a
        # datagram: 10 bytes of header and a 2-byte working counter; the datagrams padded to 44 bytes
        # (a 64-byte frame); at most 1498 bytes of datagrams per frame
        Bus(
            "ethercat",
            "EtherCAT, one 100BASE-TX frame per phase, a datagram per message",
            100e6,
            None,
            1498,
            min_payload=44,
            data_bits=((1498, 8 * 40),),
            message_bytes=12,
            packs=True,
        ),
    )
}
BUS_KINDS = tuple(BUSES)


def bus(name: str | Bus) -> Bus:
    """The bus called `name` (or `name` itself); a KeyError names the choices."""
    if isinstance(name, Bus):
        return name
    try:
        return BUSES[name]
    except KeyError:
        raise KeyError(f"unknown bus {name!r} (choose {', '.join(BUSES)})") from None


def padded(b: Bus, payload: int) -> int:
    """The payload bytes a frame really carries: padded to its minimum and to the next length it can have."""
    p = max(payload, b.min_payload)
    return next((s for s in b.payload_sizes if s >= p), p) if b.payload_sizes else p


def frame_bits(b: Bus, payload: int) -> tuple[int, int]:
    """(bits at the nominal rate, bits at the data rate) of one frame with `payload` bytes, worst case."""
    if payload > b.max_payload:
        raise ValueError(f"{b.name}: a frame carries at most {b.max_payload} bytes, got {payload}")
    p = padded(b, payload)
    fixed = next(bits for upto, bits in b.data_bits if p <= upto)
    stuff = (b.stuffed_bits + 8 * p - 1) // 4 if b.stuffing else 0
    return b.nominal_bits, fixed + 8 * p + stuff


def frame_time(b: Bus, payload: int, bitrate: float | None = None) -> float:
    """Seconds one frame with `payload` bytes occupies the bus; `bitrate`: the data rate (None: the bus's)."""
    rate = b.bitrate if not bitrate else bitrate
    nominal, data = frame_bits(b, payload)
    nominal_rate = b.nominal_bitrate or rate
    return nominal / nominal_rate + data / rate


def frames_of(b: Bus, payloads: list[int]) -> list[int]:
    """The payload of each frame the messages of one sender's phase need: each message split into
    frames of max_payload bytes, or (a bus that packs) the messages' datagrams packed into frames."""
    if not b.packs:
        return [min(b.max_payload, p - k) for p in payloads for k in range(0, max(p, 1), b.max_payload)]
    frames, fill = [], 0
    for p in payloads:
        size = p + b.message_bytes
        if size > b.max_payload:
            raise ValueError(f"{b.name}: a message of {p} bytes does not fit one frame")
        if fill + size > b.max_payload:
            frames.append(fill)
            fill = 0
        fill += size
    return frames + [fill] if payloads else frames


@dataclass(frozen=True)
class MessageBudget:
    """One message of a period on the bus."""

    message: str  # "state" or "target"
    node: int  # the module it comes from (state) or goes to (target)
    bytes: int  # on the wire, header and CRC included
    frames: int  # the frames it needs of its own (a bus that packs: 0, it shares its phase's)
    time_s: float  # its bus time (a bus that packs: its bytes' share of its phase's frames)


@dataclass(frozen=True)
class BusBudget:
    """The messages of one period of a chain on one bus, and whether they fit the sample period."""

    kind: str
    bitrate: float  # bit/s of the data
    nominal_bitrate: float  # bit/s of the arbitration phase (the data rate but for CAN FD)
    precision: str
    modules: int
    sample_period_s: float
    messages: tuple[MessageBudget, ...]
    frames: int  # per period
    bytes: int  # per period, on the wire
    bus_time_s: float  # per period
    lowest_sample_period_s: float  # the bus time: the shortest T_s the bus carries the messages in
    fits: bool  # bus_time_s <= sample_period_s

    @property
    def utilisation(self) -> float:
        """bus_time_s / sample_period_s"""
        return self.bus_time_s / self.sample_period_s

    def table(self) -> str:
        """The budget as lines for a terminal."""
        rate = "no limit" if math.isinf(self.bitrate) else f"{self.bitrate / 1e6:g} Mbit/s"
        if self.nominal_bitrate != self.bitrate:
            rate += f" data, {self.nominal_bitrate / 1e6:g} Mbit/s arbitration"
        head = [
            f"{self.kind} ({rate}), {self.modules} modules, {self.precision}:",
            f"  {'message':<10} {'node':>4} {'bytes':>6} {'frames':>7} {'bus time':>10}",
        ]
        rows = [
            f"  {m.message:<10} {m.node:>4} {m.bytes:>6} {m.frames:>7} {1e6 * m.time_s:>8.2f} us" for m in self.messages
        ]
        verdict = "fits" if self.fits else "does NOT fit"
        tail = [
            f"  per period: {self.bytes} bytes, {self.frames} frames, {1e6 * self.bus_time_s:.2f} us of bus time, "
            f"{100 * self.utilisation:.3g} % of T_s = {self.sample_period_s:g} s: {verdict}; lowest T_s "
            f"{self.lowest_sample_period_s:.3g} s"
        ]
        return "\n".join(head + rows + tail)


def cycle_budget(
    n: int, sample_period: float, precision: str = "double", kind: str | Bus = "ideal", bitrate: float = 0.0
) -> BusBudget:
    """The messages of one period of an n-joint chain on bus `kind` (`bitrate` 0: the bus's)."""
    b = bus(kind)
    rate = bitrate or b.bitrate
    sent = cycle_messages(n)
    phases: dict[str, list[tuple[Message, int]]] = {}
    for msg, node in sent:  # a phase: the messages sent at one time (every state, every target)
        phases.setdefault(msg.name, []).append((msg, node))
    rows, frames, total = [], 0, 0.0
    for group in phases.values():
        sizes = [m.size(precision) for m, _ in group]
        if b.packs:  # one phase's frames, shared in proportion to each message's bytes
            fr = frames_of(b, sizes)
            t = sum(frame_time(b, p, rate) for p in fr)
            weight = sum(s + b.message_bytes for s in sizes)
            rows += [
                MessageBudget(m.name, node, s, 0, t * (s + b.message_bytes) / weight)
                for (m, node), s in zip(group, sizes)
            ]
            frames, total = frames + len(fr), total + t
            continue
        for (m, node), s in zip(group, sizes):
            fr = frames_of(b, [s])
            t = sum(frame_time(b, p, rate) for p in fr)
            rows.append(MessageBudget(m.name, node, s, len(fr), t))
            frames, total = frames + len(fr), total + t
    return BusBudget(
        kind=b.name,
        bitrate=rate,
        nominal_bitrate=b.nominal_bitrate or rate,
        precision=precision,
        modules=n,
        sample_period_s=sample_period,
        messages=tuple(rows),
        frames=frames,
        bytes=sum(r.bytes for r in rows),
        bus_time_s=total,
        lowest_sample_period_s=total,
        fits=total <= sample_period,
    )


def bus_budget(
    chain: Chain, precision: str = "double", kind: str | None = None, bitrate: float | None = None
) -> BusBudget:
    """The budget of `chain`'s messages at its controller.sample_period on its [bus] (or on `kind`
    at `bitrate`, 0 or None: that bus's own rate)."""
    kind = chain.bus.kind if kind is None else kind
    rate = (chain.bus.bitrate if kind == chain.bus.kind else 0.0) if bitrate is None else bitrate
    return cycle_budget(chain.n, chain.controller.sample_period, precision, kind, rate)


def timeout_periods(chain: Chain) -> int:
    """bus.timeout_s in whole sample periods (rounded down; 0 given: TIMEOUT_PERIODS): a node stops
    when its newest message from a sender it needs is more than this many of its periods old."""
    ts, t = chain.controller.sample_period, chain.bus.timeout_s
    return TIMEOUT_PERIODS if t == 0 else int(math.floor(t / ts * (1 + 1e-12)))


def timeout_s(chain: Chain) -> float:
    """bus.timeout_s, or its default (TIMEOUT_PERIODS sample periods)."""
    return chain.bus.timeout_s or TIMEOUT_PERIODS * chain.controller.sample_period


def check_sections(ck, n: int, sections: dict) -> None:
    """Load-time checks across keys of the module layout (through `ck.fail`): the module count
    the message header can name, and a round trip the timeout lets the modules start with."""
    c, b = sections["controller"], sections["bus"]
    if c.layout == "modules" and n > MAX_MODULES:
        ck.fail(
            "controller.layout",
            f'"modules" gives each joint a node number in the 5 bits of the message header: at most '
            f'{MAX_MODULES} modules, this chain has {n} joints (use layout "central")',
        )
    timeout = b.timeout_s or TIMEOUT_PERIODS * c.sample_period
    round_trip = 2.0 * b.latency_s + b.jitter_s
    if round_trip >= timeout:
        ck.fail(
            "bus.latency_s",
            f"a module's first target arrives a round trip after its first state, 2 latency_s + jitter_s = "
            f"{round_trip:g} s, not before bus.timeout_s = {timeout:g} s"
            + (f" ({TIMEOUT_PERIODS} sample periods)" if not b.timeout_s else "")
            + ": every module would stop (BUS_TIMEOUT) before it; raise bus.timeout_s above the round trip",
        )


def check_fit(chain: Chain, precision: str = "double") -> BusBudget:
    """The budget of `chain` with controller.layout = "modules"; a ConfigError naming
    controller.sample_period and bus.kind when its messages do not fit the sample period."""
    budget = bus_budget(chain, precision)
    if not budget.fits:
        from mrmgen.checker import ConfigError

        raise ConfigError(
            chain.source,
            "controller.sample_period, bus.kind",
            f"the {len(budget.messages)} messages of a period ({budget.bytes} bytes, {budget.frames} frames, "
            f"{precision}) take {1e3 * budget.bus_time_s:.4g} ms of bus time on {budget.kind}, more than the "
            f"sample period {1e3 * budget.sample_period_s:g} ms; the lowest sample period that fits is "
            f"{1e3 * budget.lowest_sample_period_s:.4g} ms (or choose a faster bus: `mrmgen buses`)",
        )
    return budget
