"""A profile pair given as tables (``tables.py``) seen as a profile: the patches of its one regime, for the contact
derivation (``physics/contact.py``), with the same interface as the closed forms of ``physics/profiles.py``."""

from __future__ import annotations

import numpy as np
import sympy as sp

from railhunt.modelgen.physics.profiles import Patch
from railhunt.modelgen.tabulated.tables import INTERPOLANTS, LOAD_EXPONENTS, branch_cases, interpolant


class Tabulated:
    """A profile pair as tables (modelgen/tabulated/tables.py): one regime, every branch of each wheel a patch carrying
    its share of the wheel's load; the roll radius of each wheel is its tabulated centre height."""

    name = "tabulated"
    regimes = ("tread",)

    def __init__(self, tables: dict):
        self.tables = tables
        self._fns = {}
        for side, t in tables.items():
            # every tabulated quantity of one wheel's branches in one vector spline: per branch radius, angle,
            # lateral position, share and (Kalker) four creep coefficients; the roll rise in a scalar one, whose
            # first and second derivatives (the roll rate and its Jacobian) then cost one column, not all
            cols = []
            for b in t.branches:
                cols += [b.radius - t.radius0, b.angle, b.lateral, b.share] + list(b.creep or ())
            comps = iter(interpolant(f"w{t.digest[:8]}", t.u, np.column_stack(cols)))
            fns = {"rise": interpolant(f"r{t.digest[:8]}", t.u, t.roll_rise)[0], "branches": []}
            for b in t.branches:
                fns["branches"].append({
                    "kind": b.kind, "radius": next(comps), "angle": next(comps), "lateral": next(comps),
                    "share": next(comps), "creep": None if b.creep is None else tuple(next(comps) for _ in range(4)),
                })
            self._fns[side] = fns
        self.load_exponents = LOAD_EXPONENTS

    def _side(self, u):
        # the contact expressions are derived for the left wheel and mirrored; a symmetric pair has one table
        return "left"

    def patches(self, regime: str, u, p, side: str = "left") -> list[Patch]:
        if regime != "tread":
            raise ValueError(f"a tabulated profile has one regime, not {regime!r}")
        out = []
        for b in self._fns[side]["branches"]:
            share = b["share"](u)
            if b["creep"] is not None:
                creep = tuple(sp.Max(f(u), 0) for f in b["creep"])
            else:
                sfx = "t" if b["kind"] == "tread" else "f"
                # (a floor of 1e-18 keeps the fractional power differentiable where the branch carries nothing)
                creep = tuple(p[f"{c}_{sfx}"] * sp.Max(share, sp.Float(1e-18)) ** sp.nsimplify(e)
                              for c, e in zip(("f11", "f12", "f22", "f33"), self.load_exponents, strict=True))
            out.append(Patch(b["kind"], p["r0"] + b["radius"](u), b["angle"](u), share, b["lateral"](u), creep))
        return out

    def spline_values(self, side: str, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """The ``side`` wheel's branch splines on ``grid`` (m): shares (n_branch x n_u) and Kalker creep
        coefficients (n_branch x 4 x n_u, thesis naming f11, f12, f22, f33; None without tabulated ones)."""
        fns = self._fns[side]
        key = fns["branches"][0]["share"].__name__.rpartition("__")[0]
        vals = np.array(INTERPOLANTS[key][0].map(len(grid))(np.reshape(grid, (1, -1)))).reshape(-1, len(grid))

        def col(fn):
            return vals[int(fn.__name__.rpartition("__")[2])]

        share = np.array([col(b["share"]) for b in fns["branches"]])
        has_creep = all(b["creep"] is not None for b in fns["branches"])
        return share, (np.array([[col(c) for c in b["creep"]] for b in fns["branches"]]) if has_creep else None)

    def branch_cases(self, side: str) -> list[tuple[float, float, tuple]]:
        """[(u_lo, u_hi, branch indices)] (m): where along its excursion each of the ``side`` wheel's branches
        carries anything (``tabulated.branch_cases``, on the splines themselves, 4 points per table step)."""
        t = self.tables[side]
        grid = np.linspace(t.u[0], t.u[-1], 4 * (len(t.u) - 1) + 1)
        cases = branch_cases(grid, *self.spline_values(side, grid))
        if any(not active for _, _, active in cases):
            raise ValueError(f"the {side} wheel's table has excursions where no branch carries load")
        return cases

    def roll_radius(self, u, p, side: str = "left"):
        return p["r0"] + self._fns[side]["rise"](u)

    def roll_slope(self, u, p, side: str = "left"):
        name, _, j = self._fns[side]["rise"].__name__.rpartition("__")
        return sp.Function(f"{name}_d__{j}")(u)

    def flange_clearance(self) -> float:
        return min(t.flange_clearance for t in self.tables.values())

    def derailment_excursion(self) -> float:
        """Excursion (m) of the flange's steepest loaded contact: beyond it the wheel climbs its flange."""
        return min(t.climb for t in self.tables.values())

    def two_point_band(self) -> float:
        return max(min(t.flange_full for t in self.tables.values()) - self.flange_clearance(), 0.0)
