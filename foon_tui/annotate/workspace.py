"""An annotation workspace: where its files are, and its ``foon.toml``.

A workspace is a folder holding subgraph files (the annotator's and others'),
optionally a base universal FOON, kitchen, utensils and motion-rate tables,
videos and timestamp logs. ``foon.toml`` names them; every key is optional and
falls back to the defaults of :mod:`foon_tui.annotate.config`. A folder is a
workspace when it has a ``foon.toml`` or a ``subgraphs/`` folder.

When ``foon tui`` is started outside a workspace it opens the demo workspace:
``data/demo`` copied to a per-user folder, so the bundled files never change.
"""

from __future__ import annotations

import hashlib
import os
import shutil
from dataclasses import dataclass, field
from pathlib import Path

from ..bundled import data_dir, default_table  # data_dir is re-exported for tests and commands
from .config import CONFIG_NAME, Config, config_template, load_config

STATE_DIR = ".foon"


class WorkspaceError(Exception):
    """The path given to ``foon tui`` or ``foon init`` cannot be used."""


def input_problem(path: Path) -> str | None:
    """Why ``path`` must not be read (a FIFO, device or folder, or over the input size
    limit of :mod:`foon_tui.limits`), else None: a FIFO blocks forever, /dev/zero never
    ends. For readers that do not go through :func:`foon_tui.limits.read_input`."""
    import stat

    from ..errors import FoonError
    from ..limits import DEFAULT_MAX_INPUT_MB, kind_of, max_input_bytes

    try:
        st = path.stat()
    except OSError:
        return None  # the reader reports a missing or unreadable file itself
    if not stat.S_ISREG(st.st_mode):
        return f"{kind_of(st.st_mode)}, not a regular file; left out"
    try:
        limit = max_input_bytes()
    except FoonError:
        limit = DEFAULT_MAX_INPUT_MB << 20
    if st.st_size > limit:
        return f"larger than the {limit / 1024 / 1024:g} MB input limit; left out"
    return None


def is_workspace(folder: Path) -> bool:
    return (folder / CONFIG_NAME).is_file() or (folder / "subgraphs").is_dir()


def _foon_files(paths: list[Path]) -> list[Path]:
    from ..files import expand_paths

    files, _missing = expand_paths(p for p in paths if p.exists())
    seen: dict[Path, None] = {}
    for f in files:
        seen.setdefault(f.resolve(), None)
    return list(seen)


