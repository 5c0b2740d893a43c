"""The ``foon`` command line: the dispatcher, reports, the pre-commit hook and one
module per subcommand under ``commands/``."""

from .dispatch import main, run

__all__ = ["main", "run"]
