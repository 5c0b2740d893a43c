"""One error type for input the tool cannot use, and the helpers every layer shares.

:class:`FoonError` carries where the problem is (path, 1-based line and column) and
the exit code the CLI should use, so every layer reports the GNU way
(``path:line:col: message``) and the CLI never shows a traceback for bad input.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

# Exit codes (ruff and GNU tools): problems found, could not run, our own bug.
EXIT_PROBLEMS = 1
EXIT_USAGE = 2
EXIT_INTERNAL = 3


class FoonError(Exception):
    """Input the tool cannot use: a one-line message with where and what to do."""

    def __init__(self, message: str, path: str | None = None, line: int | None = None,
                 col: int | None = None, *, exit_code: int = EXIT_USAGE) -> None:
        super().__init__(message)
        self.message = message
        self.path = path
        self.line = line
        self.col = col
        self.exit_code = exit_code

    def location(self) -> str:
        parts = [p for p in (self.path, self.line, self.col) if p is not None]
        return ":".join(str(p) for p in parts)

    def __str__(self) -> str:
        where = self.location()
        return f"{where}: {self.message}" if where else self.message


def os_reason(exc: OSError) -> str:
    """An OSError as the lower-case reason GNU tools print ('no such file or directory')."""
    return (exc.strerror or str(exc)).lower()


@contextmanager
def paused_gc() -> Iterator[None]:
    """Pause the cyclic GC: loading makes many small objects and no cycles, and the
    collector would otherwise walk the young heap again and again."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()
