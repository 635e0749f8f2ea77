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

Every finished case is appended to ``DIR/cases.jsonl`` as soon as it finishes, keyed by the model's source
hash + the case's settings + the method; a rerun skips finished cases, so an interrupted study loses nothing,
and a failed case is stored with its error without stopping the others.  Cases run in a local process pool
(default) or on a Dask cluster (``scheduler``); workers load the generated model by name from ``generated/``,
never a pickled compiled handle.
"""

from __future__ import annotations

import copy
import csv
import hashlib
import itertools
import json
import sys
import traceback
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

#: Built-in studies, as the dict a TOML study file parses to.
BUILTIN: dict[str, dict] = {}


def _register_builtins():
    from .tables import THESIS_STUDIES, THESIS_TABLES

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
METHODS = ("linear", "thesis", "ramp", "continuation", "semi-active")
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


def load_study(name_or_file: str) -> Study:
    """A built-in study by name (``thesis-2-4`` ...) or a TOML file; errors name the missing key."""
    if name_or_file in BUILTIN:
        data = copy.deepcopy(BUILTIN[name_or_file])
    else:
        path = Path(name_or_file)
        if not path.exists():
            raise ValueError(f"no built-in study or file {name_or_file!r}; built-in: {', '.join(sorted(BUILTIN))}")
        data = tomllib.loads(path.read_text())
    for key in ("model", "grid"):
        if key not in data:
            raise ValueError(f"study {name_or_file!r} has no {key!r}")
    method = data.get("method", "linear")
    if method not in METHODS:
        raise ValueError(f"study method must be one of {', '.join(METHODS)}, got {method!r}")
    thesis = data.get("thesis", {}).get("values")
    return Study(data.get("name", Path(name_or_file).stem), data["model"], method, data.get("set", {}),
                 data["grid"], thesis, data.get("title", ""), data.get("options", {}), data.get("cases"))


#: Bumped when an analysis method changes its answer, so stored cases of the old method are not reused.
ANALYSIS_VERSION = 3


def case_key(model_hash: str, settings: dict, method: str, options: dict | None = None) -> str:
    blob = json.dumps({"model": model_hash, "settings": settings, "method": method, "options": options or {},
                       "analysis": ANALYSIS_VERSION}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:24]


def run_case(model_name: str, settings: dict, method: str, options: dict) -> dict:
    """One case, in any process: load the generated model by name and compute its critical speed (m/s)."""
    from . import load_model
    from .continuation import continue_orbits, nonlinear_speed
    from .critical import critical_speeds
    from .nonlinear import ramp_method, thesis_method

    m = load_model(model_name)
    if method == "semi-active":
        return _semi_active_case(m, settings, options)
    u, p = m.split_settings(_expand(m, settings))
    lin = critical_speeds(m, p, u, v_max=options.get("v_max", 150.0), n_grid=options.get("n_grid", 120))
    out = {"linear_critical_speed_mps": lin.critical_speed_mps, "frequency_hz": lin.frequency_hz,
           "instability_intervals_mps": lin.intervals}
    vc = lin.critical_speed_mps
    if method == "linear":
        out["critical_speed_mps"] = vc
    elif vc is None:
        out["critical_speed_mps"] = None
        out["nonlinear_status"] = f"no linear hunting onset below {options.get('v_max', 150.0):g} m/s"
    elif method == "thesis":
        r = thesis_method(m, p, u, guess=vc, tol_rel=options.get("tol_rel", 0.01))
        out["critical_speed_mps"] = r.critical_speed_mps
        out["nonlinear_status"] = r.status
    elif method == "ramp":
        r = ramp_method(m, p, u, v_start=options.get("ramp_start_factor", 1.3) * vc,
                        rate_mps2=options.get("rate_mps2", 0.05), tol_rel=options.get("tol_rel", 0.01))
        out["critical_speed_mps"] = r.critical_speed_mps
        out["nonlinear_status"] = r.status
    else:
        b = continue_orbits(m, p, u, n_points=options.get("n_points", 30), ds=options.get("ds", 1e-2),
                            amplitude0=options.get("amplitude0", 3e-4))
        out["hopf"] = b.hopf
        out["folds_mps"] = b.folds_mps
        v_nl, how, status = nonlinear_speed(m, p, u, b, vc, rate_mps2=options.get("rate_mps2", 0.05))
        out["critical_speed_mps"] = v_nl
        out["nonlinear_status"] = (f"continuation: {status}" if how == "continuation"
                                   else f"continuation: subcritical up to the flange; ramp: {status}")
    return out


def _expand(m, settings: dict) -> dict:
    """k_px / k_py without an axle number set that input on every wheelset (k_px1, k_px2, ...)."""
    expanded = {}
    for k, v in settings.items():
        axles = [m.input_names[i] for i in m.input_indices(k) if m.input_names[i] != k]
        expanded.update({n: v for n in axles} if axles else {k: v})
    return expanded


def _semi_active_case(m, settings: dict, options: dict) -> dict:
    from .control import SwitchingLaw
    from .semiactive import law_speeds

    law_set = {k: settings[k] for k in LAW_KEYS if k in settings}
    u, p = m.split_settings(_expand(m, {k: v for k, v in settings.items() if k not in LAW_KEYS}))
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


def _safe(model_name, settings, method, options):
    try:
        return {"ok": True, **run_case(model_name, settings, method, options)}
    except Exception as e:  # noqa: BLE001 - a failed case is recorded, not fatal
        return {"ok": False, "error": f"{type(e).__name__}: {e}", "traceback": traceback.format_exc()[-2000:]}


def run_study(study: Study, outdir: str | Path, workers: int | None = None, scheduler: str | None = None,
              progress: Callable[[int, int], None] | None = None, method: str | None = None) -> list[dict]:
    """Run (or resume) a study into ``outdir``; returns one row per case, in grid order."""
    from . import load_model

    method = method or study.method
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    store = out / "cases.jsonl"
    model_hash = load_model(study.model).source_hash
    done: dict[str, dict] = {}
    if store.exists():
        for line in store.read_text().splitlines():
            try:
                rec = json.loads(line)
            except ValueError:
                continue  # a line cut by an interruption
            if rec.get("ok"):
                done[rec["key"]] = rec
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
        with open(store, "a") as fh:
            fh.write(json.dumps(rec) + "\n")
            fh.flush()
        done[k] = rec
        n_done += 1
        if progress:
            progress(n_done, n_total)

    if todo:
        if scheduler:
            from dask.distributed import Client, LocalCluster  # optional dependency: pip install railhunt[dask]

            client = Client(LocalCluster(n_workers=workers or 2, threads_per_worker=1, processes=True)) \
                if scheduler == "local" else Client(scheduler)
            try:
                futs = {client.submit(_safe, study.model, s, method, study.options, pure=False): (k, c)
                        for k, c, s in todo}
                from dask.distributed import as_completed as dask_completed

                for f in dask_completed(futs):
                    record(*futs[f], f.result())
            finally:
                client.close()
        elif workers == 1:
            for k, c, s in todo:
                record(k, c, _safe(study.model, s, method, study.options))
        else:
            with ProcessPoolExecutor(max_workers=workers) as ex:
                futs = {ex.submit(_safe, study.model, s, method, study.options): (k, c) for k, c, s in todo}
                for f in as_completed(futs):
                    record(*futs[f], f.result())
    rows = []
    for i, c in enumerate(cases):
        rec = done[case_key(model_hash, {**study.fixed, **c}, method, study.options)]
        row = {**c, "method": method, "critical_speed_mps": rec.get("critical_speed_mps"),
               "linear_critical_speed_mps": rec.get("linear_critical_speed_mps"),
               "thesis_critical_speed_mps": (study.thesis[i] if study.thesis else None),
               "status": rec.get("nonlinear_status", ""), "hopf": rec.get("hopf", ""),
               "error": rec.get("error", "")}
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
    with open(out / "results.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return rows


def plot_study(study: Study, rows: list[dict], path: str | Path) -> None:
    """Critical speed versus the study's first grid parameter, one curve per combination of the others (thesis
    Figures 2-27, 2-33, 2-43, 3-9, 3-13, 3-17, 3-20, 4-15); the thesis's printed values dotted."""
    from .plots import plt

    keys = list(study.grid)
    xkey, others = keys[0], keys[1:]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in others), []).append(r)
    xs_all = [r[xkey] for r in rows]
    logx = min(xs_all) > 0 and max(xs_all) / min(xs_all) > 10
    plot = ax.semilogx if logx else ax.plot
    for g, sub in groups.items():
        label = ", ".join(f"{k} = {v:g}" for k, v in zip(others, g, strict=True)) or None
        vals = [np.nan if r["critical_speed_mps"] in (None, "") else r["critical_speed_mps"] for r in sub]
        line = plot([r[xkey] for r in sub], vals, "o-", label=label)[0]
        th = [r["thesis_critical_speed_mps"] for r in sub]
        if any(t is not None and t == t for t in th):
            plot([r[xkey] for r in sub], [np.nan if t is None else t for t in th], "s:", color=line.get_color(),
                 alpha=0.6)
    unit = {"k": "N/m", "c": "N s/m", "T": "N m", "l": "-"}.get(xkey[0], "")
    ax.set_xlabel(f"{xkey} ({unit})")
    ax.set_ylabel("critical speed (m/s)")
    ax.set_title(f"{study.name}: {study.model} ({rows[0]['method']}; dotted = thesis)", fontsize=10)
    ax.grid(True, which="both")
    if len(groups) > 1:
        ax.legend(fontsize=6 if len(groups) > 8 else 8, ncol=2 if len(groups) > 8 else 1)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