@dataclass
class Workspace:
    root: Path
    config: Config = field(default_factory=Config)
    demo: bool = False
    # Things the app says once it is up (the demo notice, for one).
    notes: list[str] = field(default_factory=list)
    # A file to open first (``foon tui path/to/file.txt``).
    initial_file: Path | None = None

    @property
    def name(self) -> str:
        return "demo" if self.demo else self.root.name or str(self.root)

    def path(self, text: str) -> Path:
        p = Path(os.path.expanduser(text))
        return p if p.is_absolute() else self.root / p

    def rel(self, path: str | Path) -> str:
        """How a file is named in diagnostics and provenance: relative to the workspace."""
        p = Path(path)
        try:
            return p.resolve().relative_to(self.root.resolve()).as_posix()
        except ValueError:
            return str(path)

    # --- what the workspace holds ---------------------------------------
    def subgraph_files(self) -> list[Path]:
        paths = [self.path(p) for p in self.config.workspace.subgraphs]
        if not self.config_file.is_file() and not any(p.exists() for p in paths):
            paths = [self.root]  # a plain folder of FOON files
        universal = {p for p in self.universal_files()}
        return [f for f in self._outside_state(_foon_files(paths)) if f not in universal]

    def universal_files(self) -> list[Path]:
        return self._outside_state(
            _foon_files([self.path(p) for p in self.config.workspace.universal]))

    def kitchen_files(self) -> list[Path]:
        found: list[Path] = []
        for p in (self.path(x) for x in self.config.workspace.kitchens):
            if p.is_dir():
                found.extend(sorted(p.glob("*.json")))
            elif p.is_file():
                found.append(p)
        default = default_table("kitchen")
        if not found and default.is_file():
            found.append(default)
        return found

    def _table(self, name: str, kind: str) -> Path | None:
        p = self.path(name)
        if p.is_file():
            return p
        d = default_table(kind)
        return d if d.is_file() else None

    def utensils_file(self) -> Path | None:
        return self._table(self.config.workspace.utensils, "utensils")

    def motions_file(self) -> Path | None:
        return self._table(self.config.workspace.motions, "motions")

    def video_dirs(self) -> list[Path]:
        return [self.path(p) for p in self.config.workspace.videos]

    def log_dirs(self) -> list[Path]:
        return [self.path(p) for p in self.config.workspace.logs]

    @property
    def config_file(self) -> Path:
        return self.root / CONFIG_NAME

    @property
    def new_file_dir(self) -> Path:
        return self.path(self.config.editor.new_files)

    @property
    def journal_dir(self) -> Path:
        from .private import inside

        d = self.path(self.config.journal.dir)
        if _writable(d) and inside(d, self.root):  # not through a symlink planted in a clone
            return d
        # A read-only workspace still gets a journal, in the user's state folder.
        digest = hashlib.sha1(str(self.root.resolve()).encode()).hexdigest()[:12]
        return _user_dir("XDG_STATE_HOME", ".local/state") / "journal" / digest

    @property
    def state_file(self) -> Path:
        """The app's state (state.py): in ``.foon/``, or per workspace in the user's state
        folder when ``.foon/`` cannot be written or leads out of the workspace."""
        from .private import inside

        d = self.root / STATE_DIR
        if _writable(d) and inside(d, self.root):
            return d / "state.json"
        digest = hashlib.sha1(str(self.root.resolve()).encode()).hexdigest()[:12]
        return _user_dir("XDG_STATE_HOME", ".local/state") / "state" / f"{digest}.json"

    @property
    def conflicts_dir(self) -> Path:
        """Where "keep both" copies go: outside what is merged and validated."""
        return self.root / STATE_DIR / "conflicts"

    def _outside_state(self, files: list[Path]) -> list[Path]:
        # The app's own folder (journal, conflict copies) holds no subgraphs of the workspace.
        state = (self.root / STATE_DIR).resolve()
        return [f for f in files if not f.is_relative_to(state)]


def _writable(folder: Path) -> bool:
    p = folder
    while not p.exists():
        if p.parent == p:
            return False
        p = p.parent
    return os.access(p, os.W_OK)


def _user_dir(env: str, fallback: str) -> Path:
    base = os.environ.get(env)
    return (Path(base) if base else Path.home() / fallback) / "foon-tui"


def conflicts_dir_for(path: Path) -> Path:
    """The conflicts folder of the workspace holding ``path``, else ``path``'s folder."""
    parent = path.resolve().parent
    for candidate in (parent, *parent.parents):
        if is_workspace(candidate):
            return candidate / STATE_DIR / "conflicts"
    return parent


def open_workspace(folder: str | Path) -> Workspace:
    root = Path(folder).expanduser()
    if not root.exists():
        raise WorkspaceError(f"{folder}: no such folder (create a workspace with 'foon init {folder}')")
    if root.is_file():
        parent = root.resolve().parent
        for candidate in (parent, *parent.parents):
            if is_workspace(candidate):
                ws = open_workspace(candidate)
                break
        else:
            ws = Workspace(root=parent, config=load_config(parent))
        ws.initial_file = root.resolve()
        return ws
    return Workspace(root=root.resolve(), config=load_config(root))


def demo_source() -> Path:
    return data_dir() / "demo"


def demo_workspace(target: Path | None = None) -> Workspace:
    """The demo: ``data/demo`` copied once to a per-user folder (or ``target``)."""
    src = demo_source()
    if not src.is_dir():
        raise WorkspaceError(f"{src}: the bundled demo workspace is missing; reinstall foon-tui")
    dest = target or (_user_dir("XDG_DATA_HOME", ".local/share") / "demo")
    if not (dest / CONFIG_NAME).is_file():
        dest.mkdir(parents=True, exist_ok=True)
        shutil.copytree(src, dest, dirs_exist_ok=True)
    ws = open_workspace(dest)
    ws.demo = True
    ws.notes.append(
        f"Demo workspace (a copy of data/demo in {dest}). "
        "Run 'foon init DIR' to create your own, then 'foon tui DIR'."
    )
    return ws


