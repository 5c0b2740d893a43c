"""The pre-commit hook: its file pattern, its entry point, and a real `pre-commit try-repo`."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from foon_tui import paths
from foon_tui.cli.hook import checked, files_of, main, split_args
from tests.helpers.fixtures import foon_text

REPO = Path(__file__).resolve().parents[2]
GOOD = foon_text("one-unit.txt")
BAD = GOOD.replace("0:01\t0:05", "0:09\t0:05")


def hook() -> dict:
    hooks = yaml.safe_load((REPO / ".pre-commit-hooks.yaml").read_text())
    (h,) = [h for h in hooks if h["id"] == "foon-validate"]
    return h


def test_manifest_declares_the_hook():
    h = hook()
    assert h["language"] == "python"
    assert h["types"] == ["text"]
    assert h["entry"].split()[-1] == "foon_tui.cli.hook"
    assert h["name"] and h["description"]


def test_manifest_files_pattern_is_the_one_paths_builds():
    assert hook()["files"] == paths.hook_files_pattern(), (
        "the 'files' of .pre-commit-hooks.yaml drifted from foon_tui.paths; set it to "
        f"{paths.hook_files_pattern()!r}")


# check-jsonschema style acceptance lists: what pre-commit passes to the hook ...
@pytest.mark.parametrize("path", [
    "subgraphs/FOON-111/0001-whipped_cream.txt",
    "subgraphs/new-recipe.txt",
    "data/Subgraphs/Pancake.TXT",
    "foon-data/universal/FOON.txt",
    "FOON.txt",
    "broken.txt",
    "recipes/x.txt",
    "recipes/omelette.txt",
    "universal/my_foon.txt",
    "my-foon/nested/deeper/recipe.txt",
    "recipes/cake.foon",
    "cake.foon",
    "recipes/cake.foon.json",
    "subgraphs/motion.txt",  # passed, then skipped by name (below)
    "notes.txt",  # passed, then skipped by content (below)
])
def test_files_pattern_passes_every_foon_suffix(path):
    assert re.search(hook()["files"], path), path


@pytest.mark.parametrize("path", [
    "src/main.py",
    "subgraphs/recipe.md",
    "subgraphs/recipe.txt.bak",
    "universal/kitchen.json",
    "universal/goal_nodes.json",
    "universal/FOON.json",
    "txt",
    "recipes/foon",
])
def test_files_pattern_skips_other_suffixes(path):
    assert not re.search(hook()["files"], path), path


# ... and what the hook then checks, by name and by content.
@pytest.mark.parametrize("name, text", [
    ("broken.txt", BAD),
    ("recipes/x.txt", GOOD),
    ("notes-on-foon.txt", "//\nO\tbowl\nS\tempty\nM\tpour\nO\tbowl\nS\tfull\n//\n"),
    ("no-leading-separator.txt", GOOD),
    ("only-an-object.txt", "O1\tbowl\t0\n//\n"),
    ("crlf.txt", GOOD.replace("\n", "\r\n")),
    ("cake.foon", "not FOON at all: the suffix says it is, the validator says why not\n"),
    ("cake.foon.json", "{}"),
])
def test_hook_checks_foon_files_wherever_they_are(tmp_path, name, text):
    path = tmp_path / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    assert checked(str(path))


@pytest.mark.parametrize("name, text", [
    ("motion.txt", "pour\t0.9\n"),
    ("motions.txt", "pour\t0.9\n"),
    ("utensils.txt", "bowl\n//\nO\tbowl\n"),  # a side table even if it looks like FOON
    ("default-motions.txt", "pour\t0.9\n"),
    ("default-utensils.txt", "bowl\njar\n"),
    ("requirements.txt", "pydantic>=2\n"),
    ("README.txt", "Open the subgraphs with foon tui.\nOne unit:\n  O bowl\n"),
    ("notes.txt", "// TODO\nOrder more eggs\nMonday\n"),
    ("cake.md", GOOD),
])
def test_hook_skips_side_tables_by_name_and_other_text_by_content(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    assert not checked(str(path))


def test_side_tables_skipped_by_name_are_the_ones_paths_knows():
    for name in paths.SIDE_TABLE_NAMES:
        assert not paths.is_foon_name(name) and not checked(name), name


def test_main_validates_the_files_it_is_given(tmp_path, capsys):
    (tmp_path / "good.txt").write_text(GOOD)
    (tmp_path / "bad.txt").write_text(BAD)
    assert main([str(tmp_path / "good.txt")]) == 0
    assert main([str(tmp_path / "good.txt"), str(tmp_path / "bad.txt")]) == 1
    assert "bad.txt:3:14: FOON402" in capsys.readouterr().out
    assert main([]) == 0  # nothing staged that matches
    assert main(["--strict", "--format", "github"]) == 0


def test_files_of_skips_options_and_their_values():
    assert files_of(["--strict", "--universal", "u/FOON.txt", "a.txt", "--format=json",
                     "--select", "time", "b.txt"]) == ["a.txt", "b.txt"]
    assert files_of(["--", "--odd.txt"]) == ["--odd.txt"]
    assert split_args(["--strict", "--universal", "u/FOON.txt", "a.txt", "--format=json"]) == (
        ["--strict", "--universal", "u/FOON.txt", "--format=json"], ["a.txt"])


def test_main_skips_what_is_not_foon_and_says_so(tmp_path, capsys):
    (tmp_path / "broken.txt").write_text(BAD)
    (tmp_path / "motion.txt").write_text("pour\t0.9\n")
    (tmp_path / "notes.txt").write_text("buy eggs\n")
    files = [str(tmp_path / n) for n in ("broken.txt", "motion.txt", "notes.txt")]
    assert main(["--format", "github", *files]) == 1
    out, err = capsys.readouterr()
    assert "broken.txt,line=3,col=14" in out and "motion.txt" not in out
    assert "not FOON, not checked:" in err and "notes.txt" in err
    assert main(files[1:]) == 0


# --- end to end: pre-commit installs the hook from this repository and runs it ------------

def _need(what: str, ok: bool) -> None:
    if not ok:
        reason = f"{what} is not available"
        if os.environ.get("CI") == "true":
            pytest.fail(reason)
        pytest.skip(reason)


def _pre_commit() -> list[str]:
    try:
        import pre_commit  # noqa: F401
    except ImportError:
        exe = shutil.which("pre-commit")
        _need("pre-commit (pip install pre-commit)", exe is not None)
        return [exe]
    return [sys.executable, "-m", "pre_commit"]


GIT_ENV = {
    "GIT_AUTHOR_NAME": "test", "GIT_AUTHOR_EMAIL": "test@example.invalid",
    "GIT_COMMITTER_NAME": "test", "GIT_COMMITTER_EMAIL": "test@example.invalid",
    "GIT_CONFIG_NOSYSTEM": "1", "GIT_CONFIG_GLOBAL": os.devnull,  # no signing, no user hooks
}


def _git(cwd: Path, *args: str, env: dict) -> str:
    return subprocess.run(["git", "-c", "commit.gpgsign=false", "-c", "init.defaultBranch=main",
                           *args], cwd=cwd, env=env, check=True, capture_output=True,
                          text=True).stdout


def _working_tree(repo: Path, env: dict) -> list[str]:
    """The files of the working tree, committed or not (ignored ones left out)."""
    try:
        out = _git(repo, "ls-files", "-z", "--cached", "--others", "--exclude-standard",
                   env=env)
        return sorted({p for p in out.split("\0") if p and (repo / p).is_file()})
    except subprocess.CalledProcessError:  # not a git checkout: take the package files
        names = ["pyproject.toml", "README.md", ".pre-commit-hooks.yaml"]
        names += [str(p.relative_to(repo)) for p in (repo / "foon_tui").rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts]
        return [n for n in names if (repo / n).is_file()]


@pytest.fixture(scope="session")
def hook_repo(tmp_path_factory) -> tuple[Path, dict]:
    """A committed copy of this working tree: try-repo on a dirty repository only takes
    tracked changes, so files not yet committed here would be missing."""
    _need("git", shutil.which("git") is not None)
    base = tmp_path_factory.mktemp("pre-commit")
    # try-repo installs into a store of its own; PRE_COMMIT_HOME keeps its log out of ~.
    env = dict(os.environ, **GIT_ENV, PRE_COMMIT_HOME=str(base / "home"))
    env.pop("GIT_DIR", None)
    env.pop("GIT_WORK_TREE", None)
    copy = base / "hook-repo"
    for name in _working_tree(REPO, env):
        target = copy / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / name, target)
    _git(copy, "init", "-q", env=env)
    _git(copy, "add", "-A", env=env)
    _git(copy, "commit", "-q", "-m", "hook under test", env=env)
    return copy, env


@pytest.fixture
def project(tmp_path, hook_repo) -> Path:
    _, env = hook_repo
    work = tmp_path / "project"
    (work / "subgraphs").mkdir(parents=True)
    (work / "subgraphs" / "good.txt").write_text(GOOD)
    (work / "subgraphs" / "bad.txt").write_text(BAD)
    (work / "subgraphs" / "motion.txt").write_text("pour\t0.9\n")
    _git(work, "init", "-q", env=env)
    _git(work, "add", "-A", env=env)
    return work


def _try_repo(project: Path, hook_repo: tuple[Path, dict], *files: str):
    repo, env = hook_repo
    cmd = [*_pre_commit(), "try-repo", str(repo), "foon-validate", "--files", *files]
    return subprocess.run(cmd, cwd=project, env=env, capture_output=True, text=True,
                          timeout=900, check=False)


@pytest.mark.slow
def test_pre_commit_try_repo_fails_on_the_broken_file(project, hook_repo):
    proc = _try_repo(project, hook_repo, "subgraphs/good.txt", "subgraphs/bad.txt",
                     "subgraphs/motion.txt")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert "Failed" in out
    assert "subgraphs/bad.txt:3:14: FOON402 end 0:05 is before start 0:09" in out
    assert "good.txt:" not in out and "motion.txt:" not in out
    assert "Found 1 problem (1 error, 0 warnings) in 1 of 2 files." in out


@pytest.mark.slow
def test_pre_commit_try_repo_fails_on_foon_files_outside_foon_folders(project, hook_repo):
    (project / "broken.txt").write_text(BAD)
    (project / "recipes").mkdir()
    (project / "recipes" / "x.txt").write_text(BAD.replace("pour", "stir"))
    (project / "recipes" / "utensils.txt").write_text("bowl\n")
    (project / "notes.txt").write_text("buy eggs\n")
    proc = _try_repo(project, hook_repo, "broken.txt", "recipes/x.txt", "recipes/utensils.txt",
                     "notes.txt")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert "Failed" in out and "(no files to check)" not in out
    assert "broken.txt:3:14: FOON402 end 0:05 is before start 0:09" in out
    assert "recipes/x.txt:3:14: FOON402" in out
    assert "Found 2 problems (2 errors, 0 warnings) in 2 files." in out


@pytest.mark.slow
def test_pre_commit_try_repo_passes_on_the_good_file(project, hook_repo):
    proc = _try_repo(project, hook_repo, "subgraphs/good.txt", "subgraphs/motion.txt")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "Passed" in out


# --- the README's forms --------------------------------------------------------------

def _readme_hook_blocks() -> list[str]:
    readme = (REPO / "README.md").read_text()
    section = readme[readme.index("## pre-commit"):readme.index("## Python API")]
    return re.findall(r"```yaml\n(.*?)```", section, re.S)


def test_readme_shows_a_local_form_and_a_published_one():
    repos = [yaml.safe_load(b)["repos"][0] for b in _readme_hook_blocks()]
    kinds = [r["repo"] for r in repos]
    assert "local" in kinds and any(k.startswith("https://") for k in kinds), kinds
    assert "https://github.com/foon-tui/foon-tui" not in kinds  # does not exist
    (local,) = [r for r in repos if r["repo"] == "local"]
    (h,) = local["hooks"]
    assert h["files"] == paths.hook_files_pattern() and h["entry"] == hook()["entry"]
    assert h["types"] == hook()["types"]


@pytest.mark.slow
def test_readme_repo_local_form_runs_and_fails_on_broken_files(tmp_path):
    (local,) = [b for b in _readme_hook_blocks() if "repo: local" in b]
    _need("git", shutil.which("git") is not None)
    work = tmp_path / "dataset"
    (work / "recipes").mkdir(parents=True)
    (work / ".pre-commit-config.yaml").write_text(local)
    (work / "broken.txt").write_text(BAD)
    (work / "recipes" / "x.txt").write_text(GOOD)
    (work / "recipes" / "motion.txt").write_text("pour\t0.9\n")
    # language: system runs the `python` on PATH: this interpreter, with this checkout.
    env = dict(os.environ, **GIT_ENV, PRE_COMMIT_HOME=str(tmp_path / "home"),
               PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
               PYTHONPATH=os.pathsep.join(filter(None, [str(REPO),
                                                        os.environ.get("PYTHONPATH")])))
    _git(work, "init", "-q", env=env)
    _git(work, "add", "-A", env=env)
    proc = subprocess.run([*_pre_commit(), "run", "--all-files"], cwd=work, env=env,
                          capture_output=True, text=True, timeout=600, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1 and "Failed" in out, out
    assert "broken.txt:3:14: FOON402" in out and "recipes/x.txt" not in out
    assert "Found 1 problem (1 error, 0 warnings) in 1 of 2 files." in out
