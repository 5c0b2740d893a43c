"""Where the bundled ``data/`` folder (default tables, demo workspace) lives.

In a source checkout or an editable install it is the repository's ``data/``;
a wheel installs it under ``<prefix>/share/foon-tui/data`` (see pyproject's
data-files). ``FOON_TUI_DATA`` overrides both.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from .paths import BUNDLED_TABLES

_CHECKOUT = Path(__file__).resolve().parent.parent / "data"
_INSTALLED = Path(sys.prefix) / "share" / "foon-tui" / "data"


def default_table(kind: str) -> Path:
    """The bundled default ``kitchen``, ``utensils`` or ``motions`` table."""
    return data_dir() / BUNDLED_TABLES[kind]


def data_dir() -> Path:
    env = os.environ.get("FOON_TUI_DATA")
    if env:
        return Path(env)
    return _CHECKOUT if _CHECKOUT.is_dir() else _INSTALLED
