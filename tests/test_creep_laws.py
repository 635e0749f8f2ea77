"""Creep-force saturation laws: Polach's method against Kalker's linear theory at small creepage and against the
adhesion limit mu N at large creepage; selectable in a spec."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from railhunt.modelgen import creep
from railhunt.tools.cli import main

FX, FY, LIM, KA, KS = sp.symbols("fx fy lim kA kS", real=True)


def _force(law, fx, fy, limit, ka=1.0, ks=1.0):
    factor = (creep.polach_factor(FX, FY, LIM, KA, KS) if law == "polach"
              else creep.vermeulen_johnson_factor(FX, FY, LIM))
    f = float(factor.subs({FX: fx, FY: fy, LIM: limit, KA: ka, KS: ks}))
    return f * math.hypot(fx, fy)


@pytest.mark.parametrize("law", ["polach", "vermeulen_johnson"])
def test_small_creepage_is_kalkers_linear_force(law):
    # Kalker's linear force 1 % of mu N: the saturated force within 1 % of it (Polach: within (pi e / 4)^2)
    for fx, fy in ((120.0, 0.0), (0.0, 120.0), (80.0, -90.0)):
        f_lin = math.hypot(fx, fy)
        assert _force(law, fx, fy, 12000.0) == pytest.approx(f_lin, rel=1e-2)
    assert _force("polach", 1.0, 0.0, 12000.0) == pytest.approx(1.0, rel=1e-7)


@pytest.mark.parametrize("law", ["polach", "vermeulen_johnson"])
def test_large_creepage_saturates_at_mu_n(law):
    for k in (1e2, 1e3, 1e4):
        f = _force(law, 12000.0 * k, 0.0, 12000.0)
        assert f == pytest.approx(12000.0, rel=2.0 / k)   # 2 mu N / pi (1/e + pi/2 - 1/e) -> mu N
        assert f <= 12000.0 * (1 + 1e-12)


def test_polach_reduction_factors_scale_the_initial_slope_and_the_series_joins():
    # F -> (k_A + k_S) / 2 F_Kalker at small creepage
    assert _force("polach", 10.0, 0.0, 12000.0, ka=1.0, ks=0.4) == pytest.approx(0.7 * 10.0, rel=1e-6)
    # the series branch of atan(x) / x meets the closed form at x = 1e-3
    e = 1e-3 * 4 / math.pi
    lo, hi = e * 12000.0 * (1 - 1e-9), e * 12000.0 * (1 + 1e-9)
    below, above = _force("polach", lo, 0.0, 12000.0) / lo, _force("polach", hi, 0.0, 12000.0) / hi
    assert below == pytest.approx(above, rel=1e-12)
    # monotone in the creepage
    fs = [_force("polach", 12000.0 * s, 0.0, 12000.0) for s in np.logspace(-3, 3, 40)]
    assert np.all(np.diff(fs) > 0)


@pytest.mark.slow
def test_a_polach_wheelset_is_generated_from_its_spec_and_hunts_near_the_vj_one(tmp_path, monkeypatch, capsys):
    import json

    spec = tmp_path / "ws_polach.toml"
    spec.write_text('extends = "wheelset"\nname = "wheelset_polach"\n[derivation]\ncreep_law = "polach"\n')
    models = tmp_path / "models"
    monkeypatch.setenv("RAILHUNT_MODELS", str(models))
    assert main(["regenerate-model", "--spec", str(spec), "--models-dir", str(models)]) == 0
    capsys.readouterr()
    out = {}
    for m in ("wheelset", "wheelset_polach"):
        assert main(["critical-speed", "--model", m, "--json"]) == 0
        out[m] = json.loads(capsys.readouterr().out)["critical_speed_mps"]
    manifest = json.loads((models / "wheelset_polach" / "manifest.json").read_text())
    assert manifest["options"]["creep_law"] == "polach"
    # both laws have Kalker's slope at small creepage; they differ in the spin-dominated saturation of the centred
    # wheelset (VJ's 1 - beta/3 against Polach's 1 - O(e^2))
    assert out["wheelset_polach"] == pytest.approx(out["wheelset"], rel=0.10)
