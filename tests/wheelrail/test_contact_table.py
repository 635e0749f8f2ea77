"""Precomputed contact tables (``solvers/wheelrail/contact_table.py``): the shipped S1002/UIC60 1:40 table of the
Cooperrider car read as its README describes it, a round trip through ``write``, and every bad table refused
with one line naming the file, the row and the column."""

from __future__ import annotations

import numpy as np
import pytest

from railhunt.solvers.wheelrail import contact_table as ct

#: the Cooperrider car's masses (kg), from ../shared/data/vehicles/cooperrider_car/README.md
M_CAR, M_BOGIE, M_WHEELSET, G = 44388.0, 2918.9, 1022.0, 9.81


def test_the_shipped_table_is_read_as_its_readme_says():
    t = ct.shipped()
    assert len(t.y_m) == 3402
    assert t.y_m[0] == pytest.approx(-0.017) and t.y_m[-1] == pytest.approx(0.01701)
    assert t.step_m == pytest.approx(1e-5, rel=1e-9)
    i = int(np.argmin(np.abs(t.y_m)))
    # the centred wheelset's two wheels carry the axle's share of the car's weight, N0 cos(delta) each
    share = (M_CAR + 2 * M_BOGIE + 4 * M_WHEELSET) * G / 8
    assert t.N0_N[i] * np.cos(t.delta[i]) == pytest.approx(share, rel=2e-3)
    # a wheel centred on its rail rolls near its nominal radius (0.425 m), its contact within 10 mm of a = 0.75 m
    assert t.r_m[i] == pytest.approx(0.425, abs=2e-3) and t.a_w_m[i] == pytest.approx(0.75, abs=1e-2)
    # towards the flange the contact angle and rolling radius grow
    assert t.delta[-1] > 10 * t.delta[i] and t.r_m[-1] > t.r_m[i]


def test_a_written_table_reads_back_equal(tmp_path):
    t = ct.shipped()
    path = tmp_path / "copy.dat"
    ct.write(t, path)
    back = ct.read(path)
    np.testing.assert_allclose(back.columns(), t.columns(), rtol=1e-10, atol=0)


def _table(tmp_path, edit=None, n=20):
    """A small valid table, optionally with one row (0-based data row index, new text) edited."""
    y = np.linspace(-1e-3, 1e-3, n)
    rows = []
    for v in y:
        vals = [v, 6.6e4, 0.04 + v, 6.5e-3, 3.5e-3, 0.75 + v, 0.425 + 0.04 * v, 5.0, 4.8, 2.5, -5e-5, 1.2e-4]
        rows.append(" ".join(f"{x:.10e}" for x in (*vals, vals[5] + vals[0])))
    if edit is not None:
        k, text = edit
        rows[k] = text(rows[k]) if callable(text) else text
    path = tmp_path / "t.dat"
    path.write_text("#\n" + " ".join(f'"{c}"' for c in ct.COLUMNS) + ' "derived"\n' + "\n".join(rows) + "\n")
    return path


def _cols(row: str, j: int, value: str) -> str:
    parts = row.split()
    parts[j] = value
    return " ".join(parts)


@pytest.mark.parametrize("edit, message", [
    ((4, lambda r: " ".join(r.split()[:12])), r"row 7: 12 columns, expected 13"),
    ((4, lambda r: _cols(r, 2, "abc")), r"row 7: column 3 \(delta\) is not a number"),
    ((5, lambda r: _cols(r, 1, "nan")), r"row 8: column 2 \(N0_N\) is nan"),
    ((6, lambda r: _cols(r, 0, "-1.0e-3")), r"row 9: y_m = -0.001 m does not increase"),
    ((6, lambda r: _cols(r, 0, "-3.0e-4")), r"row 9: y_m jumps by .*a gap or an uneven grid"),
    ((3, lambda r: _cols(r, 1, "-10.0")), r"row 6: N0_N = -10 N; it must be positive"),
    ((3, lambda r: _cols(r, 11, "-1e-5")), r"row 6: q0_m = -1e-05 m; it must be positive"),
    ((2, lambda r: _cols(r, 12, "0.5")), r"row 5: column 13 \(a_w \+ y\) is 0.5 m"),
])
def test_bad_tables_give_one_line_errors_naming_file_row_and_column(tmp_path, edit, message):
    path = _table(tmp_path, edit)
    with pytest.raises(ct.ContactTableError, match=message) as e:
        ct.read(path)
    assert str(path) in str(e.value) and "\n" not in str(e.value)


def test_missing_short_and_binary_tables_are_refused(tmp_path):
    with pytest.raises(ct.ContactTableError, match="no such file"):
        ct.read(tmp_path / "none.dat")
    with pytest.raises(ct.ContactTableError, match="5 rows of data, at least 10"):
        ct.read(_table(tmp_path, n=5))
    b = tmp_path / "b.dat"
    b.write_bytes(b"\xff\xfe\x00\x01")
    with pytest.raises(ct.ContactTableError, match="not a text file"):
        ct.read(b)


def test_a_valid_small_table_reads(tmp_path):
    t = ct.read(_table(tmp_path))
    assert len(t.y_m) == 20 and t.step_m == pytest.approx(2e-3 / 19)


def test_the_projects_own_contact_search_writes_a_table_that_agrees_with_dytsis_on_the_tread(tmp_path):
    """`railhunt contact-geometry --table`: S1002 on UIC60 1:40 by the project's contact search (an independent
    code) against DTU's shipped table, where both have the wheel on its tread away from the flange (the flange
    onsets differ by a millimetre or two: the set-ups are not the same), and the file reads back."""
    from railhunt.tools.cli import main

    out = tmp_path / "ours.dat"
    assert main(["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--radius", "0.425", "--load", "66600",
                 "--y-max", "0.006", "--y-step", "0.0005", "--table", str(out)]) == 0
    ours, ref = ct.read(out), ct.shipped()
    assert ours.step_m == pytest.approx(5e-4) and ours.y_m[0] == pytest.approx(-0.006)
    for y in (-0.006, -0.004):
        k, i = int(np.argmin(np.abs(ours.y_m - y))), int(np.argmin(np.abs(ref.y_m - y)))
        assert ours.r_m[k] == pytest.approx(ref.r_m[i], abs=2e-4)
        assert ours.a_w_m[k] == pytest.approx(ref.a_w_m[i], abs=3e-3)
        assert ours.delta[k] == pytest.approx(ref.delta[i], abs=5e-3)
        assert ours.N0_N[k] == pytest.approx(ref.N0_N[i], rel=0.01)
        assert ours.C11[k] == pytest.approx(ref.C11[i], rel=0.1)
        assert ours.q0_m[k] == pytest.approx(ref.q0_m[i], rel=0.2)


def test_a_table_of_asymmetric_profiles_is_refused(tmp_path, capsys):
    from railhunt.tools.cli import main

    assert main(["contact-geometry", "--wheel-left", "S1002", "--wheel-right", "R-UIC519-A", "--rail", "UIC60",
                 "--table", str(tmp_path / "t.dat")]) != 0
    assert "same profile to both wheels and both rails" in capsys.readouterr().err
    assert not (tmp_path / "t.dat").exists()
