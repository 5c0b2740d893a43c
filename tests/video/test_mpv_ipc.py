"""MpvClient against a scripted fake of mpv's JSON IPC server (no mpv needed)."""

from __future__ import annotations

import asyncio
import contextlib
import json
import os
import shutil
import tempfile
from collections.abc import AsyncIterator, Awaitable, Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from foon_tui.video.mpv import ipc
from foon_tui.video.mpv.ipc import (
    MpvClient,
    MpvCommandError,
    MpvConnectionError,
    MpvError,
    Throttle,
    decode_message,
    faster_speed,
    slower_speed,
)
from foon_tui.video.mpv.process import attach

TIMEOUT = 5.0  # generous: only guards against hangs

Handler = Callable[["FakeMpv", dict[str, Any]], Awaitable[None]]


class FakeMpv:
    """A unix socket server that speaks just enough of mpv's protocol.

    Every request is recorded in ``requests``; ``handler`` decides what to send back
    (by default a success reply with no data), so each test scripts its own mpv.
    """

    def __init__(self, path: Path, handler: Handler | None = None) -> None:
        self.path = path
        self.handler = handler
        self.requests: asyncio.Queue[dict[str, Any]] = asyncio.Queue()
        self.server: asyncio.Server | None = None
        self.writers: list[asyncio.StreamWriter] = []
        self.client_arrived = asyncio.Event()

    async def start(self) -> FakeMpv:
        self.server = await asyncio.start_unix_server(self._serve, path=os.fspath(self.path))
        return self

    async def stop(self) -> None:
        """Vanish like a killed mpv: drop every client and remove the socket file."""
        assert self.server is not None
        self.server.close()
        for writer in self.writers:
            writer.close()
        await self.server.wait_closed()
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()

    async def _serve(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.writers.append(writer)
        self.client_arrived.set()
        try:
            while line := await reader.readline():
                request = json.loads(line)
                await self.requests.put(request)
                if self.handler is not None:
                    await self.handler(self, request)
                else:
                    await self.reply(request)
        except ConnectionError:
            pass
        finally:
            writer.close()

    async def next_request(self) -> dict[str, Any]:
        return await asyncio.wait_for(self.requests.get(), TIMEOUT)

    async def send(self, message: dict[str, Any] | bytes) -> None:
        data = message if isinstance(message, bytes) else json.dumps(message).encode() + b"\n"
        await asyncio.wait_for(self.client_arrived.wait(), TIMEOUT)  # accept() may lag connect()
        writer = self.writers[-1]
        writer.write(data)
        await writer.drain()

    async def reply(
        self, request: dict[str, Any], data: Any = None, error: str = "success"
    ) -> None:
        message: dict[str, Any] = {"request_id": request["request_id"], "error": error}
        if data is not None:
            message["data"] = data
        await self.send(message)

    async def property_change(self, name: str, value: Any, observer_id: int = 1) -> None:
        await self.send(
            {"event": "property-change", "id": observer_id, "name": name, "data": value}
        )


@pytest.fixture
def sock(tmp_path: Path) -> Iterator[Path]:
    # Unix socket paths max out near 104 bytes; long test names can exceed that.
    path = tmp_path / "mpv.sock"
    if len(os.fsencode(path)) < 100:
        yield path
        return
    short = Path(tempfile.mkdtemp(prefix="fk-"))
    yield short / "mpv.sock"
    shutil.rmtree(short, ignore_errors=True)


@pytest.fixture
async def fake(sock: Path) -> AsyncIterator[FakeMpv]:
    server = await FakeMpv(sock).start()
    yield server
    with contextlib.suppress(Exception):
        await server.stop()


@pytest.fixture
async def client() -> AsyncIterator[MpvClient]:
    mpv = MpvClient(backoff_initial=0.01, backoff_max=0.05, command_timeout=TIMEOUT)
    yield mpv
    await mpv.close()


async def within(awaitable: Awaitable[Any]) -> Any:
    return await asyncio.wait_for(awaitable, TIMEOUT)


# ---------------------------------------------------------------------- decoding


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        (b'{"event":"idle"}\n', {"event": "idle"}),
        (b"\n", None),
        (b"not json\n", None),
        (b"[1, 2]\n", None),
        (b"42\n", None),
        (b'"text"\n', None),
        (b"\xff\xfe\xfa\n", None),
        (b'{"data":"caf\xc3\xa9 \xff"}\n', {"data": "caf\u00e9 \ufffd"}),
    ],
)
def test_decode_message(line: bytes, expected: dict[str, Any] | None) -> None:
    assert decode_message(line) == expected


