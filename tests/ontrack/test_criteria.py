"""The simulated on-track test (EN 14363): its filters, windows and limits on signals whose answer is known,
and a stable vehicle passing and a hunting one failing the stability criterion."""

import json

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.ontrack import criteria as crit
from railhunt.solvers.track import irregularity as ir
from railhunt.solvers.track.inputs import track_inputs
from railhunt.solvers.track.route import tangent


def test_band_pass_passes_f0_and_stops_far_from_it():
    fs, f0, A = 500.0, 3.0, 2.0
    t = np.arange(0, 60, 1 / fs)
    on = crit.bandpass(A * np.sin(2 * np.pi * f0 * t), fs, f0 - 2, f0 + 2)
    off = crit.bandpass(A * np.sin(2 * np.pi * (f0 + 8) * t), fs, f0 - 2, f0 + 2)
    mid = slice(len(t) // 4, 3 * len(t) // 4)
    assert np.sqrt(np.mean(on[mid] ** 2)) == pytest.approx(A / np.sqrt(2), rel=0.01)
    assert np.sqrt(np.mean(off[mid] ** 2)) < 0.02 * A


def test_sliding_windows_give_the_written_answers():
    s = np.arange(0, 1000, 0.05)
    A = 3.0
    c, rms = crit.sliding(s, A * np.sin(2 * np.pi * s / 10.0), 100.0, 10.0, "rms")
    np.testing.assert_allclose(rms, A / np.sqrt(2), rtol=2e-3)
    assert np.allclose(np.diff(c), 10.0)
    c, mean = crit.sliding(s, 0.4 + 0.3 * np.sin(2 * np.pi * s / 2.0), 2.0, 0.5, "mean")
    np.testing.assert_allclose(mean, 0.4, atol=2e-3)
    # a 1 m long bump of 1 seen through the 2 m window: the mean is 0.5 at most
    bump = ((s > 500) & (s <= 501)).astype(float)
    _, mean = crit.sliding(s, bump, 2.0, 0.05, "mean")
    assert mean.max() == pytest.approx(0.5, abs=0.03)


def test_sperling_index_of_a_harmonic():
    """Wz = 0.896 (a^3 F(f) / f)^(1/10), a in cm/s^2, F = 0.8 f^2 below 5.4 Hz and 650 / f^2 above."""
    fs = 200.0
    t = np.arange(0, 20, 1 / fs)
    for f, a in ((1.0, 0.3), (4.0, 0.5), (8.0, 0.8)):
        F = 0.8 * f ** 2 if f < 5.4 else 650 / f ** 2
        expected = 0.896 * ((100 * a) ** 3 * F / f) ** 0.1
        assert crit.sperling_wz(a * np.sin(2 * np.pi * f * t), fs) == pytest.approx(expected, rel=1e-3)


def test_limits_are_the_standard_values():
    assert crit.prudhomme_limit_n(100e3) == pytest.approx(10e3 + 100e3 / 3)
    assert crit.bogie_accel_limit(5000.0) == pytest.approx((12 - 1.0) / 2)


def test_a_stable_vehicle_passes_the_track_test(tmp_path, track_cli):
    rc, out, err = track_cli(tmp_path, ["--model", "vehicle", "--spectrum", "erri_low", "--length", "500",
                                   "--speed", "20", "--json"])
    assert rc == 0, err
    res = json.loads(out)
    for k in ("sum_Y_rms", "bogie_accel_rms", "Y_over_Q_2m", "sum_Y_2m", "sperling_Wz"):
        c = res["criteria"][k]
        assert set(c) >= {"value", "limit", "unit", "passed"} and c["passed"] is True, k
    assert res["realtime_factor"] > 1.0
    assert (tmp_path / "o" / "track_test.csv").is_file() and (tmp_path / "o" / "track_test_criteria.png").is_file()


@pytest.mark.slow
def test_a_hunting_truck_fails_the_stability_criterion_and_hunting_shows_in_the_vehicle():
    """Above its critical speed (31 m/s) the thesis vehicle hunts into two-point contact on ERRI-low track: the
    stability values are several times those of the same vehicle at 20 m/s.  (They stay below EN 14363's limits:
    the thesis vehicle's light wheelsets and 8 mm flange clearance bound the hunting forces; closing note.)  The
    thesis truck (critical speed 30 m/s) hunting at 50 m/s fails the bogie-frame acceleration criterion, and
    passes at 20 m/s."""
    from railhunt.solvers.ontrack.run import run_track_test

    m = load_model("vehicle")
    irr = ir.synthesise("erri_low", 500.0, seed=0)
    res = {}
    for V in (20.0, 60.0):
        p = m.parameters(V=V)
        res[V] = run_track_test(m, p, m.u_default, track_inputs(m, p, tangent(500.0), irr))
        assert res[V].sim.status == "completed"
    regimes = res[60.0].sim.y[:, [w.regime_output for w in m.structure.wheelsets]]
    assert np.any(regimes > 0) and not np.any(res[20.0].sim.y[:, [w.regime_output for w in m.structure.wheelsets]])
    for k in ("sum_Y_rms", "bogie_accel_rms"):
        assert res[60.0].criteria[k]["value"] > 3 * res[20.0].criteria[k]["value"], k
    tr = load_model("truck")
    for V, verdict in ((20.0, True), (50.0, False)):
        p = tr.parameters(V=V)
        r = run_track_test(tr, p, tr.u_default, track_inputs(tr, p, tangent(500.0), irr))
        assert r.sim.status == "completed"
        assert r.criteria["bogie_accel_rms"]["passed"] is verdict, V
