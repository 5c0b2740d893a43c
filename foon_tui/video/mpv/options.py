"""Which mpv command-line options a workspace's ``foon.toml`` may pass without trust.

mpv options can run code (``--script``, ``--scripts-append``, ``--input-conf``,
``--input-commands``, ``--include``, ``--vf=vapoursynth=x.vpy``, ``--ytdl-raw-options``
for yt-dlp's ``--exec``), load other configs (``--config-dir``, ``--profile``,
``--use-filedir-conf``) or write files anywhere (``--log-file``, ``--o``,
``--screenshot-directory``, ``--ao=pcm``, ``--vo=image``). mpv also accepts
``-opt value`` (one dash, value in the next argument), ``--no-opt``, list suffixes
(``--scripts-add``) and aliases, and takes any other word as a file or URL to play.

So this is an allow-list, default-deny: only ``--name=value``, ``--name`` and
``--no-name`` forms of the options below, each with a check of its value. Anything
else needs the user to trust the workspace (:mod:`foon_tui.annotate.trust`).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable

Check = Callable[[str | None], bool]

_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)%?")
_TIME = re.compile(r"[+-]?(\d+(:\d{1,2}){0,2}(\.\d+)?|\d+(\.\d+)?%)")
_GEOMETRY = re.compile(r"[0-9x%:+-]{1,40}")
_WORDS = re.compile(r"[a-z0-9_-]{1,40}(,[a-z0-9_-]{1,40}){0,15},?")
_LANGS = re.compile(r"[A-Za-z0-9_-]{1,20}(,[A-Za-z0-9_-]{1,20}){0,15}")
_MSG_LEVEL = re.compile(r"[a-z0-9_/-]{1,40}=(no|fatal|error|warn|info|status|v|debug|trace)"
                        r"(,[a-z0-9_/-]{1,40}=(no|fatal|error|warn|info|status|v|debug|trace))*")
_YES_NO = frozenset({"yes", "no"})


def _flag(*extra: str) -> Check:
    allowed = _YES_NO | set(extra)
    return lambda v: v is None or v in allowed


def _choice(*values: str) -> Check:
    allowed = frozenset(values)
    return lambda v: v is not None and all(p in allowed for p in v.rstrip(",").split(","))


def _match(pattern: re.Pattern[str], *words: str) -> Check:
    return lambda v: v is not None and (v in words or pattern.fullmatch(v) is not None)


def _text(v: str | None) -> bool:
    return v is not None and len(v) <= 200 and v.isprintable()


def _local_file(v: str | None) -> bool:
    # A path to read (subtitles, audio); not a URL (a ytdl:// URL runs yt-dlp).
    return _text(v) and "://" not in v and not v.startswith(("-", "ytdl:", "av:", "lavf:"))


_NUM = _match(_NUMBER)

# Video and audio outputs that only show a picture or play sound (not vo=image,
# vo=tct/sixel/kitty that draw on the TUI's terminal, ao=pcm that writes a file).
VIDEO_OUTPUTS = ("null", "gpu", "gpu-next", "x11", "xv", "sdl", "wlshm", "dmabuf-wayland",
                 "vaapi", "vdpau", "drm", "libmpv")
AUDIO_OUTPUTS = ("null", "pulse", "pipewire", "alsa", "jack", "sdl", "oss", "coreaudio",
                 "audiounit", "wasapi", "openal", "sndio", "opensles", "aaudio")

SAFE: dict[str, Check] = {
    "vo": _choice(*VIDEO_OUTPUTS),
    "ao": _choice(*AUDIO_OUTPUTS),
    "hwdec": _match(_WORDS),
    "gpu-api": _choice("auto", "opengl", "vulkan", "d3d11"),
    "gpu-context": _match(_WORDS),
    "video-sync": _match(_WORDS),
    "framedrop": _choice("no", "vo", "decoder", "decoder+vo"),
    "interpolation": _flag(),
    "deinterlace": _flag("auto"),
    "mute": _flag("auto"),
    "volume": _NUM,
    "volume-max": _NUM,
    "speed": _NUM,
    "pause": _flag(),
    "start": _match(_TIME, "none"),
    "keep-open": _flag("always"),
    "loop-file": _match(_NUMBER, "inf", "no", "yes"),
    "loop": _match(_NUMBER, "inf", "no", "yes"),
    "hr-seek": _flag("absolute", "default", "always"),
    "hr-seek-framedrop": _flag(),
    "cache": _flag("auto"),
    "cache-secs": _NUM,
    "demuxer-readahead-secs": _NUM,
    "fullscreen": _flag(),
    "fs": _flag(),
    "ontop": _flag(),
    "border": _flag(),
    "window-maximized": _flag(),
    "window-minimized": _flag(),
    "window-scale": _NUM,
    "geometry": _match(_GEOMETRY),
    "autofit": _match(_GEOMETRY),
    "autofit-larger": _match(_GEOMETRY),
    "autofit-smaller": _match(_GEOMETRY),
    "force-window": _flag("immediate"),
    "title": _text,
    "osc": _flag(),  # mpv's own on-screen controller, not a script from the workspace
    "osd-bar": _flag(),
    "osd-level": _choice("0", "1", "2", "3"),
    "osd-duration": _NUM,
    "osd-font-size": _NUM,
    "cursor-autohide": _match(_NUMBER, "no", "always"),
    "video-zoom": _NUM,
    "video-pan-x": _NUM,
    "video-pan-y": _NUM,
    "video-rotate": _match(_NUMBER, "no"),
    "video-aspect-override": _match(re.compile(r"[0-9.:]{1,12}"), "no", "-1"),
    "panscan": _NUM,
    "brightness": _NUM,
    "contrast": _NUM,
    "saturation": _NUM,
    "gamma": _NUM,
    "hue": _NUM,
    "sub-file": _local_file,
    "audio-file": _local_file,
    "sub-auto": _choice("no", "exact", "fuzzy", "all"),
    "sub-visibility": _flag(),
    "sub-delay": _NUM,
    "sub-scale": _NUM,
    "sub-font-size": _NUM,
    "sub-pos": _NUM,
    "audio-delay": _NUM,
    "alang": _match(_LANGS),
    "slang": _match(_LANGS),
    "aid": _match(_NUMBER, "auto", "no"),
    "sid": _match(_NUMBER, "auto", "no"),
    "vid": _match(_NUMBER, "auto", "no"),
    "msg-level": _match(_MSG_LEVEL),
    "really-quiet": _flag(),
    "quiet": _flag(),
    "input-default-bindings": _flag(),
    "input-vo-keyboard": _flag(),
    "no-config": lambda v: v is None,  # reads less, never more
}

# mpv's own aliases of allowed names (``mpv --list-options``): they mean only these.
ALIASES = {"sub-file": "sub-files-append", "audio-file": "audio-files-append",
           "fs": "fullscreen", "loop": "loop-file"}

# Why the usual suspects are refused (the rest are just "not on the allow-list").
_DANGER = (
    (re.compile(r"scripts?($|-)|lua|js-|load-scripts|script-opts|osc-"), "runs scripts"),
    (re.compile(r"input-(conf|commands|test|ipc|file)"), "runs mpv commands"),
    (re.compile(r"include|config|profile|use-filedir-conf|load-auto-profiles|reset-on-next"),
     "loads other configuration"),
    (re.compile(r"ytdl"), "runs yt-dlp with options"),
    (re.compile(r"[va]f|lavfi|vapoursynth|glsl|shader"), "loads filters or shaders"),
    (re.compile(r"log-file|screenshot|record|dump|watch-later|o$|of$|ov|oa|encode"),
     "writes files"),
)


def _name(arg: str) -> tuple[str | None, str | None, str]:
    """(name, value, why-not) of one ``--name[=value]`` argument."""
    if not arg.startswith("--") or arg in ("--", "--{", "--}"):
        return None, None, "not an option in --name=value form (a bare word is a file or URL " \
                           "to play; '-opt value' takes the next word)"
    name, eq, value = arg[2:].partition("=")
    return name, (value if eq else None), ""


def refused(args: Iterable[str]) -> list[tuple[str, str]]:
    """Each argument mpv may not get from a workspace, with the reason; [] when all pass."""
    out = []
    for arg in args:
        name, value, why = _name(arg)
        if name is None:
            out.append((arg, why))
            continue
        check = SAFE.get(name)
        if check is None and name.startswith("no-") and value is None:
            base = SAFE.get(name[3:])
            if base is not None and base(None):  # --no-flag: only for a flag
                continue
        if check is not None and check(value):
            continue
        if check is not None:
            out.append((arg, f"value {value!r} is not one --{name} may take from a workspace"
                        if value is not None else f"--{name} needs a value"))
            continue
        reason = next((r for pattern, r in _DANGER if pattern.match(name.removeprefix("no-"))),
                      "not on the allow-list")
        out.append((arg, reason))
    return out
