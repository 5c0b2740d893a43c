"""Ids across the workspace: new ids follow the other files, and clashes are warned."""

from __future__ import annotations

import pytest

from foon_tui.annotate.editing import ObjectDraft, StateDraft, UnitDraft
from foon_tui.annotate.session import Session
from foon_tui.annotate.workspace import init_workspace, open_workspace
from foon_tui.cli.dispatch import main
from foon_tui.parse import parse_text
from foon_tui.validate import WorkspaceIds, id_table

BREAD = ("//\nO48\tbread\t1\nS3\twhole\nO9\tknife\t1\nS5\tclean\nM12\tslice\t0:01\t0:04\n"
         "O48\tbread\t0\nS7\tsliced\nO344\tplate\t0\nS2\tempty\n//\n")
TOAST = "//\nO48\tbread\t1\nS7\tsliced\nM30\ttoast\t0:05\t0:40\nO48\tbread\t0\nS8\ttoasted\n//\n"
# O1 is aluminium foil here (as in the issue); bread is O2 and S7 is 'folded' only here
FOIL = ("//\nO1\taluminium foil\t1\nS3\twhole\nO2\tbread\t1\nS3\twhole\n"
        "M40\twrap\t0:01\t0:02\nO1\taluminium foil\t0\nS7\tfolded\n//\n")


@pytest.fixture
def session(tmp_path) -> Session:
    root = tmp_path / "ws"
    init_workspace(root)
    (root / "subgraphs/0001-bread.txt").write_text(BREAD)
    (root / "subgraphs/0002-toast.txt").write_text(TOAST)
    s = Session(open_workspace(root))
    s.load()
    return s


def draft(*inputs: tuple[str, str], motion: str, outputs: tuple[tuple[str, str], ...]):
    def objs(pairs):
        return [ObjectDraft(label=a, states=[StateDraft(label=b)]) for a, b in pairs]
    return UnitDraft(inputs=objs(inputs), motion=motion, start="0:01", end="0:02",
                     outputs=objs(outputs))


def test_a_new_file_takes_the_workspaces_ids_and_the_next_free_one(session):
    doc = session.new_document("0003-sandwich.txt")
    check = session.check(doc, draft(("bread", "sliced"), ("cheese", "sliced"), motion="slice",
                                     outputs=(("plate", "full"),)), None)
    ids = {ln.split("\t")[1]: ln.split("\t")[0] for ln in check.lines if "\t" in ln}
    # issue 9: a new file started at O1 while the workspace already had O48 bread, O344 plate
    assert ids["bread"] == "O48" and ids["plate"] == "O344" and ids["slice"] == "M12"
    assert ids["sliced"] == "S7"
    assert ids["cheese"] == "O345" and ids["full"] == "S9"  # next free across the workspace
    # opening another file changes nothing (it did: new ids jumped to O457)
    session.open(session.ws.path("subgraphs/0002-toast.txt"))
    again = session.check(doc, draft(("bread", "sliced"), ("cheese", "sliced"), motion="slice",
                                     outputs=(("plate", "full"),)), None)
    assert again.lines == check.lines
    assert not [d for d in check.diagnostics if d.code in ("FOON503", "FOON504")]


def test_two_new_files_never_give_one_new_id_to_two_labels(session):
    first = session.new_document("a.txt")
    unit = session.check(first, draft(("cheese", "whole"), motion="grate",
                                      outputs=(("cheese", "grated"),)), None).unit
    first.add_unit(unit)
    second = session.new_document("b.txt")
    lines = session.check(second, draft(("ham", "whole"), motion="cut",
                                        outputs=(("ham", "diced"),)), None).lines
    assert lines[0].startswith("O346\tham")  # cheese took O345 in the unsaved a.txt


def test_a_clash_with_another_file_is_a_warning_in_the_editor_and_the_file(session):
    root = session.ws.root
    (root / "subgraphs/0004-foil.txt").write_text(FOIL)
    session.load()
    doc = session.open(root / "subgraphs/0004-foil.txt")
    _, diags = session.file_diagnostics(doc)
    assert [(d.line, d.code, d.message) for d in diags if d.code.startswith("FOON50")] == [
        (4, "FOON503", "object 'bread' is O2 here but O48 in subgraphs/0001-bread.txt; use O48, "
                       "the id the workspace gives it"),
        (8, "FOON504", "id S7 is state 'folded' here but 'sliced' in subgraphs/0001-bread.txt; "
                       "one id names one state across the workspace, so renumber one of them"),
    ]
    assert all(not d.is_error for d in diags)  # ids across files are a convention
    # the editor: a unit with bread keeps the file's O2, and is told about O48
    check = session.check(doc, draft(("bread", "whole"), motion="slice",
                                     outputs=(("bread", "sliced"),)), None)
    assert check.lines[0].startswith("O2\tbread")
    assert {d.code for d in check.diagnostics} == {"FOON503"}
    assert all(check.first_line <= d.line for d in check.diagnostics)
    # bread.txt agrees with toast.txt, which the workspace's ids follow there: no warning
    _, bread = session.file_diagnostics(session.open(root / "subgraphs/0001-bread.txt"))
    assert [d.code for d in bread if d.code.startswith("FOON50")] == []


def test_foon_validate_of_a_folder_checks_ids_across_its_files(tmp_path, capsys):
    for name, text in (("0001-bread.txt", BREAD), ("0002-toast.txt", TOAST),
                       ("0004-foil.txt", FOIL)):
        (tmp_path / name).write_text(text)
    assert main(["validate", str(tmp_path)]) == 0  # warnings only
    out = capsys.readouterr().out
    assert out.count("FOON503") == 1 and out.count("FOON504") == 1
    assert "0004-foil.txt:4:2: FOON503 object 'bread' is O2 here but O48 in " in out
    # files named one by one (as the hook names staged files) are each their own
    assert main(["validate", *(str(f) for f in sorted(tmp_path.glob("*.txt")))]) == 0
    assert "FOON50" not in capsys.readouterr().out


def test_workspace_ids_first_file_decides_and_one_file_is_never_checked_against_itself():
    a = parse_text(BREAD, "a.txt")
    ids = WorkspaceIds()
    assert not ids and ids.check(a) == []
    ids.add("a.txt", id_table(a.subgraph))
    assert ids.check(a) == []
    ids.add("b.txt", {"O": {"bread": 5}, "S": {}, "M": {}})  # later files do not override
    assert ids.by_label[("O", "bread")] == (48, "a.txt")
    unindexed = parse_text("//\nO\tbread\nS\twhole\nM\tslice\nO\tbread\nS\tsliced\n//\n")
    assert id_table(unindexed.subgraph) == {"O": {}, "S": {}, "M": {}}
    assert ids.check(unindexed) == []
