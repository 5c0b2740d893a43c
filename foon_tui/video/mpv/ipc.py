"""Asyncio client for mpv's JSON IPC protocol over a unix socket.

mpv speaks newline-delimited JSON: we send ``{"command": [...], "request_id": n}`` and
it answers ``{"request_id": n, "error": "success", "data": ...}``, while events such as
``{"event": "property-change", ...}`` arrive at any moment in between. Everything here
runs on the event loop (no threads, no blocking sockets) so a Textual app can use it
directly; callbacks are invoked on the loop too.
"""

from __future__ import annotations

import asyncio
import contextlib
import inspect
import itertools
import json
import logging
import math
import os
import time
from collections.abc import Awaitable, Callable
from typing import Any, Generic, Protocol, Self, TypeVar

from ...errors import os_reason

log = logging.getLogger(__name__)

T = TypeVar("T")

EventCallback = Callable[[dict[str, Any]], object]
PropertyCallback = Callable[[Any], object]
ConnectionCallback = Callable[[bool], object]
EventMatch = str | Callable[[dict[str, Any]], bool]

# mpv's replies can be large (track-list, playlist); the default 64 KiB limit is too small.
_LINE_LIMIT = 16 * 1024 * 1024

# Speeds that slower()/faster() step through: predictable stops beat mpv's x1.1 drift.
SPEED_STEPS: tuple[float, ...] = (0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 3.0, 4.0)

_DEFAULT_TIMEOUT = 10.0


class MpvError(Exception):
    """Anything that went wrong talking to mpv."""


class MpvConnectionError(MpvError):
    """Not connected, the connection dropped, or the client was closed."""


class MpvCommandError(MpvError):
    """mpv answered a command with an error such as "property unavailable"."""

    def __init__(self, command: tuple[Any, ...], error: str) -> None:
        self.command = command
        self.error = error
        shown = " ".join(str(part) for part in command)
        super().__init__(f"mpv command {shown!r} failed: {error}")


def decode_message(line: bytes) -> dict[str, Any] | None:
    """Parse one IPC line; None for blank lines, garbage and non-object JSON."""
    # mpv passes file names and metadata through byte-for-byte, so invalid UTF-8 happens.
    text = line.decode("utf-8", errors="replace").strip()
    if not text:
        return None
    try:
        message = json.loads(text)
    except ValueError:
        log.debug("ignoring non-JSON line from mpv: %.200r", text)
        return None
    if not isinstance(message, dict):
        log.debug("ignoring non-object JSON from mpv: %.200r", text)
        return None
    return message


def slower_speed(current: float) -> float:
    """The next step of SPEED_STEPS below ``current`` (or the slowest one)."""
    lower = [step for step in SPEED_STEPS if step < current - 1e-9]
    return lower[-1] if lower else SPEED_STEPS[0]


def faster_speed(current: float) -> float:
    """The next step of SPEED_STEPS above ``current`` (or the fastest one)."""
    higher = [step for step in SPEED_STEPS if step > current + 1e-9]
    return higher[0] if higher else SPEED_STEPS[-1]


class _TimerHandle(Protocol):
    def cancel(self) -> None: ...


CallLater = Callable[[float, Callable[[], None]], _TimerHandle]


class Throttle(Generic[T]):
    """Deliver at most ``rate`` values per second, never dropping the latest one.

    The first value after a quiet spell goes out at once; values arriving faster than
    the interval are coalesced and the newest is delivered when the interval is up.
    ``clock`` and ``call_later`` are injectable so tests can drive time by hand.
    """

    def __init__(
        self,
        deliver: Callable[[T], object],
        rate: float = 10.0,
        *,
        clock: Callable[[], float] = time.monotonic,
        call_later: CallLater | None = None,
    ) -> None:
        if not rate > 0:
            raise ValueError(f"throttle rate must be positive, got {rate!r}")
        self.interval = 1.0 / rate
        self._deliver = deliver
        self._clock = clock
        self._call_later = call_later
        self._last = -math.inf
        self._pending: T | None = None
        self._has_pending = False
        self._timer: _TimerHandle | None = None

    def push(self, value: T) -> None:
        now = self._clock()
        if self._timer is None and now - self._last >= self.interval:
            self._fire(value, now)
            return
        self._pending = value
        self._has_pending = True
        if self._timer is None:
            delay = max(0.0, self._last + self.interval - now)
            call_later = self._call_later or asyncio.get_running_loop().call_later
            self._timer = call_later(delay, self._on_timer)

    def flush(self) -> None:
        """Deliver a pending value now instead of waiting for the interval."""
        if self._timer is not None:
            self._timer.cancel()
        self._on_timer()

    def cancel(self) -> None:
        """Drop any pending value (used when the subscriber goes away)."""
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None
        self._pending = None
        self._has_pending = False

    @property
    def pending(self) -> bool:
        return self._has_pending

    def _on_timer(self) -> None:
        self._timer = None
        if self._has_pending:
            value = self._pending
            self._pending = None
            self._has_pending = False
            self._fire(value, self._clock())  # type: ignore[arg-type]

    def _fire(self, value: T, now: float) -> None:
        self._last = now
        self._deliver(value)


