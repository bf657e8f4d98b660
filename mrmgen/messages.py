"""The messages of one period of controller.layout = "modules" (docs/bus.md): who sends what to
whom, the field order, types and sizes, the header and the checksum.

Dependency-free: the bus budget (mrmgen.buses), the generator (templates/bus.h.j2) and the
simulation read the same layout. Every message is a little-endian byte string with no padding:

    byte 0      kind << 5 | node          kind: STATE 1, TARGET 2; node: 0 the head, i module i
    byte 1      status                    the sender's status code (mrmgen.status.STATUS)
    bytes 2-3   sequence number           uint16, +1 per message of its sender and kind (wraps)
    ...         the fields below          IEEE 754 binary64 (double) or binary32 (float) each
    last 2      CRC-16/CCITT-FALSE        of every byte before it (poly 0x1021, init 0xFFFF, no
                                          reflection, no final xor; check value 0x29B1)

A state message names its sender (module i); a target message its destination (module i).
On a bus every node hears every message (CAN, CAN FD and EtherCAT do): module i also reads the
states and targets of the modules before it, the inputs of its IDC term (eq. 2-3).
"""

from __future__ import annotations

from dataclasses import dataclass

KIND_BITS, NODE_BITS = 3, 5  # byte 0 of the header
MAX_MODULES = (1 << NODE_BITS) - 1  # node 0 is the head
HEADER_BYTES = 4  # kind|node, status, sequence number
CRC_BYTES = 2
REAL_BYTES = {"double": 8, "float": 4}
CRC_POLY, CRC_INIT = 0x1021, 0xFFFF  # CRC-16/CCITT-FALSE
CRC_CHECK = 0x29B1  # of the ASCII bytes "123456789"
HEAD_NODE = 0


@dataclass(frozen=True)
class Message:
    """One message kind: its payload fields (reals, in this order) after the header."""

    name: str
    kind: int
    sender: str
    receivers: str
    fields: tuple[tuple[str, str], ...]  # (name, meaning)
    doc: str

    def size(self, precision: str = "double") -> int:
        """Bytes of the message on the wire: header, fields, CRC."""
        return HEADER_BYTES + REAL_BYTES[precision] * len(self.fields) + CRC_BYTES

    def layout(self, precision: str = "double") -> list[tuple[int, int, str, str]]:
        """(offset, bytes, name, type) of every part of the message, in wire order."""
        r = REAL_BYTES[precision]
        out = [(0, 1, "kind_node", "uint8"), (1, 1, "status", "uint8"), (2, 2, "seq", "uint16")]
        out += [(HEADER_BYTES + r * i, r, f, precision) for i, (f, _) in enumerate(self.fields)]
        out.append((self.size(precision) - CRC_BYTES, CRC_BYTES, "crc", "uint16"))
        return out


STATE = Message(
    "state",
    1,
    "module i, when it samples its sensors",
    "the head; the modules after i (their IDC)",
    (("q", "joint angle q_i (rad)"), ("qd", "joint rate qd_i (rad/s)")),
    "the module's encoder sample and its input status",
)
TARGET = Message(
    "target",
    2,
    "the head, after its step",
    "module i; the modules after i (their IDC)",
    (
        ("q_d", "reference q_d,i (rad)"),
        ("qd_d", "reference rate qd_d,i (rad/s)"),
        ("qdd_d", "reference acceleration qdd_d,i (rad/s^2)"),
        ("tau_jf", "interaction torque tau_jf,i = (J^T f)_i (N m)"),
    ),
    "the head's targets for joint i and its status",
)
MESSAGES = (STATE, TARGET)


def cycle_messages(n: int) -> list[tuple[Message, int]]:
    """The messages of one period, in the order they are sent: every module's state, then the
    head's target for every module; (message, node) with node the module's number 1..n."""
    return [(STATE, i) for i in range(1, n + 1)] + [(TARGET, i) for i in range(1, n + 1)]


def crc16(data: bytes) -> int:
    """CRC-16/CCITT-FALSE of `data`, bit by bit (the generated C uses a 16-entry table)."""
    crc = CRC_INIT
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ CRC_POLY) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def crc16_nibble_table() -> list[int]:
    """The CRC of each 4-bit value shifted to the top nibble: the generated C's table."""
    table = []
    for v in range(16):
        crc = v << 12
        for _ in range(4):
            crc = ((crc << 1) ^ CRC_POLY) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
        table.append(crc)
    return table