# ---------------------------------------------------------------------- commands


async def test_command_sends_request_id_and_returns_data(fake: FakeMpv, client: MpvClient) -> None:
    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        await server.reply(request, data=10.0)

    fake.handler = handler
    await client.connect(fake.path)
    assert client.connected
    assert await client.command("get_property", "duration") == 10.0
    request = await fake.next_request()
    assert request["command"] == ["get_property", "duration"]
    assert isinstance(request["request_id"], int) and request["request_id"] > 0


async def test_replies_are_matched_despite_interleaved_events(
    fake: FakeMpv, client: MpvClient
) -> None:
    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        await server.send({"event": "seek"})
        await server.send({"request_id": 999, "error": "success", "data": "not yours"})
        await server.send({"request_id": 0, "error": "invalid parameter"})  # mpv's own
        await server.property_change("time-pos", 1.5)
        await server.reply(request, data="yours")
        await server.send({"event": "playback-restart"})

    fake.handler = handler
    seen: list[str] = []
    restarted = asyncio.Event()

    def on_event(event: dict[str, Any]) -> None:
        seen.append(event["event"])
        if event["event"] == "playback-restart":
            restarted.set()

    client.on_event(on_event)
    await client.connect(fake.path)
    assert await client.command("seek", 1, "absolute") == "yours"
    await within(restarted.wait())
    assert seen == ["seek", "property-change", "playback-restart"]
    assert client.properties["time-pos"] == 1.5


async def test_concurrent_commands_answered_out_of_order(fake: FakeMpv, client: MpvClient) -> None:
    held: list[dict[str, Any]] = []

    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        held.append(request)
        if len(held) == 2:  # answer the second first
            for waiting in reversed(held):
                await server.reply(waiting, data=waiting["command"][1])

    fake.handler = handler
    await client.connect(fake.path)
    results = await within(
        asyncio.gather(client.get_property("pause"), client.get_property("speed"))
    )
    assert results == ["pause", "speed"]


async def test_error_reply_raises_mpv_error(fake: FakeMpv, client: MpvClient) -> None:
    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        error = (
            "property unavailable" if request["command"][1] == "time-pos" else "property not found"
        )
        await server.reply(request, error=error)

    fake.handler = handler
    await client.connect(fake.path)
    with pytest.raises(MpvCommandError) as caught:
        await client.get_property("no-such-thing")
    assert isinstance(caught.value, MpvError)
    assert caught.value.error == "property not found"
    assert "get_property no-such-thing" in str(caught.value)
    assert "property not found" in str(caught.value)
    assert await client.time_pos() is None  # unavailable means "no file", not a failure


