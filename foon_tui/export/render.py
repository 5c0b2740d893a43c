"""Run the real Graphviz ``dot`` program: DOT source in, svg/png/pdf bytes out.

The program is found on PATH and run with an argument list (never a shell); the
source goes in on stdin, so no file name from the user reaches its command line.
"""

from __future__ import annotations

import shutil
import subprocess

from ..errors import FoonError, os_reason

INSTALL_HINT = ("Graphviz's 'dot' program is not installed (or not on PATH): install "
                "graphviz (e.g. 'apt install graphviz') or use --to dot for the source")
TIMEOUT = 300  # seconds; a universal FOON of thousands of units takes well under this


def dot_program() -> str | None:
    return shutil.which("dot")


def render(source: str, fmt: str) -> bytes:
    """``source`` rendered by ``dot -T<fmt>``; raises FoonError when dot is missing or fails."""
    if fmt not in ("svg", "png", "pdf"):
        raise ValueError(f"unknown picture format {fmt!r}")
    program = dot_program()
    if program is None:
        raise FoonError(INSTALL_HINT)
    try:
        done = subprocess.run([program, f"-T{fmt}"], input=source.encode("utf-8"),
                              capture_output=True, timeout=TIMEOUT, check=False)
    except subprocess.TimeoutExpired:
        raise FoonError(f"dot took longer than {TIMEOUT} s; export --to dot and render a "
                        "smaller part") from None
    except OSError as exc:
        raise FoonError(f"cannot run {program}: {os_reason(exc)}") from None
    if done.returncode != 0:
        reason = done.stderr.decode("utf-8", "replace").strip().splitlines()
        raise FoonError(f"dot failed ({reason[0] if reason else f'exit {done.returncode}'})",
                        exit_code=1)
    return done.stdout
