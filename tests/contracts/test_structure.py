"""The structure contract: analyses find states, inputs and outputs through the manifest's structure block,
never by name.  A model whose every name is changed runs through every command with the same numbers."""

from __future__ import annotations

import ast
import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from railhunt.solvers import load_model
from railhunt.solvers.runtime.paths import PACKAGED_MODELS
from railhunt.tools.cli import main

ROOT = Path(__file__).resolve().parents[2]
THESIS_NAME = re.compile(r"^(y|psi|phi|yd|psid|phid)_(w|f|b|c|rail_[LR])\d*$|^(regime|Y_L|Q_L|YQ_L|u_L)_w\d+$")


def _all_state_names() -> set[str]:
    names = set()
    for d in PACKAGED_MODELS.iterdir():
        if (d / "manifest.json").is_file():
            m = json.loads((d / "manifest.json").read_text())
            names |= {s["name"] for s in m["states"]} | {s["name"] for s in m["outputs"]}
    return names


def test_runtime_and_command_line_contain_no_thesis_state_names():
    names = _all_state_names()
    found = []
    for folder in ("solvers", "tools"):
        for path in sorted((ROOT / folder).glob("*.py")):
            tree = ast.parse(path.read_text())
            for node in ast.walk(tree):
                if isinstance(node, ast.Constant) and isinstance(node.value, str):
                    text = node.value
                    if text in names or THESIS_NAME.match(text) or re.match(r"^(y|psi|yd|psid)_(w|f|rail_[LR])$",
                                                                           text.rstrip("{")):
                        found.append(f"{path.relative_to(ROOT)}:{node.lineno}: {text!r}")
    assert not found, "state/output names used as literals:\n" + "\n".join(found)


@pytest.mark.parametrize("name", ["wheelset", "wheelset_conical", "truck", "vehicle"])
def test_structure_block_covers_every_state_once_and_matches_the_model(name):
    m = load_model(name)
    s = m.structure
    seen = [k for b in s.bodies for k in list(b.coordinates.values()) + list(b.rates.values())]
    assert sorted(seen) == list(range(m.nx))
    for w in s.wheelsets:
        assert {"k_px", "k_py"} <= set(w.inputs)
        assert m.manifest["states"][w.lateral]["unit"] == "m" and m.manifest["states"][w.yaw]["unit"] == "rad"
        assert m.manifest["states"][w.lateral_rate]["unit"] == "m/s"
    assert s.wheelsets[0].leading
    assert s.run_length_s == (50.0 if name.startswith("wheelset") else 10.0)
    assert (s.carbody is not None) == (name == "vehicle")


def _renamed_copy(tmp_path, name: str) -> Path:
    """The generated model with every state, input and output renamed (``q0``, ``in0``, ``out0``, ...)."""
    root = tmp_path / "models"
    shutil.copytree(PACKAGED_MODELS / name, root / name)
    mpath = root / name / "manifest.json"
    man = json.loads(mpath.read_text())
    for key, prefix in (("states", "q"), ("inputs", "in"), ("outputs", "out")):
        for k, s in enumerate(man[key]):
            s["name"] = f"{prefix}{k}"
    mpath.write_text(json.dumps(man))
    return root


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


@pytest.mark.slow
def test_a_model_with_other_names_gives_the_same_answers(tmp_path, monkeypatch, capsys):
    from railhunt.solvers.control.laws import SwitchingLaw
    from railhunt.solvers.control.semiactive import run_law

    law = SwitchingLaw("relative_yaw", 2.85e5, 2.85e6, threshold=0.001)
    truck = load_model("truck")
    ref_law = run_law(truck, truck.p_default, truck.u_default, law, 25.0, t_end=2.0)
    ref_bif = _json(capsys, ["bifurcation", "--model", "truck", "--points", "1", "--json"])
    ref_cs = _json(capsys, ["critical-speed", "--model", "truck", "--json", "--set", "k_px=2.85e6"])
    ref_sched = _json(capsys, ["schedule-stiffness", "speed", "--model", "truck", "--speeds", "30", "--json"])
    assert main(["simulate", "--model", "truck", "--speed", "40", "--t-end", "1", "--out", str(tmp_path / "a")]) == 0
    ref_sim = np.load(tmp_path / "a" / "simulation.npz")
    capsys.readouterr()

    monkeypatch.setenv("RAILHUNT_GENERATED", str(_renamed_copy(tmp_path, "truck")))
    other = load_model("truck")
    assert other is not truck and other.state_names[0] == "q0" and other.input_names[0] == "in0"
    cs = _json(capsys, ["critical-speed", "--model", "truck", "--json", "--set", "k_px=2.85e6"])
    assert cs["critical_speed_mps"] == pytest.approx(ref_cs["critical_speed_mps"], rel=1e-12)
    assert cs["instability_intervals_mps"] == pytest.approx(ref_cs["instability_intervals_mps"], rel=1e-12) \
        if all(v is not None for iv in cs["instability_intervals_mps"] for v in iv) else True
    sched = _json(capsys, ["schedule-stiffness", "speed", "--model", "truck", "--speeds", "30", "--json"])
    assert sched["points"][0]["k_px"] == pytest.approx(ref_sched["points"][0]["k_px"], rel=1e-9)
    assert main(["simulate", "--model", "truck", "--speed", "40", "--t-end", "1", "--out", str(tmp_path / "b")]) == 0
    sim = np.load(tmp_path / "b" / "simulation.npz")
    np.testing.assert_array_equal(sim["x"], ref_sim["x"])
    for f in ("time_histories.png", "phase_portraits.png", "rail_displacements.png"):
        assert (tmp_path / "b" / f).stat().st_size > 0
    assert main(["demo", "--model", "truck", "--no-vehicle"]) == 0
    assert "rails pushed outwards" in capsys.readouterr().out
    f = tmp_path / "s.toml"
    f.write_text('model = "truck"\nmethod = "thesis"\n[grid]\nk_px = [2.85e6]\n')
    assert main(["study", str(f), "--out", str(tmp_path / "st"), "--workers", "1"]) == 0
    row = (tmp_path / "st" / "results.csv").read_text().splitlines()[1].split(",")
    assert 40 < float(row[2]) < 80
    capsys.readouterr()
    bif = _json(capsys, ["bifurcation", "--model", "truck", "--points", "1", "--json"])
    assert bif["linear_critical_speed_mps"] == pytest.approx(ref_bif["linear_critical_speed_mps"], rel=1e-12)
    assert [q["amplitude_m"] for q in bif["branch"]] == pytest.approx([q["amplitude_m"] for q in ref_bif["branch"]],
                                                                      rel=1e-9)
    got = run_law(other, other.p_default, other.u_default, law, 25.0, t_end=2.0)
    assert got == ref_law


def test_role_and_per_wheelset_input_names(capsys):
    truck = load_model("truck")
    u, _ = truck.split_settings({"k_px": 1e6})
    assert all(u[i] == 1e6 for i in truck.input_indices("k_px"))
    u, _ = truck.split_settings({"k_px@w2": 2e6})
    k = truck.input_indices("k_px")
    assert u[k[1]] == 2e6 and u[k[0]] == truck.u_default[k[0]]
    with pytest.raises(ValueError, match="no input 'k_px' on body 'w7'"):
        truck.split_settings({"k_px@w7": 1.0})
    assert main(["critical-speed", "--model", "truck", "--set", "k_px@w9=1e6"]) == 2
    assert "w9" in capsys.readouterr().err
