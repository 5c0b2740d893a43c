"""The ``foon`` program's early exit (foon_tui.cli.dispatch.run): what a command loaded
goes with the process, not one object at a time when the command returns; main() as a
library frees it as usual."""

from __future__ import annotations

import gc
import os
import sys
import weakref

import pytest

from foon_tui import cache
from foon_tui.cli import dispatch
from tests.helpers.fixtures import SOUP_GOAL


@pytest.fixture
def loaded(monkeypatch) -> list[weakref.ref]:
    """Weak references to each PreparedFoon a command loads."""
    refs: list[weakref.ref] = []
    real = cache.load_search

    def spy(*args, **kwargs):
        found = real(*args, **kwargs)
        refs.append(weakref.ref(found[0]))
        return found

    monkeypatch.setattr(cache, "load_search", spy)
    return refs


def _argv(foon_dir) -> list[str]:
    return ["search", "--foon", str(foon_dir / "universal.txt"), *SOUP_GOAL, "--no-cache"]


@pytest.fixture
def gc_back():
    """run() turns the collector off for good (the process is leaving): on again after."""
    was = gc.isenabled()
    yield
    if was:
        gc.enable()


def test_the_early_exit_takes_what_the_command_loaded(foon_dir, loaded, monkeypatch, capsys,
                                                      gc_back):
    alive_at_exit = []
    collecting = []

    def exit_now(code: int):
        collecting.append(gc.isenabled())
        gc.collect()
        alive_at_exit.append([ref() is not None for ref in loaded])
        raise SystemExit(code)

    monkeypatch.setattr(os, "_exit", exit_now)
    monkeypatch.setattr(sys, "argv", ["foon", *_argv(foon_dir)])
    monkeypatch.setattr(dispatch, "_kept", None)  # run() sets it; put back afterwards
    with pytest.raises(SystemExit) as exited:
        dispatch.run()
    assert exited.value.code == 0 and "1. turn on" in capsys.readouterr().out
    assert alive_at_exit == [[True]]  # still held when the process leaves
    # No collection since the command: the first would walk all it loaded (still young).
    assert collecting == [False]


def test_main_as_a_library_frees_what_the_command_loaded(foon_dir, loaded, capsys):
    assert dispatch._kept is None
    assert dispatch.main(_argv(foon_dir)) == 0
    gc.collect()
    assert len(loaded) == 1 and loaded[0]() is None
    dispatch.keep_until_exit(object())  # outside run(): nothing is kept
    assert dispatch._kept is None
