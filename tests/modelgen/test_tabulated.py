"""Tabulated-contact models: closed forms given as tables equal their closed-form models; the S1002/UIC60 models
are mirror symmetric, their exact Jacobians match finite differences across contact branches, and their branches
share each wheel's load."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.nonlinear import equilibrium


def _same_parameters(a, b):
    p = b.p_default.copy()
    for n, info in b.params.items():
        if n in a.params:
            p[info.index] = a.p_default[a.params[n].index]
    return p


def _tread_states(rng, n, lim=0.006, rail=True):
    xs = []
    for _ in range(n):
        x = np.array([rng.uniform(-lim, lim), rng.normal(0, 2e-3), rng.normal(0, 0.05), rng.normal(0, 0.05),
                      rng.normal(0, 2e-5), rng.normal(0, 2e-5)])
        xs.append(x if rail else x[:4])
    return xs


@pytest.mark.parametrize("closed, table, rail", [("wheelset_conical", "wheelset_cone_table", True),
                                                 ("wheelset", "wheelset_new_table", True)])
def test_a_closed_form_given_as_a_table_is_the_same_model(closed, table, rail):
    a, b = load_model(closed), load_model(table)
    pb = _same_parameters(a, b)
    rng = np.random.default_rng(3)
    lim = 0.007 if closed == "wheelset" else 0.01   # the new wheel's tread ends at y_FC = 8 mm
    for x in _tread_states(rng, 8, lim):
        fa, fb = a.rhs(x, a.u_default, a.p_default), b.rhs(x, b.u_default, pb)
        np.testing.assert_allclose(fb, fa, rtol=1e-9, atol=1e-9 * np.max(np.abs(fa)))
        Ja, Jb = a.jac_x(x, a.u_default, a.p_default), b.jac_x(x, b.u_default, pb)
        np.testing.assert_allclose(Jb, Ja, rtol=1e-7, atol=1e-7 * np.max(np.abs(Ja)))
    va = critical_speeds(a, a.p_default, a.u_default).critical_speed_mps
    vb = critical_speeds(b, pb, b.u_default).critical_speed_mps
    assert vb == pytest.approx(va, rel=5e-3)   # the 0.5 %; measured 3e-8


@pytest.mark.parametrize("name", ["wheelset_s1002", "truck_s1002", "vehicle_s1002"])
def test_s1002_models_are_mirror_symmetric_with_exact_jacobians(name):
    m = load_model(name)
    p, u = m.p_default, m.u_default
    xe = equilibrium(m, p, u)
    assert np.max(np.abs(m.rhs(xe, u, p))) < 1e-8
    np.testing.assert_allclose(m.mirror(xe), xe, atol=1e-10)
    rng = np.random.default_rng(5)
    lead = m.structure.wheelsets[0].lateral
    # the leading wheelset in the tread, across the branch changes (0.2 mm, 4.7-5.1 mm) and in flange contact
    for y in (0.0003, 0.0021, 0.0049, 0.0052, 0.0068, -0.0068):
        x = xe + rng.normal(0, 1e-5, m.nx)
        x[lead] = y
        np.testing.assert_allclose(m.rhs(m.mirror(x), u, p), m.mirror(m.rhs(x, u, p)), rtol=1e-9, atol=1e-8)
        J = m.jac_x(x, u, p)
        h = 1e-8
        fd = np.column_stack([(m.rhs(x + h * e, u, p) - m.rhs(x - h * e, u, p)) / (2 * h) for e in np.eye(m.nx)])
        assert np.max(np.abs(J - fd)) <= 1e-4 * max(1.0, np.max(np.abs(J))), y


def test_s1002_wheel_loads_add_up_and_two_point_contact_has_two_patches():
    m = load_model("wheelset_s1002")
    p, u = m.p_default, m.u_default
    xe = equilibrium(m, p, u)
    q_static = (p[m.params["N_axle"].index] + p[m.params["m_w"].index] * p[m.params["g"].index])
    for y in (0.0, 0.0021, 0.0049):
        x = xe.copy()
        x[0] = y
        out = m.outputs(x, u, p)
        assert out["Q_L_w1"] + out["Q_R_w1"] == pytest.approx(q_static, rel=0.02)
        # y > 0 moves the wheelset towards the left rail (u_L = y - y_rail,L, thesis sign)
        loaded = [k for k in ("FN_LT_w1", "FN_LF_w1") if out[k] > 100.0]
        if y == 0.0049:  # the flange root touches while the tread still carries load
            assert len(loaded) == 2
        assert out["regime_w1"] in (0, 1, 2, 3, 4)
    # flange contact is reported as such
    x = xe.copy()
    x[0] = -0.007
    out = m.outputs(x, u, p)
    assert out["regime_R_w1"] == 2 and out["FN_RF_w1"] > out["FN_RT_w1"]


@pytest.mark.slow
def test_new_wheel_table_keeps_the_thesis_method_speeds(tmp_path):
    """Table 2-4 cells by the thesis method on the closed-form model and on its table: within 2 %."""
    from railhunt.solvers.studies.runner import run_study
    from railhunt.solvers.studies.schema import load_study

    base = load_study("thesis-2-4", method="thesis")
    cells = {"k_px": [2.85e5, 2.85e6], "k_py": [5.84e4, 1.84e6]}
    rows = {}
    for model in ("wheelset", "wheelset_new_table"):
        st = dataclasses.replace(base, model=model, grid=cells, name=f"t-{model}", thesis=None)
        rows[model] = {(r["k_px"], r["k_py"]): r["critical_speed_mps"]
                       for r in run_study(st, tmp_path / model, workers=2, method="thesis")}
    for key, v in rows["wheelset"].items():
        assert rows["wheelset_new_table"][key] == pytest.approx(v, rel=0.02), key


@pytest.mark.slow
def test_profile_study_regenerates_each_setting_and_the_shipped_one_agrees(tmp_path, monkeypatch, capsys):
    """A [profile_grid] study generates one model per profile setting; the setting of the shipped wheelset_s1002,
    given the other way round (inclination named, gauge by value), gives its critical speed."""
    import csv

    from railhunt.tools.cli import main

    f = tmp_path / "s.toml"
    f.write_text('model = "wheelset_s1002"\nmethod = "linear"\n[profile_grid]\ngauge = [1.435]\n'
                 'inclination = [0.025]\n')
    monkeypatch.chdir(tmp_path)
    assert main(["study", str(f), "--out", str(tmp_path / "out")]) == 0
    rows = list(csv.DictReader(open(tmp_path / "out" / "results.csv")))
    by_gauge = {float(r["profile_gauge"]): float(r["critical_speed_mps"]) for r in rows}
    m = load_model("wheelset_s1002")
    vc = critical_speeds(m, m.p_default, m.u_default).critical_speed_mps
    assert by_gauge[1.435] == pytest.approx(vc, rel=1e-6)
    # a rerun finds the variants up to date and every case stored
    capsys.readouterr()
    assert main(["study", str(f), "--out", str(tmp_path / "out")]) == 0
    assert "generating" not in capsys.readouterr().err


def test_commands_run_on_a_tabulated_model(tmp_path, capsys):
    import json

    from railhunt.tools.cli import main

    assert main(["demo", "--model", "wheelset_s1002", "--no-vehicle"]) == 0
    assert main(["critical-speed", "--model", "vehicle_s1002", "--json"]) == 0
    capsys.readouterr()
    assert main(["simulate", "--model", "wheelset_s1002", "--speed", "50", "--t-end", "2", "--out",
                 str(tmp_path / "sim")]) == 0
    assert (tmp_path / "sim" / "simulation.csv").is_file()
    capsys.readouterr()
    assert main(["parameters", "--model", "wheelset_s1002", "--json"]) == 0
    names = {p["name"] for p in json.loads(capsys.readouterr().out)["parameters"]}
    assert {"a", "mu", "r0"} <= names and "lambda_" not in names   # the table replaces the conicity


@pytest.mark.slow
def test_new_wheel_table_keeps_the_vehicle_thesis_method_speeds(tmp_path, monkeypatch):
    """Table 4-3 cells by the thesis method on the thesis vehicle and on the same vehicle with its new wheel given
    as a table (generated here): within 2 %."""
    from railhunt.solvers.studies.runner import run_study
    from railhunt.solvers.studies.schema import load_study
    from railhunt.tools.cli import main

    spec = tmp_path / "vehicle_new_table.toml"
    spec.write_text('extends = "vehicle"\nname = "vehicle_new_table"\nprofile = { closed_form = "new_wheel" }\n')
    models = tmp_path / "models"
    assert main(["regenerate-model", "--spec", str(spec), "--models-dir", str(models)]) == 0
    monkeypatch.setenv("RAILHUNT_MODELS", str(models))
    base = load_study("thesis-4-3", method="thesis")
    cells = {"k_px": [9.12e5], "k_py": [5.84e4, 5.84e5]}
    rows = {}
    for model in ("vehicle", "vehicle_new_table"):
        st = dataclasses.replace(base, model=model, grid=cells, name=f"t-{model}", thesis=None)
        rows[model] = {(r["k_px"], r["k_py"]): (r["critical_speed_mps"], r["linear_critical_speed_mps"])
                       for r in run_study(st, tmp_path / model, workers=2, method="thesis")}
    for key, (v, lin) in rows["vehicle"].items():
        v_tab, lin_tab = rows["vehicle_new_table"][key]
        assert lin_tab == pytest.approx(lin, rel=5e-3), key
        assert v_tab == pytest.approx(v, rel=0.02), key
