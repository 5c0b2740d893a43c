"""Workspaces: discovery, foon.toml and its defaults, the demo, `foon init`, the keymap."""

from __future__ import annotations

import tomllib

import pytest
from tests.helpers.app import demo_copy

from foon_tui.bundled import default_table
from foon_tui.cli.dispatch import main
from foon_tui.tui.keymap import GROUPS, check_keymap
from foon_tui.annotate.workspace import (
    CONFIG_TEMPLATE,
    Config,
    ConfigError,
    WorkspaceError,
    data_dir,
    demo_workspace,
    discover,
    is_workspace,
    open_workspace,
    parse_config,
)


def test_template_documents_every_setting_with_its_default():
    raw = tomllib.loads(CONFIG_TEMPLATE)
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
    assert (target / "foon.toml").read_text() == CONFIG_TEMPLATE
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
