"""Groundwork of the nonlinear critical speed: the decaying/sustained rule on clear cases and the bisection."""

import numpy as np

from solvers.critical import critical_speeds
from solvers.nonlinear import classify, thesis_method


def test_classifier_on_clear_cases(ws):
    vc = critical_speeds(ws, n_grid=60).critical_speed_mps
    below = classify(ws, ws.parameters(V=0.7 * vc), t_end=10.0)
    above = classify(ws, ws.parameters(V=1.3 * vc), t_end=10.0)
    assert below.verdict == "decaying" and below.final_amplitude_m < 0.2 * below.amplitudes_m[0]
    assert above.verdict == "sustained" and above.final_amplitude_m > 0.008  # flange hunting


def test_thesis_method_brackets_near_the_supercritical_linear_onset(ws):
    """The wheelset's Hopf is supercritical (thesis 2.4): the simulated onset lies close to the linear one."""
    u = np.array([2.85e6, 1.84e6])
    vc = critical_speeds(ws, u=u, n_grid=60).critical_speed_mps
    r = thesis_method(ws, u=u, guess=vc, tol_mps=0.25)
    assert r.status == "bracketed" and abs(r.critical_speed_mps / vc - 1) < 0.03
    assert {c.verdict for c in r.runs} == {"decaying", "sustained"}
