"""Wheel profiles: rolling radius R(u) and contact angle delta(u) per contact patch.

u is the excursion of a wheel towards its own flange relative to its rail (MODEL_NOTES.md):
u_L = y_w - y_rail,L and u_R = y_rail,R - y_w.

* ``NewWheel`` -- the thesis's AAR 1-in-20 "new wheel" as `rolling_radius.m` / `contact_angle.m` compute it:
  conical tread up to the flange clearance y_FC; between y_FC and y_FC + y_FCTOL two-point contact (tread patch
  plus a flange patch whose radius rises quadratically); beyond, flange contact only at 70 degrees.
  The flange formulas are written relative to the tread so that they stay continuous for any r0 and lambda;
  with the defaults they are the code's literal 0.3566 + 13700 (u - 0.008)^2 and 0.3703 + 2.5833 (u - 0.009).
  The code's comments swap the labels of the last two regions; the branch logic (eq 2.44) is followed.
* ``ConstantConicity`` -- thesis 2.3.1 / eq 2.47: R = r0 + lambda u without limit, delta = atan(lambda), no flange.
* ``ConicalFlangeSpring`` -- the common benchmark form: the same cone, and the flange as a stiff lateral spring
  k_fl beyond the flange clearance y_FC (a dead band of +-y_FC, then F = k_fl (u - y_FC) between wheel and rail);
  the flange carries no creep force and no vertical load.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

#: Profile constants of the new wheel (appendix `rolling_radius.m`, `contact_angle.m`).
FLANGE_CURVATURE = sp.Integer(13700)          # 1/m: R_f = R(y_fc) + 13700 (u - y_fc)^2 in the two-point band
FLANGE_SLOPE_RATE = sp.Integer(2648)          # 1/m: tan(delta_f) = lambda + 2648 (u - y_fc) in the band
FLANGE_RADIUS_SLOPE = sp.Rational(25833, 10000)  # dR/du on the flank beyond the band (code: 2.5833)
FLANGE_FLANK_TAN = sp.Rational(2748, 1000)    # tan(70 deg) used by the code beyond the band (2.748)


@dataclass(frozen=True)
class Patch:
    """One contact patch on one wheel: kind is "tread" or "flange"; radius and angle are sympy expressions of u.

    A tabulated profile's patches also carry their share of the wheel's normal load, their lateral distance from
    the wheelset centre (else the parameter a) and their creep coefficients f11, f12, f22, f33 (else the
    parameters of their kind)."""

    kind: str
    radius: sp.Expr
    angle: sp.Expr
    share: sp.Expr | None = None
    lateral: sp.Expr | None = None
    creep: tuple | None = None


class ConstantConicity:
    name = "conical"
    #: wheel regimes this profile can be in
    regimes = ("tread",)

    def patches(self, regime: str, u, p) -> list[Patch]:
        if regime != "tread":
            raise ValueError(f"constant-conicity profile has no {regime!r} regime")
        return [Patch("tread", p["r0"] + p["lambda_"] * u, sp.atan(p["lambda_"]))]


class NewWheel:
    name = "new_wheel"
    regimes = ("tread", "two_point", "flange")

    def patches(self, regime: str, u, p) -> list[Patch]:
        lam, r0, yfc, tol = p["lambda_"], p["r0"], p["y_fc"], p["y_fctol"]
        tread = Patch("tread", r0 + lam * u, sp.atan(lam))
        r_fc = r0 + lam * yfc
        if regime == "tread":
            return [tread]
        if regime == "two_point":
            flange = Patch("flange", r_fc + FLANGE_CURVATURE * (u - yfc) ** 2,
                           sp.atan(lam + FLANGE_SLOPE_RATE * (u - yfc)))
            return [tread, flange]
        if regime == "flange":
            r_band = r_fc + FLANGE_CURVATURE * tol**2
            return [Patch("flange", r_band + FLANGE_RADIUS_SLOPE * (u - yfc - tol), sp.atan(FLANGE_FLANK_TAN))]
        raise ValueError(f"unknown wheel regime {regime!r}")


class ConicalFlangeSpring(ConstantConicity):
    name = "conical_flange"
    #: "flange_spring": the tread regime plus the spring, from u > y_FC (contact.flange_spring_regime)
    regimes = ("tread", "flange_spring")

    def patches(self, regime: str, u, p) -> list[Patch]:
        return super().patches("tread", u, p)


class Tabulated:
    """A profile pair as tables (modelgen/tabulated.py): one regime, every branch of each wheel a patch carrying
    its share of the wheel's load; the roll radius of each wheel is its tabulated centre height."""

    name = "tabulated"
    regimes = ("tread",)

    def __init__(self, tables: dict):
        from railhunt.modelgen.tabulated import LOAD_EXPONENTS, interpolant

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
        from railhunt.modelgen.tabulated import INTERPOLANTS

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
        from railhunt.modelgen.tabulated import branch_cases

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


PROFILES = {"new_wheel": NewWheel(), "conical": ConstantConicity(), "conical_flange": ConicalFlangeSpring()}


def profile_object(profile):
    """A profile object from its name (the closed forms) or the object itself (a tabulated pair)."""
    return PROFILES[profile] if isinstance(profile, str) else profile
