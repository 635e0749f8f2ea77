"""Bad inputs on the command line: each is one line on stderr, exit status 2, names the culprit, no traceback,
and nothing is written.  Checked before any computation, so every case here runs in well under a second."""

from __future__ import annotations

import os

import pytest

from railhunt.tools.cli import main

STUDY_OK = 'model = "wheelset_conical"\nmethod = "linear"\n[grid]\nlambda_ = [0.05, 0.1]\n'

#: (id, argv, files to create first {name: text or None for a folder}, text the one error line must contain)
CASES = [
    ("grid-too-coarse", ["critical-speed", "--grid", "1"], {}, "--grid"),
    ("grid-not-integer", ["critical-speed", "--grid", "2.5"], {}, "--grid"),
    ("v-max-beyond-model-range", ["critical-speed", "--v-max", "20000"], {}, "--v-max 20000 m/s"),
    ("v-min-above-v-max", ["critical-speed", "--v-min", "50", "--v-max", "40"], {}, "--v-min 50 m/s"),
    ("v-min-negative", ["critical-speed", "--v-min", "-1"], {}, "--v-min"),
    ("v-max-nan", ["critical-speed", "--v-max", "nan"], {}, "--v-max"),
    ("model-typo", ["critical-speed", "--model", "wheelst"], {}, "did you mean wheelset"),
    ("unknown-parameter", ["critical-speed", "--set", "k_pz=1"], {}, "k_pz"),
    ("negative-stiffness", ["critical-speed", "--set", "k_px=-5"], {}, "k_px"),
    ("not-a-number", ["critical-speed", "--set", "m_w=abc"], {}, "m_w"),
    ("set-without-value", ["critical-speed", "--set", "m_w"], {}, "NAME=VALUE"),
    ("set-twice", ["critical-speed", "--set", "m_w=1000", "--set", "m_w=2000"], {}, "m_w is given twice"),
    ("set-nan", ["critical-speed", "--set", "c_py=nan"], {}, "c_py"),
    ("speed-in-scan", ["critical-speed", "--set", "V=30"], {}, "--set V"),
    ("plot-bad-format", ["critical-speed", "--plot", "fig.txt"], {}, "--plot fig.txt"),
    ("plot-missing-folder", ["critical-speed", "--plot", "nofolder/fig.png"], {}, "nofolder"),
    ("plot-is-folder", ["critical-speed", "--plot", "adir.png"], {"adir.png": None}, "is a folder"),
    ("simulate-no-speed", ["simulate"], {}, "--speed"),
    ("simulate-speed-twice", ["simulate", "--speed", "30", "--set", "V=60"], {}, "conflicts with --speed 30"),
    ("simulate-zero-speed", ["simulate", "--speed", "0"], {}, "--speed"),
    ("simulate-speed-beyond-range", ["simulate", "--speed", "400"], {}, "--speed 400 m/s"),
    ("simulate-t-end-huge", ["simulate", "--speed", "30", "--t-end", "1e9"], {}, "--t-end"),
    ("simulate-t-end-negative", ["simulate", "--speed", "30", "--t-end", "-1"], {}, "--t-end"),
    ("simulate-rtol", ["simulate", "--speed", "30", "--rtol", "1"], {}, "--rtol"),
    ("simulate-method", ["simulate", "--speed", "30", "--method", "euler"], {}, "--method"),
    ("simulate-out-is-file", ["simulate", "--speed", "30", "--out", "afile"], {"afile": "x"}, "--out afile"),
    ("demo-speed-text", ["demo", "--speed", "fast"], {}, "--speed"),
    ("demo-unknown-model", ["demo", "--model", "tram"], {}, "--model"),
    ("demo-speed-by-set-out-of-range", ["demo", "--no-vehicle", "--set", "V=500"], {}, "500 m/s"),
    ("study-unknown", ["study", "thesis-9-9"], {}, "thesis-9-9"),
    ("study-workers-too-many", ["study", "thesis-2-4", "--workers", "1000"], {}, "--workers"),
    ("study-workers-zero", ["study", "thesis-2-4", "--workers", "0"], {}, "--workers"),
    ("study-method", ["study", "thesis-2-4", "--method", "guess"], {}, "--method"),
    ("study-out-is-file", ["study", "s.toml", "--out", "afile"], {"s.toml": STUDY_OK, "afile": "x"}, "--out afile"),
    ("study-unknown-table", ["study", "s.toml"], {"s.toml": STUDY_OK.replace("[grid]", "[sett]\nm_w = 1\n[grid]")},
     "sett"),
    ("study-unknown-key", ["study", "s.toml"], {"s.toml": STUDY_OK.replace("method", "methd")}, "methd"),
    ("study-empty-grid", ["study", "s.toml"], {"s.toml": 'model = "wheelset_conical"\n[grid]\n'}, "[grid] is empty"),
    ("study-scalar-grid", ["study", "s.toml"], {"s.toml": 'model = "wheelset_conical"\n[grid]\nlambda_ = 0.1\n'},
     "grid.lambda_ must be a list"),
    ("study-empty-list", ["study", "s.toml"], {"s.toml": 'model = "wheelset_conical"\n[grid]\nlambda_ = []\n'},
     "grid.lambda_ is an empty list"),
    ("study-mixed-list", ["study", "s.toml"],
     {"s.toml": 'model = "wheelset_conical"\n[grid]\nlambda_ = [0.1, "a"]\n'}, "grid.lambda_ mixes"),
    ("study-grid-unknown-name", ["study", "s.toml"],
     {"s.toml": 'model = "wheelset_conical"\n[grid]\nk_pz = [1.0]\n'}, "k_pz"),
    ("study-value-out-of-range", ["study", "s.toml"],
     {"s.toml": 'model = "wheelset_conical"\n[grid]\nlambda_ = [0.1, -1.0]\n'}, "lambda_"),
    ("study-not-toml", ["study", "s.toml"], {"s.toml": "model = \n"}, "not valid TOML"),
    ("study-unknown-model", ["study", "s.toml"], {"s.toml": STUDY_OK.replace("wheelset_conical", "wheelset_conicl")},
     "wheelset_conicl"),
    ("study-unknown-option", ["study", "s.toml"], {"s.toml": STUDY_OK + "[options]\nvmax = 100\n"}, "vmax"),
    ("study-option-range", ["study", "s.toml"], {"s.toml": STUDY_OK + "[options]\nv_max = 1e5\n"}, "options.v_max"),
    ("study-thesis-length", ["study", "s.toml"], {"s.toml": STUDY_OK + "[thesis]\nvalues = [1]\n"}, "thesis.values"),
    ("study-bad-method-in-file", ["study", "s.toml"], {"s.toml": STUDY_OK.replace('"linear"', '"guess"')}, "guess"),
    ("study-scheduler-not-address", ["study", "s.toml", "--scheduler", "nowhere"], {"s.toml": STUDY_OK}, "nowhere"),
    ("study-workers-with-remote", ["study", "s.toml", "--scheduler", "tcp://127.0.0.1:1", "--workers", "2"],
     {"s.toml": STUDY_OK}, "--workers"),
    ("study-scheduler-timeout", ["study", "s.toml", "--scheduler-timeout", "0"], {"s.toml": STUDY_OK},
     "--scheduler-timeout"),
    ("bifurcation-points", ["bifurcation", "--points", "0"], {}, "--points"),
    ("bifurcation-amplitude", ["bifurcation", "--amplitude0", "1"], {}, "--amplitude0"),
    ("bifurcation-speed", ["bifurcation", "--set", "V=3"], {}, "--set V"),
    ("bifurcation-plot", ["bifurcation", "--plot", "b.doc"], {}, "--plot"),
    ("bifurcation-from-hunting", ["bifurcation", "--from-hunting", "500"], {}, "--from-hunting"),
    ("schedule-speeds", ["schedule-stiffness", "speed", "--speeds", "10", "500"], {}, "--speeds"),
    ("schedule-margin", ["schedule-stiffness", "speed", "--margin", "0.5"], {}, "--margin"),
    ("schedule-k-order", ["schedule-stiffness", "time", "--k-lo", "3e6", "--k-hi", "1e6"], {}, "--k-lo"),
    ("schedule-control-dt", ["schedule-stiffness", "time", "--control-dt", "5"], {}, "--control-dt"),
    ("schedule-collocation-dt", ["schedule-stiffness", "time", "--collocation-dt", "0.03"], {}, "--collocation-dt"),
    ("schedule-collocation-range", ["schedule-stiffness", "time", "--collocation-dt", "0.5"], {}, "--collocation-dt"),
    ("schedule-method", ["schedule-stiffness", "time", "--method", "euler"], {}, "euler"),
    ("schedule-problem", ["schedule-stiffness", "sometime"], {}, "sometime"),
    ("schedule-max-iter", ["schedule-stiffness", "time", "--max-iter", "-3"], {}, "--max-iter"),
    ("schedule-decay-fraction", ["schedule-stiffness", "time", "--decay-fraction", "0"], {}, "--decay-fraction"),
    ("table-unknown", ["table", "9-9"], {}, "9-9"),
    ("table-v-max", ["table", "2-4", "--v-max", "1000"], {}, "--v-max"),
    ("regenerate-unknown", ["regenerate-model", "tram"], {}, "tram"),
    ("regenerate-options", ["regenerate-model", "wheelset", "--options", "fancy"], {}, "--options"),
    ("regenerate-full-without-check", ["regenerate-model", "wheelset", "--full"], {}, "--full"),
    ("regenerate-jobs", ["regenerate-model", "--jobs", "0"], {}, "--jobs"),
    ("parameters-model", ["parameters", "--model", "vehicel"], {}, "did you mean vehicle"),
    ("cg-no-wheel", ["contact-geometry", "--rail", "UIC60"], {}, "--wheel is required"),
    ("cg-no-rail", ["contact-geometry", "--wheel", "S1002"], {}, "--rail is required"),
    ("cg-unknown-profile", ["contact-geometry", "--wheel", "S1003", "--rail", "UIC60"], {}, "S1003"),
    ("cg-rail-as-wheel", ["contact-geometry", "--wheel", "UIC60", "--rail", "UIC60"], {}, "shipped rail profile"),
    ("cg-bad-file", ["contact-geometry", "--wheel", "w.txt", "--rail", "UIC60"], {"w.txt": "# unit: mm\n1 2\n"},
     "--wheel: w.txt"),
    ("cg-inclination-zero-division", ["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--inclination",
                                      "1:0"], {}, "--inclination"),
    ("cg-inclination-steep", ["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--inclination", "1:5"], {},
     "--inclination"),
    ("cg-gauge", ["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--gauge", "3"], {}, "--gauge"),
    ("cg-yaw", ["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--yaw-per-displacement", "x"], {},
     "--yaw-per-displacement"),
    ("cg-y-order", ["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--y-min", "0.005", "--y-max",
                    "0.004"], {}, "--y-min"),
    ("cg-csv-suffix", ["contact-geometry", "--wheel", "S1002", "--rail", "UIC60", "--csv", "out.txt"], {}, "--csv"),
    ("cg-case-unknown", ["contact-geometry", "--case", "nowhere"], {}, "--case nowhere"),
    ("cg-case-key", ["contact-geometry", "--case", "c.toml"], {"c.toml": 'wheel = "S1002"\ngage = 1.4\n'},
     "unknown key 'gage'"),
    ("cg-case-value", ["contact-geometry", "--case", "c.toml"], {"c.toml": 'wheel = "S1002"\nload = -5.0\n'},
     "key load"),
    ("conicity-amplitudes", ["conicity", "--wheel", "S1002", "--rail", "UIC60", "--amplitude-min", "0.005",
                             "--amplitude-max", "0.002"], {}, "--amplitude-min"),
    ("conicity-plot", ["conicity", "--wheel", "S1002", "--rail", "UIC60", "--plot", "c.doc"], {}, "--plot"),
    ("profile-study-key", ["study", "p.toml"], {"p.toml": 'model = "wheelset_s1002"\n[profile_grid]\n'
                                                           'inclinaton = ["1:40"]\n'}, "profile_grid.inclinaton"),
    ("profile-study-model", ["study", "p.toml"], {"p.toml": 'model = "nomodel"\n[profile_grid]\n'
                                                             'inclination = ["1:40"]\n'}, "model"),
    ("profile-study-value", ["study", "p.toml"], {"p.toml": 'model = "wheelset_s1002"\n[profile_grid]\n'
                                                             'gauge = [3.0]\n'}, "profile.gauge"),
    # found by trying 214 bad inputs as a new user would (issue "Right on anyone's vehicle")
    ("spec-binary", ["regenerate-model", "--spec", "b.toml"], {"b.toml": b"\x7fELF\x02\x01\x00\xff\xfe"},
     "not a text file"),
    ("spec-folder", ["regenerate-model", "--spec", "d.toml"], {"d.toml": None}, "is a folder"),
    ("spec-without-name", ["regenerate-model", "--spec", "n.toml"], {"n.toml": 'extends = "vehicle"\n'}, "name"),
    ("spec-shadows-shipped", ["regenerate-model", "--spec", "v.toml"],
     {"v.toml": 'extends = "vehicle"\nname = "vehicle"\n'}, "--replace"),
    ("spec-axle-1e308", ["regenerate-model", "--spec", "a.toml"],
     {"a.toml": 'extends = "vehicle"\nname = "far"\n[[trucks]]\nx = 1.0\naxles = [1e308, -1.0]\n'
                '[[trucks]]\nx = -1.0\naxles = [1.0, -1.0]\n'}, "trucks[0].axles[0]"),
    ("spec-axles-1um-apart", ["regenerate-model", "--spec", "a.toml"],
     {"a.toml": 'extends = "vehicle"\nname = "close"\n[[trucks]]\nx = 1.0\naxles = [1.0, 0.999999]\n'
                '[[trucks]]\nx = -1.0\naxles = [1.0, -1.0]\n'}, "wheel diameter"),
    ("spec-wagon-500-axles", ["regenerate-model", "--spec", "w.toml"],
     {"w.toml": 'name = "long"\nlayout = "wagon"\naxles = [' + ", ".join(f"{1 - i / 250:g}" for i in range(500))
                + "]\n"}, "at most 6"),
    ("spec-wagon-axle-65m-out", ["regenerate-model", "--spec", "w.toml"],
     {"w.toml": 'name = "out"\nlayout = "wagon"\naxles = [9.0, -1.0]\n'}, "axles[0]"),
    ("spec-bolster-yaw-without-stiffness", ["regenerate-model", "--spec", "y.toml"],
     {"y.toml": 'extends = "vehicle"\nname = "loose"\n[values]\nk_spsi = 0.0\nT_0 = 0.0\n'}, "k_spsi"),
    ("profile-empty", ["contact-geometry", "--wheel", "e.txt", "--rail", "UIC60"], {"e.txt": ""}, "no points"),
    ("profile-no-numbers", ["contact-geometry", "--wheel", "t.txt", "--rail", "UIC60"],
     {"t.txt": "a wheel\nprofile\n"}, "no points"),
    ("profile-bom-header-only", ["contact-geometry", "--wheel", "b.txt", "--rail", "UIC60"],
     {"b.txt": "\ufeff# unit: mm\n"}, "no points"),
    ("profile-binary", ["contact-geometry", "--wheel", "w.prw", "--rail", "UIC60"],
     {"w.prw": b"\x00\x01\x02\xff\xfe"}, "not a text profile"),
    ("profile-folder", ["contact-geometry", "--wheel", "prof", "--rail", "UIC60"], {"prof": None}, "is a folder"),
    ("prr-mirror-2", ["contact-geometry", "--wheel", "S1002", "--rail", "r.prr"],
     {"r.prr": "header.begin\n type = 0\n mirror.y = 2\nheader.end\npoint.begin\n0 0\n1 1\npoint.end\n"},
     "mirror.y"),
    ("irregularities-only-s", ["track-test", "--irregularities", "i.csv", "--speed", "30"],
     {"i.csv": "s_m\n0\n1\n2\n3\n"}, "only the column s_m"),
    ("irregularities-folder", ["track-test", "--irregularities", "i.csv", "--speed", "30"], {"i.csv": None},
     "is a folder"),
    ("track-test-longer-than-memory", ["track-test", "--spectrum", "erri_high", "--length", "100000", "--speed",
                                       "30"], {}, "--length"),
    ("study-name-leaves-out", ["study", "s.toml"], {"s.toml": 'name = "../../x"\n' + STUDY_OK}, "name"),
    ("study-semi-active-without-law", ["study", "s.toml", "--method", "semi-active"],
     {"s.toml": 'model = "vehicle"\n[grid]\nk_py = [5e5]\n'}, "law"),
    ("simulate-disturbance-body", ["simulate", "--speed", "30", "--disturbance", "y@w9=0.001"], {}, "w9"),
    ("simulate-disturbance-range", ["simulate", "--speed", "30", "--disturbance", "y@w1=1"], {}, "--disturbance"),
    ("study-folder", ["study", "s.toml"], {"s.toml": None}, "is a folder"),
    ("route-folder", ["track-test", "--route", "r.toml", "--speed", "30"], {"r.toml": None}, "is a folder"),
    ("replace-without-spec", ["regenerate-model", "wheelset", "--replace"], {}, "--replace"),
    ("no-command", [], {}, "COMMAND"),
    ("unknown-command", ["hunt"], {}, "hunt"),
]


