"""Shape checks for data read back from JSON that this program wrote (the parse cache).

Each returns the value when it has the expected type and raises TypeError or ValueError
otherwise, so a reader can turn any damaged or foreign entry into one clean miss.
"""

from __future__ import annotations

from itertools import chain


def text(v) -> str:
    if type(v) is not str:
        raise TypeError("expected a string")
    return v


def opt_text(v) -> str | None:
    return None if v is None else text(v)


def opt_int(v) -> int | None:
    if v is not None and type(v) is not int:
        raise TypeError("expected an integer")
    return v


def opt_float(v) -> float | None:
    if v is not None and type(v) not in (int, float):
        raise TypeError("expected a number")
    return None if v is None else float(v)


def boolean(v) -> bool:
    if type(v) is not bool:
        raise TypeError("expected true or false")
    return v


def below(v, limit: int) -> int:
    """An index into something of ``limit`` items."""
    if type(v) is not int or not 0 <= v < limit:
        raise ValueError("expected a number in range")
    return v


def all_of(values, *types: type) -> tuple:
    """``values`` as a tuple, when each one's type is one of ``types`` (checked in C)."""
    out = tuple(values)
    if not set(map(type, out)) <= set(types):
        raise TypeError(f"expected only {'/'.join(t.__name__ for t in types)}")
    return out


def all_below(values, limit: int, offset: int = 0) -> tuple[int, ...]:
    """``values`` as a tuple, when each is a whole number from ``-offset`` below ``limit - offset``."""
    out = all_of(values, int)
    if out and (min(out) < -offset or max(out) >= limit - offset):
        raise ValueError("expected numbers in range")
    return out


def rows_below(rows, limit: int, kind=tuple) -> list:
    """``rows`` (lists of numbers) as a list of ``kind``, when every number is an index
    into something of ``limit`` items."""
    out = list(map(kind, rows))
    flat = list(chain.from_iterable(out))
    if flat and (not set(map(type, flat)) <= {int} or min(flat) < 0 or max(flat) >= limit):
        raise ValueError("expected numbers in range")
    return out
