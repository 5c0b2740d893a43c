"""Keys land where they were typed: the app's key-ordering layer.

Textual hands a key to the focused widget's queue, and a key the widget does not take
(Tab, Backspace, Enter) comes back to the app's bindings only after bubbling through
every container's queue: on a loaded machine the letters typed after it reach the old
field first. Those keys, and the letters for a text field, are applied here instead,
one at a time in the app's own loop, so focus and selection move before the next key
is read. While something the keys are meant for is on its way (a file opening, a
dialog mounting, a picker's listing), the keys are held and then replayed in order.
"""

from __future__ import annotations

from typing import Protocol

from textual import events
from textual.app import App
from textual.widget import AwaitMount
from textual.widgets import Input
from textual.widgets.input import Selection


class KeyHold(Protocol):
    """Who keeps the keys typed meanwhile: what a screen that makes keys wait needs."""

    def hold_keys(self) -> None: ...

    def release_keys(self) -> None: ...


def type_into(field: Input, text: str) -> None:
    """What Textual's Input does with a printable key."""
    if field.select_on_focus and not field.has_focus:
        # Focused just now (a Tab right before): its Focus event, which selects the
        # text so that typing replaces it, is still queued. Select now, and keep that
        # event from selecting again what is typed meanwhile.
        field.selection = Selection(0, len(field.value))
        field.select_on_focus = False
        field.call_later(setattr, field, "select_on_focus", True)  # after the Focus
    field._restart_blink()
    selection = field.selection
    if selection.is_empty:
        field.insert_text_at_cursor(text)
    else:
        field.replace(text, *selection)


class OrderedKeysApp(App):
    """An App whose keys are applied in the order they were typed (see the module)."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._held_keys: list[events.Key] | None = None  # keys waiting for a hold to end
        self._holds = 0

    async def on_event(self, event: events.Event) -> None:
        if isinstance(event, events.Key) and not event.is_forwarded:
            if self._held_keys is not None:
                self._held_keys.append(event)  # a file is opening: they are for it
                return
            if await self._key_in_field(event):
                return
        await super().on_event(event)

    async def _key_in_field(self, event: events.Key) -> bool:
        focused = self.focused
        if focused is None or self.screen.maximized is not None:
            return False
        self.app_focus = True
        self.screen._clear_tooltip()
        if await self._check_bindings(event.key, priority=True):
            return True
        if event.is_printable and isinstance(focused, Input):
            type_into(focused, event.character or "")
            return True
        return await self._check_bindings(event.key)  # the widget's, then up to the app

    def hold_keys(self) -> None:
        """Keep the keys typed from now on until :meth:`release_keys` (a file opening,
        a dialog mounting); holds nest."""
        self._holds += 1
        if self._held_keys is None:
            self._held_keys = []

    def release_keys(self) -> None:
        """End a hold; after the last, the held keys are applied in order once the
        app's queue gets to them (the keys already queued are held too)."""
        self._holds = max(0, self._holds - 1)
        if self._held_keys is not None and not self._holds:
            self.call_later(self._replay_keys)  # a message: runs even if the app is idle

    async def _replay_keys(self) -> None:
        held = self._held_keys
        while held and not self._holds:  # a replayed key may hold again (ctrl+o)
            event = held.pop(0)
            if not await self._key_in_field(event):
                await super().on_event(event)
        if held is self._held_keys and not held and not self._holds:
            self._held_keys = None

    def push_screen(self, screen, callback=None, wait_for_dismiss: bool = False, *,
                    mode: str | None = None):
        # A dialog mounts in its own turn: the keys typed meanwhile are for it.
        result = super().push_screen(screen, callback, wait_for_dismiss, mode=mode)
        if isinstance(result, AwaitMount):
            self.hold_keys()
            self.call_next(self._release_after, result)
        return result

    async def _release_after(self, mounting: AwaitMount) -> None:
        try:
            await mounting
        finally:
            self.release_keys()
