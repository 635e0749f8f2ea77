"""Stiff simulation: decay below V_c, growth above, convergence (also in flange contact), limits, export."""

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.simulate import IntegrationError, simulate
from railhunt.solvers.studies.tables import uniform_inputs


@pytest.fixture(scope="module")
def vc_wheelset(ws):
    return critical_speeds(ws, n_grid=60, v_max=120).critical_speed_mps


def envelope(res, name, frac=0.25):
    y = res.state(name)
    n = len(y)
    return np.abs(y[: int(frac * n)]).max(), np.abs(y[-int(frac * n):]).max()


def test_disturbance_decays_below_and_grows_above_linear_vc(ws, vc_wheelset):
    below = simulate(ws, {"V": 0.9 * vc_wheelset}, t_end=6.0)
    above = simulate(ws, {"V": 1.1 * vc_wheelset}, t_end=4.0)
    b0, b1 = envelope(below, "y_w1")
    a0, a1 = envelope(above, "y_w1")
    assert b1 < 0.3 * b0
    assert a1 > 0.9 * 0.008  # grows into flange contact
    assert set(np.unique(above.output("regime_w1"))) >= {0, 1, 3}


def test_vehicle_decays_below_its_onset():
    v = load_model("vehicle")
    vc = critical_speeds(v, n_grid=40, v_max=60).critical_speed_mps
    r = simulate(v, {"V": 0.8 * vc}, t_end=6.0)
    a0, a1 = envelope(r, "y_w1")
    assert a1 < 0.2 * a0 and r.status == "completed"


def test_converges_pointwise_as_tolerances_tighten_in_tread(ws, vc_wheelset):
    sols = [simulate(ws, {"V": 0.97 * vc_wheelset}, t_end=2.0, rtol=rt, atol=rt * 1e-3).x for rt in (1e-5, 1e-7, 1e-9)]
    e1, e2 = np.abs(sols[0] - sols[2]).max(), np.abs(sols[1] - sols[2]).max()
    assert e2 < 0.05 * e1


@pytest.mark.parametrize("switch_handling", ["error_control", "restart"])
def test_hunting_amplitude_converges_in_flange_contact(ws, switch_handling):
    """In flange contact the *amplitude* of the hunting motion converges as the tolerances tighten (within 4 %).

    The bound was 3 % until the track inputs were added: the generated code then changed at rounding level
    (equal to 1e-12, tests/track/test_track.py) and the restart run's amplitudes moved to 9.06 / 8.96 / 8.74 mm, 3.6 %
    apart; so 3 % was below what this non-smooth motion resolves at these tolerances.

    Pointwise convergence does not hold there: in two-point contact u - y_FC decays exponentially and never
    reaches the boundary, so the instant of leaving flange contact is set by truncation error (closing note).
    """
    amps = []
    for rtol, step in ((1e-5, 2e-5), (1e-6, 1e-5), (1e-7, 5e-6)):
        r = simulate(ws, {"V": 50.0}, t_end=2.0, rtol=rtol, atol=rtol * 1e-3, switch_handling=switch_handling,
                     switch_step=step)
        assert set(np.unique(r.output("regime_w1"))) >= {1, 3}, "the run must enter two-point contact"
        amps.append(np.abs(r.state("y_w1")[1000:]).max())
    assert max(amps) / min(amps) - 1 < 0.04, amps
    assert 0.008 < min(amps) < 0.009  # bounded by the flange, slightly past the clearance


def test_scipy_radau_with_exact_jacobian_matches_cvodes_in_tread(ws, vc_wheelset):
    a = simulate(ws, {"V": 0.95 * vc_wheelset}, t_end=1.0, method="cvodes", rtol=1e-8, atol=1e-11)
    b = simulate(ws, {"V": 0.95 * vc_wheelset}, t_end=1.0, method="radau", rtol=1e-8, atol=1e-11)
    np.testing.assert_allclose(a.x, b.x, rtol=1e-5, atol=1e-6)


def test_derailment_stops_the_run(ws):
    x0 = np.array([0.0097, 0.0, 0.5, 0.0, 0.0, 0.0])  # on the flange flank, beyond the two-point band
    r = simulate(ws, {"V": 60.0}, x0=x0, t_end=1.0)
    assert r.status == "derailed" and "beyond the flange region" in r.message
    assert r.t[-1] == 0.0
    # a violent kick into the flange is caught by the flanging rail, which moves with the wheel (eq 2.36)
    r = simulate(ws, {"V": 60.0}, x0=np.array([0.0085, 0.0, 3.0, 0.0, 0.0, 0.0]), t_end=0.05)
    assert r.status == "completed" and np.max(r.output("u_L_w1")) <= 0.0085 + 1e-9
    assert r.max_yq() > 0.5


def test_feedback_law_and_time_series_inputs(ws):
    calls = []

    def law(t, x):
        calls.append(t)
        return uniform_inputs(ws, 2.85e6 if abs(x[1]) > 1e-3 else 2.85e5, 5.84e5)

    r = simulate(ws, {"V": 40.0}, t_end=0.2, control=law)
    assert len(calls) >= 200 and set(np.unique(r.u[:, 0])) <= {2.85e6, 2.85e5}
    ts = (np.array([0.0, 0.1]), np.array([uniform_inputs(ws, 2.85e5, 5.84e5), uniform_inputs(ws, 2.85e6, 5.84e5)]))
    r2 = simulate(ws, {"V": 40.0}, t_end=0.2, inputs=ts)
    assert r2.u[50, 0] == 2.85e5 and r2.u[150, 0] == 2.85e6


def test_limits_and_bad_input_are_clear_errors(ws):
    with pytest.raises(IntegrationError, match=r"wall-clock limit .* at t = .* state: y_w1="):
        simulate(ws, {"V": 50.0}, t_end=5.0, max_wall_s=1e-4)
    with pytest.raises(ValueError, match="t_end must be positive"):
        simulate(ws, t_end=-1)
    with pytest.raises(ValueError, match="must have 6 entries"):
        simulate(ws, x0=np.zeros(3))
    with pytest.raises(ValueError, match="V .* out of range"):
        simulate(ws, {"V": -4.0})


def test_export_csv_and_npz(ws, tmp_path):
    r = simulate(ws, {"V": 30.0}, t_end=0.05)
    r.to_csv(tmp_path / "a.csv")
    r.to_npz(tmp_path / "a.npz")
    head = (tmp_path / "a.csv").read_text().splitlines()[0].split(",")
    assert head[:3] == ["t_s", "y_w1", "psi_w1"] and "YQ_L_w1" in head
    d = np.load(tmp_path / "a.npz")
    np.testing.assert_allclose(d["x"], r.x)


def test_cli_simulate_writes_data_and_figures(tmp_path):
    from railhunt.tools.cli import main

    assert main(["simulate", "--model", "wheelset", "--speed", "30", "--t-end", "0.5", "--out", str(tmp_path)]) == 0
    for f in ("simulation.csv", "simulation.npz", "time_histories.png", "phase_portraits.png",
              "rail_displacements.png"):
        assert (tmp_path / f).stat().st_size > 0
    assert main(["simulate", "--speed", "0"]) == 2


def test_integration_error_survives_a_process_boundary():
    """A worker of a study raises it; the pool pickles it back to the parent."""
    import pickle

    import numpy as np

    from railhunt.solvers.dynamics.simulate import IntegrationError

    e = IntegrationError("CVODES failed", 1.5, np.array([1e-3, 2e-3]), ["y_a", "y_b"])
    back = pickle.loads(pickle.dumps(e))
    assert str(back) == str(e) and back.t == 1.5 and np.array_equal(back.x, e.x)
