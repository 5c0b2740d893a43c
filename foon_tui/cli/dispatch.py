"""The ``foon`` command: one console script, one module per subcommand.

Each subcommand lives in ``foon_tui/cli/commands/<name>.py`` and exposes
``register(subparsers)``; its heavy imports happen inside its ``run``, so
``foon --help`` and ``foon search`` start fast and never import textual.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import sys

from .. import __version__
from ..errors import os_reason, paused_gc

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


# Commands that run until the user quits keep the cyclic GC; the others make many
# objects and no cycles worth collecting, so collection is off while they work.
KEEP_GC = frozenset({"tui"})


def _gc_for(command: str):
    return contextlib.nullcontext() if command in KEEP_GC else paused_gc()


def run() -> None:
    """The ``foon`` program: :func:`main`, then a flushed early exit.

    Tearing down what a command built (a universal FOON is a million objects) costs as
    much as a search; a finished command flushes its output and leaves at once. The TUI
    exits the ordinary way, so its libraries clean up.
    """
    argv = sys.argv[1:]
    code = main(argv)
    if any(a in KEEP_GC for a in argv):
        sys.exit(code)
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except BrokenPipeError:  # the reader went away: nothing left to tell it
        pass
    except OSError as exc:  # e.g. a full disk behind `foon merge ... > file`
        print(f"foon: cannot write the output: {os_reason(exc)}", file=sys.stderr)
        code = code or 2
    os._exit(code)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        with _gc_for(args.command):
            return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `foon validate ... | head`
        return 0


if __name__ == "__main__":
    run()
