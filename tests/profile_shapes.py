"""Synthetic wheel and rail profiles with known contact geometry, in railhunt's profile convention (y towards the
field side, z up, wheel z = 0 at the taping line), as Profile objects and as text files."""

from __future__ import annotations

import math

import numpy as np

from railhunt.solvers.wheelrail.profile_io import Profile


def _path(start, heading0, pieces, ds=2e-5):
    """A smooth curve walked towards -y from ``start``: pieces of (length m, heading at its end); the heading
    (rad below the horizontal, moving towards -y) changes linearly along each piece, so kinks become arcs."""
    y, z = [start[0]], [start[1]]
    h = heading0
    for length, h_end in pieces:
        n = max(int(length / ds), 1)
        for k in range(n):
            hk = h + (h_end - h) * (k + 0.5) / n
            y.append(y[-1] - math.cos(hk) * length / n)
            z.append(z[-1] - math.sin(hk) * length / n)
        h = h_end
    return np.array(y[::-1]), np.array(z[::-1])


def flanged_wheel(tread_slope: float, y_fc: float, flank_tan: float = 2.748, round_m: float = 4e-4,
                  field_m: float = 0.06) -> Profile:
    """A conical tread of slope ``tread_slope`` from the field side to y = -y_fc, rounded over ``round_m`` into a
    flank of slope ``flank_tan`` (70 degrees by default) and a rounded flange tip 28 mm below the taping line: the
    thesis's new wheel (1:8 tread to y_fc = 8 mm, 70 degree flank) without its two-point band."""
    a_t, a_f = math.atan(tread_slope), math.atan(flank_tan)
    start = (field_m, tread_slope * field_m)
    tread_len = (field_m + y_fc - round_m / 2) / math.cos(a_t)
    flank_depth = 0.028 - tread_slope * y_fc - 0.004
    pieces = [(tread_len, a_t), (round_m, a_f), (flank_depth / math.sin(a_f), a_f), (0.006, -a_f),
              (0.004, -a_f)]
    y, z = _path(start, a_t, pieces)
    z = z - np.interp(0.0, y, z)
    return Profile("flanged_wheel", "wheel", y, z, "synthetic")


def cone_wheel(slope: float, flange_m: float = 0.045, field_m: float = 0.06) -> Profile:
    """A pure cone with its flange ``flange_m`` inside the taping line, outside the range used."""
    return flanged_wheel(slope, flange_m, round_m=1e-3, field_m=field_m)


def hyperbolic_rail(apex_radius_m: float, flank_tan: float, half_width_m: float = 0.02) -> Profile:
    """z = -s (sqrt(y^2 + a^2) - a) with a = apex radius x s: a knife edge for a small apex radius and steep flanks
    s; the contact with a wheel slope m sits at y = m a / sqrt(s^2 - m^2) from the apex."""
    a = apex_radius_m * flank_tan
    y = np.concatenate([np.linspace(-half_width_m, -4 * a, 400, endpoint=False), np.linspace(-4 * a, 4 * a, 801),
                        np.linspace(4 * a, half_width_m, 400)[1:]])
    z = -flank_tan * (np.sqrt(y * y + a * a) - a)
    return Profile("hyperbolic_rail", "rail", y, z, "synthetic")


def hyperbolic_offset(apex_radius_m: float, flank_tan: float, slope: float) -> float:
    a = apex_radius_m * flank_tan
    return slope * a / math.sqrt(flank_tan**2 - slope**2)


def circular_rail(radius_m: float = 0.3, half_width_m: float = 0.035) -> Profile:
    """A smooth convex rail head: crown radius ``radius_m`` at the top, sides steepening as y^8 (14 mm down at
    25 mm from the crown)."""
    y = np.linspace(-half_width_m, half_width_m, 1401)
    z = -y * y / (2 * radius_m) - 0.014 * (y / 0.025) ** 8
    return Profile("circular_rail", "rail", y, z, "synthetic")


def write(profile: Profile, path, unit: str = "mm", header: bool = True) -> None:
    f = 1e3 if unit == "mm" else 1.0
    with open(path, "w") as fh:
        if header:
            fh.write(f"# unit: {unit}\n")
        for a, b in zip(profile.y * f, profile.z * f, strict=True):
            fh.write(f"{a:.9g} {b:.9g}\n")
