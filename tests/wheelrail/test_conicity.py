"""Equivalent conicity (EN 15302 Annex B and C) on cases with known answers, and the two commands' output."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from profile_shapes import circular_rail, cone_wheel, flanged_wheel, hyperbolic_rail

from railhunt.solvers.wheelrail import conicity as co
from railhunt.solvers.wheelrail import contact_geometry as cg
from railhunt.tools.cli import main


@pytest.mark.parametrize("lam", [0.025, 0.05, 0.125, 0.4])
def test_a_cone_has_its_own_conicity_at_every_amplitude(lam):
    y = np.linspace(-0.012, 0.012, 481)
    for r in co.conicity(y, 2 * lam * y, np.arange(1, 8) * 1e-3):
        assert r.tan_gamma_e == pytest.approx(lam, rel=1e-7)
        assert r.tan_gamma_e_regression == pytest.approx(lam, rel=1e-9)
        # Klingel's wavelength of the cone: 2 pi sqrt(e0 r0 / lambda)
        assert r.wavelength_m == pytest.approx(2 * math.pi * math.sqrt(0.75 * 0.46 / lam), rel=1e-7)


def test_an_offset_cone_oscillates_about_its_rolling_line():
    """Radii differing by d (E5-E8 style): the wheelset runs where Delta r = 0, y_c = -d / (2 lambda), with the cone's
    conicity about it."""
    lam, d = 0.1, 1e-3
    y = np.linspace(-0.02, 0.02, 801)
    for r in co.conicity(y, 2 * lam * y + d, [0.002, 0.005]):
        assert r.centre_m == pytest.approx(-d / (2 * lam), abs=1e-9)
        assert r.tan_gamma_e == pytest.approx(lam, rel=1e-7)
        assert r.tan_gamma_e_regression == pytest.approx(lam, rel=1e-9)


def test_cubic_delta_r_against_harmonic_linearisation():
    """Delta r = 2 (lambda y + k y^3): harmonic balance gives lambda + 3/4 k y_hat^2 for the regression exactly (the
    harmonically weighted regression is the describing function) and to first order in k y_hat^2 / lambda for the
    kinematic wheelset (the Duffing oscillator's frequency shift)."""
    lam, k = 0.05, 2000.0
    y = np.linspace(-0.01, 0.01, 8001)
    for a in (0.001, 0.002):
        r = co.conicity(y, 2 * (lam * y + k * y**3), [a])[0]
        hb = lam + 0.75 * k * a * a
        assert r.tan_gamma_e_regression == pytest.approx(hb, rel=1e-4)
        assert r.tan_gamma_e == pytest.approx(hb, rel=(0.75 * k * a * a / lam) ** 2)


def test_a_flat_delta_r_has_no_conicity_and_a_table_too_short_is_refused():
    y = np.linspace(-0.01, 0.01, 401)
    r = co.conicity(y, np.where(np.abs(y) < 0.002, 0.0, np.sign(y) * 0.002), [0.001])[0]
    assert r.tan_gamma_e == 0.0 and math.isinf(r.wavelength_m)
    with pytest.raises(ValueError, match="does not fit"):
        co.conicity(y, 0.1 * y, [0.011])


def test_cone_profile_on_a_rail_through_the_contact_search_has_its_conicity():
    lam = 0.05
    w, r = cone_wheel(lam), circular_rail(0.3)
    p = cg.pair(w, w, r, r, cg.Setup(inclination=0.0, roll=False))
    ys = np.arange(-0.009, 0.00901, 0.1e-3)
    dr = np.array([s.delta_r_m for s in cg.table(p, ys)])
    for res in co.conicity(ys, dr, [0.001, 0.003, 0.007]):
        assert res.tan_gamma_e == pytest.approx(lam, rel=2e-4)
        assert res.tan_gamma_e_regression == pytest.approx(lam, rel=2e-4)


def test_thesis_new_wheel_on_a_knife_edge_has_its_tread_conicity_below_the_flange():
    lam, yfc = 0.125, 0.008
    w, r = flanged_wheel(lam, yfc), hyperbolic_rail(2e-5, 30.0)
    a = 2e-5 * 30.0
    y_gauge = -math.sqrt((0.014 / 30.0 + a) ** 2 - a * a)
    p = cg.pair(w, w, r, r, cg.Setup(inclination=0.0, roll=False, gauge_m=2 * (0.75 + y_gauge)))
    ys = np.arange(-0.0115, 0.01151, 0.1e-3)
    dr = np.array([s.delta_r_m for s in cg.table(p, ys)])
    res = co.conicity(ys, dr, [0.002, 0.005, 0.0075, 0.0095])
    for r_ in res[:3]:
        assert r_.tan_gamma_e == pytest.approx(lam, rel=1e-4)
    # beyond the flange clearance the flank (slope 2.748) raises the conicity
    assert res[3].tan_gamma_e > 1.5 * lam


def _run(argv, capsys):
    code = main(argv)
    cap = capsys.readouterr()
    assert code == 0, cap.err
    return cap.out


def test_contact_geometry_json_has_the_documented_fields(capsys, tmp_path):
    out = _run(["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--y-max", "0.004", "--y-step", "0.001",
                "--json", "--plot", str(tmp_path / "cg.png"), "--csv", str(tmp_path / "cg.csv")], capsys)
    d = json.loads(out)
    assert [s["y_m"] for s in d["steps"]] == pytest.approx([-0.004, -0.003, -0.002, -0.001, 0, 0.001, 0.002, 0.003,
                                                            0.004])
    for s in d["steps"]:
        for side in ("left", "right"):
            assert s[side] and all({"y_rail_m", "y_wheel_m", "radius_m", "angle_rad"} <= set(c) for c in s[side])
    assert (tmp_path / "cg.png").stat().st_size > 10_000
    header = (tmp_path / "cg.csv").read_text().splitlines()[0]
    assert "radius_m" in header and "normal_force_n" in header


def test_manchester_case_runs_from_its_case_file(capsys):
    d = json.loads(_run(["contact-geometry", "--case", "manchester-a22", "--json"], capsys))
    assert len(d["steps"]) == 21 and d["steps"][-1]["y_m"] == pytest.approx(0.010)
    assert d["steps"][4]["yaw_rad"] == pytest.approx(2.4 * 0.002)
    assert d["setup"]["inclination"] == pytest.approx(1 / 40)


def test_conicity_json_and_the_3mm_figure(capsys, tmp_path):
    d = json.loads(_run(["conicity", "--case", "en15302-e1", "--json", "--plot", str(tmp_path / "c.png")], capsys))
    assert d["amplitude_m"][0] == pytest.approx(0.001) and d["amplitude_m"][-1] == pytest.approx(0.007)
    assert len(d["tan_gamma_e"]) == len(d["amplitude_m"])
    i3 = int(np.argmin(np.abs(np.array(d["amplitude_m"]) - 0.003)))
    assert d["tan_gamma_e_3mm"] == pytest.approx(d["tan_gamma_e"][i3])
    assert 0.0 < d["tan_gamma_e_3mm"] < 1.0
    assert (tmp_path / "c.png").stat().st_size > 10_000
