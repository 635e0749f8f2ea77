"""Parameter studies: declarative TOML files, built-in thesis tables, resumable execution.

A study names a model, a grid (parameters and inputs by name, SI units), the analysis and where it came from::

    name = "thesis-2-4"
    model = "wheelset"
    method = "linear"            # "linear" (critical.py) or "thesis" (nonlinear.py)
    [set]                        # fixed overrides
    c_px = 8376.9
    [grid]                       # every combination is one case; k_px/k_py set every wheelset's input
    k_px = [2.85e4, 9.12e4]
    k_py = [5.84e4, 1.84e5]
    [thesis]                     # optional: the thesis's printed values, row-major over the grid
    values = [11, 18, 14, 20]

Every key, value and case is checked against the study schema and the model's manifest before anything is
computed or written (one-line errors naming the key, its unit and range).  Every finished case is appended to
``DIR/cases.jsonl`` as soon as it finishes (one write of one line, flushed to disk), keyed by the model's source
hash + the case's settings + the method; a rerun skips finished cases, so an interrupted study loses nothing,
and a failed case is stored with its error without stopping the others.  A torn last line (a run killed while
writing) is cut off and that case recomputed.  ``DIR/.lock`` keeps a second run out of the same folder.  Cases
run in a local process pool (default) or on a Dask cluster (``scheduler``); workers load the generated model by
name, never a pickled compiled handle.  Ctrl-C or SIGTERM stops the pool at once (its workers are terminated),
keeping every finished case.
"""

from __future__ import annotations

import copy
import difflib
import itertools
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from railhunt.solvers import load_model
from railhunt.solvers.control.laws import KINDS
from railhunt.solvers.runtime.model import ModelError
from railhunt.solvers.runtime.paths import available_models
from railhunt.solvers.studies.tables import THESIS_STUDIES, THESIS_TABLES
from railhunt.solvers.track.irregularity import SPECTRA

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


#: Built-in studies, as the dict a TOML study file parses to.
BUILTIN: dict[str, dict] = {}


def _register_builtins():
    for key, tab in THESIS_TABLES.items():
        flat = [v for row in tab["thesis"] for v in row]
        BUILTIN[f"thesis-{key}"] = {
            "name": f"thesis-{key}", "title": tab["title"], "model": tab["model"], "method": "thesis",
            "set": dict(tab["set"]), "grid": {"k_px": list(tab["k_px"]), "k_py": list(tab["k_py"])},
            **({"thesis": {"values": flat}} if any(v is not None for v in flat) else {})}
    for key, st in THESIS_STUDIES.items():
        BUILTIN[f"thesis-{key}"] = {"name": f"thesis-{key}", "title": st["title"], "model": st["model"],
                                    "method": "thesis", "set": dict(st["set"]),
                                    "grid": {k: list(v) for k, v in st["grid"].items()}}


THRESHOLDS_5_2 = [0.0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.006]


BUILTIN["thesis-5-2"] = {
    "name": "thesis-5-2", "model": "vehicle", "method": "semi-active",
    "title": "full vehicle, k_px 2.85e5/2.85e6 N/m switched by wheelset yaw (eq 5.2) vs threshold (thesis Table 5-2); "
             "lateral law (eq 5.1, sec 5.2.1) and the yaw-work law for comparison",
    "set": {"k_lo": 2.85e5, "k_hi": 2.85e6, "k_py": 5.84e5},
    "grid": {"law": ["relative_yaw"], "threshold": THRESHOLDS_5_2},
    "cases": [{"law": "relative_yaw", "threshold": t} for t in THRESHOLDS_5_2]
    + [{"law": "lateral", "threshold": t} for t in (0.002, 0.005)]
    + [{"law": "yaw_work", "threshold": t} for t in (0.0, 0.001)]
    + [{"law": "passive_lo", "threshold": 0.0}, {"law": "passive_hi", "threshold": 0.0}]
    # sec 5.2.2's last paragraph: k_py x 10 above the yaw threshold instead, k_px held at 2.85e5 N/m
    + [{"law": "relative_yaw", "threshold": 0.003, "target": "k_py", "k_lo": 5.84e5, "k_hi": 5.84e6, "k_px": 2.85e5}],
}


_register_builtins()


BUILTIN = dict(sorted(BUILTIN.items(), key=lambda kv: [int(n) for n in kv[0].split("-")[1:]]))


METHODS = ("linear", "thesis", "ramp", "continuation", "semi-active", "track-test")


#: Settings of a track-test case that describe the track, not the model: spectrum name, seed, length (m)
TRACK_KEYS = ("spectrum", "seed", "length_m")


#: Settings of a semi-active case that belong to the law, not to the model (SI units).
LAW_KEYS = ("law", "threshold", "hysteresis", "min_dwell_s", "k_lo", "k_hi", "target")


