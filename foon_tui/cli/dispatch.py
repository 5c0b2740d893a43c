"""The ``foon`` command: one console script, one module per subcommand.

Each subcommand lives in ``foon_tui/cli/commands/<name>.py`` and exposes
``register(subparsers)``; its heavy imports happen inside its ``run``, so
``foon --help`` and ``foon search`` start fast and never import textual.

:func:`main` turns every failure into one line on stderr and an exit code: bad
input (a :class:`~foon_tui.errors.FoonError`, any ``OSError``, input nested too
deeply) exits 2, and anything unexpected is our bug: "internal error", exit 3, the
traceback only with ``--debug``, so that CI never reads a crash as "problems found".
"""

from __future__ import annotations

import argparse
import contextlib
import errno
import gc
import importlib
import os
import sys

from .. import __version__
from ..errors import EXIT_INTERNAL, EXIT_USAGE, FoonError, os_reason, paused_gc
from ..limits import MAX_INPUT_ENV

EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE: the reader went away (`foon ... | head`)
_OUTPUT_ERRNOS = frozenset({errno.ENOSPC, errno.EIO, errno.EFBIG,
                            getattr(errno, "EDQUOT", errno.ENOSPC)})

# Order is the order shown in ``foon --help``.
COMMANDS = ("validate", "merge", "schema", "search", "compare", "export", "stats", "cache", "init",
            "tui")

EPILOG = """\
examples:
  foon validate subgraphs/                   check every subgraph file in a folder
  foon merge subgraphs/ -o universal.txt     merge subgraphs into one universal FOON
  foon search --foon universal.txt --goal "whipped cream" --state whipped --algorithm bfs
  foon tui my-workspace/                     annotate in the terminal app

Run 'foon COMMAND --help' for a command's options and examples.

exit codes: 0 success, 1 problems found (or goal not found), 2 bad input or usage,
3 internal error (a bug: run again with --debug and report the traceback).
"""


class Formatter(argparse.RawDescriptionHelpFormatter):
    pass


def add_command(
    sub: argparse._SubParsersAction, name: str, *, help: str, description: str, epilog: str
) -> argparse.ArgumentParser:
    """A subcommand parser with the shared help layout (examples kept as written)."""
    p = sub.add_parser(
        name, help=help, description=description, epilog=epilog, formatter_class=Formatter
    )
    add_common_options(p, default=argparse.SUPPRESS)  # so 'foon CMD --debug' works too
    return p


def add_common_options(p: argparse.ArgumentParser, default=None) -> None:
    p.add_argument("--debug", action="store_true", default=default or False,
                   help="show the traceback of an internal error")
    p.add_argument("--max-input-mb", type=float, metavar="MB", default=default,
                   help=f"refuse input files larger than this (default: ${MAX_INPUT_ENV} "
                   "or 256)")


def command_of(argv: list[str]) -> str | None:
    """The command ``argv`` names, or None (none, an unknown one, or help asked first)."""
    takes_value = False
    for arg in argv:
        if takes_value:
            takes_value = False
        elif arg in ("-h", "--help"):
            return None
        elif arg == "--max-input-mb":
            takes_value = True
        elif not arg.startswith("-"):
            return arg if arg in COMMANDS else None
    return None


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The parser; with ``argv`` naming a command, only that command's part of it (a
    command's run never needs the others', and each costs an import and its options)."""
    only = command_of(argv) if argv is not None else None
    parser = argparse.ArgumentParser(
        prog="foon",
        description="Build, validate, merge and search FOONs (functional object-oriented networks).",
        epilog=EPILOG,
        formatter_class=Formatter,
    )
    parser.add_argument("--version", action="version", version=f"foon-tui {__version__}")
    add_common_options(parser)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS if only is None else (only,):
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


# What commands loaded, kept for the early exit (see run); None when main() is called as
# a library (tests), where it goes as usual when the command returns.
_kept: list | None = None


def keep_until_exit(*values: object) -> None:
    """Let the program's early exit take ``values`` (a loaded FOON) with it: freeing a
    million objects one by one when the command returns costs seconds."""
    if _kept is not None:
        _kept.extend(values)


def run() -> None:
    """The ``foon`` program: :func:`main`, then a flushed early exit.

    Tearing down what a command built (a universal FOON is a million objects) costs as
    much as a search; a finished command flushes its output and leaves at once, with
    what it loaded (:func:`keep_until_exit`). The TUI exits the ordinary way, so its
    libraries clean up.
    """
    global _kept
    argv = sys.argv[1:]
    if any(a in KEEP_GC for a in argv):
        sys.exit(main(argv))
    _kept = []
    # And no collection before the exit either: the first one after the command would
    # walk everything it loaded, all of it still young (made while collection was off).
    gc.disable()
    code = main(argv)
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
    parser = build_parser(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_USAGE
    debug = bool(args.debug or os.environ.get("FOON_DEBUG"))
    prog = f"foon {args.command}"
    limit_before = os.environ.get(MAX_INPUT_ENV)
    try:
        return _run(args, debug, prog)
    finally:  # main() may run again in this process (tests, the library)
        if limit_before is None:
            os.environ.pop(MAX_INPUT_ENV, None)
        else:
            os.environ[MAX_INPUT_ENV] = limit_before


def _run(args: argparse.Namespace, debug: bool, prog: str) -> int:
    try:
        if args.max_input_mb is not None:
            if not 0 < args.max_input_mb <= 1024 * 1024:
                raise FoonError("--max-input-mb must be between 0 and 1048576")
            os.environ[MAX_INPUT_ENV] = f"{args.max_input_mb:g}"
        with _gc_for(args.command):
            code = int(args.func(args) or 0)
        sys.stdout.flush()  # here, so a full disk is reported, not lost at exit
        return code
    except KeyboardInterrupt:
        _error("interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        _silence_stdout()  # like a tool killed by SIGPIPE: quiet, but not success
        return EXIT_BROKEN_PIPE
    except FoonError as exc:
        _error(f"{prog}: {_one_line(str(exc))}")
        return exc.exit_code
    except RecursionError:
        _error(f"{prog}: input nested too deeply to read")
        return EXIT_USAGE
    except OSError as exc:
        if exc.filename is None and exc.errno in _OUTPUT_ERRNOS:
            _silence_stdout()
            _error(f"{prog}: cannot write the output: {os_reason(exc)}")
        else:
            where = f"{_shorten(os.fsdecode(exc.filename))}: " if exc.filename else ""
            _error(f"{prog}: {where}{os_reason(exc)}")
        return EXIT_USAGE
    except Exception as exc:  # noqa: BLE001 - the one place that catches everything
        if debug:
            import traceback

            traceback.print_exc()
        hint = "" if debug else "; run again with --debug for the traceback"
        _error(f"{prog}: internal error ({type(exc).__name__}: {_shorten(str(exc))}). "
               f"This is a bug in foon-tui{hint}, and please report it")
        return EXIT_INTERNAL


def _one_line(text: str) -> str:
    return text if "\n" not in text else text.replace("\r", "").replace("\n", " | ")


def _shorten(text: str, width: int = 120) -> str:
    text = _one_line(text)
    return text if len(text) <= width else text[: width - 3] + "..."


def _error(text: str) -> None:
    try:
        print(text, file=sys.stderr, flush=True)
    except (OSError, ValueError):  # stderr itself is gone: nothing left to tell
        pass


def _silence_stdout() -> None:
    """Point stdout at /dev/null, so the interpreter's last flush cannot fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


if __name__ == "__main__":
    run()
