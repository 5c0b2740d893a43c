"""Private files the app keeps inside a workspace someone else may have prepared.

A cloned workspace can hold anything at the names the app uses (``.foon/journal``,
``.foon/state.json``): a symlink to ``~/.bashrc``, a FIFO, a folder owned by someone
else. So the app's own files are created with ``O_CREAT | O_EXCL | O_NOFOLLOW`` in a
0700 folder it checked (a real folder, ours, inside the workspace), replaced by
rename (which replaces a symlink, never what it points to), and read with
``O_NOFOLLOW | O_NONBLOCK`` and a size limit.
"""

from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path

from ..errors import os_reason

# Refuse to read more than this from one private file (a journal is compacted at 1 MiB).
READ_LIMIT = 64 << 20


class PrivateError(OSError):
    """A private folder or file cannot be used safely; ``str()`` says why and where."""


def inside(path: Path, root: Path) -> bool:
    """True when ``path``, with every symlink resolved, lies in ``root`` (resolved)."""
    try:
        path.resolve().relative_to(root.resolve())
    except (ValueError, OSError, RuntimeError):
        return False
    return True


def private_dir(folder: Path, root: Path | None = None) -> Path:
    """Create (or check) ``folder`` as a 0700 folder of ours, inside ``root`` if given."""
    if root is not None and not inside(folder, root):
        raise PrivateError(f"{folder}: resolves outside the workspace {root} (a symlink?); "
                           "remove it or set [journal] dir in foon.toml")
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
        st = os.lstat(folder)
    except OSError as exc:
        raise PrivateError(f"{folder}: cannot create the folder: {os_reason(exc)}") from None
    if not stat.S_ISDIR(st.st_mode):
        raise PrivateError(f"{folder}: not a folder (a symlink or file is in the way); remove it")
    if st.st_uid != os.getuid():
        raise PrivateError(f"{folder}: owned by uid {st.st_uid}, not by you; remove it")
    if stat.S_IMODE(st.st_mode) != 0o700:
        os.chmod(folder, 0o700)
    return folder


def create(path: Path, *, append: bool = True) -> int:
    """A new file only we can read, opened for writing; never follows or reuses a name."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC
    if append:
        flags |= os.O_APPEND
    return os.open(path, flags, 0o600)


def replace(path: Path, data: bytes, *, durable: bool = True) -> None:
    """Write ``data`` to a fresh private file, then rename it over ``path``."""
    tmp = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp")
    fd = create(tmp, append=False)
    try:
        os.write(fd, data)
        if durable:
            os.fsync(fd)
    except BaseException:
        os.close(fd)
        tmp.unlink(missing_ok=True)
        raise
    os.close(fd)
    os.replace(tmp, path)


def read(path: Path, limit: int = READ_LIMIT, *, follow: bool = False) -> bytes:
    """The bytes of a regular file at ``path`` (never a FIFO or device; not through a
    symlink unless ``follow``)."""
    flags = os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC | (0 if follow else os.O_NOFOLLOW)
    fd = os.open(path, flags)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise PrivateError(f"{path}: not a regular file")
        if st.st_size > limit:
            raise PrivateError(f"{path}: {st.st_size} bytes, over the {limit} byte limit")
        chunks = []
        left = limit + 1
        while left > 0 and (chunk := os.read(fd, min(left, 1 << 20))):
            chunks.append(chunk)
            left -= len(chunk)
        data = b"".join(chunks)
        if len(data) > limit:
            raise PrivateError(f"{path}: over the {limit} byte limit")
        return data
    finally:
        os.close(fd)
