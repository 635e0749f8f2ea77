"""Radau collocation, the smooth right-hand side, and the collocation time schedule on the full vehicle."""


import casadi as ca
import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.control.collocation import defects, point_times, radau
from railhunt.solvers.control.laws import SwitchingLaw
from railhunt.solvers.control.schedule import VERIFY_RATIO, compare_on_case, optimal_time_schedule
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.solvers.studies.tables import uniform_inputs

K_LO, K_HI = 2.85e5, 2.85e6


@pytest.mark.parametrize("degree", [1, 2, 3, 4])
def test_radau_coefficients_differentiate_and_integrate_polynomials_exactly(degree):
    r = radau(degree)
    for k in range(degree + 1):  # the collocation polynomial has degree d: C differentiates t^k exactly
        assert np.allclose(r.tau ** k @ r.C, k * r.tau ** max(k - 1, 0) * (k > 0), atol=1e-12)
    for k in range(2 * degree - 1):  # Radau quadrature is exact to degree 2d - 2
        assert abs(r.b @ r.tau[1:] ** k - 1.0 / (k + 1)) < 1e-12
    assert r.tau[-1] == pytest.approx(1.0)


def test_collocation_of_a_stiff_linear_system_converges_at_order_2d_minus_1():
    """x' = A x with a slow oscillation and a fast decay (time constant 1e-5 s, as the centre plate's band):
    the error at t = 1 s falls as h^5 for d = 3, and the fast mode needs no small steps (L-stability)."""
    A = np.array([[0.0, 1.0, 0.0], [-(2 * np.pi) ** 2, 0.0, 0.0], [0.0, 0.0, -1e5]])
    x0 = np.array([1.0, 0.0, 1.0])
    exact = np.array([np.cos(2 * np.pi), -2 * np.pi * np.sin(2 * np.pi), 0.0])
    errs = []
    for n_int in (10, 20):
        r = radau(3)
        h = 1.0 / n_int
        X = ca.MX.sym("X", 3, 1 + 3 * n_int)
        res = ca.vertcat(*[ca.vec(e) for e in defects(r, X, ca.DM(A) @ X[:, 1:], h, n_int)], X[:, 0] - x0)
        J = ca.Function("J", [X], [ca.jacobian(res, X), res])
        Jv, r0 = J(np.zeros(X.shape))
        sol = np.linalg.solve(np.array(Jv), -np.array(r0).ravel()).reshape(X.shape, order="F")
        assert len(point_times(r, h, n_int)) == X.shape[1]
        errs.append(np.abs(sol[:, -1] - exact).max())
    assert errs[1] < 1e-4 and 20 < errs[0] / errs[1] < 45   # 2^5 = 32


def _relative_rate_state(m, x, rate):
    """x with every frame's yaw rate set to ``rate`` (rad/s) and the bolsters still: the centre plates' relative
    rate is ``rate``."""
    x = x.copy()
    for b in m.structure.bodies:
        if b.kind == "truck_frame":
            x[b.rates["psi"]] = rate
        if b.kind == "bolster":
            x[b.rates["psi"]] = 0.0
    return x


def test_smooth_rhs_is_the_exact_rhs_with_the_centre_plate_as_T0_tanh_C0_r_over_T0():
    m = load_model("truck")
    p, u = m.p_default, uniform_inputs(m, K_LO, 5.84e5)
    T0, C0 = (float(p[m.params[k].index]) for k in ("T_0", "C_0"))
    I_bz = float(p[m.params["I_bz"].index])
    bol = [b for b in m.structure.bodies if b.kind == "bolster"]
    assert bol and m.manifest["smooth_rhs"]["regularised"]
    rng = np.random.default_rng(3)
    x = m.initial_state() + 1e-4 * rng.standard_normal(m.nx)
    for rate in (0.3 * T0 / C0, -0.8 * T0 / C0, 2.0 * T0 / C0, 50 * T0 / C0):
        xs = _relative_rate_state(m, x, rate)
        exact = m.rhs(xs, u, p)
        smooth = np.array(m.smooth_rhs()(xs, u, p)).ravel()
        coulomb = C0 * rate if abs(rate) < T0 / C0 else np.sign(rate) * T0
        dT = T0 * np.tanh(C0 * rate / T0) - coulomb
        rows = [b.rates["psi"] for b in m.structure.bodies if b.kind in ("bolster", "truck_frame")]
        others = np.delete(np.arange(m.nx), rows)
        assert np.allclose(smooth[others], exact[others], rtol=1e-12, atol=1e-12)
        got = (smooth - exact)[bol[0].rates["psi"]] * I_bz
        assert abs(abs(got) - abs(dT)) <= 1e-9 * T0
    # far outside the band both laws are +-T0
    xs = _relative_rate_state(m, x, 50 * T0 / C0)
    assert np.allclose(np.array(m.smooth_rhs()(xs, u, p)).ravel(), m.rhs(xs, u, p), rtol=1e-9, atol=1e-12)


