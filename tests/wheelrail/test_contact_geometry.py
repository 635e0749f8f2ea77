"""Contact geometry of profile pairs against cases with known answers, Hertz against closed forms and the
classical table, Kalker's coefficients against his table and its limits."""

from __future__ import annotations

import math

import numpy as np
import pytest
from profile_shapes import circular_rail, cone_wheel, flanged_wheel, hyperbolic_offset, hyperbolic_rail

from railhunt.solvers.wheelrail import contact_geometry as cg
from railhunt.solvers.wheelrail import hertz, kalker
from railhunt.solvers.wheelrail import profile_io as pi


@pytest.fixture(scope="module")
def s1002_uic60():
    w, r = pi.load("S1002", "wheel"), pi.load("UIC60", "rail")
    p = cg.pair(w, w, r, r, cg.Setup())
    ys = np.arange(-10e-3, 10.0001e-3, 0.25e-3)
    return p, ys, cg.table(p, ys)


def test_symmetric_pair_gives_antisymmetric_delta_r_and_roll(s1002_uic60):
    _, ys, steps = s1002_uic60
    dr = np.array([s.delta_r_m for s in steps])
    roll = np.array([s.roll_rad for s in steps])
    lift = np.array([s.lift_m for s in steps])
    np.testing.assert_allclose(dr, -dr[::-1], atol=1e-8)
    np.testing.assert_allclose(roll, -roll[::-1], atol=1e-9)
    np.testing.assert_allclose(lift, lift[::-1], atol=1e-8)
    centred = steps[len(steps) // 2]
    assert abs(centred.y_m) < 1e-12 and abs(centred.delta_r_m) < 1e-9 and abs(centred.roll_rad) < 1e-9
    # mirror: the left wheel at -y is the right wheel at +y
    for a, b in zip(steps, steps[::-1], strict=True):
        ra, lb = cg.first_point(a, "right"), cg.first_point(b, "left")
        assert abs(ra.y_wheel_m - lb.y_wheel_m) < 1e-7 and abs(ra.angle_rad - lb.angle_rad) < 1e-6


def test_rigid_wheelset_touches_both_rails_and_shares_the_load(s1002_uic60):
    p, _, steps = s1002_uic60
    for s in steps[::8]:
        for side in ("left", "right"):
            pts = getattr(s, side)
            assert min(c.gap_m for c in pts) == pytest.approx(0.0, abs=1e-12)
            vertical = sum(c.normal_force_n * math.cos(c.angle_rad) for c in pts)
            assert vertical == pytest.approx(p.setup.load_n, rel=1e-6)


def test_wheel_climbs_the_flange_with_roll_and_lift(s1002_uic60):
    _, ys, steps = s1002_uic60
    far = steps[-1]
    assert far.lift_m > 3e-3 and far.roll_rad > 5e-3
    assert math.degrees(cg.first_point(far, "right").angle_rad) > 40  # flange contact on the right wheel


def test_pure_cone_without_roll_gives_delta_r_2_lambda_y_and_its_angle():
    lam = 0.05
    w, r = cone_wheel(lam, flange_m=0.045), circular_rail(0.3)
    p = cg.pair(w, w, r, r, cg.Setup(inclination=0.0, roll=False))
    for y in np.linspace(-8e-3, 8e-3, 17):
        s = cg.step(p, float(y))
        assert s.delta_r_m == pytest.approx(2 * lam * y, abs=1e-7)
        for side in ("left", "right"):
            assert cg.first_point(s, side).angle_rad == pytest.approx(math.atan(lam), abs=2e-4)


def test_thesis_new_wheel_on_a_knife_edge_rail_follows_the_closed_form():
    """1:8 tread to the flange clearance 8 mm, then the 70 degree flank (thesis 2.1, `rolling_radius.m` beyond its
    two-point band) on a rail with a 0.02 mm apex; wheels lowered without roll, the apex under the taping lines."""
    lam, yfc, flank = 0.125, 0.008, 2.748
    apex, steep = 2e-5, 30.0
    w, r = flanged_wheel(lam, yfc, flank), hyperbolic_rail(apex, steep)
    z_g = -0.014
    y_gauge = -math.sqrt(((-z_g / steep) + apex * steep) ** 2 - (apex * steep) ** 2)
    setup = cg.Setup(inclination=0.0, roll=False, gauge_m=2 * (0.75 + y_gauge))
    p = cg.pair(w, w, r, r, setup)

    def radius(u):  # rolling radius rise at excursion u towards the flange
        return lam * u if u <= yfc else lam * yfc + flank * (u - yfc)

    for y in np.linspace(-0.0115, 0.0115, 47):
        s = cg.step(p, float(y))
        closed = radius(y) - radius(-y)
        if abs(abs(y) - yfc) < 6e-4:
            continue  # the profile's 0.4 mm rounding of the kink
        # the contact sits off the apex by the rail's own slope offset
        # (2e-7 m: the contact point is interpolated between dense profile points 0.02 mm apart)
        tol = 2e-7 if abs(y) < yfc else flank * hyperbolic_offset(apex, steep, flank) + 2e-6
        assert s.delta_r_m == pytest.approx(closed, abs=tol), y


def test_yaw_changes_the_cross_section_evenly_and_moves_the_contact_along_x():
    w, r = pi.load("S1002", "wheel"), pi.load("UIC60", "rail")
    plus = cg.pair(w, w, r, r, cg.Setup(yaw_per_m=2.4))
    minus = cg.pair(w, w, r, r, cg.Setup(yaw_per_m=-2.4))
    none = cg.pair(w, w, r, r, cg.Setup())
    for y in (3e-3, 6e-3, 8e-3):
        a, b, c = cg.step(plus, y), cg.step(minus, y), cg.step(none, y)
        assert a.delta_r_m == pytest.approx(b.delta_r_m, abs=1e-9)
        pa, pb = cg.first_point(a, "right"), cg.first_point(b, "right")
        assert pa.x_track_m == pytest.approx(-pb.x_track_m, abs=1e-9)
        assert cg.first_point(c, "right").x_track_m == pytest.approx(0.0, abs=1e-12)
    # in flange contact (about 55 degrees) the yawed right wheel touches ahead of its axle by r tan(delta) tan(psi)
    # (delta measured in the wheelset, which rolls by about 9 mrad: a few per cent)
    s = cg.step(plus, 8e-3)
    pt = cg.first_point(s, "right")
    expected = pt.radius_m * math.tan(pt.angle_rad) * math.tan(s.yaw_rad)
    assert pt.x_track_m - (-0.75 * math.sin(s.yaw_rad)) == pytest.approx(expected, rel=0.08)


def test_contact_jumps_are_stable_under_resampling():
    """S1002/UIC60: the jumps located on profiles resampled at 0.1 mm and 0.5 mm agree within 0.2 mm."""
    w, r = pi.load("S1002", "wheel"), pi.load("UIC60", "rail")
    ys = np.arange(-9e-3, 9.0001e-3, 0.2e-3)
    found = {}
    for h in (1e-4, 5e-4):
        ww, rr = pi.resample(w, h), pi.resample(r, h)
        p = cg.pair(ww, ww, rr, rr, cg.Setup())
        found[h] = [e for e in cg.events(p, cg.table(p, ys)) if e.kind == "jump" and e.side == "right"]
    assert len(found[1e-4]) == len(found[5e-4]) >= 2
    for a, b in zip(found[1e-4], found[5e-4], strict=True):
        assert abs(a.y_m - b.y_m) < 2e-4


def test_hertz_circle_of_two_crossed_equal_cylinders():
    """Crossed cylinders of equal radius R touch as a sphere on a plane: a = (3 N R / (4 E*))^(1/3)."""
    R, N, E, nu = 0.46, 1e4, 2.1e11, 0.28
    es = hertz.contact_modulus(E, nu)
    e = hertz.ellipse(1 / (2 * R), 1 / (2 * R), N, E, nu)
    a = (3 * N * R / (4 * es)) ** (1 / 3)
    assert e.a == pytest.approx(a, rel=1e-9) and e.b == pytest.approx(a, rel=1e-9)
    assert e.p0 == pytest.approx(3 * N / (2 * math.pi * a * a), rel=1e-9)
    assert e.approach == pytest.approx(a * a / R, rel=1e-9)
    near = hertz.ellipse(1 / (2 * R), 1 / (2 * R) * (1 + 1e-6), N, E, nu)  # the elliptic branch meets the circle
    assert near.a == pytest.approx(a, rel=1e-5) and near.approach == pytest.approx(a * a / R, rel=1e-5)


@pytest.mark.parametrize("theta_deg, m, n", [(30, 2.731, 0.493), (40, 2.136, 0.567), (50, 1.754, 0.641),
                                             (60, 1.486, 0.717), (80, 1.128, 0.893)])
def test_hertz_against_the_classical_m_n_table(theta_deg, m, n):
    """Timoshenko and Goodier, *Theory of Elasticity* (1951), section 140: a = m (3 N / (4 E* (A+B)))^(1/3),
    b = n (...), cos(theta) = (B - A) / (A + B)."""
    t = math.radians(theta_deg)
    A = 1.0
    B = A * (1 + math.cos(t)) / (1 - math.cos(t))
    N, E, nu = 5e4, 2.1e11, 0.3
    e = hertz.ellipse(A, B, N, E, nu)
    base = (3 * N / (4 * hertz.contact_modulus(E, nu) * (A + B))) ** (1 / 3)
    assert e.a / base == pytest.approx(m, rel=2e-3)
    assert e.b / base == pytest.approx(n, rel=2e-3)


def test_hertz_rejects_conformal_curvatures():
    with pytest.raises(ValueError, match="positive relative curvatures"):
        hertz.ellipse(1.0, -0.5, 1e4)


def test_kalker_coefficients_at_a_circle_are_his_table_values():
    c, clamped = kalker.coefficients_c(1.0, 0.25)
    np.testing.assert_allclose(c, [4.12, 3.67, 1.47, 1.19], rtol=1e-12)
    c0, _ = kalker.coefficients_c(1.0, 0.0)
    np.testing.assert_allclose(c0, [3.40, 3.40, 1.33, 1.21], rtol=1e-12)
    assert not clamped


def test_kalker_table_limits():
    """nu = 0 makes longitudinal and lateral creep alike (C11 = C22 on every row); a patch narrow in the rolling
    direction tends to C11 -> pi^2 / (4 (1 - nu)), C22 -> pi^2 / 4 (Kalker 1967)."""
    ab, vals = kalker.table()
    np.testing.assert_allclose(vals[:, 0, 0], vals[:, 1, 0])
    for nu in (0.0, 0.25, 0.5):
        c, _ = kalker.coefficients_c(0.1, nu)
        assert c[0] == pytest.approx(math.pi**2 / (4 * (1 - nu)), rel=0.05)
        assert c[1] == pytest.approx(math.pi**2 / 4, rel=0.05)
    # nu = 0.28 lies between the 0.25 and 0.5 columns
    for g in (0.3, 1.0, 3.0):
        lo, hi, mid = (kalker.coefficients_c(g, nu)[0] for nu in (0.25, 0.5, 0.28))
        assert np.all(np.minimum(lo, hi) <= mid + 1e-12) and np.all(mid <= np.maximum(lo, hi) + 1e-12)
    assert kalker.coefficients_c(20.0)[1]


def test_creep_coefficients_scale_with_the_patch():
    a, b, E, nu = 6e-3, 4e-3, 2.1e11, 0.28
    k = kalker.coefficients(a, b, E, nu)
    G = E / (2 * (1 + nu))
    assert k.f11 == pytest.approx(G * a * b * k.c11) and k.f33 == pytest.approx(G * (a * b) ** 2 * k.c33)
    assert k.f23 == pytest.approx(G * (a * b) ** 1.5 * k.c23)
