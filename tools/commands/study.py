"""`railhunt study`: a parameter study (built-in thesis tables or a TOML file), resumable."""

from __future__ import annotations

import sys
import time

from railhunt.solvers.studies.runner import run_study
from railhunt.solvers.studies.schema import BUILTIN, METHODS, load_study
from railhunt.tools import validate as val
from railhunt.tools.commands.profile_study import has_profile_grid, run_profile_study
from railhunt.tools.commands.semiactive_report import report_semi_active
from railhunt.tools.figures.studies import plot_study
from railhunt.tools.output import bar
from railhunt.tools.validate import InputError, number


def add_parsers(sub) -> None:
    st = sub.add_parser("study", help="run a parameter study (built-in thesis-<table> or a TOML file), resumable")
    st.add_argument("study", nargs="?", help="built-in name (thesis-2-3 ... thesis-5-2; see --list) or a TOML file")
    st.add_argument("--list", action="store_true", help="list the built-in studies")
    st.add_argument("--out", help="output folder (default out/<study>); rerunning skips finished cases")
    st.add_argument("--method", choices=METHODS,
                    help="override the study's analysis method (built-in studies: thesis)")
    st.add_argument("--workers", type=val.workers,
                    help=f"local worker processes, 1-{val.cpu_count()} (default: one per core; 1 = in-process)")
    st.add_argument("--scheduler", type=val.scheduler,
                    help="Dask scheduler address (tcp://host:port), or 'local' for a LocalCluster")
    st.add_argument("--scheduler-timeout", type=number("s", 0.0, 600.0, lo_open=True), default=10.0,
                    help="seconds to wait for a Dask scheduler to answer, (0, 600] (default 10)")
    st.set_defaults(func=cmd_study)


def cmd_study(args) -> int:


    if args.list or not args.study:
        for name, d in BUILTIN.items():
            n = len(d["cases"]) if d.get("cases") else 1
            if not d.get("cases"):
                for v in d["grid"].values():
                    n *= len(v)
            print(f"  {name:11s} {d['model']:17s} {n:3d} cases  {d['title']}")
        if not args.list:
            raise InputError("study: give a built-in study name or a TOML file (the list is above)")
        return 0
    if args.scheduler and args.workers and args.scheduler != "local":
        raise InputError("--workers applies to the local pool or --scheduler local, not to a remote scheduler")

    if has_profile_grid(args.study):  # each profile setting is a model of its own
        return run_profile_study(args)
    st = load_study(args.study, method=args.method)
    out = val.out_folder(args.out or f"out/{st.name}")

    def progress(done, total):
        bar(done / max(total, 1), f"{done}/{total} cases", prefix=f"{st.name}: ")

    t0 = time.perf_counter()
    try:
        rows = run_study(st, out, workers=args.workers, scheduler=args.scheduler, progress=progress,
                         method=args.method, scheduler_timeout_s=args.scheduler_timeout)
    finally:
        print(file=sys.stderr)
    if st.method == "semi-active":

        return report_semi_active(st, rows, out, time.perf_counter() - t0)
    plot_study(st, rows, out / "critical_speed.png")
    failed = [r for r in rows if r["error"]]
    print(f"{st.name}: {len(rows)} cases ({len(failed)} failed) in {time.perf_counter() - t0:.1f} s -> "
          f"{out / 'results.csv'}, {out / 'critical_speed.png'}")
    for r in rows:
        th = r["thesis_critical_speed_mps"]
        vc = r["critical_speed_mps"]
        keys = ", ".join(f"{k}={r[k]:g}" if isinstance(r[k], (int, float)) else f"{k}={r[k]}" for k in st.grid)
        lin = r["linear_critical_speed_mps"]
        print(f"  {keys}: {'-' if vc is None else f'{vc:.2f}'} m/s ({r['method']})"
              + ("" if lin is None else f"  linear {lin:.2f}") + ("" if th is None else f"  [thesis {th}]")
              + (f"  {r['status']}" if r["status"] and vc is None else "")
              + (f"  ERROR {r['error']}" if r["error"] else ""))
    return 1 if failed else 0
