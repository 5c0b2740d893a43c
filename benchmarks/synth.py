"""Seeded synthetic FOONs for the scale benchmarks.

Recipe chains over a shared pantry: each unit takes 2-4 inputs (the chain's previous
product and pantry items or finished dishes of earlier recipes) and makes 1-2 outputs.
A few percent of units are exact copies (duplicates, as when subgraphs overlap) and a
few percent are alternative producers of an object that another unit already makes.
One long chain that eats the dishes of earlier chains ends in ``goal (done)``: the
deep goal.

    python benchmarks/synth.py 20000 out-dir/     writes FOON.txt, kitchen.json, utensils.txt
"""

from __future__ import annotations

import json
import random
import sys
from pathlib import Path

GOAL = {"label": "goal", "states": ["done"], "ingredients": [], "container": None}


def synthetic_foon(n_units: int, seed: int = 7, pantry: int = 400) -> str:
    rng = random.Random(seed)
    lines = ["# Source:\thttp://example.com/synthetic.mp4", "//"]
    motions = [f"motion{i}" for i in range(120)]
    dishes: list[str] = []  # finished dishes of earlier chains
    made: list[list[str]] = []  # lines of units written so far, for duplicates
    written = 0

    def unit(inputs: list[tuple[str, str]], motion: str, outputs: list[tuple[str, str]]):
        block = []
        for label, state in inputs:
            block += [f"O\t{label}", f"S\t{state}"]
        block.append(f"M\t{motion}")
        for label, state in outputs:
            block += [f"O\t{label}", f"S\t{state}"]
        return block

    def emit(block: list[str]) -> None:
        nonlocal written
        lines.extend(block)
        lines.append("//")
        made.append(block)
        written += 1

    deep_len = max(10, min(400, n_units // 50))
    recipe = 0
    while written < n_units - deep_len:
        steps = rng.randint(3, 12)
        prev = None
        for s in range(steps):
            if written >= n_units - deep_len:
                break
            ins = [] if prev is None else [(prev, "done")]
            while len(ins) < rng.randint(2, 4):
                if dishes and rng.random() < 0.15:
                    ins.append((rng.choice(dishes), "done"))
                else:
                    ins.append((f"item{rng.randrange(pantry)}", "raw"))
            product = f"r{recipe}_s{s}"
            outs = [(product, "done")]
            if rng.random() < 0.3:
                outs.append((f"r{recipe}_s{s}_scraps", "left over"))
            emit(unit(ins, rng.choice(motions), outs))
            r = rng.random()
            if r < 0.03 and made:  # a duplicate of some earlier unit
                emit(list(rng.choice(made)))
            elif r < 0.06:  # an alternative producer of this product
                alt = [(f"item{rng.randrange(pantry)}", "raw") for _ in range(rng.randint(2, 4))]
                emit(unit(alt, rng.choice(motions), [(product, "done")]))
            prev = product
        if prev is not None:
            dishes.append(prev)
        recipe += 1
    # The deep goal: a chain through dishes of earlier recipes.
    prev = None
    for s in range(deep_len):
        ins = [(f"item{rng.randrange(pantry)}", "raw")]
        ins.append((prev, "done") if prev is not None else (rng.choice(dishes or ["item0"]),
                                                           "done" if dishes else "raw"))
        if dishes and rng.random() < 0.5:
            ins.append((rng.choice(dishes), "done"))
        product = "goal" if s == deep_len - 1 else f"deep{s}"
        emit(unit(ins, rng.choice(motions), [(product, "done")]))
        prev = product
    return "\n".join(lines) + "\n"


def kitchen(pantry: int = 400) -> list[dict]:
    return [{"label": f"item{i}", "states": ["raw"], "ingredients": [], "container": None}
            for i in range(pantry)]


def write(n_units: int, folder: Path, seed: int = 7) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    foon = folder / "FOON.txt"
    foon.write_text(synthetic_foon(n_units, seed))
    (folder / "kitchen.json").write_text(json.dumps(kitchen()))
    (folder / "utensils.txt").write_text("")
    (folder / "goal.json").write_text(json.dumps(GOAL))
    return foon


if __name__ == "__main__":
    print(write(int(sys.argv[1]), Path(sys.argv[2])))
