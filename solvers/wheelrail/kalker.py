"""Kalker's linear-theory creepage and spin coefficients C11, C22, C23, C33 and the creep coefficients f_ij.

Table: J. J. Kalker (1967), *On the rolling contact of two elastic bodies in the presence of dry friction*, thesis,
Delft, table of C_ij against the semi-axis ratio for Poisson's ratio 0, 0.25 and 0.5, as reproduced in
Kalker (1990) *Three-dimensional elastic bodies in rolling contact*, Kluwer, table E3 and in Iwnicki (ed.)
*Handbook of Railway Vehicle Dynamics* (2006), chapter 4.  a is the semi-axis in the rolling direction, b the
lateral one.  Between the table's rows the coefficients are interpolated monotonically (PCHIP) in ln(a/b), and
between its three Poisson's ratios by the quadratic through them; outside 0.1 <= a/b <= 10 they are clamped to the
last row (and the result says so).

Creep coefficients (Kalker's linear theory; the thesis's f11, f22, f23, f33 of eq 2.23 are of this form):
f11 = G a b C11 (longitudinal), f22 = G a b C22 (lateral), f23 = G (a b)^(3/2) C23 (lateral/spin),
f33 = G (a b)^2 C33 (spin), with G = E / (2 (1 + nu)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.interpolate import PchipInterpolator

NU_COLUMNS = (0.0, 0.25, 0.5)
#: rows: a/b from 0.1 to 1, then b/a from 0.9 down to 0.1; per coefficient the values at nu = 0, 0.25, 0.5
_ROWS = [
    # g,   C11 (nu=0,.25,.5),  C22,               C23,                 C33
    ("a/b", 0.1, (2.51, 3.31, 4.85), (2.51, 2.52, 2.53), (0.334, 0.473, 0.731), (6.42, 8.28, 11.7)),
    ("a/b", 0.2, (2.59, 3.37, 4.81), (2.59, 2.63, 2.66), (0.483, 0.603, 0.809), (3.46, 4.27, 5.66)),
    ("a/b", 0.3, (2.68, 3.44, 4.80), (2.68, 2.75, 2.81), (0.607, 0.715, 0.889), (2.49, 2.96, 3.72)),
    ("a/b", 0.4, (2.78, 3.53, 4.82), (2.78, 2.88, 2.98), (0.720, 0.823, 0.977), (2.02, 2.32, 2.77)),
    ("a/b", 0.5, (2.88, 3.62, 4.83), (2.88, 3.01, 3.14), (0.827, 0.929, 1.07), (1.74, 1.93, 2.22)),
    ("a/b", 0.6, (2.98, 3.72, 4.91), (2.98, 3.14, 3.31), (0.930, 1.03, 1.18), (1.56, 1.68, 1.86)),
    ("a/b", 0.7, (3.09, 3.81, 4.97), (3.09, 3.28, 3.48), (1.03, 1.14, 1.29), (1.43, 1.50, 1.60)),
    ("a/b", 0.8, (3.19, 3.91, 5.05), (3.19, 3.41, 3.65), (1.13, 1.25, 1.40), (1.34, 1.37, 1.42)),
    ("a/b", 0.9, (3.29, 4.01, 5.12), (3.29, 3.54, 3.82), (1.23, 1.36, 1.51), (1.27, 1.27, 1.27)),
    ("a/b", 1.0, (3.40, 4.12, 5.20), (3.40, 3.67, 3.98), (1.33, 1.47, 1.63), (1.21, 1.19, 1.16)),
    ("b/a", 0.9, (3.51, 4.22, 5.30), (3.51, 3.81, 4.16), (1.44, 1.59, 1.77), (1.16, 1.11, 1.06)),
    ("b/a", 0.8, (3.65, 4.36, 5.42), (3.65, 3.99, 4.39), (1.58, 1.75, 1.94), (1.10, 1.04, 0.954)),
    ("b/a", 0.7, (3.82, 4.54, 5.58), (3.82, 4.21, 4.67), (1.76, 1.95, 2.18), (1.05, 0.965, 0.852)),
    ("b/a", 0.6, (4.06, 4.78, 5.80), (4.06, 4.50, 5.04), (2.01, 2.23, 2.50), (1.01, 0.892, 0.751)),
    ("b/a", 0.5, (4.37, 5.10, 6.11), (4.37, 4.90, 5.56), (2.35, 2.62, 2.96), (0.958, 0.819, 0.650)),
    ("b/a", 0.4, (4.84, 5.57, 6.57), (4.84, 5.48, 6.31), (2.88, 3.24, 3.70), (0.912, 0.747, 0.549)),
    ("b/a", 0.3, (5.57, 6.34, 7.34), (5.57, 6.40, 7.51), (3.79, 4.32, 5.01), (0.868, 0.674, 0.446)),
    ("b/a", 0.2, (6.96, 7.78, 8.82), (6.96, 8.14, 9.79), (5.72, 6.63, 7.89), (0.828, 0.601, 0.341)),
    ("b/a", 0.1, (10.7, 11.7, 12.9), (10.7, 12.8, 16.0), (12.2, 14.6, 18.0), (0.795, 0.526, 0.228)),
]
AB_RANGE = (0.1, 10.0)


def table() -> tuple[np.ndarray, np.ndarray]:
    """(a/b for each row, values [row, coefficient C11 C22 C23 C33, nu column])."""
    ab = np.array([g if kind == "a/b" else 1.0 / g for kind, g, *_ in _ROWS])
    vals = np.array([[c11, c22, c23, c33] for _, _, c11, c22, c23, c33 in _ROWS], dtype=float)
    return ab, vals


def _nu_weights(nu: float) -> np.ndarray:
    x = NU_COLUMNS
    return np.array([math.prod((nu - x[j]) / (x[i] - x[j]) for j in range(3) if j != i) for i in range(3)])


@dataclass(frozen=True)
class CreepCoefficients:
    """Kalker's C11, C22, C23, C33 (-) and f11, f22 (N), f23 (N m), f33 (N m^2) for one patch."""

    c11: float
    c22: float
    c23: float
    c33: float
    f11: float
    f22: float
    f23: float
    f33: float
    clamped: bool


