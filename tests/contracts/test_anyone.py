"""Right on anyone's vehicle: every verdict judges every wheelset, the model's own values are used, user models
are the user's, runs stop and resume cleanly (issue "Right on anyone's vehicle").

The test vehicle is the shipped spec ``coach`` (modelgen/specs/coach.toml): a passenger coach whose hunting mode
is largest on the rear bogie's trailing wheelset, w4, while the leading one moves less than a fifth as much."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.continuation import Branch
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.nonlinear import classify, lateral_motion, quarter_peaks, thesis_method
from railhunt.solvers.dynamics.nonlinear_speed import nonlinear_speed
from railhunt.solvers.dynamics.shooting import OrbitPoint
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.dynamics.stability import equilibrium, hunting_wheelset
from railhunt.solvers.studies.store import CaseStore
from railhunt.tools.cli import main

RAILHUNT = [str(Path(sys.executable).with_name("railhunt"))]


@pytest.fixture(scope="module")
def coach():
    return load_model("coach")


def _hunting_mode_amplitudes(m, V):
    p = m.parameters(V=V)
    xe = equilibrium(m, p, m.u_default)
    lam, vec = np.linalg.eig(m.jac_x(xe, m.u_default, p))
    k = max((i for i in range(len(lam)) if lam[i].imag > 1e-9), key=lambda i: lam[i].real)
    a = np.array([abs(vec[w.lateral, k]) for w in m.structure.wheelsets])
    return a / a.max()


def test_the_coach_hunts_on_its_rear_trailing_wheelset_and_is_measured_there(coach):
    vc = critical_speeds(coach).critical_speed_mps
    amps = _hunting_mode_amplitudes(coach, vc)
    assert int(np.argmax(amps)) == 3 and amps[0] < 0.3  # w4 hunts, w1 nearly still
    assert hunting_wheelset(coach, coach.parameters(V=vc)).label == "wheelset 4"


@pytest.mark.parametrize("name", ["truck", "vehicle"])
def test_in_the_thesis_vehicles_every_wheelset_moves_at_least_90_percent_so_the_leading_one_measures(name):
    """The thesis watched the leading wheelset; on its vehicles that is the wheelset that moves most, within 10 %
    (so its tables keep their values when every wheelset is judged)."""
    m = load_model(name)
    vc = critical_speeds(m).critical_speed_mps
    amps = _hunting_mode_amplitudes(m, vc)
    assert amps.min() >= 0.9, amps
    assert hunting_wheelset(m, m.parameters(V=vc)).label == "wheelset 1"


def test_a_run_of_the_coach_just_below_its_linear_speed_hunts_on_the_rear_bogie(coach):
    """30 s from the thesis disturbance at 39 m/s, below the linear critical speed (subcritical): w4 reaches its
    flange while w1 stays a quarter as large; the verdict is sustained and names w4."""
    c = classify(coach, coach.parameters(V=39.0), coach.u_default, t_end=30.0)
    amps = c.wheelset_amplitudes_m
    assert c.verdict == "sustained" and c.wheelset == "wheelset 4" and c.flange_contact
    assert amps["wheelset 4"] > coach.flange_clearance() and amps["wheelset 1"] < 0.4 * amps["wheelset 4"]


def test_the_coach_thesis_method_speed_agrees_with_longer_runs_on_every_wheelset(coach):
    """The thesis method's answer (10 s runs) lies below the linear critical speed, as a subcritical Hopf needs,
    is decided by w4, and 30 s runs agree: just above it the motion lasts, well below it every wheelset decays."""
    u = coach.u_default
    vc = critical_speeds(coach).critical_speed_mps
    r = thesis_method(coach, coach.p_default, u, guess=vc)
    assert r.critical_speed_mps < vc and r.wheelset == "wheelset 4"
    above = classify(coach, coach.parameters(V=1.01 * r.critical_speed_mps), u, t_end=30.0)
    assert above.verdict == "sustained"
    p = coach.parameters(V=0.97 * r.critical_speed_mps)
    run = simulate(coach, p, t_end=30.0, inputs=u)
    b1, b2 = quarter_peaks(lateral_motion(coach, run.x, equilibrium(coach, p, u)))
    assert np.all(b2 < b1), (b1, b2)


@pytest.mark.slow
def test_the_coach_ramp_speed_lies_below_the_linear_one_and_is_decided_by_w4(coach):
    from railhunt.solvers.dynamics.nonlinear import ramp_method

    vc = critical_speeds(coach).critical_speed_mps
    r = ramp_method(coach, coach.p_default, coach.u_default, v_start=1.3 * vc, rate_mps2=0.05)
    assert r.critical_speed_mps is not None and r.critical_speed_mps < vc and r.wheelset == "wheelset 4"


def test_a_wheel_sliding_along_the_two_point_boundary_is_in_flange_contact():
    """Table 5-2's 5 mrad row: at 31 m/s under eq 5.2 the thesis vehicle's wheels reach the two-point boundary and
    slide along it (the sliding-mode rule), so their excursion never exceeds y_FC; the contact regime says
    two-point contact, and the flange-hunting verdict follows it (it read 43.4 m/s instead of 30.09 while it
    compared the excursion with y_FC)."""
    from railhunt.solvers.control.laws import SwitchingLaw, controller
    from railhunt.solvers.control.semiactive import run_law

    m = load_model("vehicle")
    u0 = m.u_default.copy()
    u0[m.input_indices("k_py")] = 5.84e5
    law = SwitchingLaw("relative_yaw", k_lo=2.85e5, k_hi=2.85e6, threshold=0.005)
    q = m.parameters(V=31.0)
    sim = simulate(m, q, x0=m.initial_state(), t_end=10.0, control=controller(m, law, u0), dt_out=2e-3)
    n = len(sim.t) // 4
    assert m.rail_excursions(sim.x[3 * n:]).max() <= m.flange_clearance(q)
    regimes = np.rint(sim.y[3 * n:, [w.regime_output for w in m.structure.wheelsets]])
    assert np.isin(regimes, (1, 3)).any()
    assert run_law(m, m.p_default, u0, law, 31.0).flange


def _branch(m, hopf, speeds, stable):
    b = Branch(m.name, 45.0, hopf, folds_mps=[min(speeds)], left_range=True)
    b.points = [OrbitPoint(v, 0.5, 1e-3, s, np.ones(2), np.zeros(m.nx)) for v, s in zip(speeds, stable, strict=True)]
    b.nonlinear_critical_speed_mps = min(v for v, s in zip(speeds, stable, strict=True) if s)
    return b


def test_a_subcritical_answer_above_the_linear_speed_is_reported_as_a_contradiction(monkeypatch):
    from railhunt.solvers.dynamics import nonlinear as nl

    m = load_model("wheelset")
    monkeypatch.setattr(nl, "ramp_method", lambda *a, **k: SimpleNamespace(critical_speed_mps=47.0, status="died",
                                                                          wheelset="wheelset 1"))
    v, how, status = nonlinear_speed(m, m.p_default, m.u_default, _branch(m, "subcritical", [46, 46.5], [0, 1]),
                                     45.0)
    assert v is None and status.startswith("contradiction") and "46.5" in status
    # a supercritical branch's cycles lie above its Hopf point: no contradiction
    v, _, _ = nonlinear_speed(m, m.p_default, m.u_default, _branch(m, "supercritical", [46, 46.5], [1, 1]), 45.0)
    assert v == 46.0


@pytest.mark.parametrize("order", [("k_px@w1=1e6", "k_px=2e6"), ("k_px=2e6", "k_px@w1=1e6"),
                                   ("k_px1=1e6", "k_px=2e6")])
def test_a_per_wheelset_setting_wins_over_a_broadcast_one_in_either_order(coach, order):
    st = dict(kv.split("=") for kv in order)
    u, _ = coach.split_settings({k: float(v) for k, v in st.items()})
    k = coach.input_indices("k_px")
    assert u[k[0]] == 1e6 and all(u[i] == 2e6 for i in k[1:])


def test_a_per_body_parameter_wins_over_a_model_wide_one_in_either_order(coach):
    for items in ({"m_f@f1": 3000.0, "m_f": 5000.0}, {"m_f": 5000.0, "m_f@f1": 3000.0}):
        p = coach.parameters(items)
        assert p[coach.params["m_f@f1"].index] == 3000.0 and p[coach.params["m_f@f2"].index] == 5000.0


def test_every_command_takes_the_spec_values_not_the_thesis_defaults(coach, capsys, monkeypatch, tmp_path):
    """The coach's values all differ from the thesis vehicle's where it sets them (k_py 5e5 against 5.84e5, the
    masses, b, l_s); critical-speed, simulate and schedule-stiffness use them."""
    assert main(["critical-speed", "--model", "coach", "--json", "--grid", "30"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["parameters"]["m_c"] == 42000.0 and out["parameters"]["b"] == 1.25
    assert out["inputs"]["k_py1"] == 5e5 and out["inputs"]["k_px1"] == 1.5e6 and out["inputs"]["k_px2"] == 1e6
    from railhunt.tools.commands import schedule

    seen = {}

    def fake(m, p, u, speeds, margin):
        seen["u"], seen["p"] = u.copy(), p.copy()
        return []

    monkeypatch.setattr(schedule, "speed_schedule", fake)
    main(["schedule-stiffness", "speed", "--model", "coach", "--speeds", "20"])
    assert list(seen["u"][coach.input_indices("k_py")]) == [5e5] * 4
    assert seen["p"][coach.params["m_c"].index] == 42000.0
    d = tmp_path / "sim"
    assert main(["simulate", "--model", "coach", "--speed", "30", "--t-end", "0.5", "--out", str(d),
                 "--disturbance", "y@w4=0.004"]) == 0
    text = capsys.readouterr().out
    assert "largest: wheelset 4" in text
    x = np.load(d / "simulation.npz")["x"]
    w4 = coach.structure.wheelsets[3].lateral
    xe = equilibrium(coach, coach.parameters(V=30.0), coach.u_default)
    assert x[0, w4] == pytest.approx(xe[w4] + 0.004, abs=1e-12)
    head = (d / "simulation.csv").read_text().splitlines()[0].split(",")
    assert head[0] == "t (s)" and "y_w1 (m)" in head and "k_py1 (N/m)" in head and "regime_w1 (-)" in head


def test_user_specs_go_to_the_users_folder_and_shadow_only_when_asked(tmp_path, monkeypatch, capsys):
    from railhunt.solvers.runtime.paths import PACKAGED_MODELS

    user = tmp_path / "mine"
    monkeypatch.setenv("RAILHUNT_MODELS", str(user))
    spec = tmp_path / "cone.toml"
    spec.write_text('extends = "wheelset_conical"\nname = "my_cone"\n[values]\nlambda_ = 0.1\n')
    assert main(["regenerate-model", "--spec", str(spec)]) == 0
    assert (user / "my_cone" / "manifest.json").is_file() and not (PACKAGED_MODELS / "my_cone").exists()
    spec.write_text('extends = "wheelset_conical"\nname = "wheelset_conical"\n[values]\nlambda_ = 0.1\n')
    capsys.readouterr()
    assert main(["regenerate-model", "--spec", str(spec)]) == 2
    assert "--replace" in capsys.readouterr().err and not (user / "wheelset_conical").exists()
    assert main(["regenerate-model", "--spec", str(spec), "--replace"]) == 0
    capsys.readouterr()
    assert main(["models", "--json"]) == 0
    row = next(r for r in json.loads(capsys.readouterr().out) if r["name"] == "wheelset_conical")
    assert row["folder"] == str(user / "wheelset_conical")
    assert row["shadows"] == [str(PACKAGED_MODELS / "wheelset_conical")]


def test_a_lock_left_by_a_dead_run_is_taken_over_with_a_notice(tmp_path, capsys):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    (tmp_path / ".lock").write_text(str(dead.pid))
    with CaseStore(tmp_path):
        err = capsys.readouterr().err
        assert f"pid {dead.pid}" in err and "is gone" in err and len(err.strip().splitlines()) == 1
    assert (tmp_path / ".lock").read_text() == ""  # released cleanly: the next run takes it without a notice
    with CaseStore(tmp_path):
        assert capsys.readouterr().err == ""


def _children_of_study(marker: str) -> list[int]:
    out = subprocess.run(["pgrep", "-f", marker], capture_output=True, text=True).stdout
    return [int(x) for x in out.split()]


@pytest.mark.slow
def test_a_study_killed_with_sigkill_leaves_no_worker_and_resumes(tmp_path):
    """kill -9 of a pooled study: its workers die with it (so nothing holds the folder), and the rerun takes the
    folder over with a notice and finishes every case once."""
    f = tmp_path / "killed_study.toml"
    f.write_text('model = "wheelset"\nmethod = "thesis"\n[grid]\nk_px = [2.85e4, 9.12e4, 2.85e5, 9.12e5, 2.85e6, '
                 '5e6]\n')
    out = tmp_path / "o"
    proc = subprocess.Popen([*RAILHUNT, "study", str(f), "--out", str(out), "--workers", "2"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    recs = out / "cases.jsonl"
    for _ in range(1200):
        if recs.exists() and recs.read_text().strip():
            break
        time.sleep(0.1)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    for _ in range(300):  # the kernel ends the workers (PR_SET_PDEATHSIG); poll rather than assume a time
        if not _children_of_study(str(f)):
            break
        time.sleep(0.1)
    assert not _children_of_study(str(f)), "pool workers outlived their killed parent"
    r = subprocess.run([*RAILHUNT, "study", str(f), "--out", str(out), "--workers", "2"], capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "is gone; taking it over" in r.stderr
    keys = [json.loads(ln)["key"] for ln in recs.read_text().splitlines()]
    assert len(keys) == 6 == len(set(keys))


def test_a_decimal_comma_profile_reads_as_its_decimal_point_twin(tmp_path):
    from railhunt.solvers.wheelrail.profile_io import SHIPPED, read

    dots = (SHIPPED / "RUIC519A.dat").read_text()
    (tmp_path / "dot.txt").write_text("# unit: mm\n" + dots)
    (tmp_path / "comma.txt").write_text("\ufeff# unit: mm\n" + dots.replace(".", ","), encoding="utf-8")
    a, b = read(tmp_path / "dot.txt", "wheel"), read(tmp_path / "comma.txt", "wheel")
    assert np.array_equal(a.y, b.y) and np.array_equal(a.z, b.z)


def test_an_irregularity_file_with_a_byte_order_mark_reads_as_without(tmp_path):
    from railhunt.solvers.track.irregularity import load_irregularities

    text = "s_m,alignment_mm\n" + "".join(f"{s},{np.sin(s / 7):.4f}\n" for s in range(50))
    (tmp_path / "a.csv").write_text(text)
    (tmp_path / "b.csv").write_text("\ufeff" + text, encoding="utf-8")
    a, b = load_irregularities(tmp_path / "a.csv"), load_irregularities(tmp_path / "b.csv")
    assert np.array_equal(a.alignment, b.alignment) and np.array_equal(a.s, b.s)


def test_a_wheelset_without_spin_creep_has_a_finite_jacobian_continuous_in_f12(tmp_path, monkeypatch):
    """f12 = 0 on a conical tread: the centred wheelset carries no creep force, where the saturation's square
    root has no derivative; its critical speed is the limit of small f12's."""
    models = tmp_path / "models"
    for name, f12 in (("nospin", 0.0), ("littlespin", 1e-3)):
        spec = tmp_path / f"{name}.toml"
        spec.write_text(f'extends = "wheelset_conical"\nname = "{name}"\n[values]\nf12_t = {f12}\nf22_t = {f12}\n')
        assert main(["regenerate-model", "--spec", str(spec), "--models-dir", str(models)]) == 0
    monkeypatch.setenv("RAILHUNT_GENERATED", str(models))
    m0, m1 = load_model("nospin"), load_model("littlespin")
    J = m0.jac_x(equilibrium(m0, m0.p_default), m0.u_default, m0.p_default)
    assert np.all(np.isfinite(J))
    v0, v1 = critical_speeds(m0).critical_speed_mps, critical_speeds(m1).critical_speed_mps
    assert v0 == pytest.approx(v1, rel=1e-6)


@pytest.mark.slow
def test_a_run_that_never_settles_on_a_cycle_is_reported_as_such(coach):
    """At 45 m/s both of the coach's bogies hunt in flange contact and their motions beat: the run's section keeps
    moving 1e-3 per period after 240 s, so there is no periodic orbit to start a branch on, and the command says
    that rather than "Newton failed" alone."""
    from railhunt.solvers.dynamics.continuation import continue_orbits
    from railhunt.solvers.dynamics.nonlinear import hunting_state

    p, u = coach.p_default, coach.u_default
    b = continue_orbits(coach, p, u, ds=0.05, n_points=1, start=(hunting_state(coach, p, u), 45.0))
    assert not b.points and "did not settle on a periodic cycle" in b.status
