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
import csv
import difflib
import errno
import fcntl
import hashlib
import itertools
import json
import os
import re
import sys
import threading
import traceback
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.control.laws import KINDS, SwitchingLaw
from railhunt.solvers.control.semiactive import law_speeds
from railhunt.solvers.dynamics.continuation import nonlinear_critical_speed
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.ontrack.run import GROUPS, run_track_test
from railhunt.solvers.runtime.interrupt import ignore_in_worker, reraise_interrupt, stop_pool
from railhunt.solvers.runtime.model import ModelError
from railhunt.solvers.runtime.paths import available_models
from railhunt.solvers.studies.tables import THESIS_STUDIES, THESIS_TABLES
from railhunt.solvers.track.inputs import track_inputs
from railhunt.solvers.track.irregularity import SPECTRA, synthesise
from railhunt.solvers.track.route import tangent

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


class StudyInterrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM stopped a study; finished cases are stored."""


def _unknown(kind: str, key: str, known) -> StudyError:
    close = difflib.get_close_matches(key, list(known), n=3)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    return StudyError(f"unknown {kind} {key!r}{hint} (known: {', '.join(known)})")


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_value(where: str, v) -> None:
    if isinstance(v, str):
        return  # law names and targets of semi-active studies; the law checks them
    if not _is_number(v):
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
            kinds = {"number" if _is_number(x) else type(x).__name__ for x in v}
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
        if not _is_number(v) or not lo <= v <= hi:
            raise StudyError(f"options.{k} = {v!r} is out of range; allowed [{lo:g}, {hi:g}] {unit}")
    th = data.get("thesis")
    if th is not None:
        if set(th) - {"values"}:
            raise _unknown("key of [thesis]", sorted(set(th) - {"values"})[0], ["values"])
        vals = th.get("values", [])
        if not isinstance(vals, list) or not all(_is_number(x) or x is None for x in vals):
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
    _check_against_model(st)
    return st


def _check_against_model(st: Study) -> None:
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
            raise StudyError(f"case {i + 1} ({', '.join(f'{k}={v:g}' for k, v in c.items() if _is_number(v))}): "
                             f"{e}") from None


def _check_track_case(i: int, settings: dict) -> None:

    sp = settings.get("spectrum")
    if sp not in SPECTRA:
        raise StudyError(f"case {i + 1}: spectrum = {sp!r} must be one of {', '.join(SPECTRA)}")
    seed = settings.get("seed", 0)
    if not isinstance(seed, int) or seed < 0:
        raise StudyError(f"case {i + 1}: seed = {seed!r} must be a non-negative integer")
    length = settings.get("length_m", 2000.0)
    if not _is_number(length) or not 200.0 <= length <= 1e5:
        raise StudyError(f"case {i + 1}: length_m = {length!r} is out of range; allowed [200, 1e5] m")


#: Bumped when an analysis method changes its answer, so stored cases of the old method are not reused.
ANALYSIS_VERSION = 4


def case_key(model_hash: str, settings: dict, method: str, options: dict | None = None) -> str:
    blob = json.dumps({"model": model_hash, "settings": settings, "method": method, "options": options or {},
                       "analysis": ANALYSIS_VERSION}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:24]


def run_case(model_name: str, settings: dict, method: str, options: dict) -> dict:
    """One case, in any process: load the generated model by name and compute its critical speed (m/s)."""

    m = load_model(model_name)
    if method == "semi-active":
        return _semi_active_case(m, settings, options)
    if method == "track-test":
        return _track_case(m, settings, options)
    u, p = m.split_settings(settings)
    lin = critical_speeds(m, p, u, v_max=options.get("v_max", 150.0), n_grid=options.get("n_grid", 120))
    out = {"linear_critical_speed_mps": lin.critical_speed_mps, "frequency_hz": lin.frequency_hz,
           "instability_intervals_mps": lin.intervals}
    vc = lin.critical_speed_mps
    if method == "linear":
        out["critical_speed_mps"] = vc
    elif vc is None:
        out["critical_speed_mps"] = None
        out["nonlinear_status"] = f"no linear hunting onset below {options.get('v_max', 150.0):g} m/s"
    else:
        nl = nonlinear_critical_speed(m, p, u, method, vc, options)
        out["critical_speed_mps"] = nl.speed_mps
        out["nonlinear_status"] = nl.status
        out["wheelset"] = nl.wheelset
        if method == "continuation":
            out["hopf"] = nl.hopf
            out["folds_mps"] = nl.folds_mps
    return out


def _semi_active_case(m, settings: dict, options: dict) -> dict:

    law_set = {k: settings[k] for k in LAW_KEYS if k in settings}
    u, p = m.split_settings({k: v for k, v in settings.items() if k not in LAW_KEYS})
    kind = law_set.pop("law")
    k_lo, k_hi = law_set.get("k_lo", 2.85e5), law_set.get("k_hi", 2.85e6)
    if kind.startswith("passive"):
        u[m.input_indices("k_px")] = k_lo if kind == "passive_lo" else k_hi
        law = None
    else:
        law = SwitchingLaw(kind, **{k: (v if k == "target" else float(v)) for k, v in law_set.items()})
    out = law_speeds(m, p, u, law, tol_rel=options.get("tol_rel", 0.02),
                     amplitude_speed_mps=options.get("amplitude_speed_mps", 30.0))
    out["law"] = kind
    out["critical_speed_mps"] = out["flange_hunting_speed_mps"]
    return out


def _track_case(m, settings: dict, options: dict) -> dict:
    """The lowest speed (m/s) of a sweep at which the simulated EN 14363 test fails its stability criterion
    (Sigma Y rms or bogie-frame acceleration, or the run leaves the flange region), beside the linear critical
    speed."""

    track = {k: settings[k] for k in TRACK_KEYS if k in settings}
    u, p = m.split_settings({k: v for k, v in settings.items() if k not in TRACK_KEYS})
    length = float(track.get("length_m", 2000.0))
    irr = synthesise(track["spectrum"], length, seed=int(track.get("seed", 0)))
    lin = critical_speeds(m, p, u, v_max=options.get("v_max", 150.0), n_grid=options.get("n_grid", 120))
    v, v_max, dv = options.get("v_start", 20.0), options.get("v_max", 80.0), options.get("v_step", 5.0)
    runs, fail = [], None
    i_v = m.params["V"].index
    while v <= v_max + 1e-9:
        q = p.copy()
        q[i_v] = v
        r = run_track_test(m, q, u, track_inputs(m, q, tangent(length), irr), rtol=options.get("rtol", 1e-6))
        c = r.criteria
        stab = [c[k]["passed"] for k in GROUPS["stability"] if c[k]["passed"] is not None]
        runs.append({"speed_mps": v, "status": r.sim.status, "sum_Y_rms_kN": c["sum_Y_rms"]["value"],
                     "sum_Y_rms_ratio": c["sum_Y_rms"]["value"] / c["sum_Y_rms"]["limit"],
                     "bogie_accel_rms_mps2": c["bogie_accel_rms"]["value"], "stable_by_standard": all(stab)})
        if not all(stab):
            fail = v
            break
        v += dv
    return {"linear_critical_speed_mps": lin.critical_speed_mps, "frequency_hz": lin.frequency_hz,
            "critical_speed_mps": fail, "runs": runs,
            "nonlinear_status": (f"fails the stability criterion at {fail:g} m/s" if fail is not None
                                 else f"passes up to {v_max:g} m/s")}


def _safe(model_name, settings, method, options):
    try:
        return {"ok": True, **run_case(model_name, settings, method, options)}
    except Exception as e:  # noqa: BLE001 - a failed case is recorded, not fatal
        reraise_interrupt(e)  # CasADi reports Ctrl-C as a RuntimeError: that is not a failed case
        return {"ok": False, "error": f"{type(e).__name__}: {e}", "traceback": traceback.format_exc()[-2000:]}


class CaseStore:
    """``DIR/cases.jsonl`` under an exclusive lock: read finished cases, append one record per line."""

    #: lock files this process holds: a POSIX record lock does not keep out a second store in the same process
    _held: set[str] = set()

    def __init__(self, outdir: Path):
        self.path = outdir / "cases.jsonl"
        key = str((outdir / ".lock").resolve())
        if key in CaseStore._held:
            raise StudyError(f"--out {outdir} is in use by another running study (pid {os.getpid()}); wait for it "
                             f"to finish or choose another --out")
        self._lock = open(outdir / ".lock", "a+")  # noqa: SIM115 - held for the store's lifetime
        self._key = key
        self._lock.seek(0)
        before = self._lock.read().strip()
        try:
            # a POSIX record lock belongs to this process alone: pool workers forked from it do not hold it, so
            # the lock dies with its owner even when workers outlive it (flock's was shared with them)
            fcntl.lockf(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            if e.errno not in (errno.EACCES, errno.EAGAIN):
                raise
            self._lock.close()
            raise StudyError(f"--out {outdir} is in use by another running study (pid {before or '?'}); wait for "
                             f"it to finish or choose another --out") from None
        if before and before != str(os.getpid()):
            print(f"note: --out {outdir}: the run that held it (pid {before}) is gone; taking it over, its finished "
                  f"cases are kept", file=sys.stderr)
        self._lock.seek(0)
        self._lock.truncate()
        self._lock.write(str(os.getpid()))
        self._lock.flush()
        CaseStore._held.add(key)
        self._repair()

    def _repair(self) -> None:
        """Cut a torn last line (a run killed mid-write), so the next record starts on a line of its own."""
        if not self.path.exists():
            return
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            keep = data.rfind(b"\n") + 1
            with open(self.path, "r+b") as fh:
                fh.truncate(keep)

    def finished(self) -> dict[str, dict]:
        done: dict[str, dict] = {}
        if self.path.exists():
            for line in self.path.read_text().splitlines():
                try:
                    rec = json.loads(line)
                except ValueError:
                    continue  # a damaged line: that case is recomputed
                if isinstance(rec, dict) and rec.get("ok") and "key" in rec:
                    done[rec["key"]] = rec
        return done

    def append(self, rec: dict) -> None:
        line = (json.dumps(rec) + "\n").encode()
        fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            os.write(fd, line)
            os.fsync(fd)
        finally:
            os.close(fd)

    def close(self) -> None:
        """Release the lock; the pid is cleared, so only a run that died leaves one behind."""
        self._lock.seek(0)
        self._lock.truncate()
        self._lock.flush()
        self._lock.close()
        CaseStore._held.discard(self._key)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _dask_client(scheduler: str, workers: int | None, timeout_s: float):
    """(client, cluster or None).  The connection runs in a watched thread: Dask's own timeout does not cover a
    server that accepts the connection and then never answers."""

    try:
        from dask.distributed import Client, LocalCluster  # optional dependency: pip install railhunt[dask]
    except ImportError:
        raise StudyError("--scheduler needs Dask: pip install 'railhunt[dask]'") from None
    if scheduler == "local":
        cluster = LocalCluster(n_workers=workers or 2, threads_per_worker=1, processes=True)
        return Client(cluster, timeout=f"{timeout_s}s"), cluster
    if "://" not in scheduler and ":" not in scheduler:
        raise StudyError(f"--scheduler {scheduler!r}: give an address such as tcp://host:8786, or 'local'")
    box: dict = {}

    def connect():
        try:
            box["client"] = Client(scheduler, timeout=f"{timeout_s}s")
        except BaseException as e:  # noqa: BLE001 - handed to the caller below
            box["error"] = e

    th = threading.Thread(target=connect, daemon=True)
    th.start()
    th.join(timeout_s + 2.0)
    if th.is_alive() or isinstance(box.get("error"), (OSError, TimeoutError)):
        raise StudyError(f"--scheduler {scheduler}: no Dask scheduler answered within {timeout_s:g} s "
                         f"(--scheduler-timeout)")
    if "error" in box:
        raise StudyError(f"--scheduler {scheduler!r}: cannot connect ({type(box['error']).__name__}: "
                         f"{box['error']})")
    return box["client"], None


def run_study(study: Study, outdir: str | Path, workers: int | None = None, scheduler: str | None = None,
              progress: Callable[[int, int], None] | None = None, method: str | None = None,
              scheduler_timeout_s: float = 10.0) -> list[dict]:
    """Run (or resume) a study into ``outdir``; returns one row per case, in grid order.

    Raises StudyError if ``outdir`` is locked by another run, StudyInterrupted on Ctrl-C/SIGTERM (finished cases
    kept)."""
    if method is not None and method != study.method:
        study = copy.copy(study)
        study.method = method
        _check_against_model(study)
    # connect first: an unreachable scheduler must not leave an output folder behind
    dask = _dask_client(scheduler, workers, scheduler_timeout_s) if scheduler else None
    try:
        out = Path(outdir)
        out.mkdir(parents=True, exist_ok=True)
        with CaseStore(out) as store:
            return _run(study, out, store, workers, dask, progress)
    finally:
        if dask is not None:
            dask[0].close(timeout=5)
            if dask[1] is not None:
                dask[1].close(timeout=5)


def _run(study: Study, out: Path, store: CaseStore, workers, dask, progress):

    method = study.method
    model = load_model(study.model)
    model_hash = model.source_hash
    done = store.finished()
    cases = study.cases()
    todo = []
    for c in cases:
        settings = {**study.fixed, **c}
        k = case_key(model_hash, settings, method, study.options)
        if k not in done:
            todo.append((k, c, settings))
    n_total, n_done = len(cases), len(cases) - len(todo)
    if progress:
        progress(n_done, n_total)

    def record(k, c, res):
        nonlocal n_done
        rec = {"key": k, "case": c, "method": method, **res}
        store.append(rec)
        done[k] = rec
        n_done += 1
        if progress:
            progress(n_done, n_total)

    def interrupted() -> StudyInterrupted:
        return StudyInterrupted(f"interrupted: {n_done} of {n_total} cases are stored in {store.path}; rerun the "
                                f"same command to finish the rest")

    if todo:
        if dask is not None:
            client = dask[0]
            futs = {}
            try:
                futs = {client.submit(_safe, study.model, s, method, study.options, pure=False): (k, c)
                        for k, c, s in todo}
                from dask.distributed import as_completed as dask_completed

                for f in dask_completed(futs):
                    record(*futs[f], f.result())
            except KeyboardInterrupt:
                client.cancel(list(futs))
                raise interrupted() from None
        elif workers == 1:
            try:
                for k, c, s in todo:
                    record(k, c, _safe(study.model, s, method, study.options))
            except KeyboardInterrupt:
                raise interrupted() from None
        else:
            ex = ProcessPoolExecutor(max_workers=min(workers or os.cpu_count() or 1, len(todo)),
                                     initializer=ignore_in_worker,
                                     initargs=(os.getpid(),))
            try:
                futs = {ex.submit(_safe, study.model, s, method, study.options): (k, c) for k, c, s in todo}
                for f in as_completed(futs):
                    record(*futs[f], f.result())
            except KeyboardInterrupt:
                stop_pool(ex)
                raise interrupted() from None
            ex.shutdown()
    rows = []
    for i, c in enumerate(cases):
        rec = done[case_key(model_hash, {**study.fixed, **c}, method, study.options)]
        row = {**c, "method": method, "critical_speed_mps": rec.get("critical_speed_mps"),
               "linear_critical_speed_mps": rec.get("linear_critical_speed_mps"),
               "thesis_critical_speed_mps": (study.thesis[i] if study.thesis else None),
               "status": rec.get("nonlinear_status", ""), "hopf": rec.get("hopf", ""),
               "wheelset": rec.get("wheelset", ""), "error": rec.get("error", "")}
        if method == "track-test":
            row["runs"] = json.dumps(rec.get("runs", []))
        if method == "semi-active":
            th = c.get("threshold")
            row = {"law": c.get("law"), "target": c.get("target", "k_px"),
                   "threshold_rad": th if c.get("law") in ("relative_yaw", "yaw_work") else "",
                   "threshold_m": th if c.get("law") == "lateral" else "",
                   **{k: rec.get(k) for k in ("onset_speed_mps", "flange_hunting_speed_mps", "bounded_amplitude_m",
                                              "amplitude_speed_mps", "fraction_stiff", "switches_per_s",
                                              "peak_carbody_accel_mps2", "decay_time_s")},
                   "method": method, "error": rec.get("error", "")}
        rows.append(row)
    names = list(rows[0])
    with open(out / "results.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([_with_unit(model, k) if k in study.grid or k in study.fixed else k for k in names])
        w.writerows([[r.get(k, "") for k in names] for r in rows])
    return rows


def _with_unit(model, name: str) -> str:
    """A results.csv column for the setting ``name``: its name with its SI unit (``k_px_N/m``, ``lambda__-``),
    as the result columns carry theirs (``critical_speed_mps``); names without a unit (a law, a spectrum) as
    they are."""
    unit = model.unit_of(name)
    return name if unit is None else f"{name}_{unit}"


def plot_study(study: Study, rows: list[dict], path: str | Path) -> None:
    """Critical speed versus the study's first grid parameter, one curve per combination of the others (thesis
    Figures 2-27, 2-33, 2-43, 3-9, 3-13, 3-17, 3-20, 4-15); the thesis's printed values dotted."""
    from railhunt.tools.figures.dynamics import plt

    keys = list(study.grid)
    numeric = [k for k in keys if all(_is_number(v) for v in study.grid[k])]
    if not numeric:
        return  # nothing to put on an axis (a study over names only): results.csv holds everything
    xkey = numeric[0]
    others = [k for k in keys if k != xkey]
    model = load_model(study.model)

    def unit_of(k):
        u = model.unit_of(k)
        return f" {u}" if u not in (None, "-") else ""

    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in others), []).append(r)
    xs_all = [r[xkey] for r in rows]
    logx = min(xs_all) > 0 and max(xs_all) / min(xs_all) > 10
    plot = ax.semilogx if logx else ax.plot
    has_thesis = False
    for g, sub in groups.items():
        label = ", ".join(f"{k} = {v:g}{unit_of(k)}" if _is_number(v) else f"{v}"
                          for k, v in zip(others, g, strict=True)) or None
        vals = [np.nan if r["critical_speed_mps"] in (None, "") else r["critical_speed_mps"] for r in sub]
        line = plot([r[xkey] for r in sub], vals, "o-", label=label)[0]
        if rows[0]["method"] == "track-test":  # the theory's answer beside the standard's
            plot([r[xkey] for r in sub], [np.nan if r["linear_critical_speed_mps"] is None
                                          else r["linear_critical_speed_mps"] for r in sub], "--",
                 color=line.get_color(), alpha=0.5)
        th = [r["thesis_critical_speed_mps"] for r in sub]
        if any(t is not None and t == t for t in th):
            has_thesis = True
            plot([r[xkey] for r in sub], [np.nan if t is None else t for t in th], "s:", color=line.get_color(),
                 alpha=0.6)
    ax.set_xlabel(f"{xkey} ({model.unit_of(xkey) or '-'})")
    # the line styles' meaning in the legend itself, and only for what is drawn
    ax.plot([], [], "ko-", label=f"{rows[0]['method']} method")
    if has_thesis:
        ax.plot([], [], "ks:", alpha=0.6, label="the thesis's printed value")
    if rows[0]["method"] == "track-test":
        ax.plot([], [], "k--", alpha=0.5, label="linear critical speed")
        ax.set_ylabel("speed failing the EN 14363 stability criterion (m/s)")
    else:
        ax.set_ylabel("critical speed (m/s)")
    ax.set_title(f"{study.name}: {study.model}", fontsize=10)
    ax.grid(True, which="both")
    ax.legend(fontsize=6 if len(groups) > 8 else 8, ncol=2 if len(groups) > 8 else 1, loc="upper left",
              bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
