"""Studies: built-ins, TOML, resumability (every case computed exactly once), failures recorded."""

import json

import pytest

from railhunt.solvers.studies import methods as studies
from railhunt.solvers.studies.runner import run_study
from railhunt.solvers.studies.schema import load_study


def test_builtin_table_study_linear_matches_thesis_within_5_percent(tmp_path):
    st = load_study("thesis-2-4")
    rows = run_study(st, tmp_path, workers=2, method="linear")
    assert len(rows) == 20
    for r in rows:
        assert abs(r["critical_speed_mps"] / r["thesis_critical_speed_mps"] - 1) < 0.05
    assert (tmp_path / "results.csv").read_text().startswith("k_px_N/m,k_py_N/m,method,critical_speed_mps")


def test_interrupted_study_resumes_computing_each_case_once(tmp_path, monkeypatch):
    f = tmp_path / "s.toml"
    f.write_text('name = "small"\nmodel = "wheelset_conical"\n[grid]\nlambda_ = [0.05, 0.1, 0.15, 0.2]\n')
    st = load_study(str(f))
    calls = []
    real = studies.run_case

    def counting(model, settings, method, options):
        calls.append(settings["lambda_"])
        if len(calls) == 3 and not getattr(counting, "interrupted", False):
            counting.interrupted = True
            raise KeyboardInterrupt  # the user stops the study mid-way
        return real(model, settings, method, options)

    monkeypatch.setattr(studies, "run_case", counting)
    with pytest.raises(KeyboardInterrupt):
        run_study(st, tmp_path / "out", workers=1)
    first = [json.loads(line)["case"]["lambda_"] for line in (tmp_path / "out/cases.jsonl").read_text().splitlines()]
    assert first == [0.05, 0.1]
    rows = run_study(st, tmp_path / "out", workers=1)
    assert [r["lambda_"] for r in rows] == [0.05, 0.1, 0.15, 0.2]
    # 0.15 was interrupted once and computed once; every other case exactly once
    assert sorted(calls) == sorted([0.05, 0.1, 0.15, 0.15, 0.2])
    rows2 = run_study(st, tmp_path / "out", workers=1)
    assert len(calls) == 5 and rows2 == rows


def test_failed_case_is_recorded_and_does_not_stop_the_others(tmp_path, monkeypatch):
    import railhunt.solvers.studies.methods as studies

    real = studies.run_case

    def flaky(model_name, settings, method, options):
        if settings["lambda_"] == 0.2:
            raise RuntimeError("equilibrium did not converge (injected)")
        return real(model_name, settings, method, options)

    monkeypatch.setattr(studies, "run_case", flaky)
    f = tmp_path / "s.toml"
    f.write_text('model = "wheelset_conical"\n[grid]\nlambda_ = [0.1, 0.2, 0.15]\n')
    rows = run_study(load_study(str(f)), tmp_path / "o", workers=1)
    assert rows[0]["critical_speed_mps"] > 0 and rows[0]["error"] == "" and rows[2]["critical_speed_mps"] > 0
    assert rows[1]["error"] == "RuntimeError: equilibrium did not converge (injected)"


def test_bad_study_file_is_a_clear_error(tmp_path):
    f = tmp_path / "x.toml"
    f.write_text('model = "wheelset"\n')
    with pytest.raises(ValueError, match=r"needs a \[grid\] table"):
        load_study(str(f))
    with pytest.raises(ValueError, match="no built-in study or file"):
        load_study("thesis-9-9")


def test_dask_local_cluster_gives_the_same_table_as_the_process_pool(tmp_path):
    pytest.importorskip("distributed", reason="dask[distributed] is part of the test extra")
    f = tmp_path / "s.toml"
    f.write_text('name = "small"\nmodel = "wheelset_conical"\n[grid]\nlambda_ = [0.05, 0.1, 0.2]\n')
    st = load_study(str(f))
    pool = run_study(st, tmp_path / "pool", workers=2)
    dask = run_study(st, tmp_path / "dask", workers=2, scheduler="local")
    assert dask == pool and all(r["critical_speed_mps"] > 0 for r in pool)
    assert (tmp_path / "dask/results.csv").read_text() == (tmp_path / "pool/results.csv").read_text()


def test_thesis_5_2_cases_and_result_columns(tmp_path, monkeypatch):
    """The built-in control study covers the thesis's thresholds 0..6 mrad, eq 5.1, the yaw-work law, both passive
    ends and the k_py variant, and writes the columns the thesis's Table 5-2 comparison needs (the analysis
    itself is stubbed here: it is tested in test_control.py)."""
    st = load_study("thesis-5-2")
    cases = st.cases()
    yaw = [c["threshold"] for c in cases if c["law"] == "relative_yaw" and c.get("target", "k_px") == "k_px"]
    assert yaw == [0.0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.006]
    assert {c["law"] for c in cases} == {"relative_yaw", "lateral", "yaw_work", "passive_lo", "passive_hi"}
    assert st.fixed["k_lo"] == 2.85e5 and st.fixed["k_hi"] == 2.85e6 and st.fixed["k_py"] == 5.84e5
    seen = []

    def fake(model, settings, method, options):
        seen.append(settings)
        return {"onset_speed_mps": 20.0, "flange_hunting_speed_mps": 20.0 + 1e4 * settings["threshold"],
                "bounded_amplitude_m": 1e-3, "amplitude_speed_mps": 30.0, "fraction_stiff": 0.1,
                "switches_per_s": 10.0, "peak_carbody_accel_mps2": 0.3, "decay_time_s": None,
                "critical_speed_mps": 20.0}

    monkeypatch.setattr(studies, "run_case", fake)
    rows = run_study(st, tmp_path, workers=1)
    assert len(rows) == len(cases) == len(seen)
    header = (tmp_path / "results.csv").read_text().splitlines()[0].split(",")
    for col in ("law", "target", "threshold_rad", "threshold_m", "onset_speed_mps", "flange_hunting_speed_mps",
                "bounded_amplitude_m", "amplitude_speed_mps"):
        assert col in header
    lat = [r for r in rows if r["law"] == "lateral"]
    assert [r["threshold_m"] for r in lat] == [0.002, 0.005] and all(r["threshold_rad"] == "" for r in lat)
    assert all(s["k_py"] == 5.84e5 for s in seen if s.get("target") != "k_py")
