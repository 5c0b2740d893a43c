"""What foon-tui accepts from untrusted input, and reading input files within it.

Every file is untrusted (a subgraph, a kitchen, a goal list, ``foon.toml``): numbers
are ASCII digits of bounded length, inputs are regular files of bounded size, and
fuzzy matching looks at a bounded prefix, so no file can crash, hang or exhaust
the tool.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from .errors import EXIT_USAGE, FoonError

MAX_ID_DIGITS = 9  # O/S/M ids: a billion nodes is far beyond any FOON
MAX_TIME_DIGITS = 9  # each part of a time, e.g. the minutes of m:ss (about 1,900 years)
MAX_FUZZY_CHARS = 200  # a longer label is not a typo of a known one
MAX_INPUT_ENV = "FOON_MAX_INPUT_MB"
DEFAULT_MAX_INPUT_MB = 256  # the shared universal FOON is 0.5 MB

_KINDS = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


def is_ascii_digits(text: str) -> bool:
    """``str.isdigit`` accepts '²' and '٣', which ``int`` rejects or reads oddly."""
    return text.isascii() and text.isdigit()


def kind_of(mode: int) -> str:
    """What a non-regular file is, for messages ('a FIFO (named pipe)')."""
    for test, name in _KINDS:
        if test(mode):
            return name
    return "not a regular file"


def max_input_bytes() -> int:
    """The input size limit: ``$FOON_MAX_INPUT_MB`` megabytes, default 256."""
    text = os.environ.get(MAX_INPUT_ENV, "").strip()
    if not text:
        return DEFAULT_MAX_INPUT_MB * 1024 * 1024
    try:
        mb = float(text)
    except ValueError:
        raise FoonError(f"${MAX_INPUT_ENV}={text[:40]!r} is not a number of megabytes",
                        exit_code=EXIT_USAGE) from None
    if not mb > 0 or mb > 1024 * 1024:
        raise FoonError(f"${MAX_INPUT_ENV}={text[:40]!r} must be between 0 and 1048576",
                        exit_code=EXIT_USAGE)
    return int(mb * 1024 * 1024)


def read_input(path: str | Path) -> bytes:
    """The bytes of an input file: a regular file within the size limit.

    A FIFO, device, socket or folder raises :class:`FoonError` at once (it is opened
    non-blocking, so a FIFO with no writer cannot hang us), as does a file over the
    limit; other problems raise ``OSError``.
    """
    limit = max_input_bytes()
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise FoonError(f"{kind_of(info.st_mode)}, not a regular file; "
                            "give the path of a file", str(path), exit_code=EXIT_USAGE)
        if info.st_size > limit:
            raise too_big(path, limit)
        # os.read of the size fstat gave (and on to the end, for a file that grows or
        # does not know its size); a buffered read(limit + 1) allocates the whole limit.
        parts, n = [], 0
        while n <= limit:
            chunk = os.read(fd, min(limit + 1 - n, max(info.st_size + 1 - n, 1 << 16)))
            if not chunk:
                break
            parts.append(chunk)
            n += len(chunk)
    finally:
        os.close(fd)
    if n > limit:  # it grew while we read it
        raise too_big(path, limit)
    return parts[0] if len(parts) == 1 else b"".join(parts)


def too_big(path: str | Path, limit: int) -> FoonError:
    return FoonError(f"larger than the input limit of {limit:,} bytes; "
                     f"raise it with --max-input-mb or ${MAX_INPUT_ENV}", str(path),
                     exit_code=EXIT_USAGE)
