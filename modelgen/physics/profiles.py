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


PROFILES = {"new_wheel": NewWheel(), "conical": ConstantConicity(), "conical_flange": ConicalFlangeSpring()}


def profile_object(profile):
    """A profile object from its name (the closed forms) or the object itself (a tabulated pair)."""
    return PROFILES[profile] if isinstance(profile, str) else profile
