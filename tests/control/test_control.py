"""Semi-active stiffness laws (thesis chapter 5) and the nlpsol schedules, on the full vehicle (truck for the
time schedule, whose shooting NLP costs minutes on the vehicle)."""

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.control.laws import SwitchingLaw, controller
from railhunt.solvers.control.schedule import compare_on_case, optimal_time_schedule, speed_schedule
from railhunt.solvers.control.semiactive import _lowest_speed, run_law
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.studies.tables import uniform_inputs

K_LO, K_HI = 2.85e5, 2.85e6


@pytest.fixture(scope="module")
def veh():
    m = load_model("vehicle")
    u0 = uniform_inputs(m, K_LO, 5.84e5)
    p = m.parameters()
    return m, u0, p, critical_speeds(m, p, u0).critical_speed_mps


def test_laws_validate_their_settings():
    with pytest.raises(ValueError, match="unknown law kind"):
        SwitchingLaw("yaw")
    with pytest.raises(ValueError, match="k_lo must be a positive stiffness in N/m"):
        SwitchingLaw("lateral", k_lo=-1.0)
    with pytest.raises(ValueError, match="threshold must be >= 0"):
        SwitchingLaw("relative_yaw", threshold=float("nan"))


@pytest.mark.slow
def test_eq_5_2_bounds_the_motion_where_eq_5_1_and_the_passive_vehicle_flange(veh):
    m, u0, p, v_on = veh
    V = 35.0  # 1.7 x the passive onset
    passive = run_law(m, p, u0, None, V)
    lateral = run_law(m, p, u0, SwitchingLaw("lateral", K_LO, K_HI, threshold=0.005), V)
    yaw = run_law(m, p, u0, SwitchingLaw("relative_yaw", K_LO, K_HI, threshold=0.001), V)
    assert V > 1.5 * v_on
    assert passive.flange and lateral.flange
    assert not yaw.flange and yaw.amplitude_m < 0.4 * float(p[m.params["y_fc"].index])
    assert 0.0 < yaw.fraction_stiff < 0.5


@pytest.mark.slow
def test_neither_eq_5_1_nor_eq_5_2_moves_the_onset(veh):
    """Soft while the motion is small: a 0.1 mm disturbance grows just above the passive onset, as passively."""
    m, u0, p, v_on = veh
    scale = 1e-4 / abs(m.initial_state()[0])
    for law in (SwitchingLaw("lateral", K_LO, K_HI, threshold=0.005),
                SwitchingLaw("relative_yaw", K_LO, K_HI, threshold=0.001)):
        above = run_law(m, p, u0, law, 1.1 * v_on, scale)
        below = run_law(m, p, u0, law, 0.9 * v_on, scale)
        assert above.growing and not below.growing
        assert above.fraction_stiff == 0.0  # the law never switched


@pytest.mark.slow
def test_yaw_work_law_raises_the_onset_independently_of_the_disturbance(veh):
    """Found by bisection from a 0.05 mm disturbance; a 4x larger one decays 4 % below and grows 4 % above it."""
    m, u0, p, v_on = veh
    law = SwitchingLaw("yaw_work", K_LO, K_HI)
    small, large = (a / abs(m.initial_state()[0]) for a in (5e-5, 2e-4))
    v, status = _lowest_speed(lambda V: run_law(m, p, u0, law, V, small).growing, 35.0, 80.0, 0.02)
    assert status == "bracketed" and v > 2.0 * v_on
    assert not run_law(m, p, u0, law, 0.96 * v, large).growing
    assert run_law(m, p, u0, law, 1.04 * v, large).growing


@pytest.mark.slow
def test_minimum_dwell_time_limits_the_switching_rate(veh):
    m, u0, p, _ = veh
    q = p.copy()
    q[m.speed_index] = 30.0
    rates = []
    for dwell in (0.0, 0.02):
        c = controller(m, SwitchingLaw("yaw_work", K_LO, K_HI, min_dwell_s=dwell), u0)
        simulate(m, q, t_end=3.0, control=c, dt_out=5e-4)
        rates.append(c.switches.mean() / 3.0)
    assert rates[1] <= 1 / 0.02 + 1e-9 < rates[0]


def test_speed_schedule_meets_the_margin_at_every_point(veh):
    m, u0, p, _ = veh
    pts = speed_schedule(m, p, u0, [20.0, 35.0], margin=1.2)
    for pt in pts:
        assert pt.status == "Solve_Succeeded" and pt.linear_onset_mps >= 1.2 * pt.operating_speed_mps
    assert pts[1].k_px > pts[0].k_px > K_LO


def test_infeasible_speed_schedule_is_reported_not_raised(veh):
    m, u0, p, _ = veh
    (pt,) = speed_schedule(m, p, u0, [60.0], margin=1.2, k_max=3e5)
    assert pt.k_px is None and "Infeasible" in pt.status


@pytest.mark.slow
def test_optimal_time_schedule_decays_on_the_full_model_using_less_than_eq_5_2():
    m = load_model("truck")
    u0 = uniform_inputs(m, K_LO, 5.84e5)
    p = m.parameters({"V": 30.0})
    x0 = m.initial_state()
    sched = optimal_time_schedule(m, p, u0, x0, K_LO, K_HI, horizon_s=2.0, control_dt_s=0.1, max_iter=12,
                                  method="shooting", warm_law=SwitchingLaw("relative_yaw", K_LO, K_HI, threshold=5e-4))
    assert sched.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level", "Maximum_Iterations_Exceeded")
    laws = [SwitchingLaw("relative_yaw", K_LO, K_HI, threshold=t) for t in (0.0, 0.001, 0.002, 0.003)]
    rows = compare_on_case(m, p, u0, x0, 2.0, K_LO, K_HI, sched, laws)
    opt, eq52 = rows[0], rows[2:]   # rows[1]: the passive yardstick
    assert opt["decayed"] and opt["max_excursion_m"] < float(p[m.params["y_fc"].index])
    decaying = [r for r in eq52 if r["decayed"]]
    assert decaying, "eq 5.2 with threshold 0 (always stiff) must decay"
    assert opt["stiffness_use_s"] <= min(r["stiffness_use_s"] for r in decaying)
    # and it is a real saving over the always-stiff law (threshold 0), not a tie
    assert opt["stiffness_use_s"] < 0.75 * eq52[0]["stiffness_use_s"]


def test_ipopt_iteration_limit_is_a_result_not_a_crash():
    m = load_model("truck")
    u0 = uniform_inputs(m, K_LO, 5.84e5)
    sched = optimal_time_schedule(m, m.parameters({"V": 30.0}), u0, m.initial_state(), horizon_s=0.5,
                                  control_dt_s=0.1, max_iter=1)
    assert not sched.success and sched.status == "Maximum_Iterations_Exceeded"
    assert sched.k_px.shape == (5, 2) and np.all((sched.k_px >= K_LO - 1) & (sched.k_px <= K_HI + 1))
