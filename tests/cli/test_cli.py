"""The `foon` entry point: help with examples, fast start without textual."""

from __future__ import annotations

import subprocess
import sys

import pytest

from foon_tui.cli.dispatch import COMMANDS, build_parser, main


def test_help_lists_commands_with_examples(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert "examples:" in out
    for name in ("validate", "merge", "schema"):
        assert name in out


@pytest.mark.parametrize("name", [c for c in COMMANDS])
def test_each_subcommand_help_shows_examples(name, capsys):
    parser = build_parser()
    actions = [a for a in parser._actions if a.dest == "command"]
    if name not in actions[0].choices:
        pytest.skip(f"'{name}' is not registered in this build")
    with pytest.raises(SystemExit):
        main([name, "--help"])
    assert "examples:" in capsys.readouterr().out


def _commands(parser) -> set[str]:
    return set(next(a for a in parser._actions if a.dest == "command").choices)


@pytest.mark.parametrize("argv, built", [
    (["merge", "a.txt", "-o", "b.txt"], {"merge"}),
    (["--max-input-mb", "3", "--debug", "search", "--foon", "x"], {"search"}),
    (["--max-input-mb", "search"], set(COMMANDS)),  # 'search' is the option's value
    (["--help", "merge"], set(COMMANDS)),
    (["bogus", "merge"], set(COMMANDS)),  # argparse names the valid choices
    ([], set(COMMANDS)),
])
def test_a_command_builds_only_its_own_parser(argv, built):
    assert _commands(build_parser(argv)) == built & _commands(build_parser())


def test_no_command_prints_help_and_exits_2(capsys):
    assert main([]) == 2
    assert "usage: foon" in capsys.readouterr().out


def test_core_and_cli_start_without_textual():
    code = (
        "import sys; import foon_tui.cli.dispatch as c; c.build_parser(); "
        "import foon_tui.parse, foon_tui.index, foon_tui.merge, foon_tui.write; "
        "bad = [m for m in sys.modules if m == 'textual' or m.startswith('textual.')]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    proc = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_module_entry_point_runs():
    proc = subprocess.run([sys.executable, "-m", "foon_tui", "--version"], check=False,
                          capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.startswith("foon-tui ")


def _run(code: str) -> list[str]:
    proc = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True,
                          text=True)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.split()


def test_the_parser_needs_only_the_names_of_the_algorithms():
    # One ALGORITHMS list (foon_tui.search.names), read without loading the search.
    assert _run("import sys; import foon_tui.cli.dispatch as c; c.build_parser(); "
                "from foon_tui.search import ALGORITHMS, OBJECTIVES; "
                "print(sorted(m for m in sys.modules if m.startswith('foon_tui.search')), "
                "'pydantic' in sys.modules)") == ["['foon_tui.search',", "'foon_tui.search.names']",
                                                  "False"]
    assert _run("from foon_tui.search import ALGORITHMS, search; "
                "from foon_tui.search.algorithms import ALGORITHMS as A; "
                "from foon_tui.search.retrieve import search as s; "
                "print(A is ALGORITHMS, s is search)") == ["True", "True"]
