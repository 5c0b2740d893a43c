"""`foon validate` on the real data reports its real defects and nothing else."""

from __future__ import annotations

import subprocess
import sys
from collections import Counter

import pytest

from foon_tui.cli.dispatch import main
from foon_tui.files import expand_paths, load
from foon_tui.parse import read_file
from foon_tui.tables import load_motion_rates, load_utensils
from foon_tui.validate import ValidationContext, validate

# Every error in FOON-111, by file:line:code, each checked by hand against the file.
ERRORS = {
    ("0003-grilled_barbecued_ribs.txt", 62, "FOON402"),  # 0:42:50 -> 0:4:50
    ("0005-chipotle-bean_sandwich.txt", 343, "FOON107"),  # empty []
    ("0018-barbecue-style_country_ribs.txt", 94, "FOON203"),  # pick-and-place, no outputs
    ("0042-perfect_omelette.txt", 195, "FOON401"),  # 3:0s7
    ("0054-quick_ramen_noodles.txt", 88, "FOON402"),  # 0:49 -> 0:41
    ("0071-banana_pudding.txt", 308, "FOON108"),  # {...,whipped cream,}
    ("0083-pastel-fried_savory_pastry.txt", 471, "FOON108"),  # {garlic powder,salt,garlic powder,}
    ("0083-pastel-fried_savory_pastry.txt", 479, "FOON108"),
    ("0083-pastel-fried_savory_pastry.txt", 484, "FOON108"),
    ("0083-pastel-fried_savory_pastry.txt", 499, "FOON108"),
    ("0083-pastel-fried_savory_pastry.txt", 517, "FOON201"),  # egg, bowl, ... and no M line
    ("0086-apple_turnover.txt", 316, "FOON402"),  # 2:37 -> 2:28
    ("ACT-0053-lentil_kofta-1.txt", 117, "FOON403"),  # 1:116
    ("ACT-0054-lentil_kofta-2.txt", 72, "FOON104"),  # motion flag 00
    ("EPIC-P01_05-cooked_potato_and_sausage.txt", 252, "FOON402"),  # 20:30 -> 10:37
    ("EPIC-P04_23-massaman_curry_paste.txt", 473, "FOON402"),  # 10:21 -> 0:22
}

WARNINGS = {
    # the same unit twice in one file (merging keeps one)
    ("0006-blood_orange_salad.txt", 57, "FOON205"),
    ("0018-barbecue-style_country_ribs.txt", 250, "FOON205"),
    ("0046-cook_beef_steak.txt", 193, "FOON205"),
    ("0075-pesto_linguine.txt", 220, "FOON205"),
    ("0083-pastel-fried_savory_pastry.txt", 738, "FOON205"),
    ("ACT-0077-crayfish_wrap.txt", 151, "FOON205"),
    # 'cook' whose outputs are its inputs
    ("0066-cilantro-lime_rice.txt", 82, "FOON206"),
    # a unit wholly before the timed unit above it
    ("0015-garlic_bread-student-mealz.txt", 169, "FOON404"),  # 0:59 after 1:35
    ("0074-tuna_patties.txt", 355, "FOON404"),  # 1:52 after 2:52
    ("EPIC-P01_01-stir-fry_rice.txt", 256, "FOON404"),  # 6:25 after 0:07:31
    ("EPIC-P04_24-massaman_curry.txt", 65, "FOON404"),  # 0:32 after 0:48
}


@pytest.fixture(scope="module")
def findings(foon111):
    files, _ = expand_paths([foon111])
    assert len(files) == 111
    out = []
    for f in files:
        out.extend(validate(read_file(f, f.name)))
    return out


def test_exactly_the_real_errors(findings):
    assert {(d.path, d.line, d.code) for d in findings if d.is_error} == ERRORS


def test_exactly_the_expected_warnings(findings):
    assert {(d.path, d.line, d.code) for d in findings if not d.is_error} == WARNINGS


def test_each_finding_once(findings):
    assert len(findings) == len(ERRORS) + len(WARNINGS)


def test_ids_are_consistent_in_every_file(findings):
    # FOON-111 uses one id space throughout: no id conflicts, so none may be reported.
    assert not [d for d in findings if d.code.startswith("FOON5")]


