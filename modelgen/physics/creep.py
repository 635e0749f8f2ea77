"""Kalker linear creep (eq 2.9) and its saturation: the modified Vermeulen-Johnson law (eqs 2.10, 2.11),
Shen-Hedrick-Elkins' heuristic and Polach's method."""

from __future__ import annotations

import sympy as sp


def kalker_linear(xi_x, xi_y, xi_sp, f11, f12, f22, f33):
    """Unsaturated patch forces (N) and spin moment (N m) in the contact-patch frame, eq 2.9."""
    fx = -f33 * xi_x
    fy = -f11 * xi_y - f12 * xi_sp
    mz = f12 * xi_y - f22 * xi_sp
    return fx, fy, mz


#: (N) added in quadrature to the resultant |(fx, fy)| of every closed-form patch: the saturation's square root
#: has no derivative at zero force, where the saturated force's does (it is the linear law there); a vehicle
#: without spin creep (f12 = 0) on a conical tread has exactly zero force at its centred equilibrium, and its
#: Jacobian was NaN.  At the thesis's patch forces (1e2-1e4 N) the floor changes them by under 1e-15 relative.
FORCE_FLOOR_N = 1e-6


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


def polach_factor(fx, fy, limit, k_a, k_s, floor_n=None):
    """Saturation factor F / |F_Kalker| of Polach's method (Polach, *A fast wheel-rail forces calculation computer
    code*, Vehicle System Dynamics Suppl. 33 (1999) 728-739; *Creep forces in simulations of traction vehicles
    running on adhesion limit*, Wear 258 (2005) 992-1000) applied to the resultant of Kalker's linear forces:

        F = 2 mu N / pi (k_A e / (1 + (k_A e)^2) + atan(k_S e)),   e = pi |F_Kalker| / (4 mu N),

    (Polach's gradient of the tangential stress, e = 2/3 C pi a^2 b s / (mu N), written with Kalker's creep force
    G a b c_jj s = F_Kalker), so that F -> (k_A + k_S) / 2 F_Kalker at small creepage and F -> mu N at large.
    ``limit`` is mu N (N); the factor's removable singularity at e = 0 is taken by its series."""
    f_lin = sp.sqrt(fx**2 + fy**2 + (floor_n**2 if floor_n else 0))
    e = sp.pi * f_lin / (4 * limit)
    x = k_s * e
    atan_over = sp.Piecewise((k_s * (1 - x**2 / 3 + x**4 / 5), x < sp.Float(1e-3)), (sp.atan(x) / e, True))
    return k_a / (2 * (1 + (k_a * e) ** 2)) + atan_over / 2


#: The saturation laws ``saturate`` knows (``Options.creep_law``, ``options.CHOICES``).


def saturate(law: str, fx, fy, mz, limit, k_a=None, k_s=None, floor_n=None):
    """Saturated patch forces (N) and spin moment (N m) from Kalker's linear ones (eq 2.9) by ``law``:

    * "vermeulen_johnson": the thesis's modified Vermeulen-Johnson law, eqs 2.10-2.11: the cubic's factor of the
      resultant |(fx, fy)| / limit scales both forces and the spin moment;
    * "shen_hedrick_elkins": the heuristic of Shen, Hedrick and Elkins (*A comparison of alternative creep force
      models for rail vehicle dynamic analysis*, Proc. 8th IAVSD Symposium, 1983, 591-605) as it is usually
      stated: the same cubic on the resultant of Kalker's linear forces, spin included, scaling the two forces;
      the spin moment stays Kalker's linear one;
    * "polach": Polach's factor (``polach_factor``) scaling forces and moment alike.
    """
    if law == "polach":
        eps = polach_factor(fx, fy, limit, k_a, k_s, floor_n=floor_n)
    else:  # "vermeulen_johnson", "shen_hedrick_elkins"
        eps = vermeulen_johnson_factor(fx, fy, limit, floor_n=floor_n)
    return eps * fx, eps * fy, (mz if law == "shen_hedrick_elkins" else eps * mz)


def load_scaled_coefficients(f11, f12, f22, f33, fn, fn_star):
    """Creep coefficients at the patch load F_N from their values at F_N* (eq 2.8)."""
    q = fn / fn_star
    return f11 * q ** sp.Rational(2, 3), f12 * q, f22 * q ** sp.Rational(4, 3), f33 * q
