"""Periodic-orbit continuation: Hopf end, criticality, Floquet stability, cross-check by long simulation."""

import numpy as np
import pytest

from railhunt.solvers.dynamics.continuation import continue_orbits
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.cycles import cycle_from_run
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.studies.tables import uniform_inputs

#: every test here runs the nonlinear analyses (tens of seconds): CI runs them, the fast subset does not
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def branch(ws):
    # thesis Figure 2-32: K_PX = 2.85e4, K_PY = 5.84e6 -- limit cycles inside the tread region
    return continue_orbits(ws, u=uniform_inputs(ws, 2.85e4, 5.84e6), n_points=6, ds=1e-2, amplitude0=3e-4)


def test_branch_starts_at_the_linear_hopf_point(ws, branch):
    vc = critical_speeds(ws, u=uniform_inputs(ws, 2.85e4, 5.84e6), v_max=200).critical_speed_mps
    assert branch.hopf_speed_mps == pytest.approx(vc, abs=1e-6)
    first = branch.points[0]
    assert abs(first.speed_mps - vc) / vc < 0.02          # 0.3 mm orbit, close to the Hopf point
    lam_period = first.period_s
    assert 2 * np.pi / lam_period == pytest.approx(2 * np.pi * 9.6, rel=0.2)  # about the hunting frequency


def test_supercritical_with_stable_growing_cycles(branch):
    assert branch.hopf == "supercritical"
    V = [q.speed_mps for q in branch.points]
    A = [q.amplitude_m for q in branch.points]
    assert all(np.diff(V) > 0) and all(np.diff(A) > 0)
    assert all(q.stable for q in branch.points)
    # the trivial Floquet multiplier is 1
    assert all(np.min(np.abs(q.multipliers - 1)) < 1e-5 for q in branch.points)
    assert branch.nonlinear_critical_speed_mps == pytest.approx(branch.points[0].speed_mps)


def test_branch_agrees_with_a_long_simulation(ws, branch):
    q = branch.points[-1]
    p = ws.parameters(V=q.speed_mps)
    u = uniform_inputs(ws, 2.85e4, 5.84e6)
    x0 = q.x0 * np.array([1.3, 1.3, 1.3, 1.3, 1, 1])  # start off the cycle; a stable cycle attracts it
    r = simulate(ws, p, x0=x0, t_end=30.0, inputs=u)
    amp_sim = np.abs(r.state("y_w1")[-2000:]).max()
    assert amp_sim == pytest.approx(q.amplitude_m, rel=0.05)


