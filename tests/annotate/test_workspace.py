"""Workspaces: discovery, foon.toml and its defaults, the demo, `foon init`, the keymap."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from foon_tui.annotate.config import Config, ConfigError, config_template, parse_config
from foon_tui.annotate.workspace import (
    WorkspaceError,
    data_dir,
    demo_workspace,
    discover,
    is_workspace,
    open_workspace,
)
from foon_tui.bundled import default_table
from foon_tui.cli.dispatch import main
from foon_tui.tui.keymap import GROUPS, check_keymap
from tests.helpers.app import demo_copy


def test_template_documents_every_setting_with_its_default():
    raw = tomllib.loads(config_template())
    assert Config.model_validate(raw) == Config()
    defaults = Config().model_dump()
    for section, values in defaults.items():
        if section == "keys":
            continue
        assert set(raw[section]) == set(values), section


def test_config_errors_name_file_line_and_setting():
    with pytest.raises(ConfigError) as exc:
        parse_config("[workspace]\nsubgraphs = \n", "ws/foon.toml")
    assert str(exc.value).startswith("ws/foon.toml:2:13: invalid TOML")
    with pytest.raises(ConfigError) as exc:
        parse_config("[editor]\n\ndialect = 'json'\n", "foon.toml")
    assert str(exc.value).startswith("foon.toml:3:1: setting 'editor.dialect'")
    with pytest.raises(ConfigError) as exc:
        parse_config("[workspace]\nsubgrafs = ['x']\n", "foon.toml")
    assert "unknown setting 'workspace.subgrafs'" in str(exc.value)
    # a single path is accepted where a list is expected
    assert parse_config("[workspace]\nsubgraphs = 'mine'\n").workspace.subgraphs == ["mine"]


def test_discovery_current_folder_or_demo(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    root = demo_copy(tmp_path)
    assert is_workspace(root)
    assert discover(None, cwd=root).root == root.resolve()
    plain = tmp_path / "plain"
    plain.mkdir()
    demo = discover(None, cwd=plain)
    assert demo.demo and "data/demo" in demo.notes[0]
    assert (demo.root / "foon.toml").read_bytes() == (data_dir() / "demo/foon.toml").read_bytes()
    # edits to the demo copy survive the next start; the bundled demo is never touched
    (demo.root / "subgraphs/green_tea.txt").write_text("//\n")
    again = demo_workspace()
    assert (again.root / "subgraphs/green_tea.txt").read_text() == "//\n"
    assert "steep" in (data_dir() / "demo/subgraphs/green_tea.txt").read_text()
    with pytest.raises(WorkspaceError, match="foon init"):
        discover(tmp_path / "missing")


def test_workspace_files_and_bundled_fallbacks(tmp_path):
    root = demo_copy(tmp_path)
    ws = open_workspace(root)
    assert [ws.rel(p) for p in ws.subgraph_files()] == [
        "subgraphs/green_tea.txt", "subgraphs/scrambled_eggs.txt", "subgraphs/tomato_salad.txt"]
    assert [ws.rel(p) for p in ws.universal_files()] == ["universal/pantry.txt"]
    assert [ws.rel(p) for p in ws.kitchen_files()] == [
        "kitchen.json", "kitchens/breakfast-only.json"]
    (root / "motion.txt").unlink()
    assert ws.motions_file() == default_table("motions")
    # a file given on the command line opens in the workspace around it
    inner = open_workspace(root / "subgraphs" / "tomato_salad.txt")
    assert inner.root == root.resolve()
    assert inner.initial_file == (root / "subgraphs" / "tomato_salad.txt").resolve()
    # a plain folder of FOON files is its own subgraph folder
    loose = tmp_path / "loose"
    loose.mkdir()
    (loose / "a.txt").write_text("//\n")
    assert [p.name for p in open_workspace(loose).subgraph_files()] == ["a.txt"]


def test_read_only_workspace_journals_in_the_user_state_folder(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    root = demo_copy(tmp_path)
    ws = open_workspace(root)
    assert ws.journal_dir == root.resolve() / ".foon" / "journal"
    root.chmod(0o555)
    try:
        if ws.journal_dir.is_relative_to(root.resolve()):
            pytest.skip("running as a user who can write anywhere (root)")
        assert ws.journal_dir.is_relative_to(tmp_path / "state")
    finally:
        root.chmod(0o755)


def test_foon_init_creates_a_documented_workspace(tmp_path, capsys):
    target = tmp_path / "ws"
    assert main(["init", str(target)]) == 0
    out = capsys.readouterr().out
    assert "created" in out and f"foon tui {target}" in out
    assert (target / "foon.toml").read_text() == config_template()
    for folder in ("subgraphs", "videos", "logs", "kitchens"):
        assert (target / folder).is_dir()
    assert is_workspace(target)
    assert main(["init", str(target)]) == 2
    assert "already a workspace" in capsys.readouterr().err
    assert main(["init", str(target), "--force", "--demo"]) == 0
    assert (target / "subgraphs" / "green_tea.txt").is_file()
    # the demo's config comes along, so its base universal FOON is used
    assert open_workspace(target).config.workspace.universal == ["universal/pantry.txt"]
    assert (target / "universal" / "pantry.txt").is_file()


def test_foon_tui_reports_a_bad_config_without_a_traceback(tmp_path, capsys):
    root = demo_copy(tmp_path)
    (root / "foon.toml").write_text("[keys\n")
    assert main(["tui", str(root)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("foon tui: ") and "foon.toml:1:" in err
    assert main(["tui", "--keys"]) == 0
    assert "apply-unit" in capsys.readouterr().out


def test_keymap_ids_are_unique_and_checked():
    ids = [s.id for specs in GROUPS.values() for s in specs]
    assert len(ids) == len(set(ids))
    keymap, warnings = check_keymap({"save": " f10 , ctrl+s", "sav": "f2", "undo": ""})
    assert keymap == {"save": "f10,ctrl+s"}
    assert len(warnings) == 2 and "unknown binding id 'sav'" in warnings[0]


HOSTILE = Path(__file__).parents[1] / "fixtures" / "hostile"


@pytest.mark.parametrize(("name", "where", "setting"), [
    ("foon-journal-outside.toml", "foon.toml:5:7:", "journal.dir"),
    ("foon-new-files-outside.toml", "foon.toml:3:15:", "editor.new_files"),
])
def test_folders_the_app_writes_to_must_lie_in_the_workspace(tmp_path, capsys, name, where,
                                                              setting):
    root = demo_copy(tmp_path)
    (root / "foon.toml").write_bytes((HOSTILE / name).read_bytes())
    with pytest.raises(ConfigError) as exc:
        open_workspace(root)
    assert str(exc.value).endswith(f"{where} setting '{setting}': " + str(exc.value).split(
        f"'{setting}': ", 1)[1]) and "outside the workspace" in str(exc.value)
    assert str(exc.value).startswith(str(root / "foon.toml") + where[len("foon.toml"):])
    assert main(["tui", str(root)]) == 2
    assert "outside the workspace" in capsys.readouterr().err


def test_a_planted_symlink_does_not_carry_the_journal_outside(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    root = demo_copy(tmp_path)
    victim = tmp_path / "victim"
    victim.mkdir()
    (root / ".foon").symlink_to(victim)  # as a cloned repository can carry it
    ws = open_workspace(root)
    assert ws.journal_dir.is_relative_to(tmp_path / "state")


def test_new_files_never_land_outside_the_workspace(tmp_path):
    from foon_tui.annotate.session import Session

    root = demo_copy(tmp_path)
    outside = tmp_path / "outside"
    outside.mkdir()
    (root / "planted").symlink_to(outside)
    session = Session(open_workspace(root))
    for name in ("../escape.txt", "planted/x.txt"):
        with pytest.raises(ValueError, match="outside the workspace"):
            session.new_document(name)
    assert list(outside.iterdir()) == []
    assert session.new_document("fine.txt").path == root.resolve() / "subgraphs" / "fine.txt"


def test_devices_fifos_and_huge_files_are_left_out_with_a_message(tmp_path):
    """``universal = ["/dev/zero"]`` and a FIFO: the load ends, in bounded memory."""
    import os
    import subprocess
    import sys

    root = demo_copy(tmp_path)
    (root / "foon.toml").write_bytes((HOSTILE / "foon-universal-dev-zero.toml").read_bytes())
    os.mkfifo(root / "universal" / "pipe.txt")
    os.mkfifo(root / "subgraphs" / "fifo.txt")
    os.mkfifo(root / "kitchens" / "fifo.json")  # the table readers read whatever they get
    script = (
        "import resource, sys\n"
        "resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))\n"
        "from foon_tui.annotate.session import Session\n"
        "from foon_tui.annotate.workspace import open_workspace\n"
        "from foon_tui.annotate.document import Document\n"
        "s = Session(open_workspace(sys.argv[1]))\n"
        "r = s.load()\n"
        "print('\\n'.join(r.problems))\n"
        "print('files', r.files, 'units', len(s.index))\n"
        "print('fifo:', Document.open(s.ws.root / 'subgraphs/fifo.txt').read_only_reason)\n")
    out = subprocess.run([sys.executable, "-c", script, str(root)], capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    lines = out.stdout.splitlines()
    assert "/dev/zero:1:1: FOON100 a character device, not a regular file; left out" in lines
    assert "universal/pipe.txt:1:1: FOON100 a FIFO (named pipe), not a regular file; left out" \
        in lines
    assert "subgraphs/fifo.txt:1:1: FOON100 a FIFO (named pipe), not a regular file; left out" \
        in lines
    assert "kitchens/fifo.json:1:1: FOON100 a FIFO (named pipe), not a regular file; left out" \
        in lines
    assert "files 3 units 16" in lines  # the real subgraph files still load
    assert any(line.startswith("fifo: a FIFO (named pipe), not a regular file") for line in lines)
