"""The annotator driver of benchmarks/bench_entry.py on one small unit: the file it types
key by key has the reference's unit, and its keys replayed as one burst give the same
file (keeps the benchmark from rotting; the figures are the benchmark's)."""

from __future__ import annotations

import pytest

from foon_tui.parse import read_file
from tests.helpers.app import build, demo_copy, send_burst, settle, until
from tests.helpers.entry import Annotator, file_shapes, ready

pytestmark = pytest.mark.asyncio

UNIT = """//
O15\tkettle\t1
S2\tempty
O16\twater\t1
S5\tin\t[tap]
M11\tfill\t0:02\t0:09
O15\tkettle\t0
S3\tcontains\t{water}
O16\twater\t0
S5\tin\t[kettle]
"""


async def test_the_driver_types_a_unit_and_its_burst_gives_the_same_file(tmp_path):
    reference = tmp_path / "reference.txt"
    reference.write_text(UNIT)
    root = demo_copy(tmp_path, "slow")
    app = build(root, video=False, journal=False)
    async with app.run_test(size=(160, 48)) as pilot:
        await ready(pilot)
        who = Annotator(pilot)
        await who.new_file("tiny.txt")
        await who.enter_units(read_file(reference).subgraph.units)
        await settle(pilot)
    saved = root / "subgraphs" / "tiny.txt"
    assert file_shapes(saved) == file_shapes(reference)
    assert who.entry.per_unit[0] < len(UNIT)  # fewer keys than the bytes (no paste)

    again = demo_copy(tmp_path, "burst")
    burst = again / "subgraphs" / "tiny.txt"
    app = build(again, video=False, journal=False)
    async with app.run_test(size=(160, 48)) as pilot:
        await ready(pilot)
        send_burst(app, who.entry.keys)
        await until(pilot, lambda: burst.exists() and "fill" in burst.read_text(), "the save")
        await settle(pilot)
    assert burst.read_text() == saved.read_text()
