"""Folds of a branch from its orbits' speeds (``continuation.folds_of``): real turns of V(a) are folds at the
vertex of V(a), the shooting's noise on a branch vertical in speed is not."""

from __future__ import annotations

import numpy as np
import pytest

from railhunt.solvers.dynamics.continuation import FOLD_DV_MPS, folds_of
from railhunt.solvers.dynamics.cycles import mean_period, section_drift
from railhunt.solvers.dynamics.shooting import OrbitPoint


def _branch(a, v):
    return [OrbitPoint(float(vi), 1.0, float(ai), False, np.ones(1), np.zeros(1)) for ai, vi in zip(a, v, strict=True)]


def test_a_parabolic_fold_is_found_at_its_vertex():
    a = np.linspace(0.2e-3, 6e-3, 25)
    v = 45.10 + 2e3 * (a - 3.3e-3) ** 2           # minimum 45.10 m/s at 3.3 mm, between two orbits
    folds = folds_of(_branch(a, v))
    assert len(folds) == 1
    assert folds[0] == pytest.approx(45.10, abs=1e-9)


def test_noise_on_a_vertical_branch_makes_no_fold():
    rng = np.random.default_rng(0)
    a = np.linspace(0.2e-3, 3e-3, 30)
    v = 30.0 + rng.normal(0, 3e-6, a.size) + 1e-5 * np.sin(a * 2e3)   # V constant to 1e-5 m/s, as measured
    assert folds_of(_branch(a, v)) == []
    # the same speeds, without the filter, turn back and forth many times
    assert np.sum(np.diff(np.sign(np.diff(v))) != 0) > 5


def test_two_folds_and_a_shallow_wiggle_between_them():
    # down from the Hopf point to a fold, up to a second fold, down again; a 0.3 mm/s wiggle on the way up
    a = np.linspace(0.2e-3, 8e-3, 79)
    v = 49.7 - 0.4 * np.sin(np.pi * (a - 0.2e-3) / 4e-3) + 3e-4 * np.sin(a * 4e4)
    folds = folds_of(_branch(a, v))
    assert len(folds) == 2
    assert folds[0] == pytest.approx(49.3, abs=2e-3)
    assert folds[1] == pytest.approx(50.1, abs=2e-3)
    assert 3e-4 < FOLD_DV_MPS


def test_an_arclength_turn_in_amplitude_takes_the_extreme_orbit():
    # amplitude turning back at the extreme orbit (pseudo-arclength past an amplitude fold): no parabola in a
    a = [1e-3, 2e-3, 3e-3, 2.5e-3, 2e-3]
    v = [47.5, 47.45, 47.40, 47.42, 47.5]
    assert folds_of(_branch(a, v)) == [47.40]


def test_a_kink_at_the_flange_is_a_fold_at_the_extreme_orbit():
    # the vehicle's (9.12e5, 5.84e5) branch: flat on the tread, then steeply up in flange contact
    a = [5.825e-3, 6.825e-3, 7.825e-3, 8.010e-3, 8.060e-3]
    v = [30.7683, 30.7645, 30.7644, 30.9949, 31.0615]
    assert folds_of(_branch(a, v)) == [30.7644]


