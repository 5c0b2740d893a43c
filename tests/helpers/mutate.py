"""Mutations of real FOON files for fuzzing (the hypothesis test and benchmarks/fuzz.py).

A mutation is data (kind, where, which payload), so hypothesis can shrink it and a
long campaign can draw it from a seeded random generator; :func:`apply` does the rest.
"""

from __future__ import annotations

from typing import NamedTuple

KINDS = ("flip", "truncate", "insert", "delete_line", "duplicate_line")

# What goes in: huge numbers, odd Unicode, long whitespace runs, line endings, separators.
PAYLOADS = (
    b"9" * 400, b"7" * 5000, b"1:" + b"5" * 320, "²".encode(), "٣".encode(), "\u2028".encode(),
    "\ufeff".encode(), "\u0301".encode(), " " * 20_000 + "x", b"\t" * 50, b"\r", b"\r\r\n",
    b"\n//\n", b"//", b"\x00", b"\xff\xfe", b"[", b"{", b"<", b"#", b"# Source:",
    b"# Provenance:\tf.txt:", b"\nO\t", b"\nS\t", b"\nM\t", b"Assumed", b"\t-1", b"\t0:60",
)


class Mutation(NamedTuple):
    kind: str
    at: float  # where, as a fraction of the file
    payload: int  # which payload (insertions) or bit (flips)


def apply(data: bytes, mutations: list[Mutation]) -> bytes:
    out = bytearray(data)
    for m in mutations:
        pos = min(int(m.at * len(out)), len(out))
        if m.kind == "flip" and out:
            out[min(pos, len(out) - 1)] ^= 1 << (m.payload % 8)
        elif m.kind == "truncate":
            del out[pos:]
        elif m.kind == "insert":
            payload = PAYLOADS[m.payload % len(PAYLOADS)]
            out[pos:pos] = payload if isinstance(payload, bytes) else payload.encode()
        elif m.kind in ("delete_line", "duplicate_line"):
            start = out.rfind(b"\n", 0, pos) + 1
            end = out.find(b"\n", pos)
            end = len(out) if end < 0 else end + 1
            if m.kind == "delete_line":
                del out[start:end]
            else:
                out[start:start] = out[start:end]
    return bytes(out)
