"""A footer that rebuilds only when the keys it shows change, and names the mode.

Textual's Footer recomposes on every focus change; moving between the fields of
the unit editor does not change the keys shown, and rebuilding them each time
costs a full layout of the screen (noticeable over ssh). While video mode is on
(its keys are active), the footer starts with the mode's name.
"""

from __future__ import annotations

from textual.app import ComposeResult
from textual.screen import Screen
from textual.widgets import Footer, Static

# A binding id that is active only in a mode -> the name the footer shows.
MODES = {"video-mode-leave": "VIDEO MODE"}


class QuietFooter(Footer):
    _shown: tuple | None = None

    def _signature(self, screen: Screen) -> tuple:
        return tuple(
            (binding.key, binding.description, enabled, binding.action)
            for (_, binding, enabled, _tip) in screen.active_bindings.values()
            if binding.show or binding.id in MODES
        )

    def mode(self) -> str | None:
        """The mode whose keys are active, if any."""
        for _, binding, _enabled, _tip in self.screen.active_bindings.values():
            if binding.id in MODES:
                return MODES[binding.id]
        return None

    def compose(self) -> ComposeResult:
        # Record what is actually built, so a change skipped while the app had
        # no focus (Footer does not rebuild then) is not mistaken for shown.
        self._shown = self._signature(self.screen)
        mode = self.mode() if self._bindings_ready else None
        if mode is not None:
            yield Static(f" {mode} ", classes="footer-mode")
        yield from super().compose()

    def bindings_changed(self, screen: Screen) -> None:
        if (self.is_attached and screen is self.screen and self._bindings_ready
                and self._signature(screen) == self._shown):
            return
        super().bindings_changed(screen)
