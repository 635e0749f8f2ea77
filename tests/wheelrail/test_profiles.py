"""Profile files: the shipped formats read into one convention, and bad files rejected with a clear message."""

from __future__ import annotations

import numpy as np
import pytest
from profile_shapes import cone_wheel, write

from railhunt.solvers.wheelrail import profile_io as pi


def test_every_shipped_profile_reads_and_has_its_licence():
    cat = pi.catalogue()
    assert {"S1002", "UIC60", "R-UIC519-A", "R-UIC519-B", "R-UIC519-H", "R-UIC519-I", "S-UIC519-A"} <= set(cat)
    for name, entry in cat.items():
        p = pi.load(name, entry["kind"])
        assert (pi.SHIPPED / entry["licence"]).is_file()
        assert np.all(np.diff(p.y) > 0)
        if p.kind == "wheel":
            assert abs(np.interp(0.0, p.y, p.z)) < 1e-12            # taping line at z = 0
            assert p.y[np.argmin(p.z)] < -0.02                        # flange inside, pointing down
        else:
            assert p.z.max() > p.z[0] + 0.01 and p.z.max() > p.z[-1] + 0.01
    assert (pi.SHIPPED / "NOTICE.md").is_file()


def test_miniprof_and_simpack_files_of_the_same_rail_agree():
    a, b = pi.load("UIC60", "rail"), pi.load("UIC60-ban", "rail")
    np.testing.assert_allclose(a.points, b.points, atol=1e-12)


def test_simpack_wheel_is_mirrored_and_turned_up():
    """The benchmark S1002 file has its flange at +y with z down (SIMPACK); read, its flange tip is 28 mm below the
    taping line (S1002's flange height) on the inner side, 49-57 mm from the taping line."""
    s = pi.load("S1002", "wheel")
    tip = int(np.argmin(s.z))
    assert s.z[tip] == pytest.approx(-0.028, abs=2e-4) and -0.057 < s.y[tip] < -0.049


def test_plain_text_in_m_and_mm_and_resampling_agree(tmp_path):
    w = cone_wheel(0.05)
    write(w, tmp_path / "w_mm.txt", "mm")
    write(w, tmp_path / "w_m.dat", "m", header=False)
    a = pi.read(tmp_path / "w_mm.txt", "wheel")
    b = pi.read(tmp_path / "w_m.dat", "wheel", unit="m")
    np.testing.assert_allclose(a.points, b.points, atol=1e-9)
    r = pi.resample(a, 1e-4)
    assert np.max(np.abs(np.interp(r.y, a.y, a.z) - r.z)) < 1e-6


def _lines(profile, f=1e3, every=20):
    return [f"{y * f:.6f} {z * f:.6f}" for y, z in zip(profile.y[::every], profile.z[::every], strict=True)]


BAD = {
    # id: (file text maker, kind, unit, message fragment)
    "no-unit": (lambda L: "\n".join(L), "wheel", None, "length unit is not stated"),
    "unit-wrong-scale": (lambda L: "# unit: m\n" + "\n".join(L), "wheel", None, "implausible"),
    "too-few-points": (lambda L: "# unit: mm\n" + "\n".join(L[:5]), "wheel", None, "at least 20"),
    "not-numbers": (lambda L: "# unit: mm\n" + "\n".join(L[:30] + ["1.0 abc"] + L[30:]), "wheel", None,
                    "not two numbers"),
    "nan": (lambda L: "# unit: mm\n" + "\n".join(L[:30] + ["nan 1.0"] + L[30:]), "wheel", None, "not a finite"),
    "non-monotone": (lambda L: "# unit: mm\n" + "\n".join(L[:30] + [L[28]] + L[30:]), "wheel", None,
                     "not strictly monotone"),
    "spike": (lambda L: "# unit: mm\n" + "\n".join(
        L[:40] + [f"{float(L[40].split()[0]):.6f} {float(L[40].split()[1]) + 3:.6f}"] + L[41:]), "wheel", None,
        "spike at point"),
    "gap": (lambda L: "# unit: mm\n" + "\n".join(L[:30] + L[45:]), "wheel", None, "gap of"),
    "upside-down": (lambda L: "# unit: mm\n" + "\n".join(f"{a} {-float(b):.6f}" for a, b in (s.split() for s in L)),
                    "wheel", None, "flange points up"),
    "mirrored": (lambda L: "# unit: mm\n" + "\n".join(f"{-float(a):.6f} {b}" for a, b in (s.split() for s in L)),
                 "wheel", None, "flange is at positive y"),
    "unit-conflict": (lambda L: "# unit: m\n" + "\n".join(L), "wheel", "mm", "header says the unit is m"),
}
RAIL_BAD = {
    "rail-upside-down": (lambda L: "# unit: mm\n" + "\n".join(f"{a} {-float(b):.6f}" for a, b in
                                                               (s.split() for s in L)), "rail head points down"),
    "rail-flat": (lambda L: "# unit: mm\n" + "\n".join(f"{a} 0.0" for a, _ in (s.split() for s in L)),
                  "no rail head"),
}


@pytest.mark.parametrize("key", sorted(BAD))
def test_bad_profile_file_is_rejected_clearly(key, tmp_path):
    make, kind, unit, fragment = BAD[key]
    w = cone_wheel(0.05)
    path = tmp_path / "profile.txt"
    path.write_text(make(_lines(w)) + "\n")
    with pytest.raises(pi.ProfileError) as e:
        pi.read(path, kind, unit=unit)
    msg = str(e.value)
    assert fragment in msg and str(path) in msg and "\n" not in msg


@pytest.mark.parametrize("key", sorted(RAIL_BAD))
def test_bad_rail_file_is_rejected_clearly(key, tmp_path):
    from profile_shapes import circular_rail

    make, fragment = RAIL_BAD[key]
    path = tmp_path / "rail.txt"
    path.write_text(make(_lines(circular_rail(), 1e3, every=1)) + "\n")
    with pytest.raises(pi.ProfileError, match=fragment):
        pi.read(path, "rail")


def test_bad_simpack_files(tmp_path):
    good = (pi.SHIPPED / "S1002_mbench_v3.prw").read_text()
    cases = {
        "no-points": (good.split("point.begin")[0], "point.begin"),
        "wrong-type": (good.replace("type          =  1", "type          =  0"), "type = 0"),
        "bad-factor": (good.replace("units.len.f    = +1.000000000000000e+03", "units.len.f    = -1"),
                       "units.len.f"),
        "rotated": (good.replace("rotate         = +0.000000000000000e+00", "rotate         = 0.1"), "rotate"),
    }
    for key, (text, fragment) in cases.items():
        path = tmp_path / f"{key}.prw"
        path.write_text(text)
        with pytest.raises(pi.ProfileError, match=fragment):
            pi.read(path, "wheel")
    with pytest.raises(pi.ProfileError, match="shipped rail profile, not a wheel"):
        pi.load("UIC60", "wheel")
    with pytest.raises(pi.ProfileError, match="no such file"):
        pi.load(tmp_path / "missing.prw", "wheel")
