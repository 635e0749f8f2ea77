"""Kalker linear creep (eq 2.9) and the modified Vermeulen-Johnson saturation (eqs 2.10, 2.11)."""

from __future__ import annotations

import sympy as sp


def kalker_linear(xi_x, xi_y, xi_sp, f11, f12, f22, f33):
    """Unsaturated patch forces (N) and spin moment (N m) in the contact-patch frame, eq 2.9."""
    fx = -f33 * xi_x
    fy = -f11 * xi_y - f12 * xi_sp
    mz = f12 * xi_y - f22 * xi_sp
    return fx, fy, mz


def vermeulen_johnson_factor(fx, fy, limit, floor_n=None):
    """Saturation coefficient epsilon of eq 2.10 with beta = |(fx, fy)| / limit.

    Written as 1 - beta/3 + beta^2/27 below beta = 3 (the thesis's (1/beta)(beta - beta^2/3 + beta^3/27)
    without the division), so that it is finite and smooth at beta = 0 where the spin creepage of the
    centred wheelset already makes it slightly below 1.  ``floor_n`` (N) keeps |(fx, fy)| away from 0 for patches
    that can carry no force.
    """
    # floor_n (N): added in quadrature so that a patch with no creep force has a finite derivative
    beta = sp.sqrt(fx**2 + fy**2 + (floor_n**2 if floor_n else 0)) / limit
    return sp.Piecewise((1 - beta / 3 + beta**2 / 27, beta < 3), (1 / beta, True))


def load_scaled_coefficients(f11, f12, f22, f33, fn, fn_star):
    """Creep coefficients at the patch load F_N from their values at F_N* (eq 2.8)."""
    q = fn / fn_star
    return f11 * q ** sp.Rational(2, 3), f12 * q, f22 * q ** sp.Rational(4, 3), f33 * q