@dataclass
class Study:
    name: str
    model: str
    method: str
    fixed: dict
    grid: dict
    thesis: list | None = None
    title: str = ""
    options: dict = field(default_factory=dict)
    explicit: list[dict] | None = None   # a list of cases instead of the grid's product

    def cases(self) -> list[dict]:
        if self.explicit:
            return [dict(c) for c in self.explicit]
        keys = list(self.grid)
        return [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*(self.grid[k] for k in keys))]


#: Top-level keys of a study file and what each holds.
STUDY_KEYS = {"name": "study name", "title": "title", "model": "model name", "method": "analysis method",
              "set": "table of fixed settings", "grid": "table of lists", "cases": "list of tables of settings",
              "thesis": "table with values = [...] (m/s)", "options": "table of analysis options"}


#: Analysis options: (unit, lower, upper) of each; every one is optional.
OPTION_RANGES = {
    "v_max": ("m/s", 1.0, 300.0), "n_grid": ("speeds", 10, 100000), "tol_rel": ("-", 1e-4, 0.2),
    "ramp_start_factor": ("-", 1.0, 3.0), "rate_mps2": ("m/s^2", 1e-3, 5.0), "n_points": ("steps", 1, 1000),
    # the ramp's dwell at each speed (default the thesis run length, ``nonlinear.run_length_s``)
    "dwell_s": ("s", 1.0, 600.0),
    "ds": ("-", 1e-6, 1.0), "amplitude0": ("m", 1e-7, 0.01), "amplitude_speed_mps": ("m/s", 1.0, 300.0),
    # track-test: the speeds tried, from v_start in steps of v_step up to v_max (m/s)
    "v_start": ("m/s", 1.0, 300.0), "v_step": ("m/s", 0.1, 50.0), "rtol": ("-", 1e-9, 1e-3),
}


MAX_CASES = 100000


class StudyError(ValueError):
    """A study file or name that cannot be run; the message names the key."""


def _unknown(kind: str, key: str, known) -> StudyError:
    close = difflib.get_close_matches(key, list(known), n=3)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    return StudyError(f"unknown {kind} {key!r}{hint} (known: {', '.join(known)})")


def is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_value(where: str, v) -> None:
    if isinstance(v, str):
        return  # law names and targets of semi-active studies; the law checks them
    if not is_number(v):
        raise StudyError(f"{where} must be a number (SI units) or a name, got {v!r}")
    if v != v or v in (float("inf"), float("-inf")):
        raise StudyError(f"{where} is {v}; give a finite number (SI units)")


def _check_schema(data: dict, origin: str) -> None:
    """The study's structure: known keys, the right kinds of value, a non-empty grid of uniform lists."""
    for k in data:
        if k not in STUDY_KEYS:
            raise _unknown(f"key in study {origin}:", k, STUDY_KEYS)
    if "model" not in data or not isinstance(data["model"], str):
        raise StudyError(f"study {origin} needs model = \"<name>\" (a string)")
    method = data.get("method", "linear")
    if method not in METHODS:
        raise StudyError(f"study {origin}: method must be one of {', '.join(METHODS)}, got {method!r}")
    for table in ("set", "grid", "options", "thesis"):
        if table in data and not isinstance(data[table], dict):
            raise StudyError(f"study {origin}: [{table}] must be a table, got {data[table]!r}")
    for k, v in data.get("set", {}).items():
        _check_value(f"set.{k}", v)
    cases = data.get("cases")
    if cases is not None:
        # an empty table is one case with the model's own settings
        if not isinstance(cases, list) or not cases or not all(isinstance(c, dict) for c in cases):
            raise StudyError(f"study {origin}: cases must be a non-empty list of tables of settings")
        for i, c in enumerate(cases):
            for k, v in c.items():
                _check_value(f"cases[{i}].{k}", v)
    grid = data.get("grid")
    if grid is None and cases is None:
        raise StudyError(f"study {origin} needs a [grid] table (or a cases list)")
    if grid is not None and cases is None:
        if not grid:
            raise StudyError(f"study {origin}: [grid] is empty; give at least one key = [values]")
        n = 1
        for k, v in grid.items():
            if not isinstance(v, list):
                raise StudyError(f"grid.{k} must be a list of values, got {v!r}; write {k} = [{v!r}]")
            if not v:
                raise StudyError(f"grid.{k} is an empty list; give at least one value")
            kinds = {"number" if is_number(x) else type(x).__name__ for x in v}
            if len(kinds) > 1:
                raise StudyError(f"grid.{k} mixes {' and '.join(sorted(kinds))} values ({v!r}); use one kind")
            for j, x in enumerate(v):
                _check_value(f"grid.{k}[{j}]", x)
            n *= len(v)
        if n > MAX_CASES:
            raise StudyError(f"study {origin}: the grid has {n} cases; at most {MAX_CASES}")
    for k, v in data.get("options", {}).items():
        if k not in OPTION_RANGES:
            raise _unknown("option", k, OPTION_RANGES)
        unit, lo, hi = OPTION_RANGES[k]
        if not is_number(v) or not lo <= v <= hi:
            raise StudyError(f"options.{k} = {v!r} is out of range; allowed [{lo:g}, {hi:g}] {unit}")
    th = data.get("thesis")
    if th is not None:
        if set(th) - {"values"}:
            raise _unknown("key of [thesis]", sorted(set(th) - {"values"})[0], ["values"])
        vals = th.get("values", [])
        if not isinstance(vals, list) or not all(is_number(x) or x is None for x in vals):
            raise StudyError("thesis.values must be a list of speeds (m/s)")