def test_messages_say_what_is_wrong(findings):
    by_place = {(d.path, d.line, d.code): d.message for d in findings}
    assert by_place[("0003-grilled_barbecued_ribs.txt", 62, "FOON402")].startswith(
        "end 0:04.50 is before start 0:42.50")
    assert by_place[("EPIC-P01_05-cooked_potato_and_sausage.txt", 252, "FOON402")].startswith(
        "end 10:37 is before start 20:30")
    assert "line 19" in by_place[("0006-blood_orange_salad.txt", 57, "FOON205")]
    assert "3:0s7" in by_place[("0042-perfect_omelette.txt", 195, "FOON401")]


def test_cli_summary_and_exit_code(foon111, capsys):
    code = main(["validate", str(foon111)])
    out = capsys.readouterr().out.splitlines()
    assert code == 1
    assert out[-1] == "Found 27 problems (16 errors, 11 warnings) in 21 of 111 files."
    assert len(out) == 28
    assert f"{foon111}/0042-perfect_omelette.txt:195:14: FOON401 malformed time '3:0s7'" \
        in "\n".join(out)


def test_cli_errors_only(foon111, capsys):
    code = main(["validate", str(foon111), "--select", "FOON1,FOON2,FOON4", "--ignore",
                 "FOON205,FOON206,FOON404", "-q"])
    out = capsys.readouterr().out.splitlines()
    assert code == 1 and len(out) == len(ERRORS)


def test_subprocess_github_format(foon111):
    proc = subprocess.run(
        [sys.executable, "-m", "foon_tui", "validate", str(foon111), "--format", "github"],
        capture_output=True, text=True, check=False)
    assert proc.returncode == 1 and proc.stderr == ""
    lines = proc.stdout.splitlines()
    assert len(lines) == 27
    assert sum(line.startswith("::error ") for line in lines) == 16
    assert f"::error file={foon111}/ACT-0053-lentil_kofta-1.txt,line=117,col=17," \
           "title=FOON403::" in proc.stdout


@pytest.fixture(scope="module")
def universal_context(universal_dir):
    index, _, missing = load([universal_dir / "FOON.txt"])
    assert not missing and len(index) == 2376
    return ValidationContext.from_index(
        index, load_motion_rates(universal_dir / "motion.txt"),
        objects=load_utensils(universal_dir / "utensils.txt"))


def test_universal_foon_findings(universal_file, universal_context):
    result = read_file(universal_file, "FOON.txt")
    plain = validate(result)
    # one unit without outputs (a known defect of the data) and six that change nothing
    assert [(d.line, d.code) for d in plain if d.is_error] == [(25433, "FOON203")]
    assert sorted(d.line for d in plain if d.code == "FOON206") == \
        [82, 3291, 5189, 15948, 16943, 17608]
    assert len(plain) == 7
    # against its own vocabulary: every motion is rated, no label is a near miss of another
    own = validate(result, universal_context)
    assert not [d for d in own if d.code in ("FOON301", "FOON302")]


def test_foon111_against_the_universal_vocabulary(foon111, universal_file, universal_context):
    files, _ = expand_paths([foon111])
    vocab = []
    for f in files:
        vocab.extend(d for d in validate(read_file(f, f.name), universal_context)
                     if d.code.startswith("FOON3"))
    assert {(d.path, d.line, d.code) for d in vocab if d.code not in ("FOON303", "FOON304")} == {
        ("0050-scrambled_eggs_with_bacon-cheese.txt", 119, "FOON301"),  # 'wipe' is not rated
        ("0004-pancake_batter.txt", 37, "FOON302"),  # eggshell / egg shell
        ("0009-potato_salad.txt", 223, "FOON302"),
        ("0020-breakfast_muffins-broke-college-recipes.txt", 76, "FOON302"),
        ("0076-bloody_mary.txt", 52, "FOON302"),  # tobasco sauce / tabasco sauce
    }
    hints = {d.message.rsplit("'", 2)[1] for d in vocab if "did you mean" in d.message}
    assert {"tabasco sauce", "cinnamon", "chocolate", "egg white and yolk"} <= hints
    # FOON304: states FOON.txt never uses, once per state and file; FOON-111's 'clean'
    # and 'dirty' are among them (FOON.txt has neither)
    unknown = Counter(d.message.split("'")[1] for d in vocab if d.code == "FOON304")
    assert unknown["clean"] >= 100 and unknown["dirty"] >= 70 and unknown["with"] >= 70
    known = {s.label for u in read_file(universal_file, "FOON.txt").subgraph.units
             for o in (*u.inputs, *u.outputs) for s in o.states}
    assert not set(unknown) & known
    assert any("state 'flake' " in d.message and "did you mean 'flaked'" in d.message
               for d in vocab)
    assert not [d for d in vocab if d.is_error]