def discover(path: str | Path | None = None, cwd: Path | None = None) -> Workspace:
    """``foon tui [WORKSPACE]``: the folder given, else the current one, else the demo."""
    if path is not None:
        return open_workspace(path)
    here = cwd or Path.cwd()
    if is_workspace(here):
        return open_workspace(here)
    return demo_workspace()


EMPTY_VOCABULARY_HINT = (
    "The universal FOON is empty, so nothing completes and nothing is checked against a "
    'vocabulary: name a base universal FOON in foon.toml (universal = ["path/to/FOON.txt"] '
    "under [workspace]), or start the workspace with foon init --universal PATH")


def universal_problem(path: Path) -> str | None:
    """Why ``path`` cannot be a base universal FOON (missing, not a regular file or
    folder, no functional units in it), else None. Reads it: a folder of FOON files or
    one FOON file in any dialect."""
    from ..files import load

    if not path.exists():
        return "no such file or folder"
    if not path.is_dir() and (problem := input_problem(path)):
        return problem.removesuffix("; left out")
    index, results, _ = load([path])
    for r in results:
        for d in r.diagnostics:
            if d.code in ("FOON100", "FOON111", "FOON112"):  # unreadable, not text
                return f"{d.message} ({d.path})"
    if not len(index):
        return "no functional units found (expected a FOON file such as universal/FOON.txt)"
    return None


def universal_setting(given: str, root: Path, cwd: Path | None = None) -> str:
    """What ``foon.toml`` in ``root`` says for a universal FOON the user named as
    ``given`` (from ``cwd``): the text as given when it names the same file from the
    workspace, else the path relative to the workspace (paths there are relative to it)."""
    cwd = cwd or Path.cwd()
    target = Path(given).expanduser()
    if target.is_absolute():
        return given
    here = (cwd / target).resolve()
    if (root / target).resolve() == here:
        return given
    return os.path.relpath(here, root.resolve())


def init_workspace(folder: str | Path, *, demo: bool = False, force: bool = False,
                   universal: str | None = None) -> list[Path]:
    """Create a workspace; returns what was created. Existing files are kept.

    ``universal``: a base universal FOON as the user named it (from the current folder);
    it must exist and hold functional units, and is written into ``foon.toml``."""
    root = Path(folder).expanduser()
    config = root / CONFIG_NAME
    if config.exists() and not force:
        raise WorkspaceError(f"{config}: already a workspace (use --force to rewrite foon.toml)")
    setting = None
    if universal is not None:
        if demo:
            raise WorkspaceError("--universal and --demo: the demo names its own universal FOON")
        if problem := universal_problem(Path(universal).expanduser()):
            raise WorkspaceError(f"--universal {universal}: {problem}")
        setting = universal_setting(universal, root)
    created: list[Path] = []
    for sub in ("subgraphs", "videos", "logs", "kitchens"):
        d = root / sub
        if not d.exists():
            d.mkdir(parents=True)
            created.append(d)
    from ..atomic import write_atomic

    # The demo's own foon.toml names its base universal FOON; a plain workspace starts blank.
    values = {"workspace": {"universal": [setting]}} if setting is not None else None
    template = (demo_source() / CONFIG_NAME).read_bytes() if demo else \
        config_template(values).encode()
    write_atomic(config, template)
    created.append(config)
    ignore = root / ".gitignore"
    if not ignore.exists():
        ignore.write_text(f"# the app's journal of unsaved edits\n{STATE_DIR}/\n")
        created.append(ignore)
    if demo:
        src = demo_source()
        for f in sorted(src.rglob("*")):
            if f.is_file() and f.name != CONFIG_NAME and not f.name.startswith("."):
                dest = root / f.relative_to(src)
                if not dest.exists():
                    dest.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy2(f, dest)
                    created.append(dest)
    return created
