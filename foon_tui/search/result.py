"""The result of a search as pydantic models; ``to_json()`` is the CLI's JSON contract."""

from __future__ import annotations

from functools import cached_property
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, computed_field

from ..errors import paused_gc
from ..model import FunctionalUnit, Subgraph
from .identity import Identity, View


class Obj(BaseModel):
    """An object as search sees it: plain states only, ingredients, container."""

    model_config = ConfigDict(frozen=True)

    label: str
    states: list[str] = Field(default_factory=list)
    ingredients: list[str] = Field(default_factory=list)
    container: str | None = None

    @classmethod
    def of_view(cls, v: View) -> Obj:
        return cls(label=v.identity.label, states=list(v.states),
                   ingredients=list(v.ingredients), container=v.identity.container)

    @classmethod
    def of_identity(cls, i: Identity) -> Obj:
        return cls(label=i.label, states=sorted(i.states), ingredients=list(i.ingredients),
                   container=i.container)

    def describe(self) -> str:
        """``label (state, state; ingredients: a, b; in container)`` for people."""
        parts = [", ".join(self.states)] if self.states else []
        if self.ingredients:
            parts.append("with " + ", ".join(self.ingredients))
        if self.container:
            parts.append(f"in {self.container}")
        return f"{self.label} ({'; '.join(parts)})" if parts else self.label


class Source(BaseModel):
    """Where the unit was written, and whether it can run where it stands."""

    model_config = ConfigDict(frozen=True)

    file: str | None = None
    line: int | None = None
    video: str | None = None
    unmet: list[Obj] = Field(
        default_factory=list,
        description="Inputs that neither the kitchen nor an earlier step provides: the tree "
        "has no executable order here (e.g. a unit that consumes its own output).")


class UnitRef(BaseModel):
    """A unit named by its motion and where it was written."""

    model_config = ConfigDict(frozen=True)

    motion: str
    file: str | None = None
    line: int | None = None

    def describe(self) -> str:
        return f"{self.motion} ({self.file or '?'}:{self.line or 0})"


class BlockedLink(BaseModel):
    """On the way from the goal to what blocked it: an object and the unit used for it."""

    object: Obj
    unit: UnitRef
    others: int = Field(description="Other units that make the object.")


class Blocked(BaseModel):
    """Why nothing was found: the first object the search could not get, how it got there."""

    object: Obj
    chain: list[BlockedLink] = Field(
        default_factory=list, description="From the goal down: each object on the way and "
        "the unit the search used for it.")
    tried: list[UnitRef] = Field(
        default_factory=list, description="Units that make the object, all of which need "
        "something that cannot be made (empty: no unit makes it).")

    def describe(self) -> str:
        """One line for people, e.g. for the search pane."""
        what = self.object.describe()
        if self.tried:
            text = f"blocked by {what}: tried " + ", ".join(u.describe() for u in self.tried)
        else:
            text = f"blocked by {what}: no unit makes it and the kitchen lacks it"
        if self.chain:
            last = self.chain[-1]
            text += f"; needed by {last.unit.describe()} for {last.object.describe()}"
            if last.others:
                text += (" (1 other unit makes it)" if last.others == 1
                         else f" ({last.others} other units make it)")
        return text


class Step(BaseModel):
    """One unit of the tree (steps are shared between results: they are frozen)."""

    model_config = ConfigDict(frozen=True)

    motion: str
    success_rate: float | None = Field(description="From the motion table; null when unknown.")
    inputs: list[Obj]
    outputs: list[Obj]
    source: Source


class SearchResult(BaseModel):
    """A task tree and its figures. ``to_json()`` gives the CLI's JSON contract.

    The steps (``units``) are built from the tree on first access, so that callers who
    only need the figures (``foon compare``) do not pay for them.
    """

    goal: Obj
    algorithm: str
    found: bool = Field(description="The algorithm returned a tree with every leaf in the "
                        "kitchen (for the paper's four algorithms, as they define it: the tree "
                        "may still contain a cycle; see executable).")
    executable: bool = Field(description="The tree's units can run in some order, each input "
                             "(utensil rule applied) in the kitchen or made by an earlier "
                             "unit, and the goal is made.")
    unit_count: int
    depth: int = Field(description="Units on the longest chain from the goal to a leaf.")
    average_success_rate: float | None = Field(
        description="Mean success rate of the units whose motion has a known rate.")
    expanded: int = Field(description="Objects whose producers the search looked up "
                          "(for ids: over all depth limits).")
    missing: list[Obj] = Field(description="Objects neither in the kitchen nor producible.")
    objective: str | None = Field(default=None, description="optimal: units, success or lex.")
    optimal: bool | None = Field(default=None, description="optimal: the tree is proved best "
                                 "(an alternative: proved next best); with no tree, the goal "
                                 "is proved to have none.")
    objective_value: float | None = Field(
        default=None, description="optimal: the tree's value (units: unit count; success: sum "
        "of -ln(rate); lex: unit count plus that sum over one more than its subgraph total).")
    lower_bound: float | None = Field(
        default=None, description="optimal: no executable tree has a lower value.")
    gap: float | None = Field(
        default=None, description="optimal: (objective_value - lower_bound) / objective_value; "
        "0 when proved.")
    first_seconds: float | None = Field(
        default=None, description="optimal: when the instant (heuristic) tree was ready.")
    extra_items: list[Obj] | None = Field(
        default=None, description="--suggest-items: the fewest objects to add to the kitchen "
        "for the tree to be executable.")
    blocked_by: Blocked | None = Field(None, description="Not found: the first object that "
                                       "blocked the tree and the units tried for it.")
    seconds: float

    # (unit number, numbers of its unmet inputs) in step order, and what turns them into
    # models: set by the search.
    _plan: tuple[tuple[int, tuple[int, ...]], ...] = PrivateAttr(default=())
    _presenter: Any = PrivateAttr(default=None)

    @computed_field(description="The steps, in an order a robot can execute, leaves first.")
    @cached_property
    def units(self) -> list[Step]:
        if self._presenter is None:
            return []
        step = self._presenter.step
        with paused_gc():  # many small models and no cycles: see search()
            return [step(u, unmet) for u, unmet in self._plan]

    @property
    def functional_units(self) -> tuple[FunctionalUnit, ...]:
        """The tree's units as stored in the universal FOON, in step order."""
        if self._presenter is None:
            return ()
        units = self._presenter.units
        return tuple(units[u] for u, _ in self._plan)

    @property
    def unknown_motions(self) -> list[str]:
        return list(dict.fromkeys(s.motion for s in self.units if s.success_rate is None))

    @property
    def blocked_steps(self) -> list[int]:
        """1-based numbers of the steps that cannot run where they stand."""
        return [n for n, (_, unmet) in enumerate(self._plan, 1) if unmet]

    def to_json(self) -> dict:
        """The JSON contract, keys in its order."""
        d = self.model_dump(mode="json")
        return {k: d[k] for k in CONTRACT_KEYS}

    def subgraph(self, dialect: str = "unindexed") -> Subgraph:
        """The tree as a FOON file (units in step order), for ``write.write_text``."""
        return Subgraph(dialect=dialect, units=self.functional_units)


CONTRACT_KEYS = ("goal", "algorithm", "found", "executable", "units", "unit_count", "depth",
                 "average_success_rate", "expanded", "missing", "objective", "optimal",
                 "objective_value", "lower_bound", "gap", "first_seconds", "extra_items",
                 "blocked_by", "seconds")
