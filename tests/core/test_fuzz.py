"""Fuzzing the parser, validator, writer and merge with mutated real files (issue 14).

Bounded (a few seconds); ``benchmarks/fuzz.py`` runs the same checks for as long as
you like. Each case must hold: nothing raises, the writer never makes units of its
own (what it writes reads back as the same units), and a merge that leaves out the
units with errors gives a FOON that passes validation.
"""

from __future__ import annotations

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.helpers.fuzzcheck import check_case
from tests.helpers.mutate import KINDS, PAYLOADS, Mutation, apply

REPO = Path(__file__).resolve().parents[2]
SEEDS = sorted((REPO / "data" / "demo").rglob("*.txt"))
SEEDS = [p for p in SEEDS if p.parent.name in ("subgraphs", "universal")]

MUTATIONS = st.lists(
    st.builds(Mutation, st.sampled_from(KINDS), st.floats(0, 1),
              st.integers(0, 4 * len(PAYLOADS))),
    min_size=1, max_size=6)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.sampled_from(SEEDS), mutations=MUTATIONS)
def test_mutated_real_files_never_crash_and_merge_clean(seed, mutations, tmp_path_factory):
    data = apply(seed.read_bytes(), mutations)
    check_case(data, tmp_path_factory.mktemp("case"))


def test_seeds_are_real_files():
    assert len(SEEDS) >= 3 and all(p.stat().st_size > 100 for p in SEEDS)