@lru_cache(maxsize=16)
def _interpolant(poisson: float) -> PchipInterpolator:
    ab, vals = table()
    at_nu = vals @ _nu_weights(poisson)           # [row, coefficient]
    order = np.argsort(ab)
    return PchipInterpolator(np.log(ab[order]), at_nu[order], axis=0)


def coefficients_c(a_over_b: float, poisson: float = 0.28) -> tuple[np.ndarray, bool]:
    """(C11, C22, C23, C33) at a/b and Poisson's ratio (0-0.5), and whether a/b was clamped to the table."""
    if not 0.0 <= poisson <= 0.5:
        raise ValueError(f"Poisson's ratio {poisson:g} is outside Kalker's table, [0, 0.5]")
    clamped = not AB_RANGE[0] <= a_over_b <= AB_RANGE[1]
    x = math.log(min(max(a_over_b, AB_RANGE[0]), AB_RANGE[1]))
    return np.asarray(_interpolant(float(poisson))(x), dtype=float), clamped


def coefficients(a_m: float, b_m: float, young_pa: float = 2.1e11, poisson: float = 0.28) -> CreepCoefficients:
    """Kalker's coefficients of an a x b (m) patch: C_ij and f_ij = G (ab)^k C_ij."""
    c, clamped = coefficients_c(a_m / b_m, poisson)
    g = young_pa / (2.0 * (1.0 + poisson))
    ab = a_m * b_m
    return CreepCoefficients(*map(float, c), g * ab * c[0], g * ab * c[1], g * ab**1.5 * c[2], g * ab**2 * c[3],
                             clamped)