def load_study(name_or_file: str, method: str | None = None) -> Study:
    """A built-in study by name (``thesis-2-4`` ...) or a TOML file, checked against the schema and the model's
    manifest (names, units, ranges) before anything runs; errors name the key.  ``method`` overrides the
    study's own analysis method."""
    if name_or_file in BUILTIN:
        data = copy.deepcopy(BUILTIN[name_or_file])
        origin = name_or_file
    else:
        path = Path(name_or_file)
        if path.is_dir():
            raise StudyError(f"study {path}: is a folder, not a study file (TOML)")
        if not path.is_file():
            close = difflib.get_close_matches(name_or_file, list(BUILTIN), n=3)
            hint = f"did you mean {', '.join(close)}? " if close else ""
            raise StudyError(f"no built-in study or file {name_or_file!r}; {hint}built-in: {', '.join(BUILTIN)}")
        try:
            data = tomllib.loads(path.read_text())
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
            raise StudyError(f"study file {path} is not valid TOML: {e}") from None
        origin = str(path)
    return study_from_data(data, origin, Path(name_or_file).stem, method)


def study_from_data(data: dict, origin: str, default_name: str, method: str | None = None) -> Study:
    """A study from its table (a file's content), checked as ``load_study`` checks a file."""
    _check_schema(data, origin)
    if method is not None and method not in METHODS:
        raise StudyError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    thesis = data.get("thesis", {}).get("values")
    grid = data.get("grid") or {k: sorted({c[k] for c in data["cases"] if k in c}, key=str)
                                for k in dict.fromkeys(k for c in data["cases"] for k in c)}
    name = data.get("name", default_name)
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,80}", name) or ".." in name:
        raise StudyError(f"study {origin}: name = {name!r} must be letters, digits, '_', '-' and '.' (it names the "
                         f"output folder out/<name>; no '/' or '..')")
    st = Study(name, data["model"], method or data.get("method", "linear"),
               data.get("set", {}), grid, thesis, data.get("title", ""), data.get("options", {}), data.get("cases"))
    if st.thesis is not None and len(st.thesis) != len(st.cases()):
        raise StudyError(f"thesis.values has {len(st.thesis)} entries for {len(st.cases())} cases")
    check_against_model(st)
    return st


def check_against_model(st: Study) -> None:
    """Every case's settings are names the model knows, with values inside their ranges (SI units)."""

    known = available_models()
    if st.model not in known:
        raise _unknown("model", st.model, known)
    try:
        m = load_model(st.model)
    except ModelError as e:
        raise StudyError(str(e)) from None
    if st.method == "semi-active" and not m.input_indices("k_px"):
        raise StudyError(f"method semi-active needs a model with k_px inputs; {st.model} has none")
    laws = (*KINDS, "passive_lo", "passive_hi")
    for i, c in enumerate(st.cases()):
        if st.method == "semi-active" and {**st.fixed, **c}.get("law") not in laws:
            raise StudyError(f"case {i + 1}: method semi-active needs law = one of {', '.join(laws)} in [set], "
                             f"[grid] or the case, got {({**st.fixed, **c}).get('law')!r}")
        own = LAW_KEYS if st.method == "semi-active" else TRACK_KEYS if st.method == "track-test" else ()
        settings = {k: v for k, v in {**st.fixed, **c}.items() if k not in own}
        if st.method == "track-test":
            _check_track_case(i, {**st.fixed, **c})
        for k, v in settings.items():
            if isinstance(v, str):
                raise StudyError(f"case {i + 1}: {k} = {v!r} must be a number (SI units)")
        try:
            m.split_settings(settings)
        except ValueError as e:
            raise StudyError(f"case {i + 1} ({', '.join(f'{k}={v:g}' for k, v in c.items() if is_number(v))}): "
                             f"{e}") from None


def _check_track_case(i: int, settings: dict) -> None:

    sp = settings.get("spectrum")
    if sp not in SPECTRA:
        raise StudyError(f"case {i + 1}: spectrum = {sp!r} must be one of {', '.join(SPECTRA)}")
    seed = settings.get("seed", 0)
    if not isinstance(seed, int) or seed < 0:
        raise StudyError(f"case {i + 1}: seed = {seed!r} must be a non-negative integer")
    length = settings.get("length_m", 2000.0)
    if not is_number(length) or not 200.0 <= length <= 1e5:
        raise StudyError(f"case {i + 1}: length_m = {length!r} is out of range; allowed [200, 1e5] m")
