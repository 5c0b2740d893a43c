"""foon-tui: build, validate, merge and search FOONs.

The core (model, dialects, validation, merge, search) imports without textual;
only :mod:`foon_tui.tui.app` and its screens and widgets need it.
"""

__version__ = "0.1.0"
