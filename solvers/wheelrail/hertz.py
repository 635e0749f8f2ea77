"""Hertz's elliptical contact: the semi-axes, peak pressure and approach of a contact patch.

Johnson, K. L. (1985) *Contact Mechanics*, section 4.2, eqs (4.39)-(4.40): two bodies with relative principal
curvatures A (rolling direction x) and B (lateral y), both positive (non-conformal), pressed together by the
normal force N, touch on an ellipse whose eccentricity e solves

    B'/A' = ((1 - e^2)^-1 E(e) - K(e)) / (K(e) - E(e)),   A' = min(A, B), B' = max(A, B),

with the major semi-axis along the direction of the smaller curvature,

    major^3 = 3 N (K - E) / (2 pi e^2 A' E*),   minor = major sqrt(1 - e^2),   p0 = 3 N / (2 pi a b),

and the approach of distant points delta = p0 minor K(e) / E*.  E* is the contact modulus,
1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (equal materials: E / (2 (1 - nu^2))).  K and E are the complete elliptic
integrals of the first and second kind with modulus e (scipy's ellipk/ellipe take the parameter e^2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.optimize import brentq
from scipy.special import ellipe, ellipk


@dataclass(frozen=True)
class Ellipse:
    """Semi-axes a (rolling direction) and b (lateral) in m, peak pressure p0 in Pa, approach in m."""

    a: float
    b: float
    p0: float
    approach: float


def contact_modulus(young_pa: float, poisson: float) -> float:
    """E* (Pa) of two bodies of the same elastic material."""
    return young_pa / (2.0 * (1.0 - poisson**2))


def _ratio(e: float) -> float:
    m = e * e
    k, ee = ellipk(m), ellipe(m)
    return (ee / (1.0 - m) - k) / (k - ee)


def ellipse(A: float, B: float, normal_force_n: float, young_pa: float = 2.1e11, poisson: float = 0.28) -> Ellipse:
    """Hertz contact ellipse for relative curvatures A (rolling direction) and B (lateral), 1/m, and the
    normal force (N); raises ValueError for a non-positive curvature (conformal contact is not Hertzian)."""
    if not (A > 0 and B > 0):
        raise ValueError(f"Hertz contact needs positive relative curvatures, got A = {A:g} 1/m, B = {B:g} 1/m")
    if normal_force_n <= 0:
        raise ValueError(f"normal force {normal_force_n:g} N must be positive")
    es = contact_modulus(young_pa, poisson)
    small, big = min(A, B), max(A, B)
    q = big / small
    if q - 1.0 < 1e-9:  # a circle: the limit of the formulas as e -> 0
        r = (3.0 * normal_force_n / (8.0 * small * es)) ** (1.0 / 3.0)
        p0 = 3.0 * normal_force_n / (2.0 * math.pi * r * r)
        return Ellipse(r, r, p0, r * r * 2.0 * small)
    hi = 1.0 - 1e-16
    e = brentq(lambda x: _ratio(x) - q, 1e-6, hi, xtol=1e-15, rtol=1e-14, maxiter=500)
    m = e * e
    k, ee = ellipk(m), ellipe(m)
    major = (3.0 * normal_force_n * (k - ee) / (2.0 * math.pi * m * small * es)) ** (1.0 / 3.0)
    minor = major * math.sqrt(1.0 - m)
    p0 = 3.0 * normal_force_n / (2.0 * math.pi * major * minor)
    approach = p0 * minor * k / es
    a, b = (major, minor) if A <= B else (minor, major)
    return Ellipse(a, b, p0, approach)
