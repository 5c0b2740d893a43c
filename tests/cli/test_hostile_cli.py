"""Regression tests for hostile input to the CLI (issue 14): every bad input is one line
and exit 2, output targets are never replaced unless they are regular files, a crash is
exit 3, and a full disk or a closed pipe is never exit 0."""

from __future__ import annotations

import os
import signal
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from foon_tui.cli.dispatch import main

HOSTILE = Path(__file__).resolve().parents[1] / "fixtures" / "hostile"
UNIT = "O\tegg\nM\tcrack\nO\tyolk\n//\n"


def foon(*args: str, timeout: float = 120, **kw) -> subprocess.CompletedProcess:
    """Run the real `foon` in a subprocess; the timeout only guards against a hang."""
    kw.setdefault("stdout", subprocess.PIPE)
    return subprocess.run([sys.executable, "-m", "foon_tui", *args], stderr=subprocess.PIPE,
                          text=True, timeout=timeout, **kw)


def one_line(stderr: str) -> str:
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr[:2000]
    assert "Traceback" not in stderr
    return lines[0]


@pytest.fixture
def good(tmp_path: Path) -> Path:
    path = tmp_path / "good.txt"
    path.write_text(UNIT)
    return path


# --- output targets -------------------------------------------------------------

@pytest.mark.parametrize("kind", ["fifo", "folder", "device"])
def test_merge_refuses_a_target_that_is_not_a_regular_file(kind, good, tmp_path, capsys):
    target = tmp_path / "out"
    if kind == "fifo":
        os.mkfifo(target)
    elif kind == "folder":
        target.mkdir()
    elif os.geteuid() == 0:  # a device node of our own: a regression must not hit /dev
        os.mknod(target, 0o666 | stat.S_IFCHR, os.makedev(1, 7))
    else:
        target = Path("/dev/full")  # not writable without root: safe to aim at
    before = os.stat(target).st_mode
    assert main(["merge", str(good), "-o", str(target), "-q"]) == 2
    assert "not a regular file" in one_line(capsys.readouterr().err)
    assert os.stat(target).st_mode == before  # still a FIFO, folder or device


def test_merge_to_dev_stdout_on_a_pipe_is_refused(good, tmp_path):
    stdout = tmp_path / "stdout"  # what /dev/stdout is, without risking /dev itself
    stdout.symlink_to("/proc/self/fd/1")
    result = foon("merge", str(good), "-q", "-o", str(stdout))
    assert result.returncode == 2
    assert "a FIFO (named pipe), not a regular file" in one_line(result.stderr)


def test_merge_writes_through_a_symlink(good, tmp_path, capsys):
    real_dir = tmp_path / "real"
    real_dir.mkdir()
    real = real_dir / "universal.txt"
    real.write_text("old\n")
    link = tmp_path / "link.txt"
    link.symlink_to(real)
    assert main(["merge", str(good), "-o", str(link), "-q"]) == 0
    assert link.is_symlink() and link.resolve() == real
    assert "O\tyolk" in real.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.txt", "link.txt", "real"]