async def test_garbage_and_invalid_utf8_are_skipped(
    fake: FakeMpv, client: MpvClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(ipc, "_LINE_LIMIT", 1024)
    events: list[dict[str, Any]] = []

    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        await server.send(b"\xff\xfe\xfa\x00 binary junk\n")
        await server.send(b"this is not json\n")
        await server.send(b"[1, 2, 3]\n\n   \n")
        await server.send(b"x" * 5000 + b"\n")  # longer than the (patched) line limit
        await server.send(b'{"event":"metadata-update","title":"caf\xc3\xa9 \xff\xfe"}\n')
        # A reply split across two writes must still be reassembled.
        reply = json.dumps({"request_id": request["request_id"], "error": "success", "data": 7})
        await server.send(reply[:10].encode())
        await asyncio.sleep(0.01)
        await server.send(reply[10:].encode() + b"\n")

    fake.handler = handler
    client.on_event(events.append)
    await client.connect(fake.path)
    assert await client.command("get_property", "volume") == 7
    assert events == [{"event": "metadata-update", "title": "caf\u00e9 \ufffd\ufffd"}]
    assert client.connected


async def test_command_timeout_and_late_reply(fake: FakeMpv, client: MpvClient) -> None:
    held: list[dict[str, Any]] = []

    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        if request["command"] == ["slow"]:
            held.append(request)
        else:
            await server.reply(request, data="ok")

    fake.handler = handler
    await client.connect(fake.path)
    with pytest.raises(MpvError, match="did not answer 'slow'"):
        await client.command("slow", timeout=0.05)
    await fake.reply(held[0], data="too late")  # must be ignored quietly
    assert await client.command("fast") == "ok"


async def test_callback_errors_do_not_break_the_client(fake: FakeMpv, client: MpvClient) -> None:
    ran = asyncio.Event()

    def broken(event: dict[str, Any]) -> None:
        raise RuntimeError("bug in the UI")

    async def async_callback(event: dict[str, Any]) -> None:
        ran.set()

    client.on_event(broken)
    client.on_event(async_callback)
    await client.connect(fake.path)
    await fake.send({"event": "idle"})
    await within(ran.wait())
    assert await client.command("get_version") is None


# ---------------------------------------------------------------------- events, properties


async def test_event_stream_iterates_and_ends_on_close(fake: FakeMpv, client: MpvClient) -> None:
    await client.connect(fake.path)
    async with client.events() as stream:
        for name in ("start-file", "file-loaded", "playback-restart"):
            await fake.send({"event": name})
        names = [(await within(anext(stream)))["event"] for _ in range(3)]
        assert names == ["start-file", "file-loaded", "playback-restart"]
        await client.close()
        with pytest.raises(StopAsyncIteration):
            await within(anext(stream))


async def test_event_stream_drops_oldest_when_full(fake: FakeMpv, client: MpvClient) -> None:
    await client.connect(fake.path)
    stream = client.events(maxsize=2)
    for index in range(5):
        await fake.send({"event": "tick", "n": index})
    await fake.send({"event": "last"})
    await within(client.wait_for_event("last"))
    assert [(await anext(stream)).get("n") for _ in range(2)] == [4, None]
    stream.close()


async def test_observe_property_callback_and_cache(fake: FakeMpv, client: MpvClient) -> None:
    await client.connect(fake.path)
    values: list[Any] = []
    got = asyncio.Event()

    def on_pause(value: Any) -> None:
        values.append(value)
        got.set()

    remove = await client.observe_property("pause", on_pause, max_rate=None)
    request = await fake.next_request()
    assert request["command"] == ["observe_property", 1, "pause"]
    await fake.property_change("pause", True)
    await within(got.wait())
    assert values == [True] and client.properties["pause"] is True
    # Observing again reuses the observer; removing the callback stops deliveries.
    await client.observe_property("pause")
    remove()
    await fake.send({"event": "property-change", "id": 1, "name": "pause"})  # no data
    await within(client.wait_for_event("property-change"))
    assert values == [True] and client.properties["pause"] is None
    await client.unobserve_property("pause")
    assert (await fake.next_request())["command"] == ["unobserve_property", 1]


async def test_property_updates_are_throttled_but_latest_arrives(
    fake: FakeMpv, client: MpvClient
) -> None:
    await client.connect(fake.path)
    throttled: list[float] = []
    everything: list[float] = []
    done = asyncio.Event()

    def on_throttled(value: float) -> None:
        throttled.append(value)
        if value == 49:
            done.set()

    await client.observe_property("time-pos", on_throttled, max_rate=10)
    await client.observe_property("time-pos", everything.append, max_rate=None)
    for frame in range(50):  # one burst, far faster than 10 per second
        await fake.property_change("time-pos", frame)
    await within(done.wait())
    assert everything == list(range(50))
    assert throttled[0] == 0 and throttled[-1] == 49
    assert len(throttled) <= 10  # 50 in; a slow machine may need a few intervals


async def test_load_waits_for_file_loaded(fake: FakeMpv, client: MpvClient) -> None:
    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        await server.reply(request, data={"playlist_entry_id": 1})
        if request["command"][0] != "loadfile":
            return
        if request["command"][1].endswith("broken.mp4"):
            await server.send(
                {"event": "end-file", "reason": "error", "file_error": "unrecognized file format"}
            )
        else:
            await server.send({"event": "end-file", "reason": "stop"})  # the previous file
            await server.send({"event": "start-file"})
            await server.send({"event": "file-loaded"})

    fake.handler = handler
    await client.connect(fake.path)
    await within(client.load(Path("/videos/clip.mp4")))
    assert (await fake.next_request())["command"] == ["loadfile", "/videos/clip.mp4", "replace"]
    with pytest.raises(MpvError, match="could not open /videos/broken.mp4: unrecognized"):
        await within(client.load("/videos/broken.mp4"))


# ---------------------------------------------------------------------- playback helpers


async def recorded_commands(fake: FakeMpv) -> list[list[Any]]:
    commands = []
    while not fake.requests.empty():
        commands.append((await fake.requests.get())["command"])
    return commands


async def test_playback_helpers_send_the_right_commands(fake: FakeMpv, client: MpvClient) -> None:
    await client.connect(fake.path)
    await client.toggle_pause()
    await client.seek_relative(-5)
    await client.seek_relative(1)
    await client.seek_absolute(12.5)
    await client.frame_step()
    await client.frame_back_step()
    await client.play()
    await client.pause()
    await client.normal_speed()
    assert await recorded_commands(fake) == [
        ["cycle", "pause"],
        ["seek", -5.0, "relative+exact"],
        ["seek", 1.0, "relative+exact"],
        ["seek", 12.5, "absolute+exact"],
        ["frame-step"],
        ["frame-back-step"],
        ["set_property", "pause", False],
        ["set_property", "pause", True],
        ["set_property", "speed", 1.0],
    ]
    with pytest.raises(ValueError):
        await client.seek_absolute(float("nan"))
    with pytest.raises(ValueError):
        await client.set_speed(0)


def test_speed_ladder() -> None:
    assert faster_speed(1.0) == 1.25 and slower_speed(1.0) == 0.75
    assert faster_speed(1.1) == 1.25 and slower_speed(1.1) == 1.0  # off-ladder snaps
    assert slower_speed(0.1) == 0.1 and faster_speed(4.0) == 4.0  # clamped at the ends


async def test_slower_and_faster_read_then_set_speed(fake: FakeMpv, client: MpvClient) -> None:
    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        await server.reply(request, data=1.0 if request["command"][0] == "get_property" else None)

    fake.handler = handler
    await client.connect(fake.path)
    assert await client.faster() == 1.25
    assert await client.slower() == 0.75
    assert (await recorded_commands(fake))[1::2] == [
        ["set_property", "speed", 1.25],
        ["set_property", "speed", 0.75],
    ]


async def test_play_span_uses_mpv_ab_loop(fake: FakeMpv, client: MpvClient) -> None:
    async def handler(server: FakeMpv, request: dict[str, Any]) -> None:
        old_mpv = request["command"][1:2] == ["ab-loop-count"]
        await server.reply(request, error="property not found" if old_mpv else "success")

    fake.handler = handler
    await client.connect(fake.path)
    await client.play_span(1, 2.5)
    assert await recorded_commands(fake) == [
        ["set_property", "ab-loop-a", "no"],
        ["set_property", "ab-loop-b", "no"],
        ["seek", 1.0, "absolute+exact"],
        ["set_property", "ab-loop-a", 1.0],
        ["set_property", "ab-loop-b", 2.5],
        ["set_property", "ab-loop-count", "inf"],  # refused by "old mpv": still plays
        ["set_property", "pause", False],
    ]
    for bad in [(3, 2), (2, 2), (-1, 2)]:
        with pytest.raises(ValueError, match="span"):
            await client.play_span(*bad)
    assert fake.requests.empty()


# ---------------------------------------------------------------------- connection loss


async def test_connect_failure_is_clear(sock: Path) -> None:
    client = MpvClient()
    with pytest.raises(MpvConnectionError, match=f"cannot connect to mpv at {sock}"):
        await client.connect(sock)
    with pytest.raises(MpvConnectionError, match="not connected"):
        await client.command("get_version")
    await client.close()


async def test_pending_command_fails_when_mpv_goes_away(fake: FakeMpv, client: MpvClient) -> None:
    async def never_answer(server: FakeMpv, request: dict[str, Any]) -> None:
        await server.stop()

    fake.handler = never_answer
    client.auto_reconnect = False
    await client.connect(fake.path)
    with pytest.raises(MpvConnectionError, match="lost"):
        await within(client.command("get_property", "pause"))
    assert not client.connected


async def test_close_fails_pending_and_later_commands(fake: FakeMpv, client: MpvClient) -> None:
    async def never_answer(server: FakeMpv, request: dict[str, Any]) -> None:
        pass

    fake.handler = never_answer
    await client.connect(fake.path)
    pending = asyncio.create_task(client.command("get_property", "pause"))
    await fake.next_request()
    await client.close()
    with pytest.raises(MpvConnectionError, match="closed"):
        await within(pending)
    with pytest.raises(MpvConnectionError):
        await client.command("get_version")


async def test_reconnects_when_mpv_restarts(sock: Path, client: MpvClient) -> None:
    async def hold_get_property(server: FakeMpv, request: dict[str, Any]) -> None:
        if request["command"][0] != "get_property":
            await server.reply(request)

    first = await FakeMpv(sock, hold_get_property).start()
    states: asyncio.Queue[bool] = asyncio.Queue()
    client.on_connection(states.put_nowait)
    await client.connect(sock)
    assert await within(states.get()) is True
    await client.observe_property("time-pos")
    await client.observe_property("pause")
    assert [(await first.next_request())["command"] for _ in range(2)] == [
        ["observe_property", 1, "time-pos"],
        ["observe_property", 2, "pause"],
    ]
    await first.property_change("time-pos", 2.0)
    await within(client.wait_for_event("property-change"))
    pending = asyncio.create_task(client.get_property("speed"))
    await first.next_request()

    await first.stop()  # mpv dies
    assert await within(states.get()) is False
    with pytest.raises(MpvConnectionError):
        await within(pending)
    with pytest.raises(MpvConnectionError, match="not connected"):
        await client.command("get_version")
    assert client.properties == {}  # stale values are dropped

    await asyncio.sleep(0.1)  # let a few reconnect attempts fail against nothing
    second = await FakeMpv(sock).start()  # mpv comes back on the same path
    assert await within(states.get()) is True
    assert [(await second.next_request())["command"] for _ in range(2)] == [
        ["observe_property", 1, "time-pos"],
        ["observe_property", 2, "pause"],
    ]
    await second.property_change("time-pos", 3.5)
    await within(client.wait_for_event("property-change"))
    assert client.properties["time-pos"] == 3.5
    assert await client.command("get_version") is None
    await second.stop()


async def test_manual_reconnect_without_auto(sock: Path) -> None:
    client = MpvClient(auto_reconnect=False, backoff_initial=0.01, backoff_max=0.05)
    server = await FakeMpv(sock).start()
    await client.connect(sock)
    await within(server.client_arrived.wait())  # stop() can only drop accepted clients
    await server.stop()
    await within(_until_disconnected(client))
    with pytest.raises(MpvConnectionError, match=r"within 0.1 s \(last error: cannot connect"):
        await client.reconnect(timeout=0.1)
    server = await FakeMpv(sock).start()
    assert not client.connected  # nobody retries on its own
    await client.reconnect(timeout=TIMEOUT)
    assert await client.command("get_version") is None
    await client.close()
    await server.stop()


async def test_connect_retry_for_waits_for_a_late_mpv(sock: Path, client: MpvClient) -> None:
    async def start_later() -> FakeMpv:
        await asyncio.sleep(0.1)
        return await FakeMpv(sock).start()

    starter = asyncio.create_task(start_later())
    await client.connect(sock, retry_for=TIMEOUT)
    assert client.connected
    server = await starter
    await within(server.client_arrived.wait())
    await server.stop()


async def _until_disconnected(client: MpvClient) -> None:
    lost = asyncio.Event()
    remove = client.on_connection(lambda up: None if up else lost.set())
    if client.connected:
        await lost.wait()
    remove()


async def test_attach_to_running_mpv(fake: FakeMpv) -> None:
    client = await attach(fake.path)
    assert client.connected
    await client.close()


async def test_attach_explains_how_to_start_mpv(sock: Path) -> None:
    with pytest.raises(
        MpvConnectionError, match="Start one with: mpv --idle=yes --input-ipc-server="
    ):
        await attach(sock, timeout=0.1)


# ---------------------------------------------------------------------- throttle (fake clock)


class FakeTime:
    """A clock and call_later that only move when the test says so."""

    class Handle:
        def __init__(self, when: float, callback: Callable[[], None]) -> None:
            self.when, self.callback, self.cancelled = when, callback, False

        def cancel(self) -> None:
            self.cancelled = True

    def __init__(self) -> None:
        self.now = 0.0
        self.timers: list[FakeTime.Handle] = []

    def clock(self) -> float:
        return self.now

    def call_later(self, delay: float, callback: Callable[[], None]) -> FakeTime.Handle:
        handle = self.Handle(self.now + delay, callback)
        self.timers.append(handle)
        return handle

    def advance_to(self, when: float) -> None:
        while due := sorted(
            (t for t in self.timers if not t.cancelled and t.when <= when), key=lambda t: t.when
        ):
            timer = due[0]
            self.timers.remove(timer)
            self.now = timer.when
            timer.callback()
        self.now = when


def make_throttle(rate: float = 10) -> tuple[Throttle[int], list[int], FakeTime]:
    time = FakeTime()
    delivered: list[int] = []
    throttle = Throttle(delivered.append, rate, clock=time.clock, call_later=time.call_later)
    return throttle, delivered, time


def test_throttle_leading_value_is_immediate_and_latest_trails() -> None:
    throttle, delivered, time = make_throttle(rate=10)
    throttle.push(1)
    assert delivered == [1]
    time.advance_to(0.01)
    throttle.push(2)
    time.advance_to(0.05)
    throttle.push(3)
    assert delivered == [1] and throttle.pending
    assert time.timers[0].when == pytest.approx(0.1)
    time.advance_to(0.1)
    assert delivered == [1, 3]  # 2 was superseded
    time.advance_to(0.5)
    throttle.push(4)  # after a quiet spell: immediate again
    assert delivered == [1, 3, 4]


def test_throttle_caps_the_rate_of_a_flood() -> None:
    throttle, delivered, time = make_throttle(rate=10)
    for step in range(1000):  # 1000 values over one second
        time.advance_to(step / 1000)
        throttle.push(step)
    time.advance_to(2.0)
    assert 9 <= len(delivered) <= 11
    assert delivered[-1] == 999


def test_throttle_flush_and_cancel() -> None:
    throttle, delivered, time = make_throttle(rate=10)
    throttle.push(1)
    throttle.push(2)
    throttle.flush()
    assert delivered == [1, 2] and not throttle.pending
    time.advance_to(0.5)
    throttle.push(3)
    throttle.push(4)
    throttle.cancel()
    time.advance_to(5.0)
    assert delivered == [1, 2, 3]


def test_throttle_rejects_bad_rate() -> None:
    with pytest.raises(ValueError):
        Throttle(print, 0)


async def test_throttle_on_the_real_loop() -> None:
    delivered: list[int] = []
    done = asyncio.Event()

    def deliver(value: int) -> None:
        delivered.append(value)
        if value == 99:
            done.set()

    throttle: Throttle[int] = Throttle(deliver, rate=20)
    for value in range(100):
        throttle.push(value)
    await within(done.wait())
    assert delivered == [0, 99]