def test_a_subcritical_branch_that_stops_on_stable_tread_cycles_short_of_the_flange_asks_the_ramp(monkeypatch):
    """A subcritical branch that folds and ends, its steps run out, on stable cycles below the flange clearance
    does not give the nonlinear critical speed by itself: a flange-hunting cycle may reach far lower (Table 4-3's
    (2.85e6, 5.84e5) vehicle cell), so the ramp runs and the lower speed is the answer; once the branch has
    reached the flange, its lowest stable cycle is the answer and no ramp runs."""
    from types import SimpleNamespace

    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics import nonlinear as nl
    from railhunt.solvers.dynamics.continuation import Branch
    from railhunt.solvers.dynamics.nonlinear_speed import nonlinear_speed

    m = load_model("wheelset")
    p = m.p_default
    yfc = m.flange_clearance(p)
    ramps, dwells = [], [None, 60.0]

    def fake_ramp(model, p, u, v_start, rate_mps2, dwell_s=None, progress=None):
        ramps.append(v_start)
        assert dwell_s == dwells[len(ramps) - 1]
        return SimpleNamespace(critical_speed_mps=40.0, status="oscillation died", wheelset="wheelset 1")

    monkeypatch.setattr(nl, "ramp_method", fake_ramp)

    def branch(amplitudes, speeds, stable):
        b = Branch(m.name, 45.0, "subcritical", folds_mps=[min(speeds)], left_range=False)
        b.points = [OrbitPoint(v, 0.5, a, s, np.ones(2), np.zeros(m.nx))
                    for a, v, s in zip(amplitudes, speeds, stable, strict=True)]
        b.nonlinear_critical_speed_mps = min(v for v, s in zip(speeds, stable, strict=True) if s)
        return b

    tread = branch([1e-3, 2e-3, 3e-3], [44.9, 44.8, 44.85], [False, True, True])
    assert nonlinear_speed(m, p, m.u_default, tread, 45.0) == (40.0, "ramp", "oscillation died")
    assert ramps == [pytest.approx(1.3 * 45.0)]
    # the dwell is the caller's (``--ramp-dwell``, the study option ``dwell_s``), passed through to the ramp
    assert nonlinear_speed(m, p, m.u_default, tread, 45.0, dwell_s=60.0)[:2] == (40.0, "ramp")
    ramps.pop()
    flange = branch([4e-3, yfc + 5e-5, yfc + 1e-4], [44.9, 44.7, 45.5], [False, True, True])
    v, how, _ = nonlinear_speed(m, p, m.u_default, flange, 45.0)
    assert (v, how) == (44.7, "continuation") and len(ramps) == 1


def test_a_branch_from_a_simulated_cycle_that_folds_gives_its_fold_without_the_ramp(monkeypatch):
    """A branch followed down from a simulated flange cycle (``start=``) that turns back at a fold and goes on,
    unstable, gives the speed down to which that hunting lasts by itself, its lowest stable cycle; the ramp does
    not run (on the vehicle it would take minutes and answer for a different motion)."""
    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics import nonlinear as nl
    from railhunt.solvers.dynamics.continuation import Branch
    from railhunt.solvers.dynamics.nonlinear_speed import nonlinear_speed

    def no_ramp(*args, **kwargs):
        raise AssertionError("the ramp ran")

    monkeypatch.setattr(nl, "ramp_method", no_ramp)
    m = load_model("wheelset")
    yfc = m.flange_clearance(m.p_default)
    b = Branch(m.name, 45.0, "unknown", origin="run", folds_mps=[41.2], left_range=False)
    b.points = [OrbitPoint(v, 0.5, yfc + da, s, np.ones(2), np.zeros(m.nx))
                for v, da, s in [(48.0, 2e-4, True), (44.0, 1e-4, True), (41.3, 0.0, True), (42.0, -5e-4, False)]]
    b.nonlinear_critical_speed_mps = 41.3
    v, how, status = nonlinear_speed(m, m.p_default, m.u_default, b, 45.0)
    assert (v, how) == (41.3, "continuation") and "decays at 40.887 m/s" in status


def test_a_fold_below_which_a_run_keeps_hunting_hands_over_to_the_ramp_from_that_run(monkeypatch):
    """A fold ends one branch of cycles; where a run from the lowest stable cycle just below the fold settles onto
    another cycle instead of decaying (the coach: both bogies hunt on the branch from 40 m/s, which folds at 39.80
    m/s, and below it the rear bogie alone keeps hunting), the hunting goes on below the fold: the ramp from that
    run's end gives the answer."""
    from types import SimpleNamespace

    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics import nonlinear as nl
    from railhunt.solvers.dynamics.continuation import Branch
    from railhunt.solvers.dynamics.nonlinear_speed import nonlinear_speed

    m = load_model("wheelset")
    b = Branch(m.name, 45.0, "unknown", origin="run", folds_mps=[41.2], left_range=False)
    b.points = [OrbitPoint(v, 0.5, 8e-3, s, np.ones(2), np.full(m.nx, k))
                for k, (v, s) in enumerate([(44.0, True), (41.3, True), (42.0, False)])]
    b.nonlinear_critical_speed_mps = 41.3
    end = np.full(m.nx, 7.0)
    seen = {}

    def hunting(model, p, u, t_end=None, x0=None, **kw):
        seen["classify"] = (model.speed_of(p), x0[0], t_end)
        return SimpleNamespace(verdict="sustained", wheelset="wheelset 1", end_state=end)

    def ramp(model, p, u, v_start, rate_mps2, dwell_s=None, progress=None, x_start=None):
        seen["ramp"] = (v_start, x_start)
        return SimpleNamespace(critical_speed_mps=39.0, status="oscillation died", wheelset="wheelset 1")

    monkeypatch.setattr(nl, "classify", hunting)
    monkeypatch.setattr(nl, "ramp_method", ramp)
    v, how, status = nonlinear_speed(m, m.p_default, m.u_default, b, 45.0)
    assert (v, how) == (39.0, "ramp") and "keeps hunting at 40.887 m/s" in status
    assert seen["classify"] == (pytest.approx(40.887), 1.0, 60.0)   # from the lowest stable cycle (x0 = 1)
    assert seen["ramp"][0] == pytest.approx(40.887) and seen["ramp"][1] is end


