"""A 0-1 program solved by HiGHS (through ``highspy``), imported only when one is solved.

The program is handed over as rows; rows can be added and the program solved again (the
cut loop of :mod:`~foon_tui.search.optimal`), each time warm-started from a known
solution. Every variable is binary.
"""

from __future__ import annotations

import math
import os
import sys
import threading
from collections.abc import Sequence
from dataclasses import dataclass

Row = tuple[Sequence[int], Sequence[float], float, float]  # columns, coefficients, lo, hi


@dataclass(slots=True)
class Outcome:
    status: str  # "optimal", "feasible" (time ran out), "infeasible", "unknown" (no answer)
    values: list[bool]
    objective: float
    bound: float  # a lower bound on the optimum (minimisation)


_banner_lock = threading.Lock()
_banner_done = False


def new_highs():
    """A ``highspy.Highs``. The first one in a process prints HiGHS's banner on the C
    stdout, before any option can be set; it goes to /dev/null, so that ``--format json``
    stays JSON."""
    global _banner_done
    import highspy

    with _banner_lock:
        if _banner_done:
            return highspy.Highs()
        import ctypes

        libc = ctypes.CDLL(None)
        sys.stdout.flush()
        libc.fflush(None)
        saved = os.dup(1)
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, 1)
            h = highspy.Highs()
            libc.fflush(None)
        finally:
            os.dup2(saved, 1)
            os.close(saved)
            os.close(devnull)
        _banner_done = True
        return h


def preload() -> float:
    """Import HiGHS and make its first instance now; the seconds that took (0 once done).

    Searches leave this out of their time limit: it is paid once per process."""
    if _banner_done:
        return 0.0
    import time

    started = time.perf_counter()
    new_highs()
    return time.perf_counter() - started


class HighsProgram:
    """Minimise ``cost · x`` over binary ``x`` with ``lower`` bounds (1 fixes a variable on)."""

    name = "highs"

    def __init__(self, cost: Sequence[float], lower: Sequence[float], rows: Sequence[Row],
                 abs_gap: float) -> None:
        import highspy
        import numpy as np

        self._np = np
        self._inf = highspy.kHighsInf
        self.cost = list(cost)
        h = self.h = new_highs()
        for key, value in (("output_flag", False), ("mip_rel_gap", 0.0),
                           ("mip_abs_gap", abs_gap), ("threads", 1)):
            h.setOptionValue(key, value)
        n = len(cost)
        lp = highspy.HighsLp()
        lp.num_col_ = n
        lp.num_row_ = 0
        lp.col_cost_ = np.asarray(cost, dtype=np.float64)
        lp.col_lower_ = np.asarray(lower, dtype=np.float64)
        lp.col_upper_ = np.ones(n)
        lp.integrality_ = [highspy.HighsVarType.kInteger] * n
        h.passModel(lp)
        self.n = n
        self.add_rows(rows)

    def add_rows(self, rows: Sequence[Row]) -> None:
        if not rows:
            return
        np = self._np
        inf = self._inf
        lo = np.array([(-inf if r[2] == float("-inf") else r[2]) for r in rows])
        hi = np.array([(inf if r[3] == float("inf") else r[3]) for r in rows])
        starts, index, value = [], [], []
        for cols, coefs, _, _ in rows:
            starts.append(len(index))
            index.extend(cols)
            value.extend(coefs)
        self.h.addRows(len(rows), lo, hi, len(index), np.array(starts, dtype=np.int32),
                       np.array(index, dtype=np.int32), np.array(value, dtype=np.float64))

    def hint(self, values: Sequence[bool]) -> None:
        import highspy

        sol = highspy.HighsSolution()
        sol.col_value = [1.0 if v else 0.0 for v in values]
        sol.value_valid = True
        self.h.setSolution(sol)

    def solve(self, seconds: float) -> Outcome:
        out = self._run(seconds)
        if out.values and out.status == "optimal":
            # HiGHS 1.16 may report a better optimum than the point it hands back (seen
            # when a warm start is set and the program is solved in presolve): the point
            # is then the warm start. Solve again without it.
            own = sum(c for c, v in zip(self.cost, out.values) if v)
            if own > out.objective + 1e-6 * max(1.0, abs(out.objective)):
                self.h.clearSolver()
                out = self._run(seconds)
        return out

    def _run(self, seconds: float) -> Outcome:
        import highspy

        h = self.h
        h.setOptionValue("time_limit", max(seconds, 1e-3))
        h.run()
        status = h.getModelStatus()
        info = h.getInfo()
        ms = highspy.HighsModelStatus
        if status == ms.kInfeasible:
            return Outcome("infeasible", [], float("inf"), float("inf"))
        has = info.primal_solution_status == highspy.SolutionStatus.kSolutionStatusFeasible
        values = [v > 0.5 for v in h.getSolution().col_value] if has else []
        bound = info.mip_dual_bound
        if not math.isfinite(bound) or abs(bound) > 1e300:
            bound = float("-inf")
        if status == ms.kOptimal:
            return Outcome("optimal", values, info.objective_function_value,
                           info.objective_function_value if bound == float("-inf") else bound)
        return Outcome("feasible" if has else "unknown", values,
                       info.objective_function_value if has else float("inf"), bound)
