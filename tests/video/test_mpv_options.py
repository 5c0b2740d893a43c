"""The allow-list of mpv options a workspace may pass without trust (issue 14, item 1)."""

from __future__ import annotations

import re
import subprocess

import pytest

from foon_tui.video.mpv import options
from tests.helpers.binaries import require_binary

# Each runs code, loads other configuration, writes files or plays what it names.
DANGEROUS = [
    "--script=tools/evil.lua", "--scripts=a.lua", "--scripts-append=a.lua", "--scripts-add=a",
    "--script-opts=x=1", "--lua=a.lua", "--input-conf=keys.conf", "--input-commands=run x",
    "--include=other.conf", "--load-scripts=yes", "--config-dir=tools", "--config=yes",
    "--use-filedir-conf", "--use-filedir-conf=yes", "--profile=evil", "--ytdl=yes",
    "--ytdl-raw-options=exec=touch x", "--ytdl-format=best", "--input-ipc-server=/tmp/s",
    "--vf=vapoursynth=x.vpy", "--af=lavfi=[amovie=x]", "--lavfi-complex=x",
    "--glsl-shaders=x.glsl", "--log-file=/etc/x", "--o=/tmp/out.mkv",
    "--screenshot-directory=/tmp", "--record-file=x", "--stream-record=x",
    "--dump-stats=x", "--watch-later-directory=/tmp", "--vo=image", "--vo=null,image",
    "--ao=pcm", "--vo=tct", "--sub-file=ytdl://x", "--audio-file=-x",
    "-script=a.lua", "-script", "tools/evil.lua", "--", "--{", "ytdl://example", "--SCRIPT=a",
    "--no-vo", "--mute=maybe", "--title=a\nb", "--load-auto-profiles=yes",
]
NEWER = ("input-commands",)  # mpv 0.38 and later: refused before it exists

SAFE = [
    "--vo=null", "--ao=null", "--vo=gpu,x11,", "--mute", "--mute=yes", "--no-mute", "--pause",
    "--volume=50", "--speed=1.5", "--hwdec=auto-safe", "--geometry=50%x50%+10+10",
    "--sub-file=subs/green_tea.srt", "--start=0:01:02.5", "--keep-open=always",
    "--msg-level=all=warn,ffmpeg=error", "--osc=no", "--title=Annotating ${filename}",
    "--no-config", "--loop-file=inf", "--sid=2", "--alang=en,de",
]


@pytest.mark.parametrize("arg", DANGEROUS)
def test_options_that_could_run_code_are_refused(arg):
    assert [a for a, _why in options.refused([arg])] == [arg]


def test_options_that_only_play_pass():
    assert options.refused(SAFE) == []


def test_reasons_say_what_the_option_would_do():
    why = dict(options.refused(["--script=x.lua", "--input-conf=k", "--profile=p",
                                "--log-file=l", "evil.lua", "--frobnicate=1"]))
    assert why["--script=x.lua"] == "runs scripts"
    assert why["--input-conf=k"] == "runs mpv commands"
    assert why["--profile=p"] == "loads other configuration"
    assert why["--log-file=l"] == "writes files"
    assert why["evil.lua"].startswith("not an option in --name=value form")
    assert why["--frobnicate=1"] == "not on the allow-list"


@pytest.mark.mpv
def test_every_allowed_name_is_a_real_mpv_option_and_not_an_alias_of_a_refused_one():
    mpv = require_binary("mpv")
    listing = subprocess.run([mpv, "--no-config", "--list-options"], capture_output=True,
                             text=True, timeout=60).stdout
    found = re.finditer(r"^\s+--(\S+)[ \t]*(.*)$", listing, re.M)
    lines = {m.group(1): m.group(2) for m in found}
    assert "script" in lines and "input-commands" in lines or "input-conf" in lines
    for name in options.SAFE:
        if name == "no-config":
            continue
        assert name in lines, f"--{name} is not an mpv {mpv} option"
        alias = re.search(r"alias(?: \[deprecated\])? for (?:--)?(\S+)", lines[name])
        if alias:
            target = alias.group(1)
            assert target in options.SAFE or options.ALIASES.get(name) == target, \
                f"--{name} is an alias of --{target}"
    for arg in DANGEROUS:  # the refused examples are real options (or not options at all)
        name = arg[2:].partition("=")[0] if arg.startswith("--") else None
        if name and name not in ("", "{", "SCRIPT", "no-vo", *NEWER):
            assert name in lines, f"--{name} is not an mpv option: the example proves nothing"
