"""Running a study: the cases not yet stored, on a local process pool or a Dask cluster, each stored as it
finishes; then ``results.csv`` with every setting's unit.
"""

from __future__ import annotations

import copy
import csv
import json
import os
import threading
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from railhunt.solvers import load_model
from railhunt.solvers.runtime.interrupt import ignore_in_worker, stop_pool
from railhunt.solvers.studies.methods import case_key, run_case_safely
from railhunt.solvers.studies.schema import Study, StudyError, check_against_model
from railhunt.solvers.studies.store import CaseStore, StudyInterrupted


def _dask_client(scheduler: str, workers: int | None, timeout_s: float):
    """(client, cluster or None).  The connection runs in a watched thread: Dask's own timeout does not cover a
    server that accepts the connection and then never answers."""

    try:
        from dask.distributed import Client, LocalCluster  # deferred: Dask is optional (pip install railhunt[dask])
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
        check_against_model(study)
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
                futs = {client.submit(run_case_safely, study.model, s, method, study.options, pure=False): (k, c)
                        for k, c, s in todo}
                # deferred: Dask is optional (pip install railhunt[dask])
                from dask.distributed import as_completed as dask_completed

                for f in dask_completed(futs):
                    record(*futs[f], f.result())
            except KeyboardInterrupt:
                client.cancel(list(futs))
                raise interrupted() from None
        elif workers == 1:
            try:
                for k, c, s in todo:
                    record(k, c, run_case_safely(study.model, s, method, study.options))
            except KeyboardInterrupt:
                raise interrupted() from None
        else:
            ex = ProcessPoolExecutor(max_workers=min(workers or os.cpu_count() or 1, len(todo)),
                                     initializer=ignore_in_worker,
                                     initargs=(os.getpid(),))
            try:
                futs = {ex.submit(run_case_safely, study.model, s, method, study.options): (k, c) for k, c, s in todo}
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
