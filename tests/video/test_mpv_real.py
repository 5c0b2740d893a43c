"""The player against a real, headless mpv on a clip generated with ffmpeg.

Tests marked ``mpv`` need the mpv and ffmpeg binaries (skipped without them, failed
under CI=true). The process helpers at the top run everywhere.
"""

from __future__ import annotations

import asyncio
import contextlib
import os
import shutil
import signal
import stat
import sys
from collections.abc import AsyncIterator, Callable
from pathlib import Path
from typing import Any

import pytest

from foon_tui.video.mpv.ipc import MpvClient, MpvCommandError, MpvConnectionError, MpvError
from foon_tui.video.mpv.process import (
    MpvNotInstalled,
    MpvProcess,
    MpvStartError,
    attach,
    check_attach_path,
    check_socket_path,
    find_mpv,
    make_private_dir,
    mpv_args,
    socket_accepts,
    verify_private_dir,
)
from tests.helpers.binaries import make_clip, require_binary

TIMEOUT = 10.0  # generous: only guards against hangs
FRAME = 1 / 25  # the clip's frame duration


# ---------------------------------------------------------------------- no mpv needed


def test_missing_mpv_says_how_to_install() -> None:
    with pytest.raises(MpvNotInstalled) as caught:
        find_mpv("definitely-not-an-mpv-binary")
    message = str(caught.value)
    assert "definitely-not-an-mpv-binary" in message
    assert "apt-get install mpv" in message
    assert "brew install mpv" in message
    assert "https://mpv.io" in message


async def test_start_without_mpv_raises_not_installed() -> None:
    process = MpvProcess(mpv="definitely-not-an-mpv-binary")
    with pytest.raises(MpvNotInstalled):
        await process.start()
    assert process.private_dir is None and not process.running


def test_private_dir_is_0700_even_with_a_loose_umask() -> None:
    old = os.umask(0)
    try:
        path = make_private_dir()
    finally:
        os.umask(old)
    try:
        st = os.stat(path)
        assert stat.S_IMODE(st.st_mode) == 0o700
        assert st.st_uid == os.getuid()
        assert stat.S_IMODE(os.stat(path / "owner").st_mode) == 0o600
    finally:
        shutil.rmtree(path)


def test_verify_private_dir_rejects_shared_dirs(tmp_path: Path) -> None:
    shared = tmp_path / "shared"
    shared.mkdir()
    shared.chmod(0o755)
    with pytest.raises(MpvStartError, match="mode 0700, found mode 0755"):
        verify_private_dir(shared)


def test_overlong_socket_path_is_refused() -> None:
    with pytest.raises(MpvStartError, match="unix sockets allow at most"):
        check_socket_path(Path("/tmp/" + "x" * 200 + "/mpv.sock"))


def test_mpv_args() -> None:
    windowed = mpv_args(Path("/run/s.sock"), file="-odd name.mp4")
    assert windowed[0] == "--input-ipc-server=/run/s.sock"
    assert {"--idle=yes", "--pause", "--force-window=yes", "--input-terminal=no",
            "--ytdl=no"} <= set(windowed)
    assert windowed[-2:] == ["--", "-odd name.mp4"]
    headless = mpv_args(Path("/run/s.sock"), headless=True, extra_args=["--mute=yes"])
    assert {"--vo=null", "--ao=null", "--idle=yes", "--pause"} <= set(headless)
    assert "--force-window=yes" not in headless
    assert headless[-1] == "--mute=yes"


async def test_attaching_refuses_a_path_where_anything_but_a_socket_lies(tmp_path: Path) -> None:
    check_attach_path(tmp_path / "not-yet.sock")  # an mpv may come: fine
    sock = tmp_path / "s.sock"
    server = await asyncio.start_unix_server(lambda r, w: w.close(), path=os.fspath(sock))
    try:
        check_attach_path(sock)
    finally:
        server.close()
        await server.wait_closed()
    (tmp_path / "notes.txt").write_text("mine")
    (tmp_path / "link").symlink_to(tmp_path / "notes.txt")
    for name, kind in (("notes.txt", "a file"), ("link", "a symlink"), (".", "a folder")):
        with pytest.raises(MpvStartError, match=f"it is {kind}, not a socket"):
            check_attach_path(tmp_path / name)
    assert (tmp_path / "notes.txt").read_text() == "mine"


async def test_refuses_to_steal_a_live_socket(tmp_path: Path) -> None:
    path = tmp_path / "taken.sock"
    server = await asyncio.start_unix_server(lambda r, w: w.close(), path=os.fspath(path))
    try:
        # Any existing executable gets past find_mpv; the check happens before launch.
        process = MpvProcess(mpv=sys.executable, socket_path=path)
        with pytest.raises(MpvStartError, match="already listening"):
            await process.start()
        assert process.private_dir is None
    finally:
        server.close()
        await server.wait_closed()


# ---------------------------------------------------------------------- real mpv