class EventStream:
    """Async iterator over mpv events; ends when closed or when the client closes.

    Bounded: if the consumer falls behind, the oldest events are dropped, so a stalled
    reader cannot make memory grow without limit.
    """

    _END = object()

    def __init__(self, client: MpvClient, maxsize: int) -> None:
        self._client = client
        self._queue: asyncio.Queue[Any] = asyncio.Queue(maxsize)
        self._closed = False

    def _put(self, item: Any) -> None:
        if self._queue.full():
            self._queue.get_nowait()
        self._queue.put_nowait(item)

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self._client._streams.discard(self)
            self._put(self._END)

    def __aiter__(self) -> EventStream:
        return self

    async def __anext__(self) -> dict[str, Any]:
        item = await self._queue.get()
        if item is self._END:
            raise StopAsyncIteration
        return item

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(self, *exc: object) -> None:
        self.close()


class _Connection:
    """One live socket connection; replaced wholesale on reconnect."""

    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.reader = reader
        self.writer = writer
        self.reader_task: asyncio.Task[None] | None = None


class MpvClient:
    """Talks to one mpv over its ``--input-ipc-server`` socket.

    With ``auto_reconnect`` (the default) a dropped connection is retried with
    exponential backoff (``backoff_initial`` doubling up to ``backoff_max`` seconds)
    until it comes back or ``close()`` is called; observed properties are observed
    again on the new connection. While disconnected, commands fail fast with
    ``MpvConnectionError`` rather than queueing, so the UI never waits on a dead mpv.
    """

    def __init__(
        self,
        *,
        auto_reconnect: bool = True,
        backoff_initial: float = 0.05,
        backoff_max: float = 2.0,
        command_timeout: float | None = _DEFAULT_TIMEOUT,
    ) -> None:
        self.auto_reconnect = auto_reconnect
        self.backoff_initial = backoff_initial
        self.backoff_max = backoff_max
        self.command_timeout = command_timeout
        self.path: str | None = None
        # Latest value of each observed property, as mpv last reported it.
        self.properties: dict[str, Any] = {}
        self._conn: _Connection | None = None
        self._ready = asyncio.Event()
        self._closed = False
        self._request_ids = itertools.count(1)  # mpv uses request_id 0 for its own errors
        self._observer_ids = itertools.count(1)
        self._pending: dict[int, tuple[asyncio.Future[Any], tuple[Any, ...]]] = {}
        self._observed: dict[str, int] = {}
        self._event_callbacks: list[EventCallback] = []
        self._property_callbacks: dict[str, list[Callable[[Any], None]]] = {}
        self._throttles: set[Throttle[Any]] = set()
        self._connection_callbacks: list[ConnectionCallback] = []
        self._waiters: list[tuple[EventMatch, asyncio.Future[dict[str, Any]]]] = []
        self._streams: set[EventStream] = set()
        self._reconnect_task: asyncio.Task[None] | None = None
        self._last_error: MpvConnectionError | None = None
        self._tasks: set[asyncio.Task[Any]] = set()

    # ------------------------------------------------------------------ lifecycle

    @property
    def connected(self) -> bool:
        return self._ready.is_set()

    async def connect(self, path: str | os.PathLike[str], *, retry_for: float = 0.0) -> None:
        """Connect to mpv's socket; with ``retry_for`` keep trying (with backoff) that long."""
        await self._stop_reconnecting()
        if self._conn is not None:
            self._drop(self._conn, MpvConnectionError("connecting elsewhere"), retry=False)
        self.path = os.fspath(path)
        self._closed = False
        if retry_for <= 0:
            await self._open()
            return
        await self.reconnect(timeout=retry_for)

    async def reconnect(self, *, timeout: float | None = None) -> None:
        """Drop the current connection (if any) and retry with backoff until connected."""
        if self.path is None:
            raise MpvConnectionError("reconnect() called before connect()")
        self._closed = False
        if self._conn is not None:
            self._drop(self._conn, MpvConnectionError("reconnecting to mpv"), retry=False)
        self._ensure_reconnect_task()
        try:
            await self.wait_connected(timeout)
        except MpvConnectionError:
            if not self.auto_reconnect and self._reconnect_task is not None:
                self._reconnect_task.cancel()
            raise

    async def wait_connected(self, timeout: float | None = None) -> None:
        try:
            async with asyncio.timeout(timeout):
                await self._ready.wait()
        except TimeoutError:
            why = f" (last error: {self._last_error})" if self._last_error else ""
            raise MpvConnectionError(
                f"could not connect to mpv at {self.path} within {timeout:g} s{why}"
            ) from None

    async def close(self) -> None:
        """Disconnect for good: cancels reconnecting and fails pending commands."""
        self._closed = True
        await self._stop_reconnecting()
        conn = self._conn
        if conn is not None:
            self._drop(conn, MpvConnectionError("mpv client closed"), retry=False)
            reader_task = conn.reader_task
            if reader_task is not None and reader_task is not asyncio.current_task():
                reader_task.cancel()
                with contextlib.suppress(asyncio.CancelledError):
                    await reader_task
            with contextlib.suppress(Exception):
                await conn.writer.wait_closed()
        for throttle in list(self._throttles):
            throttle.cancel()
        for stream in list(self._streams):
            stream.close()

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.close()

    async def _stop_reconnecting(self) -> None:
        task, self._reconnect_task = self._reconnect_task, None
        if task is not None and task is not asyncio.current_task():
            task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await task

    async def _open(self) -> None:
        assert self.path is not None
        try:
            reader, writer = await asyncio.open_unix_connection(self.path, limit=_LINE_LIMIT)
        except OSError as exc:
            reason = os_reason(exc)
            raise MpvConnectionError(f"cannot connect to mpv at {self.path}: {reason}") from exc
        conn = _Connection(reader, writer)
        if self._closed:
            writer.close()
            raise MpvConnectionError("mpv client closed")
        self._conn = conn
        conn.reader_task = asyncio.create_task(self._read_loop(conn), name="mpv-ipc-reader")
        # A restarted mpv knows nothing of our observers: register them again before
        # announcing the connection, so connection callbacks see a fully working client.
        for name, observer_id in list(self._observed.items()):
            try:
                await self.command("observe_property", observer_id, name)
            except MpvCommandError as exc:
                log.warning("could not re-observe %s: %s", name, exc)
            except BaseException:  # lost mid-way, or cancelled by close()/connect()
                self._drop(conn, MpvConnectionError("connection to mpv lost"), retry=False)
                raise
        if self._conn is not conn:
            raise MpvConnectionError("connection to mpv lost")
        self._last_error = None
        self._ready.set()
        for callback in list(self._connection_callbacks):
            self._call(callback, True)

    def _ensure_reconnect_task(self) -> None:
        if self._reconnect_task is None or self._reconnect_task.done():
            self._reconnect_task = asyncio.create_task(
                self._reconnect_loop(), name="mpv-ipc-reconnect"
            )

    async def _reconnect_loop(self) -> None:
        delay = self.backoff_initial
        while not self._closed:
            try:
                await self._open()
                return
            except MpvConnectionError as exc:
                self._last_error = exc
                log.debug("mpv reconnect failed, retrying in %.2f s: %s", delay, exc)
            await asyncio.sleep(delay)
            delay = min(delay * 2, self.backoff_max)

    def _drop(self, conn: _Connection, exc: MpvConnectionError, *, retry: bool = True) -> None:
        """Tear down ``conn`` if it is still the current one; idempotent."""
        if conn is not self._conn:
            return
        was_ready = self._ready.is_set()
        self._conn = None
        self._ready.clear()
        conn.writer.close()
        pending, self._pending = self._pending, {}
        for future, _command in pending.values():
            if not future.done():
                future.set_exception(exc)
        waiters, self._waiters = self._waiters, []
        for _match, future in waiters:
            if not future.done():
                future.set_exception(exc)
        # Stale values would lie to the UI; mpv resends current ones on re-observe.
        self.properties.clear()
        if was_ready:
            for callback in list(self._connection_callbacks):
                self._call(callback, False)
        if retry and self.auto_reconnect and not self._closed:
            self._ensure_reconnect_task()

    async def _read_loop(self, conn: _Connection) -> None:
        try:
            while True:
                try:
                    line = await conn.reader.readline()
                except ValueError:
                    # Line over _LINE_LIMIT: asyncio already discarded it; carry on.
                    log.warning("ignoring an over-long line from mpv")
                    continue
                if not line:
                    break
                message = decode_message(line)
                if message is not None:
                    self._dispatch(message)
        except OSError as exc:
            log.debug("mpv socket error: %s", exc)
        finally:
            self._drop(conn, MpvConnectionError(f"connection to mpv at {self.path} lost"))

    # ------------------------------------------------------------------ messages

    def _dispatch(self, message: dict[str, Any]) -> None:
        if "event" in message:
            self._handle_event(message)
            return
        request_id = message.get("request_id")
        entry = self._pending.pop(request_id, None) if isinstance(request_id, int) else None
        if entry is None:
            log.debug("ignoring unmatched reply from mpv: %.200r", message)
            return
        future, command = entry
        if future.done():
            return
        error = message.get("error", "success")
        if error == "success":
            future.set_result(message.get("data"))
        else:
            future.set_exception(MpvCommandError(command, str(error)))

    def _handle_event(self, event: dict[str, Any]) -> None:
        if event.get("event") == "property-change" and isinstance(event.get("name"), str):
            name = event["name"]
            value = event.get("data")  # absent when the property is unavailable
            self.properties[name] = value
            for deliver in list(self._property_callbacks.get(name, ())):
                deliver(value)
        for callback in list(self._event_callbacks):
            self._call(callback, event)
        for stream in list(self._streams):
            stream._put(event)
        if self._waiters:
            still_waiting = []
            for match, future in self._waiters:
                if future.done():
                    continue
                if _matches(match, event):
                    future.set_result(event)
                else:
                    still_waiting.append((match, future))
            self._waiters = still_waiting

    def _call(self, callback: Callable[..., object], *args: Any) -> None:
        """Run a user callback; a coroutine result becomes a task. Errors are logged."""
        try:
            result = callback(*args)
        except Exception:
            log.exception("mpv callback %r failed", callback)
            return
        if inspect.isawaitable(result):
            task = asyncio.ensure_future(result)
            self._tasks.add(task)
            task.add_done_callback(self._task_done)

    def _task_done(self, task: asyncio.Task[Any]) -> None:
        self._tasks.discard(task)
        if not task.cancelled() and task.exception() is not None:
            log.error("mpv callback task failed", exc_info=task.exception())

    # ------------------------------------------------------------------ public API

    async def command(self, *args: Any, timeout: float | None | object = ...) -> Any:
        """Send one command and return its ``data``; raises MpvCommandError on error."""
        conn = self._conn
        if conn is None:
            raise MpvConnectionError(f"not connected to mpv (socket {self.path})")
        request_id = next(self._request_ids)
        future: asyncio.Future[Any] = asyncio.get_running_loop().create_future()
        self._pending[request_id] = (future, args)
        payload = {"command": list(args), "request_id": request_id}
        data = json.dumps(payload, default=os.fspath).encode() + b"\n"
        try:
            if conn.writer.is_closing():
                raise ConnectionResetError("socket is closing")
            conn.writer.write(data)
            await conn.writer.drain()
        except (OSError, RuntimeError) as exc:
            self._pending.pop(request_id, None)
            self._drop(conn, MpvConnectionError(f"connection to mpv at {self.path} lost"))
            raise MpvConnectionError(f"could not send {args[0]!r} to mpv: {exc}") from exc
        wait = self.command_timeout if timeout is ... else timeout
        try:
            async with asyncio.timeout(wait):  # type: ignore[arg-type]
                return await future
        except TimeoutError:
            raise MpvError(f"mpv did not answer {args[0]!r} within {wait:g} s") from None
        finally:
            self._pending.pop(request_id, None)

    async def get_property(self, name: str) -> Any:
        return await self.command("get_property", name)

    async def get_property_or_none(self, name: str) -> Any:
        """Like get_property, but None while the property is unavailable (no file)."""
        try:
            return await self.command("get_property", name)
        except MpvCommandError as exc:
            if exc.error == "property unavailable":
                return None
            raise

    async def set_property(self, name: str, value: Any) -> None:
        await self.command("set_property", name, value)

    async def observe_property(
        self,
        name: str,
        callback: PropertyCallback | None = None,
        *,
        max_rate: float | None = 10.0,
    ) -> Callable[[], None]:
        """Watch ``name``; keeps ``properties[name]`` current and calls ``callback(value)``.

        Callbacks are throttled to ``max_rate`` calls per second (None: every change) and
        always receive the newest value. Observing survives reconnects. May be called
        before connect(). Returns a function that removes ``callback``.
        """
        if name not in self._observed:
            observer_id = next(self._observer_ids)
            self._observed[name] = observer_id
            if self._conn is not None:
                try:
                    await self.command("observe_property", observer_id, name)
                except MpvCommandError:
                    del self._observed[name]
                    raise
        if callback is None:
            return lambda: None
        deliver: Callable[[Any], None]
        throttle: Throttle[Any] | None = None
        if max_rate is None:

            def deliver(value: Any) -> None:
                self._call(callback, value)
        else:
            throttle = Throttle(lambda value: self._call(callback, value), max_rate)
            self._throttles.add(throttle)
            deliver = throttle.push
        self._property_callbacks.setdefault(name, []).append(deliver)

        def remove() -> None:
            callbacks = self._property_callbacks.get(name, [])
            if deliver in callbacks:
                callbacks.remove(deliver)
            if throttle is not None:
                throttle.cancel()
                self._throttles.discard(throttle)

        return remove

    async def unobserve_property(self, name: str) -> None:
        observer_id = self._observed.pop(name, None)
        for deliver in self._property_callbacks.pop(name, []):
            owner = getattr(deliver, "__self__", None)
            if isinstance(owner, Throttle):
                owner.cancel()
                self._throttles.discard(owner)
        self.properties.pop(name, None)
        if observer_id is not None and self._conn is not None:
            await self.command("unobserve_property", observer_id)

    def on_event(self, callback: EventCallback) -> Callable[[], None]:
        """Call ``callback(event_dict)`` for every event (unthrottled)."""
        self._event_callbacks.append(callback)
        return _remover(self._event_callbacks, callback)

    def on_connection(self, callback: ConnectionCallback) -> Callable[[], None]:
        """Call ``callback(True)`` after each (re)connect and ``callback(False)`` on loss."""
        self._connection_callbacks.append(callback)
        return _remover(self._connection_callbacks, callback)

    def events(self, maxsize: int = 256) -> EventStream:
        """An async iterator of events from now on: ``async for event in client.events()``."""
        stream = EventStream(self, maxsize)
        self._streams.add(stream)
        return stream

    def expect_event(self, match: EventMatch) -> asyncio.Future[dict[str, Any]]:
        """A future for the next event named ``match`` (or satisfying it, if callable).

        Register it *before* sending the command that triggers the event, so the event
        cannot slip past in between. Fails with MpvConnectionError if the connection drops.
        """
        future: asyncio.Future[dict[str, Any]] = asyncio.get_running_loop().create_future()
        self._waiters.append((match, future))
        return future

    async def wait_for_event(
        self, match: EventMatch, timeout: float | None = 10.0
    ) -> dict[str, Any]:
        return await _wait(self.expect_event(match), timeout, f"mpv event {match!r}")

    # ------------------------------------------------------------------ playback helpers

    async def load(self, path: str | os.PathLike[str], *, timeout: float = 10.0) -> None:
        """Open a file and wait until mpv has loaded it (or reports why it could not)."""

        def loaded_or_failed(event: dict[str, Any]) -> bool:
            name = event.get("event")
            return name == "file-loaded" or (name == "end-file" and event.get("reason") == "error")

        outcome = self.expect_event(loaded_or_failed)
        try:
            await self.command("loadfile", os.fspath(path), "replace")
        except MpvError:
            outcome.cancel()
            raise
        event = await _wait(outcome, timeout, f"mpv to load {os.fspath(path)}")
        if event.get("event") == "end-file":
            why = event.get("file_error", "unknown error")
            raise MpvError(f"mpv could not open {os.fspath(path)}: {why}")

    async def toggle_pause(self) -> None:
        await self.command("cycle", "pause")

    async def set_pause(self, paused: bool) -> None:
        await self.set_property("pause", paused)

    async def play(self) -> None:
        await self.set_pause(False)

    async def pause(self) -> None:
        await self.set_pause(True)

    async def seek_relative(self, seconds: float) -> None:
        """Seek by ``seconds`` (e.g. ±1, ±5); exact, because annotations need the frame."""
        await self.command("seek", _finite(seconds), "relative+exact")

    async def seek_absolute(self, seconds: float) -> None:
        await self.command("seek", _finite(seconds), "absolute+exact")

    async def frame_step(self) -> None:
        await self.command("frame-step")

    async def frame_back_step(self) -> None:
        await self.command("frame-back-step")

    async def set_speed(self, speed: float) -> None:
        if not (math.isfinite(speed) and speed > 0):
            raise ValueError(f"playback speed must be a positive number, got {speed!r}")
        await self.set_property("speed", speed)

    async def slower(self) -> float:
        speed = slower_speed(float(await self.get_property("speed")))
        await self.set_speed(speed)
        return speed

    async def faster(self) -> float:
        speed = faster_speed(float(await self.get_property("speed")))
        await self.set_speed(speed)
        return speed

    async def normal_speed(self) -> None:
        await self.set_speed(1.0)

    async def time_pos(self) -> float | None:
        """Playhead in seconds, or None when no file is loaded."""
        return await self.get_property_or_none("time-pos")

    async def duration(self) -> float | None:
        return await self.get_property_or_none("duration")

    async def play_span(self, start: float, end: float) -> None:
        """Play [start, end] over and over until clear_span().

        Uses mpv's own A-B loop (``ab-loop-a``/``ab-loop-b``) rather than pausing from
        here when time-pos passes ``end``: mpv enforces the loop on its side, so it is
        frame accurate and unaffected by IPC latency, throttling or a reconnect. Setting
        the ``end`` option instead would unload the file at the end unless keep-open is
        set, and it sticks to the file afterwards.
        """
        start, end = _finite(start), _finite(end)
        if not 0 <= start < end:
            raise ValueError(f"span must satisfy 0 <= start < end, got [{start}, {end}]")
        # Clear old points first: a stale B before the new A would loop immediately.
        await self.clear_span()
        await self.seek_absolute(start)
        await self.set_property("ab-loop-a", start)
        await self.set_property("ab-loop-b", end)
        try:
            await self.set_property("ab-loop-count", "inf")  # a user config may limit it
        except MpvCommandError:
            pass  # mpv older than 0.34 has no ab-loop-count; it always loops
        await self.play()

    async def clear_span(self) -> None:
        await self.set_property("ab-loop-a", "no")
        await self.set_property("ab-loop-b", "no")


def _remover(items: list[Any], item: Any) -> Callable[[], None]:
    def remove() -> None:
        if item in items:
            items.remove(item)

    return remove


def _matches(match: EventMatch, event: dict[str, Any]) -> bool:
    if callable(match):
        try:
            return bool(match(event))
        except Exception:
            log.exception("event matcher %r failed", match)
            return False
    return event.get("event") == match


def _finite(value: float) -> float:
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"expected a finite number of seconds, got {value!r}")
    return number


async def _wait(future: Awaitable[T], timeout: float | None, what: str) -> T:
    try:
        async with asyncio.timeout(timeout):
            return await future
    except TimeoutError:
        raise MpvError(f"timed out after {timeout:g} s waiting for {what}") from None