def test_a_temp_file_left_by_kill_9_is_removed_by_the_next_write(good, tmp_path):
    out = tmp_path / "universal.txt"
    # Stop the writer between writing its temp file and renaming it, then kill -9 it.
    script = ("import os, sys\n"
              "def stop(src, dst):\n"
              "    print('written', flush=True)\n"
              "    sys.stdin.read()\n"
              "os.replace = stop\n"
              "from foon_tui.cli.dispatch import main\n"
              f"main(['merge', {str(good)!r}, '-q', '-o', {str(out)!r}])\n")
    proc = subprocess.Popen([sys.executable, "-c", script], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline() == "written\n"
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=60)
    finally:
        proc.kill()
        proc.stdout.close()
        proc.stdin.close()
    left = [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    assert len(left) == 1 and left[0].startswith(".universal.txt.~")
    # A temp file of a live writer (this process) is not touched.
    live = tmp_path / f".universal.txt.~{os.getpid()}.busy.tmp"
    live.write_text("in progress")
    assert main(["merge", str(good), "-q", "-o", str(out)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")) == [live.name]
    assert "O\tyolk" in out.read_text()


# --- stdout --------------------------------------------------------------------------

def test_stdout_on_a_full_disk_is_an_error(good):
    if not stat.S_ISCHR(os.stat("/dev/full").st_mode):
        pytest.skip("/dev/full is not the full device here")
    with open("/dev/full", "w") as full:
        result = foon("merge", str(good), "-q", stdout=full)
    assert result.returncode == 2
    assert one_line(result.stderr) == "foon merge: cannot write the output: no space left on device"


def test_closed_pipe_is_quiet_and_not_success(good, monkeypatch, capsys):
    import errno
    import io

    class ClosedPipe(io.StringIO):  # the reader went away, as with `| head`
        def write(self, text):
            raise BrokenPipeError(errno.EPIPE, "Broken pipe")

    monkeypatch.setattr(sys, "stdout", ClosedPipe())
    assert main(["merge", str(good), "-q"]) == 141
    assert capsys.readouterr().err == ""


# --- bad input: one line, exit 2 -------------------------------------------------------

@pytest.mark.parametrize("goal", [
    "goal_nested.json", "goal_5000_digits.json", "goal_not_utf8.json", "goal_nested.json#²",
    "[" * 50_000,
], ids=["nested-file", "5000-digits", "not-utf8", "superscript-index", "nested-argument"])
def test_bad_goal_json_is_one_line_and_exit_2(goal, good, capsys):
    arg = goal if goal.startswith("[") else str(HOSTILE / goal)
    assert main(["search", "--foon", str(good), "--goal-json", arg]) == 2
    one_line(capsys.readouterr().err)


def test_deeply_nested_kitchen_is_one_line_and_exit_2(good, capsys):
    assert main(["search", "--foon", str(good), "--goal", "yolk",
                 "--kitchen", str(HOSTILE / "kitchen_nested.json")]) == 2
    assert "nested too deeply" in one_line(capsys.readouterr().err)


def test_name_over_255_bytes_is_one_line_and_exit_2(capsys):
    for command in (["validate", "a" * 300], ["merge", "b" * 300],
                    ["search", "--foon", "c" * 300, "--goal", "x"]):
        assert main(command) == 2
        assert "file name too long" in one_line(capsys.readouterr().err)


def test_deeply_nested_foon_toml_is_a_config_error():
    from foon_tui.annotate.config import ConfigError, parse_config

    with pytest.raises(ConfigError, match="nested too deeply"):
        parse_config((HOSTILE / "foon_toml_nested.toml").read_text())
    with pytest.raises(ConfigError, match="invalid TOML"):
        parse_config("a = " + "9" * 5000 + "\n")


def test_goal_label_of_100_kb_answers_with_a_short_message(good):
    result = foon("search", "--foon", str(good), "--goal-json",
                  str(HOSTILE / "goal_label_100k.json"), timeout=60)
    assert result.returncode == 2
    line = one_line(result.stderr)
    assert "is in no unit" in line and len(line) < 400


# --- special and oversized inputs ---------------------------------------------------------

def test_fifo_inputs_are_refused_without_blocking(good, tmp_path):
    fifo = tmp_path / "pipe.txt"
    os.mkfifo(fifo)
    for args in (["validate", str(fifo)], ["merge", str(fifo), "-q"],
                 ["search", "--foon", str(fifo), "--goal", "x"],
                 ["search", "--foon", str(good), "--kitchen", str(fifo), "--goal", "yolk"]):
        result = foon(*args, timeout=60)  # blocked forever before
        assert result.returncode == 2, args
        assert "FIFO" in result.stdout + result.stderr
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_inputs_over_the_size_limit_are_refused(good, capsys, monkeypatch):
    big = good.parent / "big.txt"
    big.write_text(UNIT * 100)  # 1.9 KB
    assert main(["--max-input-mb", "0.001", "validate", str(big)]) == 2
    assert "larger than the input limit of 1,048 bytes" in capsys.readouterr().out
    monkeypatch.setenv("FOON_MAX_INPUT_MB", "0.001")
    assert main(["merge", str(big), "-q"]) == 2
    assert "input limit" in one_line(capsys.readouterr().err)
    assert main(["validate", str(good)]) == 0


# --- merge and errors ---------------------------------------------------------------------------

def test_merge_refuses_inputs_with_errors_and_lists_them(tmp_path, capsys):
    out = tmp_path / "u.txt"
    assert main(["merge", str(HOSTILE / "merge_with_errors.txt"), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "FOON102" in err and "--skip-invalid" in err and not out.exists()
    assert main(["merge", str(HOSTILE / "merge_with_errors.txt"), "-o", str(out),
                 "--skip-invalid"]) == 0
    err = capsys.readouterr().err
    assert err.count("left out this unit (--skip-invalid)") == 2
    assert main(["validate", str(out)]) == 0


def test_merged_foon111_passes_validate(foon111, tmp_path, capsys):
    for fmt in ("unindexed", "indexed", "json"):
        out = tmp_path / ("u.foon.json" if fmt == "json" else f"u-{fmt}.txt")
        assert main(["merge", str(foon111), "--skip-invalid", "--format", fmt, "-q",
                     "-o", str(out)]) == 0
        assert main(["validate", str(out), "-q"]) == 0, capsys.readouterr().out


# --- crashes ---------------------------------------------------------------------------------

def test_an_internal_error_exits_3_with_a_hint_and_the_traceback_under_debug(good, monkeypatch,
                                                                             capsys):
    from foon_tui.cli.commands import validate

    def crash(args):
        raise KeyError("a bug")

    monkeypatch.setattr(validate, "run", crash)
    assert main(["validate", str(good)]) == 3
    line = one_line(capsys.readouterr().err)
    assert "internal error" in line and "--debug" in line
    assert main(["validate", str(good), "--debug"]) == 3
    assert "Traceback" in capsys.readouterr().err
