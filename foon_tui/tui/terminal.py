"""The terminal driver: alt+letter is read at once, even with the next keys behind it.

A terminal sends alt+i as ESC i. Textual's parser waits after ESC for a longer escape
sequence, and when the next keys arrive within its delay (typing fast, a paste of
keys, tmux send-keys) it reads ESC i k n i f e as one unknown sequence and types
``^iknife``. Only ESC [ (CSI) and ESC O (SS3) start the sequences of keys, and ESC P,
ESC ] and ESC _ a terminal's reports: after any other character, ESC + character is
that character with alt, now.
"""

from __future__ import annotations

from collections.abc import Iterable

from textual import events
from textual._xterm_parser import XTermParser
from textual.drivers import linux_driver
from textual.drivers.linux_driver import LinuxDriver

ESC = "\x1b"
SEQUENCE_STARTS = "[O]P_"  # CSI, SS3, OSC, DCS, APC


class AltKeyParser(XTermParser):
    def _sequence_to_key_events(self, sequence: str, alt: bool = False) -> Iterable[events.Key]:
        if (len(sequence) == 2 and sequence[0] == ESC and sequence[1].isprintable()
                and sequence[1] not in SEQUENCE_STARTS):
            known = list(super()._sequence_to_key_events(sequence, alt))
            return known or super()._sequence_to_key_events(sequence[1], alt=True)
        return super()._sequence_to_key_events(sequence, alt)


class AltKeyDriver(LinuxDriver):
    """Textual's Linux driver reading keys with :class:`AltKeyParser`."""

    def run_input_thread(self) -> None:
        # LinuxDriver builds its parser from this module-level name: ours in its place.
        linux_driver.XTermParser = AltKeyParser
        super().run_input_thread()
