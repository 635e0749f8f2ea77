"""The thesis method against the thesis's nonlinear Tables 2-4 (wheelset) and 4-3 (vehicle), `thesis` option set.

Every cell must land within 5 %.  Five cells of Table 4-3 do not, with every classification rule tried (see the
issue-5 closing note and benchmarks/RESULTS.md): they are listed here as strict expected failures with the
measured deviation, so a change of the model that moves them shows up either way.
"""

import pytest

from railhunt.solvers.studies.runner import run_study
from railhunt.solvers.studies.schema import load_study
from railhunt.solvers.studies.tables import THESIS_TABLES

#: every test here runs the nonlinear analyses (tens of seconds): CI runs them, the fast subset does not
pytestmark = pytest.mark.slow

#: (table, k_px, k_py) -> measured deviation of the thesis method from the printed value
KNOWN_DEVIATIONS = {
    ("4-3", 2.85e4, 5.84e4): "-19 %: 6.5 mm motion neutral from 10 to 11 m/s, thesis 12",
    ("4-3", 2.85e4, 1.84e6): "-7.5 %",
    ("4-3", 9.12e4, 5.84e4): "-6 %",
    ("4-3", 9.12e4, 1.84e6): "-10 %: a stable 4.8 mm limit cycle from 16.2 m/s, thesis 18",
    ("4-3", 2.85e6, 1.84e6): "-10 %: subcritical, 46.6 m/s below the linear 49.7, thesis 52",
}


@pytest.fixture(scope="module")
def tables(tmp_path_factory):
    cache = {}

    def rows(key):
        if key not in cache:
            out = tmp_path_factory.mktemp(f"thesis-{key}")
            cache[key] = {(r["k_px"], r["k_py"]): r
                          for r in run_study(load_study(f"thesis-{key}"), out, workers=2, method="thesis")}
        return cache[key]

    return rows


def _cells():
    for key in ("2-4", "4-3"):
        tab = THESIS_TABLES[key]
        for kpx in tab["k_px"]:
            for kpy in tab["k_py"]:
                why = KNOWN_DEVIATIONS.get((key, kpx, kpy))
                marks = [pytest.mark.xfail(strict=True, reason=why)] if why else []
                yield pytest.param(key, kpx, kpy, marks=marks, id=f"{key}-kpx{kpx:g}-kpy{kpy:g}")


@pytest.mark.parametrize("key,kpx,kpy", list(_cells()))
def test_thesis_method_within_5_percent_of_the_printed_cell(tables, key, kpx, kpy):
    r = tables(key)[(kpx, kpy)]
    assert r["error"] == "" and r["method"] == "thesis"
    assert abs(r["critical_speed_mps"] / r["thesis_critical_speed_mps"] - 1) < 0.05, r
