"""Small hand-written FOONs the export tests share."""

from __future__ import annotations

from pathlib import Path

# Indexed dialect: a moved bowl, a goal marked '!', times, a composite motion.
SALAD = """\
# Source:\thttps://example.org/salad.mp4
//
O1\tknife\t0
O2\ttomato\t1
S1\twhole
M1\tchop\t0:05\t0:12
O1\tknife\t0
O2\ttomato\t1
S2\tchopped
//
O2\ttomato\t1
S2\tchopped
O3\tbowl\t1
S3\tempty
M2\tpour*\t0:20\t0:31
O3\tbowl\t1
S4\tcontains\t{tomato}
O4\tsalad\t0\t\t!
S5\tmixed
S6\tin\t[bowl]
//
"""


def write(tmp: Path, name: str, text: str) -> Path:
    path = tmp / name
    path.write_text(text, encoding="utf-8")
    return path