def _tree(root) -> set[str]:
    out = set()
    for d, dirs, files in os.walk(root):
        out.update(os.path.relpath(os.path.join(d, n), root) for n in dirs + files)
    return out


@pytest.mark.parametrize("argv, files, culprit", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_is_one_clear_line(argv, files, culprit, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("RAILHUNT_MODELS", str(tmp_path / "user-models"))  # regenerate-model must not write
    for name, text in files.items():
        if text is None:
            (tmp_path / name).mkdir()
        elif isinstance(text, bytes):
            (tmp_path / name).write_bytes(text)
        else:
            (tmp_path / name).write_text(text, encoding="utf-8")
    before = _tree(tmp_path)
    code = main(argv)
    cap = capsys.readouterr()
    lines = [ln for ln in cap.err.splitlines() if ln.strip()]
    assert code == 2, cap.err
    assert len(lines) == 1, cap.err
    assert culprit in lines[0], lines[0]
    assert "Traceback" not in cap.err + cap.out
    assert _tree(tmp_path) == before, "a rejected command wrote files"


def test_at_least_forty_cases_cover_every_subcommand():
    assert len(CASES) >= 40
    commands = {c[1][0] for c in CASES if c[1]}
    assert commands >= {"critical-speed", "simulate", "demo", "study", "bifurcation", "schedule-stiffness", "table",
                        "regenerate-model", "parameters"}


def test_help_lists_the_models_and_parameters_lists_units_and_ranges(capsys):
    assert main(["critical-speed", "--help"]) == 0
    out = capsys.readouterr().out
    assert "wheelset_conical" in out and "vehicle" in out
    assert main(["parameters", "--model", "wheelset"]) == 0
    out = capsys.readouterr().out
    line = next(ln for ln in out.splitlines() if ln.split()[:1] == ["m_w"])
    assert "kg" in line and "1751" in line and "(0," in line
