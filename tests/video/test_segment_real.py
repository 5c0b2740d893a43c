"""Segmentation against a real, headless mpv: three units marked while the clip plays."""

from __future__ import annotations

import asyncio
from pathlib import Path

import pytest

from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import init_workspace, open_workspace
from foon_tui.parse import read_file
from foon_tui.times import Reading, TimeFormat
from foon_tui.video.controller import PlayerState, VideoController
from foon_tui.video.locate import resolve_video
from foon_tui.video.segment import Segmentation
from tests.helpers.binaries import make_clip, require_binary

TIMEOUT = 20.0
UNIT = "O1\tbowl\t0\nS1\tempty\nM{n}\t{motion}\nO1\tbowl\t0\nS2\tfull\n//\n"


@pytest.mark.mpv
async def test_three_units_marked_while_playing_have_contiguous_spans(tmp_path: Path) -> None:
    require_binary("mpv")
    init_workspace(tmp_path)
    make_clip(tmp_path / "videos" / "soup.mp4", seconds=8)
    path = tmp_path / "subgraphs" / "0001-soup.txt"
    path.write_text("# Source:\tvideos/soup.mp4\n//\n" + "".join(
        UNIT.format(n=i + 1, motion=m) for i, m in enumerate(("pour", "stir", "heat"))))
    session = Session(open_workspace(tmp_path))
    session.load()
    doc = session.open(path)
    positions: list[float] = []
    moved = asyncio.Event()

    def on_change(state: PlayerState) -> None:
        if state.time_pos is not None:
            positions.append(state.time_pos)
            moved.set()

    async def played_past(seconds: float) -> None:
        async with asyncio.timeout(TIMEOUT):
            while not positions or positions[-1] < seconds:
                moved.clear()
                await moved.wait()

    controller = VideoController(headless=True, root=tmp_path, on_change=on_change)
    try:
        await controller.start()
        await controller.use(resolve_video(sources=doc.subgraph.header("Source"),
                                           subgraph_path=path, root=tmp_path))
        seg = Segmentation([("", "")] * len(doc.units), fmt=TimeFormat.MSSXX,
                           reading=Reading.HUNDREDTHS)
        await controller.toggle_pause()  # play
        boundaries = []
        for k in range(4):  # start of unit 1, then three boundaries
            await played_past(0.3 + 1.2 * k)
            boundaries.append(seg.boundary(await controller.mark_playhead()))
        await controller.toggle_pause()
    finally:
        await controller.stop()
    assert [b.current for b in boundaries] == [0, 1, 2, 3]
    assert boundaries[-1].changes[-1].new  # a fourth unit, to be filled in afterwards
    for i in range(3):  # the three existing units get their spans, checked as in the editor
        check = session.set_times(doc, i, *seg.spans[i])
        assert not check.errors, check.errors
    # A span the validator refuses is not stored: the end before the start (FOON402).
    assert session.set_times(doc, 0, "0:09", "0:01").errors
    assert doc.units[0].motion.spans[0].start.text == seg.spans[0][0]
    session.save(doc)

    saved = read_file(path).subgraph.units
    spans = [(u.motion.spans[0].start, u.motion.spans[0].end) for u in saved]
    for (_, end), (start, _) in zip(spans, spans[1:], strict=False):
        assert end.text == start.text  # contiguous, exactly
    for start, end in spans:
        assert start.seconds < end.seconds
    assert [u.motion.label for u in saved] == ["pour", "stir", "heat"]
