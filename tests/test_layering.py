"""The folder says the layer: a walk over every module's imports keeps it so."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers.layering import imports, violations

PACKAGE = Path(__file__).resolve().parents[1] / "foon_tui"


def test_the_package_keeps_its_layers():
    found = violations(PACKAGE)
    assert not found, "layering broken:\n" + "\n".join(map(str, found))


def test_the_walk_sees_every_module_and_lazy_imports():
    # The checker must look inside functions: the CLI's commands import lazily.
    seen = {target for _, target in imports(PACKAGE / "cli/commands/tui.py",
                                            ["foon_tui", "cli", "commands", "tui"])}
    assert "foon_tui.annotate.workspace" in seen and "foon_tui.annotate.config" in seen


def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    root = tmp_path / "foon_tui"
    for name, text in {"__init__.py": "", "tui/__init__.py": "", "annotate/__init__.py": "",
                       "video/__init__.py": "", "cli/__init__.py": "", "search/__init__.py": "",
                       **files}.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


@pytest.mark.parametrize("name, text, rule", [
    ("model.py", "import textual\n", "only tui/ imports textual"),
    ("search/goals.py", "def f():\n    from textual.app import App\n", "only tui/ imports textual"),
    ("annotate/session.py", "from textual.widget import Widget\n", "only tui/ imports textual"),
    ("parse.py", "from .annotate import workspace\n", "the core imports nothing"),
    ("search/retrieve.py", "from ..video.timelog import Cue\n", "the core imports nothing"),
    ("validate.py", "def f():\n    from foon_tui.cli import report\n", "the core imports nothing"),
    ("times.py", "from . import tui\n", "the core imports nothing"),
    ("annotate/journal.py", "from ..tui.app import FoonApp\n", "annotate/ imports nothing"),
    ("video/controller.py", "from ..cli.hook import main\n", "video/ imports nothing"),
])
def test_the_check_fails_on_a_broken_tree(tmp_path, name, text, rule):
    root = _tree(tmp_path, {name: text})
    (found,) = violations(root)
    assert rule in found.rule and found.module == "foon_tui." + name[:-3].replace("/", ".")


def test_allowed_imports_pass(tmp_path):
    root = _tree(tmp_path, {
        "tui/app.py": "import textual\nfrom ..annotate import session\nfrom ..cli import report\n",
        "cli/dispatch.py": "from ..annotate import workspace\nfrom .. import parse\n",
        "video/locate.py": "from ..annotate.config import VideoSection\n",
        "annotate/session.py": "from ..search import retrieve\nfrom ..video import marking\n",
        "search/retrieve.py": "from ..model import Subgraph\nfrom . import algorithms\n",
        "__main__.py": "from .cli.dispatch import main\n",
    })
    assert violations(root) == []
