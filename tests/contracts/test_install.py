"""A normal (non-editable) install works from anywhere: build the wheel, install it with its dependencies into a
fresh virtual environment, and run commands from an unrelated folder."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert r.returncode == 0, f"{cmd}: {r.stdout[-2000:]} {r.stderr[-3000:]}"
    return r


@pytest.mark.slow
def test_wheel_installs_into_a_fresh_venv_and_runs_from_anywhere(tmp_path):
    wheels = tmp_path / "wheels"
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w", str(wheels),
          str(ROOT)], cwd=tmp_path)
    (whl,) = wheels.glob("railhunt-*.whl")
    names = zipfile.ZipFile(whl).namelist()
    # one namespace, the models (manifest, C, serialized functions) and templates as package data
    assert {n.split("/")[0] for n in names} == {"railhunt", f"{whl.name.split('-py3')[0]}.dist-info"}
    for f in ("railhunt/generated/vehicle/manifest.json", "railhunt/generated/vehicle/vehicle.c",
              "railhunt/generated/vehicle/rhs.casadi", "railhunt/templates/model.c.j2"):
        assert f in names
    # every module of every wing, the shipped specs, and the profile files and contact tables with their licences
    shipped = [f for top in ("solvers", "modelgen", "tools") for f in (ROOT / top).rglob("*.py")]
    shipped += list((ROOT / "modelgen" / "specs").glob("*.toml"))
    shipped += [f for d in ("profiles", "tables") for f in (ROOT / "solvers" / "wheelrail" / d).rglob("*")
                if f.is_file()]
    missing = [str(f.relative_to(ROOT)) for f in shipped if "__pycache__" not in f.parts
               and f"railhunt/{f.relative_to(ROOT).as_posix()}" not in names]
    assert not missing, f"not in the wheel: {missing}"
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", str(venv)])
    py = venv / "bin" / "python"
    _run([str(py), "-m", "pip", "install", "-q", str(whl)], timeout=900)
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("RAILHUNT_GENERATED", "RAILHUNT_MODELS", "PYTHONPATH")}
    env["RAILHUNT_MODELS"] = str(tmp_path / "user-models")
    rh = str(venv / "bin" / "railhunt")
    where = _run([str(py), "-c", "import railhunt.solvers as s; print(s.__file__)"], cwd=work, env=env).stdout
    assert str(venv) in where and str(ROOT) not in where
    r = _run([rh, "critical-speed", "--model", "vehicle", "--json"], cwd=work, env=env, timeout=600)
    installed = json.loads(r.stdout)

    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics.critical import critical_speeds

    here = critical_speeds(load_model("vehicle"))
    assert installed["critical_speed_mps"] == pytest.approx(here.critical_speed_mps, rel=1e-9)
    models = json.loads(_run([rh, "models", "--json"], cwd=work, env=env).stdout)
    assert {m["model"] for m in models} >= {"wheelset", "truck", "vehicle"}
    assert all(str(venv) in m["folder"] for m in models)
    _run([rh, "regenerate-model", "--check"], cwd=work, env=env, timeout=600)
    # regenerating into a user-chosen folder, then loading from it (the installed package is left alone)
    mine = tmp_path / "mine"
    _run([rh, "regenerate-model", "wheelset_conical", "--models-dir", str(mine)], cwd=work, env=env, timeout=600)
    env_mine = {**env, "RAILHUNT_GENERATED": str(mine)}
    r = _run([rh, "critical-speed", "--model", "wheelset_conical", "--json"], cwd=work, env=env_mine)
    assert json.loads(r.stdout)["critical_speed_mps"] > 0
    assert not list(work.iterdir()), "a command wrote into the working folder"
