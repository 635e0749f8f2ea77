"""Studies: built-ins, TOML, resumability (every case computed exactly once), failures recorded."""

import json

import pytest

from solvers import studies
from solvers.studies import load_study, run_study


def test_builtin_table_study_linear_matches_thesis_within_5_percent(tmp_path):
    st = load_study("thesis-2-4")
    rows = run_study(st, tmp_path, workers=2, method="linear")
    assert len(rows) == 20
    for r in rows:
        assert abs(r["critical_speed_mps"] / r["thesis_critical_speed_mps"] - 1) < 0.05
    assert (tmp_path / "results.csv").read_text().startswith("k_px,k_py,method,critical_speed_mps")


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


def test_failed_case_is_recorded_and_does_not_stop_the_others(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('model = "wheelset_conical"\n[grid]\nlambda_ = [0.1, -1.0]\n')
    rows = run_study(load_study(str(f)), tmp_path / "o", workers=1)
    assert rows[0]["critical_speed_mps"] > 0 and rows[0]["error"] == ""
    assert "lambda_" in rows[1]["error"] and "out of range" in rows[1]["error"]


def test_bad_study_file_is_a_clear_error(tmp_path):
    f = tmp_path / "x.toml"
    f.write_text('model = "wheelset"\n')
    with pytest.raises(ValueError, match="has no 'grid'"):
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
