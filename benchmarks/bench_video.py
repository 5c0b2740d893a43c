"""Video pane benchmark: how fast log lines and marks show up.

Prints milliseconds (median and max of several runs) for

1. a line appended to a plain ``time<TAB>text`` log until the timestamp-log pane
   shows it (target: within 1000 ms; the pane polls every 0.5 s);
2. loading a 100,000-line plain log into the pane, and rendering one screen of it
   (the Line API renders only visible rows);
3. with a real headless mpv (skipped when mpv or ffmpeg is missing): a mark key
   until the text is in the field, and a seek key until the pane's clock shows it.

    python benchmarks/bench_video.py [--runs 10]
"""

from __future__ import annotations

import argparse
import asyncio
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from textual.app import App, ComposeResult
from textual.widgets import Input

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from foon_tui.annotate.config import VideoSection
from foon_tui.times import Reading, TimeFormat
from foon_tui.tui.keymap import bindings
from foon_tui.tui.widgets.video.actions import VideoActions
from foon_tui.tui.widgets.video.keys import VIDEO
from foon_tui.tui.widgets.video.pane import VideoPane
from foon_tui.tui.widgets.video.timelog_view import TimelogView


def report(name: str, values: list[float], target: float | None = None) -> None:
    ms = [v * 1000 for v in values]
    line = f"{name:<48} median {statistics.median(ms):8.1f} ms   max {max(ms):8.1f} ms"
    if target is not None:
        line += f"   target <= {target:.0f} ms: {'ok' if max(ms) <= target else 'MISSED'}"
    print(line)


class LogHost(App):
    def __init__(self, path: Path) -> None:
        super().__init__()
        self.path = path

    def compose(self) -> ComposeResult:
        yield TimelogView(self.path)


async def wait_for(pilot, predicate, limit: float = 30.0) -> None:
    deadline = time.monotonic() + limit
    while not predicate():
        if time.monotonic() > deadline:
            raise RuntimeError("timed out")
        await pilot.pause(0.005)


async def bench_tail(folder: Path, runs: int) -> None:
    path = folder / "notes.tsv"
    path.write_text("0:00\tstart\n")
    app = LogHost(path)
    latencies = []
    async with app.run_test(size=(80, 20)) as pilot:
        view = app.query_one(TimelogView)
        await wait_for(pilot, lambda: len(view.cues) == 1)
        for i in range(runs):
            await asyncio.sleep(0.13 * (i % 4))  # land at different points of the poll cycle
            count = len(view.cues)
            with path.open("a") as handle:
                handle.write(f"0:{i + 1:02d}\tline {i}\n")
            started = time.monotonic()
            await wait_for(pilot, lambda c=count: len(view.cues) == c + 1)
            latencies.append(time.monotonic() - started)
    report("appended log line -> shown in the pane", latencies, target=1000)


async def bench_long_log(folder: Path) -> None:
    path = folder / "long.tsv"
    path.write_text("".join(f"{i // 60}:{i % 60:02d}\tline {i}\n" for i in range(100_000)))
    app = LogHost(path)
    async with app.run_test(size=(80, 20)) as pilot:
        view = app.query_one(TimelogView)
        started = time.monotonic()
        await wait_for(pilot, lambda: len(view.cues) == 100_000)
        loaded = time.monotonic() - started
        renders = []
        for _ in range(20):
            started = time.perf_counter()
            for y in range(20):
                view.render_line(y)
            renders.append(time.perf_counter() - started)
    report("100,000-line log loaded into the pane", [loaded])
    report("one screen (20 rows) of it rendered", renders)


class Target:
    def __init__(self, app: App) -> None:
        self.app = app

    def times(self) -> tuple[str, str]:
        return self.app.query_one("#start", Input).value, ""

    def set_time(self, which: str, text: str) -> None:
        self.app.query_one("#start", Input).value = text

    def time_format(self) -> TimeFormat:
        return TimeFormat.MSSXX

    def time_reading(self) -> Reading:
        return Reading.HUNDREDTHS

    def describe(self) -> str:
        return "unit 1"


class PlayerHost(VideoActions, App):
    BINDINGS = bindings(VIDEO)

    def __init__(self, clip: Path) -> None:
        super().__init__()
        self.clip = clip

    def compose(self) -> ComposeResult:
        yield Input(id="start")
        yield VideoPane(VideoSection(marks_log=False), root=self.clip.parent,
                        target=Target(self), headless=True)

    def on_mount(self) -> None:
        self.query_one(VideoPane).choose_video(self.clip)


def make_clip(folder: Path) -> Path | None:
    if not (shutil.which("mpv") and shutil.which("ffmpeg")):
        return None
    clip = folder / "clip.mp4"
    subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "lavfi", "-i",
                    "testsrc=duration=30:size=160x120:rate=25", "-pix_fmt", "yuv420p",
                    os.fspath(clip)], check=True)
    return clip


async def bench_player(clip: Path | None, runs: int) -> None:
    if clip is None:
        print("mpv or ffmpeg not installed: player figures skipped")
        return
    app = PlayerHost(clip)
    marks, seeks = [], []
    async with app.run_test(size=(100, 24)) as pilot:
        pane = app.query_one(VideoPane)
        field = app.query_one("#start", Input)
        field.focus()
        await wait_for(pilot, lambda: pane.state.loaded and pane.state.duration
                       and pane.state.time_pos is not None)
        for i in range(runs):
            target = pane.state.time_pos + 1
            started = time.monotonic()
            await pilot.press("alt+l")
            await wait_for(pilot, lambda t=target: pane.state.time_pos is not None
                           and abs(pane.state.time_pos - t) < 0.05)
            seeks.append(time.monotonic() - started)
            field.value = ""
            started = time.monotonic()
            await pilot.press("alt+w")
            await wait_for(pilot, lambda: field.value != "")
            marks.append(time.monotonic() - started)
            assert field.value.startswith(f"0:{i + 1:02d}"), field.value
    report("mark key -> time in the field (real mpv)", marks)
    report("seek key -> clock shows the new time (real mpv)", seeks)


async def run(folder: Path, runs: int, clip: Path | None) -> None:
    await bench_tail(folder, runs)
    await bench_long_log(folder)
    await bench_player(clip, runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        asyncio.run(run(folder, args.runs, make_clip(folder)))


if __name__ == "__main__":
    main()
