"""Faults a long-running tool must survive: damaged files, interrupts, concurrent runs, silent servers."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from railhunt.solvers.runtime.model import Model, ModelError
from railhunt.solvers.runtime.paths import PACKAGED_MODELS
from railhunt.solvers.studies.runner import run_study
from railhunt.solvers.studies.schema import load_study
from railhunt.solvers.studies.store import CaseStore
from railhunt.tools.cli import main

RAILHUNT = [sys.executable, "-m", "railhunt.tools.cli"]
#: Six cases of about 2.5 s each (thesis method on the new-wheel wheelset).
SLOW_STUDY = 'model = "wheelset"\nmethod = "thesis"\n[grid]\nk_px = [2.85e4, 9.12e4, 2.85e5, 9.12e5, 2.85e6, 5e6]\n'


def test_damaged_cached_library_is_detected_and_rebuilt(tmp_path):
    # every load happens in a child process: damaging a library this process had mapped would crash it (SIGBUS),
    # which is what the checksum prevents in the child
    code = ("import warnings, railhunt.solvers.runtime.model as m; warnings.simplefilter('always');"
            "x = m.Model('wheelset_conical'); print(x.backend, x.rhs(x.initial_state())[0])")
    env = {**os.environ, "RAILHUNT_CACHE": str(tmp_path / "cache")}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0 and r.stdout.startswith("c "), r.stderr  # built the library
    (lib,) = (tmp_path / "cache").rglob("*.so")
    good = lib.read_bytes()
    for damage in (good[: len(good) // 3], good[:4000] + bytes([good[4000] ^ 0xFF]) + good[4001:]):
        lib.write_bytes(damage)
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
        assert r.returncode == 0, r.stderr
        assert r.stdout.startswith("c ") and "damaged" in r.stderr and "rebuilding" in r.stderr
        assert lib.read_bytes() == good  # rebuilt from the same C source (deterministic compile)


def _copy_model(tmp_path, name="wheelset_conical") -> Path:
    root = tmp_path / "models"
    shutil.copytree(PACKAGED_MODELS / name, root / name)
    return root


@pytest.mark.parametrize("victim", ["rhs.casadi", "jac_x.casadi", "wheelset_conical.h"])
def test_check_names_a_truncated_or_flipped_file(tmp_path, victim, capsys):
    root = _copy_model(tmp_path)
    f = root / "wheelset_conical" / victim
    data = f.read_bytes()
    f.write_bytes(data[: len(data) // 2])
    assert main(["regenerate-model", "wheelset_conical", "--check", "--models-dir", str(root)]) == 1
    assert f"{victim} (sha256)" in capsys.readouterr().out
    f.write_bytes(data[:100] + bytes([data[100] ^ 1]) + data[101:])
    assert main(["regenerate-model", "wheelset_conical", "--check", "--models-dir", str(root)]) == 1
    f.write_bytes(data)
    assert main(["regenerate-model", "wheelset_conical", "--check", "--models-dir", str(root)]) == 0


def test_truncated_serialized_function_is_refused_before_loading(tmp_path, monkeypatch):
    root = _copy_model(tmp_path)
    f = root / "wheelset_conical" / "rhs.casadi"
    f.write_bytes(f.read_bytes()[:-200])
    monkeypatch.setenv("RAILHUNT_GENERATED", str(root))
    with pytest.raises(ModelError, match=r"rhs.casadi is damaged: sha256 .* run `railhunt regenerate-model"):
        Model("wheelset_conical", backend="vm")


def test_a_second_run_on_the_same_out_is_refused(tmp_path, capsys):
    f = tmp_path / "s.toml"
    f.write_text('model = "wheelset_conical"\n[grid]\nlambda_ = [0.05, 0.1]\n')
    out = tmp_path / "o"
    out.mkdir()
    with CaseStore(out):  # another run holds the folder
        assert main(["study", str(f), "--out", str(out), "--workers", "1"]) == 2
        err = capsys.readouterr().err
        assert "is in use by another running study" in err and f"pid {os.getpid()}" in err
        assert not (out / "cases.jsonl").exists()
    assert main(["study", str(f), "--out", str(out), "--workers", "1"]) == 0  # released


def test_torn_last_line_is_cut_and_the_case_recomputed(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text('model = "wheelset_conical"\n[grid]\nlambda_ = [0.05, 0.1, 0.2]\n')
    st = load_study(str(f))
    out = tmp_path / "o"
    first = run_study(st, out, workers=1)
    lines = (out / "cases.jsonl").read_text().splitlines(keepends=True)
    # the run was killed while writing the third record
    (out / "cases.jsonl").write_text("".join(lines[:2]) + lines[2][: len(lines[2]) // 2])
    again = run_study(st, out, workers=1)
    recs = [json.loads(ln) for ln in (out / "cases.jsonl").read_text().splitlines()]
    assert len(recs) == 3 and len({r["key"] for r in recs}) == 3
    assert again == first


def _records(out: Path) -> list[dict]:
    p = out / "cases.jsonl"
    if not p.exists():
        return []
    return [json.loads(ln) for ln in p.read_text().splitlines() if ln.strip()]


@pytest.mark.slow
# the pool with Ctrl-C and the serial path with SIGTERM: both signals reach the same handler in either path
@pytest.mark.parametrize("workers, sig", [("2", signal.SIGINT), ("1", signal.SIGTERM)])
def test_interrupted_study_stops_promptly_and_resumes_to_one_record_per_case(tmp_path, workers, sig):
    f = tmp_path / "s.toml"
    f.write_text(SLOW_STUDY)
    out = tmp_path / "o"
    proc = subprocess.Popen([*RAILHUNT, "study", str(f), "--out", str(out), "--workers", workers],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while not _records(out) and time.monotonic() - t0 < 120:
        time.sleep(0.1)
    assert _records(out), "no case finished within 120 s"
    proc.send_signal(sig)
    # how fast it stops is measured in benchmarks/bench_interrupt.py (a loaded machine stretches any wall time);
    # the timeout only catches a run that would not stop at all
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "cases are stored" in err
    n_kept = len(_records(out))
    assert 1 <= n_kept < 6
    r = subprocess.run([*RAILHUNT, "study", str(f), "--out", str(out), "--workers", workers], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    recs = _records(out)
    assert len(recs) == 6 and len({x["key"] for x in recs}) == 6 and all(x["ok"] for x in recs)


class _SilentServer:
    """Accepts TCP connections and never answers (a firewall or a hung scheduler)."""

    def __init__(self):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(8)
        self.port = self.sock.getsockname()[1]
        self.conns = []
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self):
        while True:
            try:
                c, _ = self.sock.accept()
            except OSError:
                return
            self.conns.append(c)

    def close(self):
        for c in self.conns:
            c.close()
        self.sock.close()


@pytest.mark.slow
def test_silent_or_refused_scheduler_is_a_clear_error_within_the_timeout(tmp_path):
    pytest.importorskip("distributed", reason="dask[distributed] is part of the test extra")
    f = tmp_path / "s.toml"
    f.write_text('model = "wheelset_conical"\n[grid]\nlambda_ = [0.05]\n')
    srv = _SilentServer()
    free = socket.socket()
    free.bind(("127.0.0.1", 0))
    refused_port = free.getsockname()[1]
    free.close()
    try:
        for port in (srv.port, refused_port):
            # the subprocess timeout catches a hang; the error's own text says it waited the 2 s given
            r = subprocess.run([*RAILHUNT, "study", str(f), "--out", str(tmp_path / "o"), "--scheduler",
                                f"tcp://127.0.0.1:{port}", "--scheduler-timeout", "2"],
                               capture_output=True, text=True, timeout=120)
            assert r.returncode == 2, r.stderr
            lines = r.stderr.strip().splitlines()
            assert len(lines) == 1 and "no Dask scheduler answered within 2 s" in lines[0], r.stderr
            assert not (tmp_path / "o").exists()
    finally:
        srv.close()
