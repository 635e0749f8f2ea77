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

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

BUILTIN: dict[str, str] = {}


def _table_study(name, model, title, kpx, kpy, values):
    flat = [v for row in values for v in row] if values else None
    vals = "" if flat is None else "[thesis]\nvalues = [" + ", ".join(
        "nan" if v is None else str(v) for v in flat) + "]\n"
    return (f'name = "{name}"\ntitle = "{title}"\nmodel = "{model}"\nmethod = "linear"\n'
            f'[set]\nc_px = 8376.9\nc_py = 9048.2\n[grid]\nk_px = {kpx}\nk_py = {kpy}\n' + vals)


def _register_builtins():
    from .tables import THESIS_TABLES

    for key, tab in THESIS_TABLES.items():
        vals = None if all(v is None for row in tab["thesis"] for v in row) else tab["thesis"]
        BUILTIN[f"thesis-{key}"] = _table_study(f"thesis-{key}", tab["model"], tab["title"], tab["k_px"],
                                                tab["k_py"], vals)


_register_builtins()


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

    def cases(self) -> list[dict]:
        keys = list(self.grid)
        return [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*(self.grid[k] for k in keys))]


def load_study(name_or_file: str) -> Study:
    """A built-in study by name (``thesis-2-4`` ...) or a TOML file; errors name the missing key."""
    if name_or_file in BUILTIN:
        data = tomllib.loads(BUILTIN[name_or_file])
    else:
        path = Path(name_or_file)
        if not path.exists():
            raise ValueError(f"no built-in study or file {name_or_file!r}; built-in: {', '.join(sorted(BUILTIN))}")
        data = tomllib.loads(path.read_text())
    for key in ("model", "grid"):
        if key not in data:
            raise ValueError(f"study {name_or_file!r} has no {key!r}")
    method = data.get("method", "linear")
    if method not in ("linear", "thesis"):
        raise ValueError(f"study method must be 'linear' or 'thesis', got {method!r}")
    thesis = data.get("thesis", {}).get("values")
    return Study(data.get("name", Path(name_or_file).stem), data["model"], method, data.get("set", {}),
                 data["grid"], thesis, data.get("title", ""), data.get("options", {}))


def case_key(model_hash: str, settings: dict, method: str) -> str:
    blob = json.dumps({"model": model_hash, "settings": settings, "method": method}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:24]


def run_case(model_name: str, settings: dict, method: str, options: dict) -> dict:
    """One case, in any process: load the generated model by name and compute its critical speed (m/s)."""
    from . import load_model
    from .critical import critical_speeds
    from .nonlinear import thesis_method

    m = load_model(model_name)
    # k_px / k_py without an axle number set that input on every wheelset (k_px1, k_px2, ...)
    expanded = {}
    for k, v in settings.items():
        axles = [n for n in m.input_names if n.rstrip("0123456789") == k and n != k]
        expanded.update({n: v for n in axles} if axles else {k: v})
    u, p = m.split_settings(expanded)
    lin = critical_speeds(m, p, u, v_max=options.get("v_max", 150.0), n_grid=options.get("n_grid", 120))
    out = {"linear_critical_speed_mps": lin.critical_speed_mps, "frequency_hz": lin.frequency_hz,
           "instability_intervals_mps": lin.intervals}
    if method == "linear":
        out["critical_speed_mps"] = lin.critical_speed_mps
    else:
        r = thesis_method(m, p, u, guess=lin.critical_speed_mps, tol_rel=options.get("tol_rel", 0.01))
        out["critical_speed_mps"] = r.critical_speed_mps
        out["nonlinear_status"] = r.status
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
        k = case_key(model_hash, settings, method)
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
        rec = done[case_key(model_hash, {**study.fixed, **c}, method)]
        row = {**c, "method": method, "critical_speed_mps": rec.get("critical_speed_mps"),
               "linear_critical_speed_mps": rec.get("linear_critical_speed_mps"),
               "thesis_critical_speed_mps": (study.thesis[i] if study.thesis else None),
               "error": rec.get("error", "")}
        rows.append(row)
    with open(out / "results.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return rows


def plot_study(study: Study, rows: list[dict], path: str | Path) -> None:
    """Critical speed versus k_px, one curve per k_py (thesis Figures 2-33, 3-9, 4-15), thesis values dotted."""
    from .plots import plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    kpys = sorted({r["k_py"] for r in rows}) if rows and "k_py" in rows[0] else [None]
    for kpy in kpys:
        sub = [r for r in rows if kpy is None or r["k_py"] == kpy]
        xs = [r["k_px"] for r in sub]
        line = ax.semilogx(xs, [r["critical_speed_mps"] for r in sub], "o-", label=f"k_py = {kpy:g} N/m")[0]
        th = [r["thesis_critical_speed_mps"] for r in sub]
        if any(t is not None for t in th):
            ax.semilogx(xs, th, "s:", color=line.get_color(), alpha=0.6)
    ax.set_xlabel("primary longitudinal stiffness k_px (N/m)")
    ax.set_ylabel("critical speed (m/s)")
    ax.set_title(f"{study.name}: {study.model} ({rows[0]['method']}; dotted = thesis)")
    ax.grid(True, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
