"""read_input: a regular file's bytes, read to its end, within the size limit."""

from __future__ import annotations

import os

import pytest

from foon_tui.errors import FoonError
from foon_tui.limits import MAX_INPUT_ENV, read_input


@pytest.mark.parametrize("size", [0, 1, 65_535, 65_536, 65_537, 300_000])
def test_a_file_is_read_whole(tmp_path, size):
    path = tmp_path / "f.txt"
    data = bytes(range(256)) * (size // 256) + b"x" * (size % 256)
    path.write_bytes(data)
    assert read_input(path) == data


def test_a_file_that_says_it_is_empty_is_read_to_its_end():
    # /proc files are regular files whose fstat size is 0: the size is only where to start.
    data = read_input("/proc/self/maps")
    assert data.count(b"\n") > 3


def test_a_file_longer_than_its_size_said_is_read_on_and_held_to_the_limit(
        tmp_path, monkeypatch):
    path = tmp_path / "f.txt"
    path.write_bytes(b"O\tegg\n" * 50_000)  # 300 KB
    real = os.fstat

    def shrunk(fd):  # as if the file grew after fstat
        info = real(fd)
        return os.stat_result((info.st_mode, *info[1:6], 10, *info[7:]))

    monkeypatch.setattr(os, "fstat", shrunk)
    assert read_input(path) == path.read_bytes()
    monkeypatch.setenv(MAX_INPUT_ENV, "0.1")  # 104,857 bytes
    with pytest.raises(FoonError, match="larger than the input limit of 104,857 bytes"):
        read_input(path)


def test_a_file_over_the_limit_is_refused(tmp_path, monkeypatch):
    path = tmp_path / "f.txt"
    path.write_bytes(b"x" * 2_000)
    monkeypatch.setenv(MAX_INPUT_ENV, "0.001")  # 1,048 bytes
    with pytest.raises(FoonError, match="larger than the input limit"):
        read_input(path)
    path.write_bytes(b"x" * 1_048)
    assert read_input(path) == b"x" * 1_048
