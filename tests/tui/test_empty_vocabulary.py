"""Pilot: a workspace without a universal FOON says how to add one."""

from __future__ import annotations

import pytest

from foon_tui.annotate.workspace import EMPTY_VOCABULARY_HINT, data_dir, init_workspace
from tests.helpers.app import build, settle

pytestmark = pytest.mark.asyncio


async def test_an_empty_vocabulary_says_how_to_add_one(tmp_path):
    init_workspace(tmp_path / "fresh")  # universal = [] and no subgraphs: 0 units
    app = build(tmp_path / "fresh")
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        counts = str(app.query_one("#counts").render())
        assert "0 units" in counts and 'universal = ["path/to/FOON.txt"]' in counts
        assert "foon init --universal PATH" in counts
        assert any(EMPTY_VOCABULARY_HINT in str(n.message) for n in app._notifications)


async def test_a_workspace_with_a_universal_foon_shows_no_hint(tmp_path):
    init_workspace(tmp_path / "based", universal=str(data_dir() / "demo/universal/pantry.txt"))
    app = build(tmp_path / "based")
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        counts = str(app.query_one("#counts").render())
        assert "units" in counts and "0 units" not in counts
        assert "foon init --universal" not in counts
        assert not any(EMPTY_VOCABULARY_HINT in str(n.message) for n in app._notifications)
