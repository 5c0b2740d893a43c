"""The video pane inside the annotator app, against a real headless mpv.

The demo workspace's green_tea.txt names ``videos/green_tea.mp4`` in its
``# Source:`` header; the tests generate that clip with ffmpeg (no video is
committed), mark unit 1's motion against mpv and check the saved file.
Skipped without mpv or ffmpeg, failed under CI=true.
"""

from __future__ import annotations

import asyncio
import os
import signal
from pathlib import Path

import pytest

from foon_tui.parse import read_file
from foon_tui.tui.widgets.video.pane import VideoPane
from foon_tui.tui.widgets.video.timelog_view import TimelogView
from tests.helpers.app import build, demo_copy, settle, until
from tests.helpers.binaries import make_clip
from tests.helpers.video import demo_with_clip, loaded

pytestmark = pytest.mark.mpv

TEA = "subgraphs/green_tea.txt"
TIMEOUT = 10.0
FRAME = 1 / 25


@pytest.fixture(scope="module")
def clip(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return make_clip(tmp_path_factory.mktemp("clip") / "clip.mp4")


@pytest.fixture
def workspace(tmp_path: Path, clip: Path) -> Path:
    return demo_with_clip(tmp_path, clip)


def set_video_config(root: Path, **values: object) -> None:
    """Change keys of [video] in the workspace's foon.toml."""
    config = root / "foon.toml"
    text = config.read_text()
    for key, value in values.items():
        lines = text.splitlines(keepends=True)
        at = next(i for i, line in enumerate(lines) if line.startswith(f"{key} = "))
        shown = f'"{value}"' if isinstance(value, str) else repr(value).replace("'", '"')
        lines[at] = f"{key} = {shown}\n"
        text = "".join(lines)
    config.write_text(text)


async def keys(pilot, pane: VideoPane, *names: str, seek: bool = True) -> float:
    """Press video keys; each seek is waited for (mpv's playback-restart)."""
    client = pane.controller.client
    for name in names:
        restarted = client.expect_event("playback-restart") if seek else None
        await pilot.press(name)
        await pilot.pause()
        await pane.wait_idle()
        if restarted is not None:
            await asyncio.wait_for(restarted, TIMEOUT)
    position = await client.time_pos()
    assert position is not None
    return position


async def frame_step(pilot, pane: VideoPane) -> float:
    client = pane.controller.client
    before = client.properties["time-pos"]
    await keys(pilot, pane, "alt+u", seek=False)
    await until(pilot, lambda: client.properties.get("time-pos") != before, "a frame")
    position = await client.time_pos()
    assert position is not None
    return position


def motion_times(path: Path, index: int) -> tuple[str, str]:
    unit = read_file(path, path.name).subgraph.units[index]
    assert unit.motion is not None
    span = unit.motion.spans[0]
    return span.start.text, span.end.text


async def test_mark_a_unit_against_mpv_and_save(workspace: Path) -> None:
    set_video_config(workspace, reaction_offset_ms=600)
    app = build(workspace, video_headless=True)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        pane = app.query_one(VideoPane)
        assert pane.video == (workspace / "videos" / "green_tea.mp4").resolve()
        await loaded(pilot, pane)
        assert app.main_screen.doc.display == TEA and app.main_screen.editor.index == 0
        assert app.main_screen.editor.times() == ("0:02", "0:09")
        # The cursor is in a text field: the alt keys mark instead of typing.
        label = app.main_screen.editor._field(("in", 0, None, "label"))
        app.screen.set_focus(label)
        await pilot.pause()
        assert await keys(pilot, pane, "alt+shift+l", "alt+j", "alt+j") == pytest.approx(
            3.0, abs=FRAME)
        await keys(pilot, pane, "alt+w", seek=False)
        assert app.main_screen.editor.times()[0] == "0:02"  # 3.0 s less 600 ms, in the file's m:ss
        assert app.focused is label and app.main_screen.editor.draft.inputs[0].label == "kettle"
        await keys(pilot, pane, "alt+l", "alt+l", "alt+l", "alt+l")
        await keys(pilot, pane, "alt+e", seek=False)
        assert app.main_screen.editor.times() == ("0:02", "0:06")  # 7.0 s less 600 ms
        # An end before the start is refused and says so.
        await keys(pilot, pane, "alt+shift+j", "alt+shift+j")
        await keys(pilot, pane, "alt+e", seek=False)
        assert app.main_screen.editor.times() == ("0:02", "0:06")
        assert any("would come before the start" in str(n.message)
                   for n in app._notifications)
        await pilot.press("ctrl+s")
        await settle(pilot)
        await until(pilot, lambda: not app.main_screen.doc.dirty, "the save")
    assert motion_times(workspace / TEA, 0) == ("0:02", "0:06")
    marks = (workspace / "videos" / "green_tea.marks.tsv").read_text().splitlines()
    # Each mark names the file and the unit it went to.
    assert marks == ["0:02.40\tgreen_tea.txt unit 1 (fill) start 0:02\tsubgraphs/green_tea.txt\t1",
                     "0:06.40\tgreen_tea.txt unit 1 (fill) end 0:06\tsubgraphs/green_tea.txt\t1"]


async def test_hundredths_files_get_hundredths(workspace: Path) -> None:
    tea = workspace / TEA
    tea.write_text(tea.read_text().replace("M12\tboil\t0:10\t1:30", "M12\tboil\t0:10\t1:30:50"))
    app = build(workspace, video_headless=True)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        pane = app.query_one(VideoPane)
        await loaded(pilot, pane)
        await keys(pilot, pane, "alt+l", "alt+l")
        assert await frame_step(pilot, pane) == pytest.approx(2.04, abs=0.005)
        await keys(pilot, pane, "alt+w", seek=False)
        assert app.main_screen.editor.times()[0] == "0:02:04"  # two seconds and a frame
        await pilot.press("ctrl+s")
        await settle(pilot)
        await until(pilot, lambda: not app.main_screen.doc.dirty, "the save")
    assert motion_times(tea, 0) == ("0:02:04", "0:09")


async def test_seek_frame_step_go_to_start_and_reconnect(workspace: Path) -> None:
    (workspace / "logs" / "green_tea.tsv").write_text("0:01\tfill the kettle\n0:06\tboil\n")
    app = build(workspace, video_headless=True)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        pane = app.query_one(VideoPane)
        await loaded(pilot, pane)
        view = app.query_one(TimelogView)
        assert view.path == workspace / "logs" / "green_tea.tsv"
        await until(pilot, lambda: len(view.cues) == 2, "the log")
        assert await keys(pilot, pane, "alt+g") == pytest.approx(2.0, abs=FRAME)  # unit 1
        assert view.current == 0
        client = pane.controller.client
        assert await frame_step(pilot, pane) == pytest.approx(2.0 + FRAME, abs=0.005)
        assert await keys(pilot, pane, "alt+y") == pytest.approx(2.0, abs=0.005)
        assert await keys(pilot, pane, "alt+right") == pytest.approx(7.0, abs=FRAME)
        await until(pilot, lambda: view.current == 1, "the log to follow")
        # Enter on a cue in the log seeks there.
        await pilot.press("alt+t")
        await pilot.pause()
        assert app.focused is view
        await keys(pilot, pane, "up", seek=False)
        await keys(pilot, pane, "enter")
        assert await client.time_pos() == pytest.approx(1.0, abs=FRAME)
        # mpv killed: started again, the video back at the same place.
        first = pane.controller.process
        assert first is not None and first.pid is not None
        os.kill(first.pid, signal.SIGKILL)
        await until(pilot, lambda: not pane.state.connected, "the loss")
        # The real condition: the new mpv back at 1.0 (it reports 0.0 before the seek).
        await until(pilot, lambda: pane.controller.process is not first and pane.state.connected
                    and pane.state.loaded and pane.state.time_pos is not None
                    and abs(pane.state.time_pos - 1.0) <= 0.1, "mpv again, back at 1.0")
        assert await pane.controller.client.time_pos() == pytest.approx(1.0, abs=0.1)
        assert await keys(pilot, pane, "alt+l") == pytest.approx(2.0, abs=0.1)


async def test_help_palette_and_hiding_the_pane(workspace: Path) -> None:
    app = build(workspace, video_headless=True)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        titles = {c.title for c in app.get_system_commands(app.screen)}
        assert {"Video: Mark start", "Video: Mark end", "Video: Play/pause"} <= titles
        await pilot.press("f1")
        await pilot.pause()
        from tests.helpers.app import rich_text

        table = rich_text(app.screen.query_one("#help-keys").content)
        assert "video-mark-start" in table and "alt+w" in table
        await pilot.press("escape")
        await pilot.pause()
        place = app.query_one("#video-pane")
        assert place.display
        await pilot.press("alt+v")
        await pilot.pause()
        assert not place.display
        await pilot.press("alt+v")
        await pilot.pause()
        assert place.display


async def test_without_video_the_pane_is_one_line_and_mpv_is_not_started(tmp_path: Path) -> None:
    root = demo_copy(tmp_path)  # the demo has no videos
    app = build(root, video_headless=True)
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        pane = app.query_one(VideoPane)
        assert pane.video is None and pane.has_class("-no-log")
        assert pane.controller.process is None and pane.state.status == "off"
        assert "no video" in str(pane.query_one("#video-status").render())
        assert "▸ no video" in str(app.main_screen.query_one("#title-bar").render())
        assert app.query_one("#video-pane").outer_size.height <= 3


async def test_a_video_command_from_the_palette(workspace: Path) -> None:
    app = build(workspace, video_headless=True)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        pane = app.query_one(VideoPane)
        await loaded(pilot, pane)
        await pilot.press("ctrl+p")
        await pilot.pause()
        await pilot.press(*"Video: +1", "enter")
        await pilot.pause()
        await until(pilot, lambda: pane.state.time_pos == pytest.approx(1.0, abs=FRAME),
                    "the palette's seek")