def test_smooth_rhs_of_a_model_without_friction_elements_is_its_rhs():
    m = load_model("wheelset")
    assert m.manifest["smooth_rhs"]["regularised"] == {}
    x = m.initial_state()
    assert np.array_equal(np.array(m.smooth_rhs()(x, m.u_default, m.p_default)).ravel(), m.rhs(x))


@pytest.mark.slow
def test_vehicle_time_schedule_converges_and_its_re_simulation_on_the_exact_model_decays():
    """Issue 14's case at 25 m/s: the thesis vehicle, 2 s horizon, from the thesis disturbance, started from the
    always-stiff run (feasible, on the tread), on the same 0.02 s collocation grid but with 0.2 s control
    intervals (10 x 4 controls: 14 iterations, 10-13 s with one or two BLAS threads; before the decay was taken in
    the mean square and MUMPS's pivot tolerance raised, this speed ended in Error_In_Step_Computation).  The
    issue's 30 m/s with 20 x 4 controls is benchmarks/bench_schedule.py's case (180 iterations, 147 s); this
    10 x 4 case takes 120-155 s at 30 and 35 m/s with two threads, and 38 s at 35 m/s with one.
    The answer is a local optimum: a better one is known (benchmarks/RESULTS.md), so the test asks for
    convergence, a saving over its own start and an exact re-simulation that decays, not for a particular
    stiffness use."""
    m = load_model("vehicle")
    u0 = uniform_inputs(m, K_LO, 5.84e5)
    p = m.parameters({"V": 25.0})
    x0 = m.initial_state()
    sched = optimal_time_schedule(m, p, u0, x0, K_LO, K_HI, control_dt_s=0.2, max_cpu_s=300.0)
    assert sched.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"), sched.status
    rows = compare_on_case(m, p, u0, x0, 2.0, K_LO, K_HI, sched,
                           [SwitchingLaw("relative_yaw", K_LO, K_HI, threshold=0.0)])
    opt, _passive, stiff = rows
    assert opt["status"] == "completed" and opt["decayed"]
    # the optimiser's own decay condition (every wheelset, smooth centre plate) holds on the exact model too
    assert opt["decay_ratio"] <= VERIFY_RATIO
    assert opt["max_excursion_m"] < m.flange_clearance(p)
    # a saving over its start, always stiff (feasible), beyond IPOPT's tolerance
    assert opt["stiffness_use_s"] < 0.95 * stiff["stiffness_use_s"]
    # the optimiser's trajectory (regularised centre plate, collocation) is the exact model's re-simulation to
    # within 10 % of the initial disturbance
    lead = m.structure.wheelsets[0].lateral
    res = opt["_result"]
    y_sim = np.interp(sched.predicted["t"], res.t, res.x[:, lead])
    y0 = abs(x0[lead] - equilibrium(m, p, u0)[lead])
    assert np.max(np.abs(y_sim - sched.predicted["lead_lateral_m"])) < 0.1 * y0


def test_a_start_schedule_on_another_control_grid_is_refused_before_solving():
    from railhunt.solvers.control.schedule import TimeSchedule

    m = load_model("vehicle")
    u0 = uniform_inputs(m, K_LO, 5.84e5)
    p = m.parameters({"V": 30.0})
    other = TimeSchedule("Solve_Succeeded", True, 30.0, 0.2 * np.arange(10), np.full((10, 4), K_HI), 8.0, 8.0, 1.0)
    with pytest.raises(ValueError, match="start_schedule"):
        optimal_time_schedule(m, p, u0, m.initial_state(), K_LO, K_HI, control_dt_s=0.1, start_schedule=other)


