"""The ``foon`` command: one console script, one module per subcommand.

Each subcommand lives in ``foon_tui/cli/commands/<name>.py`` and exposes
``register(subparsers)``; its heavy imports happen inside its ``run``, so
``foon --help`` and ``foon search`` start fast and never import textual.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .. import __version__

# Order is the order shown in ``foon --help``.
COMMANDS = ("validate", "merge", "schema", "search", "compare", "export", "stats", "init", "tui")

EPILOG = """\
examples:
  foon validate subgraphs/                   check every subgraph file in a folder
  foon merge subgraphs/ -o universal.txt     merge subgraphs into one universal FOON
  foon search --foon universal.txt --goal "whipped cream" --state whipped --algorithm bfs
  foon tui my-workspace/                     annotate in the terminal app

Run 'foon COMMAND --help' for a command's options and examples.
"""


class Formatter(argparse.RawDescriptionHelpFormatter):
    pass


def add_command(
    sub: argparse._SubParsersAction, name: str, *, help: str, description: str, epilog: str
) -> argparse.ArgumentParser:
    """A subcommand parser with the shared help layout (examples kept as written)."""
    return sub.add_parser(
        name, help=help, description=description, epilog=epilog, formatter_class=Formatter
    )


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="foon",
        description="Build, validate, merge and search FOONs (functional object-oriented networks).",
        epilog=EPILOG,
        formatter_class=Formatter,
    )
    parser.add_argument("--version", action="version", version=f"foon-tui {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        try:
            module = importlib.import_module(f"foon_tui.cli.commands.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"foon_tui.cli.commands.{name}":
                raise
            continue  # a command still being built is simply not offered
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `foon validate ... | head`
        return 0


if __name__ == "__main__":
    sys.exit(main())
