"""Equivalent conicity tan(gamma_e) of a wheel/rail pair from its rolling-radius difference Delta r(y) (EN 15302).

Both methods take Delta r = r_right - r_left as a function of the wheelset's lateral displacement y (m, positive
towards the right rail), tabulated (contact_geometry) or given.

* **Kinematic wheelset (EN 15302 Annex B; Klingel 1883).**  The wheelset rolling without slip obeys, along the
  track distance x, y'' = -Delta r(y) / (2 e0 r0).  Started at rest at one extreme of an oscillation of amplitude
  y_hat it returns with the wavelength L, and tan(gamma_e) = e0 r0 (2 pi / L)^2, the conicity of the cone with the
  same wavelength.  e0 r0 cancels (it only scales x), so tan(gamma_e) depends on Delta r alone; e0 and r0 give the
  wavelength reported.  With an asymmetric pair the oscillation is not centred on y = 0: its extremes
  y_c -+ y_hat are those with equal potential, integral of Delta r from y_c - y_hat to y_c + y_hat = 0, so the
  amplitude is half the peak-to-peak motion.
* **Linear regression (EN 15302 Annex C).**  The straight line Delta r ~ c + 2 tan(gamma_e) y fitted by least
  squares over y_c -+ y_hat, weighted by the probability density of a harmonic motion of that amplitude,
  1 / (pi sqrt(y_hat^2 - (y - y_c)^2)) (so the regression is the harmonic linearisation of Delta r).

Jumps of Delta r (a contact point jumping) are kept: the table is interpolated linearly between its steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

#: Smallest equivalent conicity resolved by the kinematic method (-); below it the result is 0.
MIN_CONICITY = 1e-6
#: Sample points of the harmonic weighting in the regression.
REGRESSION_POINTS = 4001


@dataclass(frozen=True)
class Conicity:
    """Equivalent conicity at one amplitude (m): both methods, the centre of the oscillation (m) and the
    kinematic wavelength (m) for the stated e0 r0."""

    amplitude_m: float
    tan_gamma_e: float
    tan_gamma_e_regression: float
    centre_m: float
    wavelength_m: float


def _dr_function(y: np.ndarray, dr: np.ndarray):
    y = np.asarray(y, float)
    dr = np.asarray(dr, float)
    if y.ndim != 1 or y.shape != dr.shape or len(y) < 3 or np.any(np.diff(y) <= 0):
        raise ValueError("Delta r table: y (m) must increase strictly and match Delta r (m) point for point")
    return lambda q: np.interp(q, y, dr)


def centre(y: np.ndarray, dr: np.ndarray, amplitude: float) -> float:
    """y_c (m): the centre of the kinematic oscillation of amplitude ``amplitude`` (module docstring)."""
    f = _dr_function(y, dr)
    lo, hi = y[0] + amplitude, y[-1] - amplitude
    if not lo < hi:
        raise ValueError(f"amplitude {amplitude * 1e3:g} mm does not fit in the Delta r table "
                         f"({y[0] * 1e3:g} to {y[-1] * 1e3:g} mm)")

    def potential(c):
        q = np.linspace(c - amplitude, c + amplitude, 2001)
        return np.trapezoid(f(q), q)

    plo, phi = potential(lo), potential(hi)
    if plo * phi > 0:
        raise ValueError(f"no oscillation of amplitude {amplitude * 1e3:g} mm inside the Delta r table: Delta r does "
                         f"not change sign over it")
    return brentq(potential, lo, hi, xtol=1e-12)


def klingel(y: np.ndarray, dr: np.ndarray, amplitude: float, e0_r0: float = 0.75 * 0.46) -> tuple[float, float, float]:
    """(tan gamma_e, wavelength in m for e0 r0 in m^2, centre in m) by the kinematic wheelset (Annex B)."""
    f = _dr_function(y, dr)
    c = centre(y, dr, amplitude)
    top = c + amplitude
    if f(top) == 0.0 and f(c - amplitude) == 0.0:
        # Delta r vanishes at both extremes (a cylindrical stretch): nothing restores the wheelset
        return 0.0, math.inf, c
    # x scaled by sqrt(e0 r0): y'' = -Delta r / 2; half a wavelength from the top to the bottom extreme
    guess = 2.0 * math.pi / math.sqrt(max(abs(f(top) - f(c - amplitude)) / (4.0 * amplitude), 1e-6))

    def rhs(_, s):
        return [s[1], -0.5 * float(f(s[0]))]

    def bottom(_, s):
        return s[1]

    bottom.terminal, bottom.direction = True, 1.0
    # a wheelset that has not returned after the half wavelength of tan(gamma_e) = MIN_CONICITY rolls on a flat
    # stretch of Delta r: its conicity is below that, reported as 0
    t_cap = math.pi / math.sqrt(MIN_CONICITY)
    sol = solve_ivp(rhs, (0.0, t_cap), [top, 0.0], method="DOP853", events=bottom, rtol=1e-11, atol=1e-15,
                    max_step=min(guess, t_cap) / 400.0)
    if not sol.t_events[0].size:
        return 0.0, math.inf, c
    half = float(sol.t_events[0][0])
    if half <= 0.0:
        return 0.0, math.inf, c
    tan_g = (math.pi / half) ** 2
    return tan_g, 2.0 * half * math.sqrt(e0_r0), c


def regression(y: np.ndarray, dr: np.ndarray, amplitude: float, centre_m: float | None = None) -> float:
    """tan gamma_e by the harmonically weighted linear regression of Delta r (Annex C)."""
    f = _dr_function(y, dr)
    c = centre(y, dr, amplitude) if centre_m is None else centre_m
    theta = (np.arange(REGRESSION_POINTS) + 0.5) / REGRESSION_POINTS * math.pi - math.pi / 2.0
    q = c + amplitude * np.sin(theta)       # uniform phase = the harmonic density in y
    slope = np.polyfit(q, f(q), 1)[0]
    return 0.5 * float(slope)


def conicity(y: np.ndarray, dr: np.ndarray, amplitudes, e0_r0: float = 0.75 * 0.46) -> list[Conicity]:
    """Both methods at each amplitude (m)."""
    out = []
    for a in amplitudes:
        tg, wl, c = klingel(y, dr, float(a), e0_r0)
        out.append(Conicity(float(a), tg, regression(y, dr, float(a), c), c, wl))
    return out


def at_amplitude(results: list[Conicity], amplitude: float, attr: str = "tan_gamma_e") -> float | None:
    """The value at an amplitude (m), interpolated between the computed ones; None outside them."""
    a = np.array([r.amplitude_m for r in results])
    v = np.array([getattr(r, attr) for r in results])
    if not len(a) or amplitude < a.min() - 1e-12 or amplitude > a.max() + 1e-12:
        return None
    return float(np.interp(amplitude, a, v))