@pytest.fixture(scope="module")
def clip(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return make_clip(tmp_path_factory.mktemp("video") / "clip.mp4", audio=True)


@pytest.fixture
async def mpv_process() -> AsyncIterator[MpvProcess]:
    require_binary("mpv")
    process = MpvProcess(headless=True)
    await process.start()
    yield process
    await process.stop()


@pytest.fixture
async def player(mpv_process: MpvProcess, clip: Path) -> AsyncIterator[MpvClient]:
    client = await mpv_process.client(backoff_initial=0.02, backoff_max=0.2)
    # Loading ends in a playback-restart of its own (the first frame shown): wait for it,
    # or a test's first settled() takes it for its seek's and steps a seek still running.
    shown = client.expect_event("playback-restart")
    await client.load(clip)
    await asyncio.wait_for(shown, TIMEOUT)
    yield client
    await client.close()


async def until_property(client: MpvClient, name: str, predicate: Callable[[Any], bool]) -> Any:
    """Wait (by events, not polling) until property ``name`` satisfies ``predicate``."""
    found: asyncio.Future[Any] = asyncio.get_running_loop().create_future()

    def check(value: Any) -> None:
        if not found.done() and value is not None and predicate(value):
            found.set_result(value)

    remove = await client.observe_property(name, check, max_rate=None)
    try:
        if name in client.properties:
            check(client.properties[name])
        return await asyncio.wait_for(found, TIMEOUT)
    finally:
        remove()


async def settled(client: MpvClient, action: Any) -> float:
    """Run a seek-like action and return time-pos once mpv has finished it."""
    restarted = client.expect_event("playback-restart")
    await action
    await asyncio.wait_for(restarted, TIMEOUT)
    position = await client.time_pos()
    assert position is not None
    return position


@pytest.mark.mpv
async def test_a_video_brings_no_settings_of_its_own(tmp_path: Path, clip: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    """Even when the user's own mpv.conf turns use-filedir-conf on, the clip.mp4.conf beside
    a workspace's video is not read (it could write a log file anywhere, or set filters)."""
    require_binary("mpv")
    home = tmp_path / "mpv-home"  # the user's mpv config folder
    home.mkdir()
    (home / "mpv.conf").write_text("use-filedir-conf=yes\n")
    monkeypatch.setenv("MPV_HOME", os.fspath(home))
    video = tmp_path / "workspace" / "clip.mp4"
    video.parent.mkdir()
    shutil.copy(clip, video)
    written = tmp_path / "LOG-WRITTEN"
    (tmp_path / "workspace" / "clip.mp4.conf").write_text(
        f"title=FROM-THE-WORKSPACE\nlog-file={written}\n")
    process = MpvProcess(force_window=False, extra_args=("--vo=null", "--ao=null"))
    await process.start()
    try:
        assert {"--use-filedir-conf=no", "--load-unsafe-playlists=no", "--ytdl=no",
                "--access-references=no"} <= set(process.args)
        client = await process.client()
        await client.load(video)
        await until_property(client, "duration", lambda d: d > 0)  # opened: options applied
        assert await client.get_property("title") != "FROM-THE-WORKSPACE"
        assert await client.get_property("use-filedir-conf") is False
        await client.close()
    finally:
        await process.stop()
    assert not written.exists()


@pytest.mark.mpv
async def test_process_uses_private_socket_and_cleans_up(mpv_process: MpvProcess) -> None:
    assert mpv_process.running and mpv_process.pid
    socket_path, private_dir = mpv_process.socket_path, mpv_process.private_dir
    assert socket_path is not None and private_dir is not None
    assert socket_path.parent == private_dir
    assert stat.S_IMODE(os.stat(private_dir).st_mode) == 0o700
    assert stat.S_ISSOCK(os.stat(socket_path).st_mode)
    assert await socket_accepts(socket_path)
    assert "--input-ipc-server=" + os.fspath(socket_path) in mpv_process.args
    assert {"--vo=null", "--ao=null", "--idle=yes", "--pause"} <= set(mpv_process.args)
    await mpv_process.stop()
    assert not mpv_process.running and mpv_process.returncode is not None
    assert not private_dir.exists()


@pytest.mark.mpv
async def test_bad_option_reports_what_mpv_said() -> None:
    require_binary("mpv")
    process = MpvProcess(headless=True, extra_args=["--no-such-option-here"])
    with pytest.raises(
        MpvStartError, match=r"(?s)exited with code .*mpv said:.*no-such-option-here"
    ):
        await process.start()
    assert not process.running and process.private_dir is None


@pytest.mark.mpv
async def test_load_duration_and_seek(player: MpvClient) -> None:
    duration = await player.duration()
    assert duration == pytest.approx(10.0, abs=0.1)
    assert await player.time_pos() == pytest.approx(0.0, abs=FRAME)
    assert await settled(player, player.seek_absolute(3)) == pytest.approx(3.0, abs=FRAME)
    assert await settled(player, player.seek_relative(1)) == pytest.approx(4.0, abs=FRAME)
    assert await settled(player, player.seek_relative(-5)) == pytest.approx(0.0, abs=FRAME)
    assert await player.get_property("pause") is True  # seeking does not start playback


@pytest.mark.mpv
async def test_frame_step_and_back(player: MpvClient) -> None:
    start = await settled(player, player.seek_absolute(2))
    await player.frame_step()
    stepped = await until_property(player, "time-pos", lambda t: t > start + FRAME / 2)
    assert stepped - start == pytest.approx(FRAME, abs=0.005)
    await player.frame_back_step()
    back = await until_property(player, "time-pos", lambda t: t < stepped - FRAME / 2)
    assert back == pytest.approx(start, abs=0.005)
    assert await player.get_property("pause") is True


@pytest.mark.mpv
async def test_speed_and_pause(player: MpvClient) -> None:
    assert await player.faster() == 1.25
    assert await player.get_property("speed") == pytest.approx(1.25)
    await player.slower()
    assert await player.slower() == 0.75
    assert await player.get_property("speed") == pytest.approx(0.75)
    await player.normal_speed()
    assert await player.get_property("speed") == pytest.approx(1.0)
    assert await player.get_property("pause") is True
    await player.toggle_pause()
    assert await player.get_property("pause") is False
    await player.toggle_pause()
    assert await player.get_property("pause") is True


@pytest.mark.mpv
async def test_play_span_loops_inside_the_span(player: MpvClient) -> None:
    positions: list[float] = []
    looped = asyncio.Event()

    def record(position: float | None) -> None:
        if position is None:
            return
        positions.append(position)
        if any(p > 1.3 for p in positions) and position < 1.2:
            looped.set()  # reached the end and jumped back to A

    await player.set_speed(2.0)  # shorter test, same behaviour
    await player.play_span(1.0, 1.5)
    await player.observe_property("time-pos", record, max_rate=None)
    await asyncio.wait_for(looped.wait(), TIMEOUT)
    await player.pause()
    # From the first value at A on, the playhead never leaves the span.
    inside = positions[next(i for i, p in enumerate(positions) if p >= 0.95) :]
    assert all(0.95 <= p <= 1.6 for p in inside), positions
    assert await player.get_property("ab-loop-b") == pytest.approx(1.5)
    await player.clear_span()
    assert await player.get_property("ab-loop-a") == "no"


@pytest.mark.mpv
async def test_real_error_replies(player: MpvClient, tmp_path: Path) -> None:
    with pytest.raises(MpvCommandError, match="property not found"):
        await player.get_property("no-such-property")
    with pytest.raises(MpvError, match="could not open"):
        await player.load(tmp_path / "missing.mp4")


@pytest.mark.mpv
async def test_reconnect_after_mpv_is_killed_and_restarted(clip: Path) -> None:
    require_binary("mpv")
    first = MpvProcess(headless=True)
    await first.start()
    second = MpvProcess(headless=True, socket_path=first.socket_path)
    client = MpvClient(backoff_initial=0.02, backoff_max=0.2)
    states: asyncio.Queue[bool] = asyncio.Queue()
    client.on_connection(states.put_nowait)
    try:
        assert first.socket_path is not None
        await client.connect(first.socket_path)
        assert await asyncio.wait_for(states.get(), TIMEOUT) is True
        await client.observe_property("time-pos")
        await client.load(clip)

        assert first.pid is not None
        os.kill(first.pid, signal.SIGKILL)  # no goodbye, socket file left behind
        assert await asyncio.wait_for(first.wait(), TIMEOUT) == -signal.SIGKILL
        assert await asyncio.wait_for(states.get(), TIMEOUT) is False
        with pytest.raises(MpvConnectionError):
            await client.time_pos()

        await second.start()  # a new mpv on the same socket path
        assert await asyncio.wait_for(states.get(), TIMEOUT) is True
        assert await client.time_pos() is None  # the new mpv has no file yet
        await client.load(clip)
        await client.seek_absolute(5)
        # time-pos updates arrive only because the client observed it again.
        position = await until_property(client, "time-pos", lambda t: t > 4)
        assert position == pytest.approx(5.0, abs=FRAME)
    finally:
        await client.close()
        await second.stop()
        await first.stop()


@pytest.mark.mpv
async def test_attach_to_an_mpv_started_elsewhere(clip: Path) -> None:
    mpv = require_binary("mpv")
    private = make_private_dir()
    socket_path = private / "mpv.sock"
    process = await asyncio.create_subprocess_exec(
        mpv,
        "--vo=null",
        "--ao=null",
        "--idle=yes",
        "--pause",
        "--no-config",
        f"--input-ipc-server={socket_path}",
        stdin=asyncio.subprocess.DEVNULL,
        stdout=asyncio.subprocess.DEVNULL,
        stderr=asyncio.subprocess.DEVNULL,
    )
    try:
        client = await attach(socket_path, timeout=TIMEOUT)
        await client.load(clip)
        assert await client.duration() == pytest.approx(10.0, abs=0.1)
        await client.close()
    finally:
        with contextlib.suppress(ProcessLookupError):
            process.terminate()
        await process.wait()
        for leftover in private.iterdir():
            leftover.unlink()
        private.rmdir()