def test_a_grazing_end_is_where_the_squared_contact_time_extrapolates_to_zero():
    """Near a grazing-sliding bifurcation a wheel's time on the two-point boundary goes as the square root of the
    distance in speed (``grazing_speed``): from two orbits of t = sqrt(c (V - V_g)) the extrapolation gives V_g;
    the wheelset whose contact falls decides, and without falling contact there is no estimate."""
    from railhunt.solvers.dynamics.continuation import grazing_speed

    def orbit(v, contact):
        return OrbitPoint(v, 0.25, 8.1e-3, True, np.ones(2), np.zeros(1), contact_s=np.array(contact))

    def t(v, vg, c=4e-6):
        return np.sqrt(c * (v - vg))

    before = orbit(44.0, [t(44.0, 42.5), 0.010, 0.0])
    after = orbit(43.5, [t(43.5, 42.5), 0.011, 0.0])   # the second wheelset's contact grows: not ending
    assert grazing_speed(before, after) == pytest.approx(42.5, abs=1e-9)
    # two wheelsets' contacts falling: the one that vanishes first on the way down
    two = grazing_speed(orbit(44.0, [t(44.0, 42.5), t(44.0, 41.0)]), orbit(43.5, [t(43.5, 42.5), t(43.5, 41.0)]))
    assert two == pytest.approx(42.5, abs=1e-9)
    assert grazing_speed(orbit(44.0, [0.01, 0.0]), orbit(43.5, [0.011, 0.0])) is None
    assert grazing_speed(OrbitPoint(44.0, 0.25, 8e-3, True, np.ones(2), np.zeros(1)), after) is None


def test_a_grazing_is_located_by_the_square_root_law_with_its_next_term_through_three_orbits():
    """Far from the grazing t^2 = a (V - V_g) + b (V - V_g)^2: through three orbits the parabola gives V_g exactly
    where the line through the last two misses it (as on the vehicle, 10-20 ms from the grazing); an earlier
    orbit whose contact is not larger, or a parabola without a root beyond the last orbit, leaves the line's
    estimate."""
    from railhunt.solvers.dynamics.continuation import grazing_speed

    def orbit(v, t):
        return OrbitPoint(v, 0.25, 8.1e-3, True, np.ones(2), np.zeros(1), contact_s=np.array([t, 0.0]))

    def t(v, vg=37.2, a=2e-4, b=3e-5):   # s, from t^2 in s^2
        return np.sqrt(a * (v - vg) - b * (v - vg) ** 2)

    pts = [orbit(v, t(v)) for v in (39.6, 38.6, 37.6)]
    line = grazing_speed(pts[1], pts[2])
    assert abs(line - 37.2) > 0.05                                   # the law alone is rough this far out
    assert grazing_speed(pts[1], pts[2], pts[0]) == pytest.approx(37.2, abs=1e-9)
    flat = orbit(39.6, t(38.6))                                      # earlier contact not larger: the line
    assert grazing_speed(pts[1], pts[2], flat) == pytest.approx(line, abs=1e-12)
    up = [orbit(v, np.sqrt(2e-4 * (v - 37.2) + 4e-4 * (v - 37.2) ** 2)) for v in (39.6, 38.6, 37.6)]
    assert grazing_speed(up[1], up[2], up[0]) == pytest.approx(37.2, abs=1e-9)   # other curvature, same V_g
    sqrt_law = [orbit(v, np.sqrt(4e-6 * (v - 42.5))) for v in (44.5, 44.0, 43.5)]
    assert grazing_speed(sqrt_law[1], sqrt_law[2], sqrt_law[0]) == pytest.approx(42.5, abs=1e-9)


