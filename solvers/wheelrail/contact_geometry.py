"""Rigid-profile wheel/rail contact geometry of a wheelset on a track, across its lateral displacement.

Track axes: x forward, Y lateral positive towards the **right** rail, Z up (EN 15302 Annex E's sign of y and of
Delta r = r_right - r_left).  Each profile is in railhunt's convention (profile_io: y towards its own field side,
z up), so the right wheel and rail use +y -> +Y and the left ones are mirrored.

Set-up (``Setup``): each rail is inclined towards the track centre by the track's inclination less the one built
into its file, then placed so that its gauge points are ``gauge_m`` apart; the gauge point is the point of the gauge
face ``gauge_depth_m`` below the highest point of the inclined head (EN 13848-1), or the file's first point
(``gauge_reference = "first"``, the EN 15302 Annex E set-up).  The wheels' taping lines are
``back_to_back_m / 2 + inner_face_m`` from the wheelset centre, their radii there ``radius_*_m``.

Per lateral displacement y (and yaw psi = ``yaw_per_m`` y) the wheelset is lowered onto both rails:

* ``roll = True``: a rigid wheelset; its roll angle and height are those at which both wheels touch (the vertical
  gap is zero on each side);
* ``roll = False``: each wheel lowered vertically onto its rail, no roll (EN 15302 Annex E).

A yawed wheel touches the rail where its surface normal has no x component; for a surface of revolution with
radius r(u) along its axle this is at the angle alpha from the lowest point with sin(alpha) = -r'(u) tan(psi)
(the classical result, e.g. Wickens, *Fundamentals of Rail Vehicle Dynamics*, 2003, section 2.3), which shifts the
contact point forward or back and changes the wheel's effective cross-section.  Yaw psi > 0 moves the right wheel
backward (x < 0).  The wheelset rotation is roll about x after yaw about Z.

The contact points are the local minima of the vertical gap between the wheel and the rail.  A minimum is a contact
point when it carries load: the wheel load ``load_n`` is shared between the minima by their Hertz stiffness as the
elastic approach d closes their rigid gaps g_k, N_k = ((d - g_k) cos(delta_k) / c_k)^(3/2) with sum N_k cos(delta_k)
= Q (the multi-point method of Piotrowski and Chollet, Vehicle System Dynamics 43 (2005) 455-483; c_k from Hertz's
approach, hertz.py).  So a second patch appears when the load closes its gap, not at a chosen tolerance.  The
rolling radius, contact angle and Delta r of a step are those of its first (rigid) contact point.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.ndimage import minimum_filter1d
from scipy.optimize import brentq

from railhunt.solvers.wheelrail import hertz, kalker
from railhunt.solvers.wheelrail.profile_io import Profile

#: Arc-length spacing (m) of the dense profile points the contact search works on.
DENSE_SPACING_M = 2e-5
#: Depth below the top (m) of the part of a rail head that can be touched by a wheel.
RAIL_HEAD_DEPTH_M = 0.035
#: Half-width (m) of the window in which a gap minimum must be the lowest to count as a separate minimum.
MINIMUM_WINDOW_M = 1.0e-3
#: A contact point moving on the wheel faster than this many times the wheelset's displacement between two
#: steps is a jump candidate; bisection then keeps it if the point still moves by more than JUMP_M (m) across an
#: interval of 1e-6 m (a discontinuity, not a fast but continuous motion).
JUMP_RATE = 4.0
JUMP_M = 0.2e-3


@dataclass(frozen=True)
class SetupKey:
    """One value of the track and wheelset set-up, as a spec's ``[profile]`` table and the profile commands name
    it (``key``), the ``Setup`` field it fills, its SI unit, default and closed range [lo, hi] (or its choices)."""

    key: str
    field: str
    unit: str
    default: float | str | bool
    lo: float | None = None
    hi: float | None = None
    meaning: str = ""
    choices: tuple[str, ...] | None = None


#: The set-up's values, each once: ``Setup``'s defaults, the spec checks (``modelgen/tabulated``) and the
#: command-line options (``railhunt profile-*``) all read this table.  ``radius`` fills both wheels' radii.
SETUP_KEYS: tuple[SetupKey, ...] = (
    SetupKey("gauge", "gauge_m", "m", 1.435, 1.0, 1.7, "track gauge"),
    SetupKey("gauge_depth", "gauge_depth_m", "m", 0.014, 0.0, 0.03,
             "depth below the rail top at which the gauge is measured"),
    SetupKey("gauge_point", "gauge_reference", "-", "depth", meaning="gauge point: at the gauge depth or the rail "
             "file's first point (EN 15302 Annex E)", choices=("depth", "first")),
    SetupKey("back_to_back", "back_to_back_m", "m", 1.360, 0.8, 1.7, "back-to-back distance of the wheels"),
    SetupKey("inner_face", "inner_face_m", "m", 0.070, 0.0, 0.15, "taping line to the wheel's inner face"),
    SetupKey("radius", "radius_left_m", "m", 0.46, 0.2, 0.8, "rolling radius of both wheels at the taping line"),
    SetupKey("inclination", "inclination", "-", 1.0 / 40.0, 0.0, 0.2, "rail inclination (a tangent; 1:40 = 0.025)"),
    SetupKey("yaw_per_displacement", "yaw_per_m", "rad/m", 0.0, -20.0, 20.0,
             "wheelset yaw per lateral displacement (2.4 = 2.4 mrad/mm, the Manchester benchmark's A-2.2)"),
    SetupKey("load", "load_n", "N", 10e3, 1.0, 5e5, "vertical load per wheel"),
    SetupKey("young", "young_pa", "Pa", 2.1e11, 1e9, 1e12, "Young's modulus of wheel and rail"),
    SetupKey("poisson", "poisson", "-", 0.28, 0.0, 0.5, "Poisson's ratio"),
)
_SETUP = {k.field: k for k in SETUP_KEYS}


@dataclass(frozen=True)
class Setup:
    """Track and wheelset set-up; lengths in m, angles in rad, forces in N, moduli in Pa (defaults and ranges:
    ``SETUP_KEYS``)."""

    gauge_m: float = _SETUP["gauge_m"].default
    gauge_depth_m: float = _SETUP["gauge_depth_m"].default
    gauge_reference: str = _SETUP["gauge_reference"].default
    back_to_back_m: float = _SETUP["back_to_back_m"].default
    inner_face_m: float = _SETUP["inner_face_m"].default
    radius_left_m: float = _SETUP["radius_left_m"].default
    radius_right_m: float = _SETUP["radius_left_m"].default
    inclination: float = _SETUP["inclination"].default
    roll: bool = True
    yaw_per_m: float = _SETUP["yaw_per_m"].default
    load_n: float = _SETUP["load_n"].default
    young_pa: float = _SETUP["young_pa"].default
    poisson: float = _SETUP["poisson"].default

    @classmethod
    def from_keys(cls, values: dict, roll: bool = True) -> Setup:
        """A set-up from ``SETUP_KEYS``' keys (missing ones at their defaults); ``radius_left``/``radius_right``
        (m) override ``radius`` per wheel."""
        kw = {k.field: (values[k.key] if values.get(k.key) is not None else k.default) for k in SETUP_KEYS}
        kw = {f: (v if isinstance(v, str) else float(v)) for f, v in kw.items()}
        r = kw.pop("radius_left_m")
        return cls(**kw, radius_left_m=float(values.get("radius_left") or r),
                   radius_right_m=float(values.get("radius_right") or r), roll=roll)


@dataclass
class ContactPoint:
    """One contact patch; positions in m, angle in rad (positive when the normal force on the wheel points to the
    track centre), curvatures in 1/m (positive when the body is convex at the patch), force in N."""

    y_track_m: float
    z_track_m: float
    x_track_m: float
    y_rail_m: float
    z_rail_m: float
    y_wheel_m: float
    radius_m: float
    angle_rad: float
    gap_m: float
    curvature_wheel_lateral: float
    curvature_wheel_longitudinal: float
    curvature_rail_lateral: float
    normal_force_n: float = 0.0
    hertzian: bool = True
    a_m: float | None = None
    b_m: float | None = None
    p0_pa: float | None = None
    c11: float | None = None
    c22: float | None = None
    c23: float | None = None
    c33: float | None = None
    f11_n: float | None = None
    f22_n: float | None = None
    f23_nm: float | None = None
    f33_nm2: float | None = None
    #: Hertz's approach of the two bodies at the patch's normal force (m): the penetration that carries it
    approach_m: float | None = None


@dataclass
class Step:
    """The contact state at one lateral displacement y (m) and yaw (rad)."""

    y_m: float
    yaw_rad: float
    roll_rad: float
    lift_m: float
    delta_r_m: float
    left: list[ContactPoint] = field(default_factory=list)
    right: list[ContactPoint] = field(default_factory=list)
    #: rise of each wheel's centre (m) relative to y = 0: equal to lift_m for a rolling wheelset, each wheel's
    #: own when the wheels are lowered separately (roll = False)
    lift_left_m: float = 0.0
    lift_right_m: float = 0.0

    def as_dict(self) -> dict:
        return asdict(self)


# -- dense profiles ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class _Dense:
    y: np.ndarray
    z: np.ndarray
    slope: np.ndarray
    kappa: np.ndarray  # signed curvature, positive when the curve turns anticlockwise (z'' > 0)


def _dense(y: np.ndarray, z: np.ndarray, spacing: float = DENSE_SPACING_M) -> _Dense:
    """Cubic spline through the points in their arc length, sampled every ``spacing`` m."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    t = np.linspace(0.0, s[-1], max(int(s[-1] / spacing), 2) + 1)
    sy, sz = CubicSpline(s, y), CubicSpline(s, z)
    y1, z1 = sy(t, 1), sz(t, 1)
    y2, z2 = sy(t, 2), sz(t, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = z1 / y1
    kappa = (y1 * z2 - z1 * y2) / np.power(y1 * y1 + z1 * z1, 1.5)
    return _Dense(sy(t), sz(t), slope, kappa)


def _rotate(y, z, angle):
    c, s = math.cos(angle), math.sin(angle)
    return c * y - s * z, s * y + c * z


@dataclass(frozen=True)
class _Rail:
    """A placed rail's touchable upper envelope in track coordinates, ordered by increasing Y."""

    Y: np.ndarray
    Z: np.ndarray
    kappa: np.ndarray        # curvature of the rail surface, positive convex
    y_file: np.ndarray       # the same points in the rail profile's own coordinates
    z_file: np.ndarray


def _upper_envelope(Y, Z):
    top = int(np.argmax(Z))
    keep = np.zeros(len(Y), bool)
    keep[top] = True
    lo = Y[top]
    for i in range(top - 1, -1, -1):
        if Y[i] < lo:
            keep[i], lo = True, Y[i]
    hi = Y[top]
    for i in range(top + 1, len(Y)):
        if Y[i] > hi:
            keep[i], hi = True, Y[i]
    return keep


def place_rail(rail: Profile, setup: Setup, side: str) -> _Rail:
    """The rail of one side ("left"/"right") inclined and placed in the track (module docstring)."""
    d = _dense(rail.y, rail.z)
    # positive angle lowers the gauge side (y < 0) of a right-hand profile: inclined towards the track centre
    theta = math.atan(setup.inclination) - math.atan(rail.inclination)
    yr, zr = _rotate(d.y, d.z, theta)
    if setup.gauge_reference == "first":
        y_gauge = float(_rotate(rail.y[0], rail.z[0], theta)[0])
    else:
        z_g = zr.max() - setup.gauge_depth_m
        inner = np.arange(int(np.argmax(zr)) + 1)
        below = inner[zr[inner] <= z_g]
        if below.size == 0:
            raise ValueError(f"rail {rail.name}: the profile ends less than {setup.gauge_depth_m * 1e3:g} mm below "
                             f"its top on the gauge side; no gauge point")
        i = int(below[-1])
        f = (z_g - zr[i]) / (zr[i + 1] - zr[i])
        y_gauge = float(yr[i] + f * (yr[i + 1] - yr[i]))
    offset = setup.gauge_m / 2.0 - y_gauge
    head = zr >= zr.max() - RAIL_HEAD_DEPTH_M
    idx = np.flatnonzero(head)
    sl = slice(idx[0], idx[-1] + 1)
    Y, Z, kap = yr[sl] + offset, zr[sl], -d.kappa[sl]
    keep = _upper_envelope(Y, Z)
    Y, Z, kap, yf, zf = Y[keep], Z[keep], kap[keep], d.y[sl][keep], d.z[sl][keep]
    if side == "left":
        Y, Z, kap, yf, zf = -Y[::-1], Z[::-1], kap[::-1], yf[::-1], zf[::-1]
    return _Rail(Y, Z, kap, yf, zf)


@dataclass(frozen=True)
class _Wheel:
    """A wheel's touchable part (flange tip to field side): axle coordinate U (m, from the wheelset centre,
    positive to the right), radius r, dr/dU, profile coordinate and curvature."""

    U: np.ndarray
    r: np.ndarray
    drdU: np.ndarray
    y_file: np.ndarray
    kappa: np.ndarray        # lateral curvature of the wheel surface, positive convex


def place_wheel(wheel: Profile, setup: Setup, side: str) -> _Wheel:
    d = _dense(wheel.y, wheel.z)
    tip = int(np.argmin(d.z))
    sl = slice(tip, None)
    y, z, slope, kap = d.y[sl], d.z[sl], d.slope[sl], d.kappa[sl]
    tap = setup.back_to_back_m / 2.0 + setup.inner_face_m
    if side == "right":
        return _Wheel(tap + y, setup.radius_right_m - z, -slope, y, kap)
    return _Wheel(-(tap + y), setup.radius_left_m - z, slope, y, kap)


# -- the search ----------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Pair:
    """The placed profiles of a wheelset on its track."""

    setup: Setup
    rails: dict
    wheels: dict
    #: the same wheel profile on both wheels and the same rail on both rails
    symmetric: bool = False


def pair(wheel_left: Profile, wheel_right: Profile, rail_left: Profile, rail_right: Profile,
         setup: Setup) -> Pair:
    check_setup(setup)
    same = all(np.array_equal(a.y, b.y) and np.array_equal(a.z, b.z) and a.inclination == b.inclination
               for a, b in ((wheel_left, wheel_right), (rail_left, rail_right)))
    return Pair(setup, {"left": place_rail(rail_left, setup, "left"), "right": place_rail(rail_right, setup, "right")},
                {"left": place_wheel(wheel_left, setup, "left"), "right": place_wheel(wheel_right, setup, "right")},
                same)


def check_setup(s: Setup) -> None:
    """Reject a set-up outside the plausible range, naming the field, unit and range."""
    checks = [
        ("gauge_m", s.gauge_m, 0.9, 1.8, "m"), ("gauge_depth_m", s.gauge_depth_m, 0.0, 0.03, "m"),
        ("back_to_back_m", s.back_to_back_m, 0.8, 1.75, "m"), ("inner_face_m", s.inner_face_m, 0.0, 0.15, "m"),
        ("radius_left_m", s.radius_left_m, 0.2, 0.8, "m"), ("radius_right_m", s.radius_right_m, 0.2, 0.8, "m"),
        ("inclination", s.inclination, 0.0, 0.1, "(tan)"), ("yaw_per_m", s.yaw_per_m, -20.0, 20.0, "rad/m"),
        ("load_n", s.load_n, 1.0, 5e5, "N"), ("young_pa", s.young_pa, 1e9, 1e12, "Pa"),
        ("poisson", s.poisson, 0.0, 0.5, "(-)"),
    ]
    for name, v, lo, hi, unit in checks:
        if not (math.isfinite(v) and lo <= v <= hi):
            raise ValueError(f"{name} = {v:g} {unit} is outside the allowed range [{lo:g}, {hi:g}] {unit}")
    if s.gauge_reference not in ("depth", "first"):
        raise ValueError(f"gauge_reference must be 'depth' or 'first', not {s.gauge_reference!r}")


def effective_wheel(w: _Wheel, psi: float):
    """The yawed wheel's contact curve in the wheelset frame before roll: x, Y', Z' (m)."""
    sa = np.clip(-w.drdU * math.tan(psi), -0.99, 0.99)
    ca = np.sqrt(1.0 - sa * sa)
    cps, sps = math.cos(psi), math.sin(psi)
    x = -w.U * sps + w.r * sa * cps
    Yp = w.U * cps + w.r * sa * sps
    Zp = -w.r * ca
    return x, Yp, Zp


def _heights(rail: _Rail, Y, Z):
    """The height by which the wheel points (Y, Z) must be raised to just touch the rail; and the rail height."""
    zr = np.interp(Y, rail.Y, rail.Z, left=-np.inf, right=-np.inf)
    return np.max(zr - Z), zr


def _solve(p: Pair, y: float):
    """(psi, phi, h, per side (x, Y, Z of the wheel points, rail heights there))."""
    s = p.setup
    psi = s.yaw_per_m * y
    eff = {side: effective_wheel(p.wheels[side], psi) for side in ("left", "right")}

    def placed(side, phi, every=1):
        x, Yp, Zp = (a[::every] for a in eff[side])
        c, sn = math.cos(phi), math.sin(phi)
        return x, y + c * Yp - sn * Zp, sn * Yp + c * Zp

    def lift(side, phi, every=1):
        _, Y, Z = placed(side, phi, every)
        return _heights(p.rails[side], Y, Z)[0]

    def roll_root(lo, hi, every):
        f = lambda phi: lift("right", phi, every) - lift("left", phi, every)  # noqa: E731
        flo, fhi = f(lo), f(hi)
        if not (np.isfinite(flo) and np.isfinite(fhi)) or flo * fhi > 0:
            return None
        return brentq(f, lo, hi, xtol=1e-12 if every == 1 else 1e-7, rtol=1e-12)

    if s.roll:
        # a coarse root on every 8th point, then the exact one in a narrow bracket around it
        phi0 = roll_root(-0.05, 0.05, 8)
        phi = None
        if phi0 is not None:
            for width in (2e-4, 2e-3):
                phi = roll_root(phi0 - width, phi0 + width, 1)
                if phi is not None:
                    break
        if phi is None:
            phi = roll_root(-0.05, 0.05, 1)
        if phi is None:
            raise ValueError(f"no contact on both rails at y = {y * 1e3:.3f} mm (the wheelset is off the rails or "
                             f"the set-up does not fit the profiles)")
        h = {side: lift(side, phi) for side in ("left", "right")}
        h = {side: 0.5 * (h["left"] + h["right"]) for side in h}
    else:
        phi = 0.0
        h = {side: lift(side, 0.0) for side in ("left", "right")}
        if not all(np.isfinite(v) for v in h.values()):
            raise ValueError(f"no contact on both rails at y = {y * 1e3:.3f} mm")
    out = {}
    for side in ("left", "right"):
        x, Y, Z = placed(side, phi)
        Z = Z + h[side]
        out[side] = (x, Y, Z, _heights(p.rails[side], Y, Z)[1])
    return psi, phi, h, out


def _minima(gap: np.ndarray, window: int) -> list[int]:
    """Indices of the separate minima of the gap: lowest within +-window points, then distinct."""
    g = np.where(np.isfinite(gap), gap, np.inf)
    n = len(g)

    low = minimum_filter1d(g, size=2 * window + 1, mode="nearest")
    cand = np.flatnonzero((g <= low) & np.isfinite(g))
    out: list[int] = []
    for i in cand:  # a flat stretch gives neighbouring equal minima: keep one
        if out and i - out[-1] <= window:
            if g[i] < g[out[-1]]:
                out[-1] = int(i)
            continue
        if 0 < i < n - 1 or n == 1:
            out.append(int(i))
    return out


def _point(p: Pair, side: str, i: int, x, Y, Z, zr, gmin: float) -> ContactPoint:
    w, rail = p.wheels[side], p.rails[side]
    gap = Z - zr
    t = 0.0
    if 0 < i < len(gap) - 1:  # the minimum between the dense points, by the parabola through three of them
        den = gap[i - 1] - 2.0 * gap[i] + gap[i + 1]
        if den > 0:
            t = float(np.clip(0.5 * (gap[i - 1] - gap[i + 1]) / den, -0.5, 0.5))
    j = i + (1 if t > 0 else -1)
    at = (lambda arr: float(arr[i] + abs(t) * (arr[j] - arr[i]))) if t else (lambda arr: float(arr[i]))  # noqa: E731
    Yc = at(Y)
    j0, j1 = max(i - 2, 0), min(i + 2, len(Y) - 1)
    slope = (Z[j1] - Z[j0]) / (Y[j1] - Y[j0])
    angle = math.atan(slope) if side == "right" else math.atan(-slope)
    k = int(np.clip(np.searchsorted(rail.Y, Yc), 1, len(rail.Y) - 1))
    f = (Yc - rail.Y[k - 1]) / (rail.Y[k] - rail.Y[k - 1])
    yf = rail.y_file[k - 1] + f * (rail.y_file[k] - rail.y_file[k - 1])
    zf = rail.z_file[k - 1] + f * (rail.z_file[k] - rail.z_file[k - 1])
    kr = rail.kappa[k - 1] + f * (rail.kappa[k] - rail.kappa[k - 1])
    r = at(w.r)
    return ContactPoint(Yc, at(zr), at(x), float(yf), float(zf), at(w.y_file), r, angle,
                        max(at(gap) - gmin, 0.0), at(w.kappa), math.cos(angle) / r, float(kr))


def _loads(points: list[ContactPoint], s: Setup) -> None:
    """Share the wheel load between the minima by their Hertz stiffness (module docstring); fills the patches."""
    stiff = []
    for c in points:
        A = 0.5 * c.curvature_wheel_longitudinal
        B = 0.5 * (c.curvature_wheel_lateral + c.curvature_rail_lateral)
        c.hertzian = B > 0
        B = max(B, 1e-3 * A)  # conformal: the patch is long laterally; its stiffness is bounded
        stiff.append((A, B, hertz.ellipse(A, B, 1.0, s.young_pa, s.poisson).approach))  # approach = c N^(2/3)
    cos = [math.cos(c.angle_rad) for c in points]

    def force(d):
        return [((max(d - c.gap_m, 0.0) * ck) / st[2]) ** 1.5 for c, ck, st in zip(points, cos, stiff, strict=True)]

    def vertical(d):
        return sum(n * ck for n, ck in zip(force(d), cos, strict=True)) - s.load_n

    hi = 1e-5
    while vertical(hi) < 0:
        hi *= 2
    d = brentq(vertical, 0.0, hi, xtol=1e-13)
    for c, n, (A, B, _) in zip(points, force(d), stiff, strict=True):
        c.normal_force_n = float(n)
        if n > 0 and c.hertzian:
            e = hertz.ellipse(A, B, n, s.young_pa, s.poisson)
            kc = kalker.coefficients(e.a, e.b, s.young_pa, s.poisson)
            c.a_m, c.b_m, c.p0_pa, c.approach_m = e.a, e.b, e.p0, e.approach
            c.c11, c.c22, c.c23, c.c33 = kc.c11, kc.c22, kc.c23, kc.c33
            c.f11_n, c.f22_n, c.f23_nm, c.f33_nm2 = kc.f11, kc.f22, kc.f23, kc.f33


def step(p: Pair, y: float, h_ref: dict | None = None) -> Step:
    """The contact state at lateral displacement y (m); lifts relative to the heights ``h_ref`` (m, per side)."""
    h_ref = h_ref or {"left": 0.0, "right": 0.0}
    psi, phi, h, out = _solve(p, y)
    window = max(int(MINIMUM_WINDOW_M / DENSE_SPACING_M), 1)
    sides = {}
    for side in ("left", "right"):
        x, Y, Z, zr = out[side]
        gap = Z - zr
        gmin = float(np.min(gap))
        cands = [i for i in _minima(gap, window) if gap[i] - gmin < 1e-3]
        pts = [_point(p, side, i, x, Y, Z, zr, gmin) for i in cands]
        g0 = min(c.gap_m for c in pts)
        for c in pts:  # gaps relative to the first contact point, located between the dense points
            c.gap_m -= g0
        _loads(pts, p.setup)
        first = min(pts, key=lambda c: c.gap_m)
        loaded = sorted([c for c in pts if c.normal_force_n > 0 or c is first], key=lambda c: c.y_track_m)
        sides[side] = (loaded, first)
    dr = sides["right"][1].radius_m - sides["left"][1].radius_m
    lift = {side: h[side] - h_ref[side] for side in h}
    return Step(y, psi, phi, 0.5 * (lift["left"] + lift["right"]), dr, sides["left"][0], sides["right"][0],
                lift["left"], lift["right"])


def first_point(st: Step, side: str) -> ContactPoint:
    pts = st.left if side == "left" else st.right
    return min(pts, key=lambda c: c.gap_m)


def table(p: Pair, ys: np.ndarray, progress=None) -> list[Step]:
    """Contact states at the lateral displacements ``ys`` (m, increasing); lift relative to y = 0."""
    _, _, h_ref, _ = _solve(p, 0.0)
    out = []
    for k, y in enumerate(ys):
        out.append(step(p, float(y), h_ref))
        if progress:
            progress(k + 1, len(ys))
    return out


@dataclass(frozen=True)
class Event:
    """A contact jump or a change in the number of patches between two steps; y in m."""

    y_m: float
    side: str
    kind: str
    from_y_wheel_m: float
    to_y_wheel_m: float


def events(p: Pair, steps: list[Step], refine: bool = True) -> list[Event]:
    """Jumps of the first contact point (> JUMP_M on the wheel between neighbouring steps) and the y where a
    second patch appears or goes; located to 1e-6 m by bisection when ``refine``."""
    out = []
    for side in ("left", "right"):
        for s0, s1 in zip(steps[:-1], steps[1:], strict=True):
            a, b = first_point(s0, side).y_wheel_m, first_point(s1, side).y_wheel_m
            n0, n1 = len(getattr(s0, side)), len(getattr(s1, side))
            kinds = []
            if abs(b - a) > max(JUMP_M, JUMP_RATE * abs(s1.y_m - s0.y_m)):
                kinds.append("jump")
            if n0 != n1:
                kinds.append("two_point_begin" if n1 > n0 else "two_point_end")
            for kind in kinds:
                if not refine:
                    out.append(Event(0.5 * (s0.y_m + s1.y_m), side, kind, a, b))
                    continue
                found = _bisect(p, side, kind, s0, s1)
                if found is not None:
                    out.append(Event(found[0], side, kind, found[1], found[2]))
    return sorted(out, key=lambda e: e.y_m)


def _bisect(p: Pair, side: str, kind: str, s0: Step, s1: Step):
    """(y, wheel contact before, after) of the discontinuity between two steps, or None if the first contact
    point moves continuously there."""
    def state(st):
        return (first_point(st, side).y_wheel_m, len(getattr(st, side)))

    lo, hi = s0.y_m, s1.y_m
    a, b = state(s0), state(s1)
    while hi - lo > 1e-6:
        mid = 0.5 * (lo + hi)
        m = state(step(p, mid))
        if kind == "jump":  # follow the half where the point moves more per metre of displacement
            left_rate = abs(m[0] - a[0]) / (mid - lo)
            right_rate = abs(b[0] - m[0]) / (hi - mid)
            if left_rate >= right_rate:
                hi, b = mid, m
            else:
                lo, a = mid, m
        elif m[1] == a[1]:
            lo, a = mid, m
        else:
            hi, b = mid, m
    if kind == "jump" and abs(b[0] - a[0]) <= JUMP_M:
        return None
    return 0.5 * (lo + hi), a[0], b[0]
