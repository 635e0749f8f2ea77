"""Nonlinear critical speed by simulation: the decaying/sustained rule on clear cases, the bisection, the ramp."""

import numpy as np
import pytest

from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.nonlinear import classify, ramp_method, thesis_method
from railhunt.solvers.studies.tables import uniform_inputs

SUPERCRITICAL = np.array([2.85e6, 1.84e6])  # k_px, k_py (N/m): Table 2-4's last cell, Hopf supercritical


def test_classifier_on_clear_cases(ws):
    vc = critical_speeds(ws, n_grid=60).critical_speed_mps
    below = classify(ws, ws.parameters(V=0.7 * vc), t_end=10.0)
    above = classify(ws, ws.parameters(V=1.3 * vc), t_end=10.0)
    assert below.verdict == "decaying" and below.final_amplitude_m < 0.2 * below.amplitudes_m[0]
    assert above.verdict == "sustained" and above.final_amplitude_m > 0.008  # flange hunting


def test_classifier_calls_a_settled_small_limit_cycle_sustained_and_a_slow_decay_decaying(ws):
    """A stable cycle of a few mm is hunting (thesis Fig 2-32); a decay of ~1 %/s is not."""
    u = uniform_inputs(ws, 2.85e4, 5.84e6)
    cycle = classify(ws, ws.parameters(V=115.0), u, t_end=30.0)
    assert cycle.verdict == "sustained" and 1e-3 < cycle.final_amplitude_m < 6e-3
    slow = classify(ws, ws.parameters(V=0.97 * critical_speeds(ws, u=u, n_grid=60).critical_speed_mps), u,
                    t_end=30.0)
    assert slow.verdict == "decaying"
    with pytest.raises(ValueError, match="too short"):
        classify(ws, ws.parameters(V=50.0), t_end=1.0)


@pytest.mark.slow
def test_thesis_method_and_ramp_agree_with_the_linear_onset_in_the_supercritical_case(ws):
    vc = critical_speeds(ws, u=uniform_inputs(ws, *SUPERCRITICAL), n_grid=60).critical_speed_mps
    r = thesis_method(ws, u=uniform_inputs(ws, *SUPERCRITICAL), guess=vc)
    assert r.status == "bracketed" and abs(r.critical_speed_mps / vc - 1) < 0.03
    assert {c.verdict for c in r.runs} == {"decaying", "sustained"}
    fast = ramp_method(ws, u=uniform_inputs(ws, *SUPERCRITICAL), v_start=1.1 * vc, rate_mps2=0.2)
    slow = ramp_method(ws, u=uniform_inputs(ws, *SUPERCRITICAL), v_start=1.1 * vc, rate_mps2=0.05)
    assert fast.status == slow.status == "oscillation died"
    # insensitive to the deceleration rate (factor 4), and on the linear onset
    assert abs(fast.critical_speed_mps / slow.critical_speed_mps - 1) < 0.015
    assert abs(slow.critical_speed_mps / vc - 1) < 0.03


def test_ramp_reports_no_hunting_when_started_below_the_onset(ws):
    r = ramp_method(ws, u=uniform_inputs(ws, *SUPERCRITICAL), v_start=50.0)
    assert r.critical_speed_mps is None and r.status.startswith("no hunting")


def test_ramp_takes_a_slow_decay_over_many_dwells_for_the_end_of_the_hunting_where_it_began():
    """The dwell rule calls a dwell that keeps more than half of its amplitude "settling" (onto a smaller cycle);
    a motion that shrinks like that dwell after dwell is a slow decay, and the hunting ended where it began, not
    where the rule first sees a decay (the case of Table 4-3's (2.85e5, 5.84e4) cell on the vehicle)."""
    from types import SimpleNamespace

    from railhunt.solvers.dynamics.nonlinear import SLOW_DECAY_DWELLS, _ramp

    def run(verdicts):
        def dwell_at(V, x):
            k = int(round((20.0 - V) / 0.5))
            v = verdicts[k] if k < len(verdicts) else "decaying"
            return SimpleNamespace(verdict=v, final_amplitude_m=1e-3), x
        return _ramp(SimpleNamespace(name="fake"), dwell_at, 20.0, 5.0, 0.5, 0.01, 0.05, [], [])

    slow = run(["sustained"] * 3 + ["settling"] * SLOW_DECAY_DWELLS + ["decaying"])
    # sustained at 19.0 m/s, shrinking from 18.5 on: the hunting ended between them
    assert slow.status.startswith("oscillation died slowly") and "between 18.5 and 19 m/s" in slow.status
    assert slow.critical_speed_mps == pytest.approx(18.75)
    endless = run(["sustained"] * 3 + ["settling"] * 40)
    assert endless.critical_speed_mps == pytest.approx(18.75) and "still shrinking at 5 m/s" in endless.status
    settled = run(["sustained"] * 3 + ["settling"] * 2 + ["sustained"] * 3 + ["decaying"])
    assert settled.status == "oscillation died"
    # sustained at 16.5, decaying at 16.0: bisected between them
    assert 16.0 <= settled.critical_speed_mps <= 16.5
