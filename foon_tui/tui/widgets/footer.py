"""A footer that rebuilds only when the keys it shows change.

Textual's Footer recomposes on every focus change; moving between the fields of
the unit editor does not change the keys shown, and rebuilding them each time
costs a full layout of the screen (noticeable over ssh).
"""

from __future__ import annotations

from textual.app import ComposeResult
from textual.screen import Screen
from textual.widgets import Footer


class QuietFooter(Footer):
    _shown: tuple | None = None

    def _signature(self, screen: Screen) -> tuple:
        return tuple(
            (binding.key, binding.description, enabled, binding.action)
            for (_, binding, enabled, _tip) in screen.active_bindings.values()
            if binding.show
        )

    def compose(self) -> ComposeResult:
        # Record what is actually built, so a change skipped while the app had
        # no focus (Footer does not rebuild then) is not mistaken for shown.
        self._shown = self._signature(self.screen)
        yield from super().compose()

    def bindings_changed(self, screen: Screen) -> None:
        if (self.is_attached and screen is self.screen and self._bindings_ready
                and self._signature(screen) == self._shown):
            return
        super().bindings_changed(screen)
