"""Creep-force saturation laws: Polach's method against Kalker's linear theory at small creepage and against the
adhesion limit mu N at large creepage; selectable in a spec."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from railhunt.modelgen.physics import creep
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


def test_shen_hedrick_elkins_scales_the_forces_as_eq_2_10_and_leaves_the_spin_moment_linear():
    """Shen-Hedrick-Elkins and the thesis's modified Vermeulen-Johnson law share the cubic on the resultant of
    Kalker's linear forces; the thesis (eq 2.11) scales the spin moment by the same factor, SHE keeps it."""
    mz, lim = sp.Symbol("mz"), 12000.0
    for fx, fy, m in ((3000.0, -4000.0, 25.0), (30000.0, 10000.0, -40.0), (50.0, 20.0, 3.0)):
        vj = [float(v.subs({FX: fx, FY: fy, mz: m})) for v in creep.saturate("vermeulen_johnson", FX, FY, mz, lim)]
        she = [float(v.subs({FX: fx, FY: fy, mz: m})) for v in creep.saturate("shen_hedrick_elkins", FX, FY, mz, lim)]
        beta = math.hypot(fx, fy) / lim
        eps = 1 - beta / 3 + beta**2 / 27 if beta < 3 else 1 / beta        # eq 2.10
        assert vj == pytest.approx([eps * fx, eps * fy, eps * m], rel=1e-12)
        assert she[:2] == pytest.approx(vj[:2], rel=1e-12) and she[2] == m


@pytest.mark.slow
def test_a_shen_hedrick_elkins_wheelset_tends_to_the_thesis_law_as_saturation_vanishes(tmp_path, monkeypatch):
    """Generated from a spec.  Both laws tend to Kalker's linear theory as the adhesion limit grows, so the two
    models' right-hand sides approach each other at least as fast as 1/muN; at the thesis's muN they differ (the
    spin moment of a centred wheelset is already saturated, MODEL_NOTES.md), and the linear critical speed stays
    near the VJ one."""
    import json

    from railhunt.modelgen.assembly.spec import load_spec
    from railhunt.modelgen.emit.writer import generate_into
    from railhunt.solvers import load_model
    from railhunt.solvers.dynamics.critical import critical_speeds
    from railhunt.solvers.runtime.model import Model

    spec = tmp_path / "ws_she.toml"
    spec.write_text('extends = "wheelset"\nname = "wheelset_she"\n[derivation]\ncreep_law = "shen_hedrick_elkins"\n')
    out = tmp_path / "models" / "wheelset_she"
    out.mkdir(parents=True)
    generate_into(load_spec(spec), None, out)
    assert json.loads((out / "manifest.json").read_text())["options"]["creep_law"] == "shen_hedrick_elkins"
    monkeypatch.setenv("RAILHUNT_MODELS", str(tmp_path / "models"))
    she, vj = Model("wheelset_she"), load_model("wheelset")
    rng = np.random.default_rng(3)
    x0 = vj.initial_state()
    gaps = []
    for mu_n in (1e5, 1e6, 1e7):
        worst = 0.0
        for _ in range(5):
            x = x0 * rng.uniform(0.2, 1.0) + 1e-4 * rng.standard_normal(vj.nx) * (np.abs(x0) > 0)
            a = she.rhs(x, she.u_default, she.parameters({"muN": mu_n}))
            b = vj.rhs(x, vj.u_default, vj.parameters({"muN": mu_n}))
            worst = max(worst, np.max(np.abs(a - b)) / np.max(np.abs(b)))
        gaps.append(worst)
    assert gaps[0] > 0 and gaps[1] < 0.2 * gaps[0] and gaps[2] < 0.2 * gaps[1], gaps
    x = vj.initial_state()
    assert not np.allclose(she.rhs(x), vj.rhs(x), rtol=1e-9, atol=0)
    assert critical_speeds(she).critical_speed_mps == pytest.approx(critical_speeds(vj).critical_speed_mps, rel=0.10)


def test_the_option_choices_are_the_laws_the_derivation_knows_and_nothing_else():
    import sympy as sp

    from railhunt.modelgen.options import CHOICES, Options

    fx, fy, mz = sp.symbols("fx fy mz", real=True)
    for law in CHOICES["creep_law"]:
        forces = creep.saturate(law, fx, fy, mz, 1e4, k_a=0.5, k_s=0.5)
        assert all(sp.sympify(f).free_symbols for f in forces)
    with pytest.raises(ValueError, match="creep_law.*choose one of vermeulen_johnson"):
        Options(creep_law="coulomb")