def test_rms_decay_row_puts_a_sinusoid_on_the_same_edge_as_the_peak_rows():
    """A late-horizon sinusoid whose peak is the decay fraction of the initial amplitude meets the peak rows
    with equality, and the rms row (mean square / (fraction a)^2 <= 1/2) too; 10 % larger fails both."""
    from railhunt.solvers.control.schedule import _node_constraints, _state_scale, decay_ratio

    m = load_model("truck")
    p, u = m.p_default, m.u_default
    d = _state_scale(m)
    t = np.linspace(0.0, 2.0, 401)
    dx0 = np.zeros(m.nx)
    lead = m.structure.wheelsets[0]
    dx0[lead.lateral], dx0[lead.yaw] = 6e-3, 2e-3
    frac = 0.1

    def rows_z(scale):
        Z = np.zeros((m.nx, t.size))
        for w in m.structure.wheelsets:   # 0.6 s period: the last 0.3 s hold half of one
            Z[w.lateral] = scale * frac * 6.0 * np.sin(2 * np.pi * t / 0.6)
            Z[w.yaw] = scale * frac * 2.0 * np.cos(2 * np.pi * t / 0.6)
        return Z

    def rows(scale, norm):
        Z = rows_z(scale)
        X = equilibrium(m, p, u)[:, None] + d[:, None] * Z
        out = _node_constraints(m, p, u, ca.DM(X), ca.DM(Z), t, dx0, d, 2.0, frac, range(1, t.size), norm)
        return [(np.array(ca.evalf(g)).ravel(), lb, ub) for dec, g, lb, ub in out if dec]

    for scale, ok in ((1.0, True), (1.1, False)):
        peak = rows(scale, "peak")
        assert peak
        assert all(np.all(g <= ub * (1 + 1e-9)) and np.all(g >= lb * (1 + 1e-9)) for g, lb, ub in peak) == ok
        rms = rows(scale, "rms")
        assert len(rms) == 2 * len(m.structure.wheelsets)
        for g, _, _ub in rms:
            assert g[0] == pytest.approx(0.5 * scale**2, rel=0.02)
        assert all(g[0] <= ub[0] * 1.02 for g, _, ub in rms) == ok
        # the same condition on a sampled run (what the problem's start is checked with) is 1 on the edge
        x = (equilibrium(m, p, u)[:, None] + d[:, None] * rows_z(scale)).T
        for norm in ("peak", "rms"):
            r = decay_ratio(m, t, x, equilibrium(m, p, u), dx0, 2.0, frac, norm)
            assert r == pytest.approx(scale, rel=0.02 if norm == "rms" else 1e-9)


def test_the_stiffest_passive_vehicle_tells_when_the_time_problem_is_infeasible():
    """The decay condition (10 % within the horizon) is out of reach of k_hi on every wheelset at 60 m/s over
    2 s (the trailing wheelsets' yaw: the stiff vehicle's onset is near 67 m/s), within reach over 3 s and at
    30 m/s: the time problem says so before IPOPT spends minutes to report it infeasible."""
    from railhunt.solvers.control.schedule import stiff_decay_ratio

    m = load_model("vehicle")
    u0 = uniform_inputs(m, K_LO, 5.84e5)
    x0 = m.initial_state()

    def ratio(V, horizon):
        return stiff_decay_ratio(m, m.parameters({"V": V}), u0, x0, K_LO, K_HI, horizon)

    assert ratio(60.0, 2.0) > 1.2
    assert ratio(60.0, 3.0) < 0.8
    assert ratio(30.0, 2.0) < 0.8


def test_verification_passes_tighten_the_optimisers_decay_until_the_exact_model_meets_it(monkeypatch):
    """The loop of ``verified_time_schedule`` with a stand-in optimiser whose answers the exact model misses by
    1.74 sqrt(fraction / 0.1): each pass divides the optimiser's fraction by the miss and starts from the last
    answer, it stops once the exact model meets the condition asked for (within VERIFY_RATIO) and after at most
    ``passes`` re-solves."""
    from railhunt.solvers.control import schedule as sc

    calls = []

    def fake_solve(model, p, u0, x0, k_lo, k_hi, decay_fraction=0.1, start_schedule=None, **kw):
        calls.append((decay_fraction, start_schedule))
        return sc.TimeSchedule("Solve_Succeeded", True, 55.0, np.zeros(1), np.zeros((1, 1)), 1.0, 1.0, 1.0,
                               predicted={"fraction": decay_fraction})

    def fake_compare(model, p, u0, x0, t_end, k_lo, k_hi, schedule, decay_fraction=0.1, decay_norm="rms"):
        assert decay_fraction == 0.1          # always judged against what was asked
        return [{"decay_ratio": 1.74 * np.sqrt(schedule.predicted["fraction"] / 0.1)}]

    monkeypatch.setattr(sc, "optimal_time_schedule", fake_solve)
    monkeypatch.setattr(sc, "compare_on_case", fake_compare)
    sched, hist = sc.verified_time_schedule(None, None, None, None, passes=5, decay_fraction=0.1)
    ratios = [h["exact_decay_ratio"] for h in hist]
    assert ratios[-1] <= sc.VERIFY_RATIO and all(r > sc.VERIFY_RATIO for r in ratios[:-1])
    assert [h["decay_fraction"] for h in hist[1:]] == pytest.approx(
        [h["decay_fraction"] / h["exact_decay_ratio"] for h in hist[:-1]])
    assert calls[0][1] is None and all(c[1] is not None for c in calls[1:])
    calls.clear()
    _, hist = sc.verified_time_schedule(None, None, None, None, passes=1, decay_fraction=0.1)
    assert len(hist) == 2 and hist[-1]["exact_decay_ratio"] > sc.VERIFY_RATIO