def test_a_branch_from_a_run_that_ends_at_a_grazing_gives_the_grazing_speed(monkeypatch):
    """A branch from a simulated cycle, stable down to where its flange contact vanishes, gives that grazing speed
    as the speed down to which the hunting lasts; the ramp does not run."""
    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics import nonlinear as nl
    from railhunt.solvers.dynamics.continuation import Branch
    from railhunt.solvers.dynamics.nonlinear_speed import nonlinear_speed

    monkeypatch.setattr(nl, "ramp_method", lambda *a, **k: (_ for _ in ()).throw(AssertionError("the ramp ran")))
    m = load_model("wheelset")
    b = Branch(m.name, 45.0, "unknown", origin="run", left_range=False, grazing_mps=42.5, ends_at_grazing=True)
    b.points = [OrbitPoint(v, 0.25, 8.1e-3, True, np.ones(2), np.zeros(m.nx)) for v in (45.0, 44.0, 43.1)]
    b.nonlinear_critical_speed_mps = 43.1
    assert nonlinear_speed(m, m.p_default, m.u_default, b, 45.0) == (42.5, "continuation", b.status)


def test_the_parabolic_predictor_beats_the_tangent_on_a_curved_branch():
    """``_predictor``: on a branch that curves (a circle of radius 1 in two unknowns), the parabola through the
    last three orbits in chord length guesses the next with the extrapolation error of a parabola,
    |z'''| ds (2 ds) (3 ds) / 6 = ds^3, where the tangent step's is ds^2/2."""
    from railhunt.solvers.dynamics.continuation import _predictor

    def on_circle(s):
        return np.array([np.cos(s), np.sin(s)])

    ds = 0.1
    zs = [on_circle(s) for s in (0.0, ds, 2 * ds)]
    tangent = np.array([-np.sin(2 * ds), np.cos(2 * ds)])
    truth = on_circle(3 * ds)
    e_tan = np.linalg.norm(_predictor(zs[-1:], ds, tangent) - truth)
    e_par = np.linalg.norm(_predictor(zs, ds, tangent) - truth)
    assert e_tan == pytest.approx(ds ** 2 / 2, rel=0.01)
    assert e_par == pytest.approx(ds ** 3, rel=0.1)


def test_the_period_of_a_run_is_not_fooled_by_flange_bounces():
    """In flange contact the wheel bounces off the flange and its lateral rate changes sign several times a
    period; the period (s) comes from the displacement's rising crossings through its mean, with hysteresis, so a
    bounce near each turning point (three falls of the rate through zero a period, as measured on Table 4-3's
    (2.85e6, 1.84e6) vehicle cell at 52 m/s) leaves it exact."""

    T = 0.23
    t = np.arange(0.0, 10.0, 1e-4)
    y = 8e-3 * np.sin(2 * np.pi * t / T) + 4e-4 * np.sin(2 * np.pi * 11 * t / T)
    yd = np.gradient(y, t)
    falls = np.flatnonzero((yd[:-1] > 0) & (yd[1:] <= 0))
    assert np.mean(np.diff(t[falls])) < 0.5 * T          # the rate's zeros would give a third of the period or so
    assert mean_period(t, y) == pytest.approx(T, rel=1e-5)
    assert mean_period(t, np.zeros_like(t)) is None     # no oscillation
    assert mean_period(t[:4000], y[:4000]) is None       # fewer than five periods in the second half


def test_the_section_drift_of_a_run_is_its_state_change_from_one_period_to_the_next():
    """A spiral x = (e^-at sin wt, e^-at cos wt) crosses the section x0 = 0 upwards once a period; between the
    last two crossings its state (0, e^-at) has changed by e^-at (1 - e^-aT) at the earlier one, and a circle's
    not at all."""

    a, w = 0.2, 2 * np.pi / 0.25
    t = np.arange(0.0, 3.0, 1e-5)
    X = np.exp(-a * t)[:, None] * np.column_stack([np.sin(w * t), np.cos(w * t)])
    up = np.flatnonzero((X[:-1, 0] < 0) & (X[1:, 0] >= 0))
    t1 = t[up[-2]]
    assert section_drift(t, X, 0, 0.0, rising=True) == pytest.approx(np.exp(-a * t1) * (1 - np.exp(-a * 0.25)),
                                                                      rel=1e-3)
    periodic = np.column_stack([np.sin(w * t), np.cos(w * t)])
    assert section_drift(t, periodic, 0, 0.0, rising=True) < 1e-8     # a settled cycle comes back to itself
    assert section_drift(t[:100], X[:100], 0, 0.0, rising=True) == np.inf