def test_bifurcation_command_reports_both_speeds_and_the_hopf_type(capsys):
    """Constant-conicity wheelset: creep saturation makes the Hopf subcritical; the branch reaches the flange
    without a fold, so the command takes the nonlinear speed from the ramp method and says so."""
    import json

    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics.critical import critical_speeds
    from railhunt.tools.cli import main

    assert main(["bifurcation", "--model", "wheelset_conical", "--points", "6", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    m = load_model("wheelset_conical")
    vc = critical_speeds(m, m.p_default, m.u_default).critical_speed_mps
    assert out["linear_critical_speed_mps"] == pytest.approx(vc, rel=1e-6)
    assert out["hopf"] == "subcritical" and out["folds_mps"] == []
    assert all(q["speed_mps"] < vc and not q["stable"] for q in out["branch"])   # unstable, bending back
    assert out["nonlinear_method"].startswith("ramp")
    assert 0.9 * vc < out["nonlinear_critical_speed_mps"] < vc


@pytest.mark.slow
def test_new_wheel_branch_folds_where_the_ramp_says_and_continues_through_two_point_contact():
    """The thesis wheelset: a subcritical Hopf whose branch stands almost vertical on the 1:8 cone (amplitude
    steps), folds, and goes on through two-point contact (pseudo-arclength with saltation matrices).  The fold is
    the nonlinear critical speed: it must agree with the ramp method (itself bisected to 1 %) within 2 %, and the
    orbits beyond the flange clearance must be genuine: stable, in two-point contact, periodic in a long run."""
    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics.nonlinear import ramp_method

    m = load_model("wheelset")
    p, u = m.p_default, m.u_default
    b = continue_orbits(m, p, u, n_points=14, parametrisation="amplitude", da_max=1e-3)
    assert b.hopf == "subcritical" and b.folds_mps, b.status
    ramp = ramp_method(m, p, u, v_start=1.3 * b.hopf_speed_mps, rate_mps2=0.05).critical_speed_mps
    assert b.folds_mps[0] == pytest.approx(ramp, rel=0.02)
    assert b.folds_mps[0] < b.hopf_speed_mps
    yfc = m.flange_clearance(p)
    beyond = [q for q in b.points if q.amplitude_m > yfc]
    assert len(beyond) >= 2 and all(q.stable for q in beyond)
    # a long run from the last orbit stays on it: amplitude and period within 1 %
    q = beyond[-1]
    pv = m.parameters(V=q.speed_mps)
    r = simulate(m, pv, x0=q.x0, t_end=20 * q.period_s, dt_out=q.period_s / 400)
    lead = m.structure.wheelsets[0]
    y = r.x[:, lead.lateral]
    regimes = r.y[:, lead.regime_output]
    assert np.any(regimes == 1) or np.any(regimes == 3)          # the orbit is in two-point contact
    last = r.t > r.t[-1] - 5 * q.period_s
    amp = np.abs(y[last] - np.median(y[last])).max()
    assert amp == pytest.approx(q.amplitude_m, rel=0.01)
    ups = np.flatnonzero((y[:-1] < np.median(y)) & (y[1:] >= np.median(y)))
    period = np.diff(r.t[ups][-6:]).mean()
    assert period == pytest.approx(q.period_s, rel=0.01)
    # the same branch started from the other end: the flange-hunting cycle a run at 48 m/s settles on, followed
    # down in speed, reaches the Hopf branch's lowest stable cycles (two descriptions, one answer)
    s = continue_orbits(m, p, u, n_points=20, ds=0.05, start=(m.initial_state(), 48.0), monodromy="differences")
    assert s.points[0].amplitude_m > yfc and all(q.stable for q in s.points[:8])
    assert s.nonlinear_critical_speed_mps == pytest.approx(b.folds_mps[0], rel=0.005)
    assert all(q.amplitude_m > 0.5 * yfc for q in s.points)      # never on the equilibrium


def test_secondary_bifurcations_from_the_multipliers():
    from railhunt.solvers.dynamics.continuation import secondary_bifurcations
    from railhunt.solvers.dynamics.shooting import MULTIPLIER_TOL, OrbitPoint

    def orbit(mult, source="sensitivities"):
        return OrbitPoint(1.0, 1.0, 1e-3, False, np.array(mult), np.zeros(1), MULTIPLIER_TOL[source])

    trivial = [1.0]
    inside = orbit(trivial + [0.5, -0.9, 0.3 + 0.4j, 0.3 - 0.4j])
    doubled = orbit(trivial + [0.5, -1.1, 0.3 + 0.4j, 0.3 - 0.4j])      # a real multiplier through -1
    torus = orbit(trivial + [0.5, -0.9, 0.8 + 0.7j, 0.8 - 0.7j])        # a complex pair through |mu| = 1
    fold = orbit(trivial + [1.2, -0.9, 0.3 + 0.4j, 0.3 - 0.4j])         # through +1: a fold, neither
    assert secondary_bifurcations(inside, doubled) == ["period_doubling"]
    assert secondary_bifurcations(inside, torus) == ["torus"]
    assert secondary_bifurcations(torus, inside) == ["torus"]
    assert secondary_bifurcations(inside, fold) == []
    assert secondary_bifurcations(inside, inside) == []
    # a pair 1e-3 either side of the circle: a crossing for sensitivities, noise for differences of the flow
    r = 0.001
    near_in = [1.0, 0.5, (1 - r) * np.exp(0.7j), (1 - r) * np.exp(-0.7j)]
    near_out = [1.0, 0.5, (1 + r) * np.exp(0.7j), (1 + r) * np.exp(-0.7j)]
    assert secondary_bifurcations(orbit(near_in), orbit(near_out)) == ["torus"]
    assert secondary_bifurcations(orbit(near_in, "differences"), orbit(near_out, "differences")) == []


@pytest.fixture(scope="module")
def conical():
    from railhunt.solvers import load_model

    m = load_model("wheelset_conical")
    return m, continue_orbits(m, m.p_default, m.u_default, n_points=16, parametrisation="amplitude", da_max=1e-3)


def test_conical_wheelset_folds_where_the_ramp_says_beyond_its_subcritical_hopf(conical):
    """The constant-conicity wheelset has no flange: its subcritical branch bends back in speed on the cone
    until creep saturation turns it; the fold by amplitude continuation and the ramp method's
    speed (bisected to 1 %) are independent answers to the same question and must agree within 2 %."""
    from railhunt.solvers.dynamics.nonlinear import ramp_method

    m, b = conical
    assert b.hopf == "subcritical" and b.folds_mps, b.status
    assert b.folds_mps[0] < b.hopf_speed_mps
    ramp = ramp_method(m, m.p_default, m.u_default, v_start=1.3 * b.hopf_speed_mps, rate_mps2=0.05)
    assert b.folds_mps[0] == pytest.approx(ramp.critical_speed_mps, rel=0.02)
    # beyond the fold the cycles are stable, before it unstable
    i = int(np.argmin([q.speed_mps for q in b.points]))
    assert not b.points[max(i - 1, 0)].stable and all(q.stable for q in b.points[i + 1:])


def test_an_unstable_orbit_is_a_saddle_that_a_simulation_follows_and_leaves_at_its_multiplier(conical):
    """An unstable cycle of the conical wheelset's subcritical branch (before the fold): a simulation started on
    it stays on it (amplitude and period within 1 % for 50 periods), while starts 2 % larger and 2 % smaller leave
    it, one growing and one decaying, their amplitude deviation multiplied by about mu**N after N periods, mu the
    orbit's largest Floquet multiplier (the others are the trivial 1 and contracting ones: a saddle)."""
    m, b = conical
    unstable = [q for q in b.points if not q.stable]
    q = max(unstable, key=lambda q: np.abs(q.multipliers).max())
    mu = np.sort(np.abs(q.multipliers))[::-1]
    assert mu[0] > 1.002 and abs(mu[1] - 1) < 1e-4 and mu[2] < 1     # one unstable direction, the trivial one
    p = m.p_default.copy()
    p[m.speed_index] = q.speed_mps
    lead = m.structure.wheelsets[0]

    def envelope(scale, periods):
        r = simulate(m, p, x0=q.x0 * scale, t_end=periods * q.period_s, dt_out=q.period_s / 200, inputs=m.u_default)
        y = r.x[:, lead.lateral]
        k = np.minimum((r.t / q.period_s).astype(int), periods - 1)
        return r.t, y, np.array([np.abs(y[k == i]).max() for i in range(periods)])

    t, y, env = envelope(1.0, 50)
    assert np.abs(env / q.amplitude_m - 1).max() < 0.01
    ups = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    assert np.diff(t[ups]).mean() == pytest.approx(q.period_s, rel=0.01)
    n = 400
    growth = mu[0] ** n
    for eps in (0.02, -0.02):
        dev = envelope(1 + eps, n)[2][-1] / q.amplitude_m - 1
        assert np.sign(dev) == np.sign(eps)                            # leaves on its own side
        assert 0.6 * growth < dev / eps < 1.5 * growth, (dev / eps, growth)


def test_a_run_is_continued_from_a_section_in_tread_contact():
    """``_cycle_from_run`` on the thesis wheelset's flange-hunting cycle at 48 m/s: the start is a state where every
    wheel is in tread contact (at the turning point the wheel slides on the two-point boundary, where the flow map
    is not differentiable), the phase condition holds there and its state crosses the section, not turns on it."""
    from railhunt.solvers import load_model

    m = load_model("wheelset")
    p, u = m.parameters(V=48.0), m.u_default
    w = m.structure.wheelsets[0]
    z, (k, c) = cycle_from_run(m, p, u, m.initial_state(), 48.0, w.lateral_rate)
    x0, T = z[:m.nx], z[m.nx]
    assert z[m.nx + 1] == 48.0 and 0.1 < T < 1.0
    assert round(m.outputs(x0, u, p)[m.output_names[w.regime_output]]) == 0
    assert k == w.lateral and x0[k] == c
    assert abs(x0[w.lateral_rate]) > 0.3 * 2 * np.pi / T * m.flange_clearance(p)   # crossing at speed
