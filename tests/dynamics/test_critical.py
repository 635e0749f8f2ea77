"""Linear critical speed: Hopf refinement, conicity scaling, Table 2-4, command line."""

import json

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds, least_damped
from railhunt.solvers.studies.tables import THESIS_TABLES, uniform_inputs
from railhunt.tools.cli import main


def test_hopf_refinement_zero_real_part_inside_bracket(ws):
    r = critical_speeds(ws, u=uniform_inputs(ws, 9.12e5, 5.84e5), v_max=120, n_grid=60)
    assert r.status == "hunting onset found" and len(r.crossings) == 1
    c = r.crossings[0]
    assert c.bracket_mps[0] <= c.speed_mps <= c.bracket_mps[1]
    assert abs(c.real_part_at_speed) < 1e-8
    # stable just below, unstable just above (0.001 m/s resolution)
    assert least_damped(ws, ws.p_default, ws.u_default, c.speed_mps - 1e-3)[0] < 0
    assert least_damped(ws, ws.p_default, ws.u_default, c.speed_mps + 1e-3)[0] > 0
    assert r.intervals == [[c.speed_mps, None]]


def test_critical_speed_scales_with_inverse_root_conicity():
    """V_c ~ lambda^-1/2 (eq 2.48) for the constant-conicity wheelset of section 2.3.1."""
    m = load_model("wheelset_conical")
    lams = np.array([0.05, 0.085, 0.125, 0.18, 0.25])
    vc = []
    for lam in lams:
        r = critical_speeds(m, m.parameters(lambda_=lam), v_max=250, n_grid=80)
        vc.append(r.critical_speed_mps)
    slope = np.polyfit(np.log(lams), np.log(vc), 1)[0]
    assert -0.6 < slope < -0.4, slope


def test_stable_up_to_vmax_is_an_explicit_result(ws):
    r = critical_speeds(ws, u=uniform_inputs(ws, 2.85e6, 1.84e6), v_min=5, v_max=50, n_grid=20)
    assert r.critical_speed_mps is None and r.intervals == [] and "stable up to V_max" in r.status


def test_unstable_at_vmin_is_an_explicit_result(ws):
    r = critical_speeds(ws, u=uniform_inputs(ws, 2.85e4, 5.84e4), v_min=20, v_max=40, n_grid=10)
    assert r.intervals == [[None, None]] and "unstable at V_min" in r.status


def test_table_2_4_linear_within_5_percent_of_thesis(ws):
    tab = THESIS_TABLES["2-4"]
    p = ws.parameters(**tab["set"])
    worst = 0.0
    for i, kpx in enumerate(tab["k_px"]):
        for j, kpy in enumerate(tab["k_py"]):
            vc = critical_speeds(ws, p, uniform_inputs(ws, kpx, kpy), v_max=120, n_grid=60).critical_speed_mps
            worst = max(worst, abs(vc / tab["thesis"][i][j] - 1))
    assert worst < 0.05, worst


def test_cli_json_matches_api(capsys, ws):
    assert main(["critical-speed", "--model", "wheelset", "--json", "--set", "k_px=2.85e5", "--grid", "60"]) == 0
    out = json.loads(capsys.readouterr().out)
    api = critical_speeds(ws, ws.p_default, uniform_inputs(ws, 2.85e5, ws.u_default[ws.input_indices("k_py")[0]]),
                          n_grid=60)
    assert out["model"] == "wheelset"
    assert out["critical_speed_mps"] == pytest.approx(api.critical_speed_mps, abs=1e-6)
    assert out["instability_intervals_mps"][0][1] is None
    assert out["parameters"]["m_w"] == 1751.0 and out["inputs"]["k_px1"] == 2.85e5


def test_cli_plot_is_written(tmp_path):
    f = tmp_path / "locus.png"
    assert main(["critical-speed", "--grid", "40", "--plot", str(f)]) == 0
    assert f.stat().st_size > 10000


def test_cli_rejects_bad_speed_range(capsys):
    assert main(["critical-speed", "--v-min", "50", "--v-max", "10"]) == 2
    assert "--v-min 50 m/s must be below --v-max 10 m/s" in capsys.readouterr().err
