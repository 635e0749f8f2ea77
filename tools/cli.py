"""`railhunt` command line: argument parsing and output only."""

from __future__ import annotations

import argparse
import json
import sys
import time

GENERATED_MODELS = ("wheelset", "wheelset_conical", "truck", "vehicle", "wheelset_consistent", "vehicle_consistent")


def _settings(pairs: list[str] | None) -> dict[str, float]:
    out = {}
    for item in pairs or []:
        if "=" not in item:
            raise ValueError(f"--set expects NAME=VALUE (SI units), got {item!r}")
        k, v = item.split("=", 1)
        try:
            out[k.strip()] = float(v)
        except ValueError:
            raise ValueError(f"--set {k}: value {v!r} is not a number") from None
    return out


def _regenerate_one(model: str, option_name: str, check: bool, full: bool = True
                    ) -> tuple[str, list[str], list[str], float]:
    """Check or regenerate one model (in a worker process); returns (model, stale files, log lines, seconds)."""
    from modelgen import emit
    from modelgen.options import option_set

    lines: list[str] = []
    t0 = time.perf_counter()
    opts = option_set(option_name)
    if check:
        stale = emit.check(model, opts, log=lines.append, full=full)
    else:
        emit.regenerate(model, opts, log=lines.append)
        stale = []
    return model, stale, lines, time.perf_counter() - t0


def cmd_regenerate(args) -> int:
    import os
    from concurrent.futures import ProcessPoolExecutor

    from modelgen.options import MODEL_OPTION_SETS

    models = list(GENERATED_MODELS) if args.all or not args.model else [args.model]
    for m in models:
        if m not in GENERATED_MODELS:
            print(f"error: unknown model {m!r}; choose from {', '.join(GENERATED_MODELS)}", file=sys.stderr)
            return 2
    # the *_consistent variants carry their option set; --options applies to the others
    jobs = [(m, MODEL_OPTION_SETS.get(m, args.options), args.check, args.full) for m in models]
    n_proc = max(1, min(len(jobs), args.jobs or os.cpu_count() or 1))
    print(f"{'checking' if args.check else 'regenerating'} {', '.join(models)} ({n_proc} process(es)) ...")
    if n_proc == 1:
        results = [_regenerate_one(*j) for j in jobs]
    else:  # derivation is CPU-bound sympy work: one process per model
        with ProcessPoolExecutor(n_proc) as ex:
            results = list(ex.map(_regenerate_one, *zip(*jobs, strict=True)))
    stale_models = []
    for m, stale, lines, dt in results:
        for line in lines:
            print(f"  [{m}] {line.strip()}")
        if args.check and stale:
            stale_models.append(m)
            print(f"STALE: generated/{m} differs from its source in {', '.join(stale)}; "
                  f"run `railhunt regenerate-model {m}`")
        elif args.check:
            print(f"  {m} is up to date ({dt:.1f} s)")
        else:
            print(f"  {m} done in {dt:.1f} s -> generated/{m}")
    if stale_models:
        print(f"stale models: {', '.join(stale_models)}", file=sys.stderr)
        return 1
    return 0


def cmd_demo(args) -> int:
    import numpy as np

    from solvers import load_model, stability

    m = load_model(args.model)
    u, p = m.split_settings({"V": args.speed, **_settings(args.set)})
    print(f"model {m.name}: {m.manifest['description']}  [{m.backend} backend]")
    x = stability.equilibrium(m, p, u)
    print("centred equilibrium (it is not x = 0: the tread normal forces push the rails outwards):")
    for n, unit, v in zip(m.state_names, m.state_units, x, strict=True):
        print(f"  {n:10s} = {v:+.6e} {unit}")
    J = m.jac_x(x, u, p)
    print(f"eigenvalues at V = {args.speed:g} m/s ({args.speed * 3.6:.1f} km/h):")
    for mode in stability.modes(m, J):
        print("  " + mode.describe())
    t_c = m.timing()
    print(f"rhs + jac_x evaluation: {t_c * 1e6:.2f} us per call ({m.backend}, buffered)")
    if m.backend == "c":
        from solvers.model import Model

        vm = Model(m.name, backend="vm")
        print(f"                        {vm.timing(repeat=300) * 1e6:.2f} us per call (CasADi VM)")
    print(f"rails pushed outwards at the centre: left {x[m.state_names.index('y_rail_L')] * 1e6:+.1f} um, "
          f"right {x[m.state_names.index('y_rail_R')] * 1e6:+.1f} um")
    if args.vehicle:
        from solvers.critical import critical_speeds

        veh = load_model("vehicle")
        r = critical_speeds(veh)
        print(f"full vehicle (42 states, thesis defaults): linear critical speed V_c = {r.critical_speed_mps:.3f} m/s "
              f"({3.6 * r.critical_speed_mps:.1f} km/h) at {r.frequency_hz:.2f} Hz, mode {r.hunting_mode}; "
              f"unstable intervals {r.intervals}")
    return 0 if np.all(np.isfinite(J)) else 1


def cmd_critical_speed(args) -> int:
    from solvers import load_model
    from solvers.critical import critical_speeds

    m = load_model(args.model)
    u, p = m.split_settings(_settings(args.set))
    r = critical_speeds(m, p, u, v_min=args.v_min, v_max=args.v_max, n_grid=args.grid, keep_modes=bool(args.plot))
    if args.plot:
        from solvers.plots import damping_vs_speed

        damping_vs_speed(r, args.plot)
    if args.json:
        print(json.dumps(r.to_json(), indent=2))
        return 0
    if r.critical_speed_mps is None:
        print(f"{m.name}: {r.status}")
    else:
        print(f"{m.name}: linear critical speed V_c = {r.critical_speed_mps:.3f} m/s "
              f"({r.critical_speed_mps * 3.6:.1f} km/h), hunting frequency {r.frequency_hz:.3f} Hz, "
              f"mode {r.hunting_mode}")
    for lo, hi in r.intervals:
        a = "V_min" if lo is None else f"{lo:.3f}"
        b = "V_max" if hi is None else f"{hi:.3f}"
        print(f"  unstable from {a} to {b} m/s")
    return 0


def cmd_simulate(args) -> int:
    from pathlib import Path

    from solvers import load_model
    from solvers.plots import simulation_figures
    from solvers.simulate import simulate

    m = load_model(args.model)
    u, p = m.split_settings({"V": args.speed, **_settings(args.set)})

    def progress(f):
        bar = int(40 * f)
        print(f"\r  [{'#' * bar}{'.' * (40 - bar)}] {100 * f:5.1f} %", end="", file=sys.stderr, flush=True)

    r = simulate(m, p, t_end=args.t_end, inputs=u, method=args.method, rtol=args.rtol, atol=args.rtol * 1e-3,
                 progress=progress)
    print(file=sys.stderr)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    r.to_csv(out / "simulation.csv")
    r.to_npz(out / "simulation.npz")
    files = simulation_figures(r, out)
    lead = m.state_names[0]
    tail = r.x[len(r.t) // 2:, 0]
    print(f"{m.name} at V = {args.speed:g} m/s for {r.t[-1]:g} s: {r.status} ({r.message}); "
          f"{args.method} in {r.wall_time_s:.2f} s")
    print(f"  max |{lead}| over the second half: {1e3 * abs(tail).max():.3f} mm")
    print(f"  wrote {out / 'simulation.csv'}, {out / 'simulation.npz'} and {len(files)} figures")
    return 0


def _report_semi_active(st, rows, out, wall_s: float) -> int:
    """thesis-5-2 style report: the threshold table, the passive yardstick and the 35 m/s case (Figs 5-1/5-2)."""
    import json as _json

    import numpy as np

    from solvers import load_model
    from solvers.control import SwitchingLaw, controller
    from solvers.plots import semi_active_figure, simulation_figures
    from solvers.semiactive import passive_tradeoff
    from solvers.simulate import simulate

    m = load_model(st.model)
    fixed = st.fixed
    u, p = m.split_settings({m.input_names[i]: fixed["k_py"] for i in m.input_indices("k_py")})
    trade = passive_tradeoff(m, p, u, fixed["k_lo"], fixed["k_hi"])
    (out / "passive_tradeoff.json").write_text(_json.dumps(trade, indent=1))
    semi_active_figure(rows, trade, str(out / "semi_active.png"))
    law = SwitchingLaw("relative_yaw", fixed["k_lo"], fixed["k_hi"], threshold=0.003)
    q = p.copy()
    q[m.params["V"].index] = 35.0
    r = simulate(m, q, t_end=10.0, control=controller(m, law, u))
    figs = simulation_figures(r, out / "fig5-1_35mps_3mrad")
    failed = [r for r in rows if r["error"]]
    print(f"{st.name}: {len(rows)} cases ({len(failed)} failed) in {wall_s:.1f} s -> {out / 'results.csv'}, "
          f"{out / 'semi_active.png'}, {len(figs)} figures of the 35 m/s case")

    def f(v, scale=1.0, unit=""):
        return "-" if v is None or v != v else f"{scale * v:.2f}{unit}"

    def yardstick(frac):
        # the passive onset at the same fraction of time stiff (the trade-off curve, interpolated)
        if frac is None or frac == "" or frac != frac:
            return None
        return float(np.interp(frac, [t["fraction_stiff"] for t in trade], [t["onset_speed_mps"] for t in trade]))

    print(f"  {'law':13s} {'threshold':>10s} {'onset':>8s} {'flange':>8s} {'amplitude':>10s} {'stiff':>6s} "
          f"{'passive at same stiff share':>28s}")
    for row in rows:
        thr = row["threshold_rad"] if row["threshold_rad"] != "" else row["threshold_m"]
        on_kpx = row.get("target", "k_px") == "k_px"
        name = row["law"] if on_kpx else f"{row['law']} ({row['target']})"
        print(f"  {name:13s} {thr!s:>10s} {f(row['onset_speed_mps']):>8s} "
              f"{f(row['flange_hunting_speed_mps']):>8s} {f(row['bounded_amplitude_m'], 1e3, ' mm'):>10s} "
              f"{f(row['fraction_stiff']):>6s} {f(yardstick(row['fraction_stiff']) if on_kpx else None):>28s}"
              + (f"  ERROR {row['error']}" if row["error"] else ""))
    print("  passive trade-off (fraction stiff -> linear onset m/s): "
          + ", ".join(f"{t['fraction_stiff']:.2f}->{f(t['onset_speed_mps'])}" for t in trade))
    return 1 if failed else 0


def cmd_schedule(args) -> int:
    import numpy as np

    from solvers import load_model
    from solvers.plots import plt

    m = load_model(args.model)
    u, p = m.split_settings(_settings(args.set))
    if not any(k.startswith("k_py") for k in _settings(args.set)):
        u[m.input_indices("k_py")] = 5.84e5
    if args.problem == "speed":
        from solvers.schedule import speed_schedule

        t0 = time.perf_counter()
        pts = speed_schedule(m, p, u, args.speeds, margin=args.margin)
        wall = time.perf_counter() - t0
        data = {"problem": "speed", "model": m.name, "margin": args.margin, "wall_time_s": wall,
                "points": [pt.__dict__ for pt in pts]}
        if args.json:
            print(json.dumps(data, indent=1))
        else:
            print(f"speed schedule of {m.name}: smallest uniform k_px with linear onset >= {args.margin:g} x V_op "
                  f"({wall:.1f} s)")
            for pt in pts:
                k = "-" if pt.k_px is None else f"{pt.k_px:.4g} N/m"
                on = "-" if pt.linear_onset_mps is None else f"{pt.linear_onset_mps:.2f}"
                print(f"  V_op {pt.operating_speed_mps:6.1f} m/s: k_px {k:>14s}  onset {on:>7s} m/s "
                      f"(required {pt.required_mps:.1f})  IPOPT: {pt.status}")
        if args.plot:
            fig, ax = plt.subplots(figsize=(6.5, 4))
            ax.semilogy([q.operating_speed_mps for q in pts], [np.nan if q.k_px is None else q.k_px for q in pts],
                        "o-")
            ax.set_xlabel("operating speed V_op (m/s)")
            ax.set_ylabel("smallest k_px (N/m)")
            ax.set_title(f"{m.name}: linear onset >= {args.margin:g} V_op")
            ax.grid(True, which="both")
            fig.tight_layout()
            fig.savefig(args.plot, dpi=110)
        return 0 if all(q.k_px is not None for q in pts) else 1
    from solvers.control import SwitchingLaw
    from solvers.schedule import compare_on_case, optimal_time_schedule

    q = p.copy()
    q[m.params["V"].index] = args.speed
    x0 = m.initial_state()
    t0 = time.perf_counter()
    print(f"time schedule of {m.name} at {args.speed:g} m/s over {args.horizon:g} s (IPOPT, multiple shooting) ...",
          file=sys.stderr)
    sched = optimal_time_schedule(m, q, u, x0, k_lo=args.k_lo, k_hi=args.k_hi, horizon_s=args.horizon,
                                  control_dt_s=args.control_dt, max_iter=args.max_iter,
                                  warm_law=SwitchingLaw("relative_yaw", args.k_lo, args.k_hi, threshold=5e-4))
    laws = [SwitchingLaw("relative_yaw", args.k_lo, args.k_hi, threshold=t) for t in (0.0, 0.001, 0.003)] + [
        SwitchingLaw("yaw_work", args.k_lo, args.k_hi)]
    rows = compare_on_case(m, q, u, x0, args.horizon, args.k_lo, args.k_hi, sched, laws)
    wall = time.perf_counter() - t0
    clean = [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]
    data = {"problem": "time", "model": m.name, "speed_mps": args.speed, "ipopt_status": sched.status,
            "success": sched.success, "solve_time_s": sched.wall_time_s, "wall_time_s": wall,
            "t_control_s": sched.t_control_s.tolist(), "k_px": sched.k_px.tolist(), "comparison": clean}
    if args.json:
        print(json.dumps(data, indent=1))
    else:
        print(f"IPOPT: {sched.status} in {sched.wall_time_s:.1f} s; stiffness use {sched.stiffness_use_s:.3f} s "
              f"(sum over wheelsets of the time at k_hi-equivalent)")
        print(f"  {'run (full model)':28s} {'use s':>7s} {'peak a_c':>9s} {'decay s':>8s} {'end mm':>7s} "
              f"{'away':>5s}")
        for r in clean:
            dec = "-" if r["decay_time_s"] is None else f"{r['decay_time_s']:.2f}"
            acc = r["peak_carbody_accel_mps2"]
            print(f"  {r['name']:28s} {r['stiffness_use_s']:7.3f} {'-' if acc is None else f'{acc:.3f}':>9s} "
                  f"{dec:>8s} {1e3 * r['end_amplitude_m']:7.3f} {r['away_share']:5.2f}")
    if args.plot:
        fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for j in range(sched.k_px.shape[1]):
            axs[0].step(sched.t_control_s, sched.k_px[:, j], where="post", label=f"wheelset {j + 1}")
        axs[0].set_ylabel("k_px (N/m)")
        axs[0].legend(fontsize=7)
        for r in rows:
            res = r["_result"]
            axs[1].plot(res.t, 1e3 * res.x[:, 0], lw=0.8, label=r["name"])
        axs[1].set_xlabel("time (s)")
        axs[1].set_ylabel("y_w1 (mm)")
        axs[1].legend(fontsize=7)
        for a in axs:
            a.grid(True)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
    return 0 if sched.success or rows[0]["decayed"] else 1


def cmd_study(args) -> int:
    from pathlib import Path

    from solvers.studies import BUILTIN, load_study, plot_study, run_study

    if args.list or not args.study:
        for name, d in BUILTIN.items():
            n = 1
            for v in d["grid"].values():
                n *= len(v)
            print(f"  {name:11s} {d['model']:17s} {n:3d} cases  {d['title']}")
        return 0 if args.list else 2
    st = load_study(args.study)
    out = Path(args.out or f"out/{st.name}")

    def progress(done, total):
        bar = int(40 * done / max(total, 1))
        print(f"\r  {st.name}: [{'#' * bar}{'.' * (40 - bar)}] {done}/{total} cases", end="", file=sys.stderr,
              flush=True)

    t0 = time.perf_counter()
    rows = run_study(st, out, workers=args.workers, scheduler=args.scheduler, progress=progress, method=args.method)
    print(file=sys.stderr)
    if (args.method or st.method) == "semi-active":
        return _report_semi_active(st, rows, out, time.perf_counter() - t0)
    plot_study(st, rows, out / "critical_speed.png")
    failed = [r for r in rows if r["error"]]
    print(f"{st.name}: {len(rows)} cases ({len(failed)} failed) in {time.perf_counter() - t0:.1f} s -> "
          f"{out / 'results.csv'}, {out / 'critical_speed.png'}")
    for r in rows:
        th = r["thesis_critical_speed_mps"]
        vc = r["critical_speed_mps"]
        keys = ", ".join(f"{k}={r[k]:g}" for k in st.grid)
        lin = r["linear_critical_speed_mps"]
        print(f"  {keys}: {'-' if vc is None else f'{vc:.2f}'} m/s ({r['method']})"
              + ("" if lin is None else f"  linear {lin:.2f}") + ("" if th is None else f"  [thesis {th}]")
              + (f"  {r['status']}" if r["status"] and vc is None else "")
              + (f"  ERROR {r['error']}" if r["error"] else ""))
    return 1 if failed else 0


def cmd_bifurcation(args) -> int:
    from solvers import load_model
    from solvers.continuation import continue_orbits, nonlinear_speed

    m = load_model(args.model)
    u, p = m.split_settings(_settings(args.set))
    b = continue_orbits(m, p, u, amplitude0=args.amplitude0, ds=args.ds, n_points=args.points)
    if args.plot and b.points:
        from solvers.plots import bifurcation_diagram

        bifurcation_diagram(b, args.plot)
    nl, how = b.nonlinear_critical_speed_mps, "continuation (lowest stable limit cycle on the branch)"
    if b.hopf_speed_mps:
        if b.hopf != "supercritical" and not b.folds_mps:
            print("subcritical branch reached the flange without a fold: ramp method for the nonlinear speed ...",
                  file=sys.stderr)
        nl, method, status = nonlinear_speed(m, p, u, b, b.hopf_speed_mps)
        if method == "ramp":
            how = f"ramp method ({status})"
    out = {
        "model": m.name,
        "linear_critical_speed_mps": b.hopf_speed_mps,
        "nonlinear_critical_speed_mps": nl,
        "nonlinear_method": how,
        "hopf": b.hopf,
        "folds_mps": b.folds_mps,
        "status": b.status,
        "branch": [{"speed_mps": q.speed_mps, "amplitude_m": q.amplitude_m, "period_s": q.period_s,
                    "stable": q.stable, "max_nontrivial_multiplier": float(sorted(abs(q.multipliers))[-2])}
                   for q in b.points],
        "parameters": m.parameter_dict(p),
    }
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print(f"{m.name}: linear critical speed (Hopf) {b.hopf_speed_mps:.3f} m/s, {b.hopf}; nonlinear critical speed "
          f"{'-' if nl is None else f'{nl:.3f} m/s'} by {how}; branch: {b.status}")
    for q in b.points:
        print(f"  V = {q.speed_mps:8.3f} m/s  amplitude {1e3 * q.amplitude_m:6.3f} mm  period {q.period_s:.4f} s  "
              f"{'stable' if q.stable else 'unstable'}")
    return 0


def cmd_table(args) -> int:
    from solvers import load_model
    from solvers.critical import critical_speeds
    from solvers.tables import THESIS_TABLES, uniform_inputs

    tab = THESIS_TABLES[args.table]
    m = load_model(tab["model"])
    print(f"Table {args.table}: linear critical speed (m/s) [thesis nonlinear value] -- {tab['title']}")
    print("k_px \\ k_py " + "".join(f"{k:>16.3g}" for k in tab["k_py"]))
    for i, kpx in enumerate(tab["k_px"]):
        row = []
        for j, kpy in enumerate(tab["k_py"]):
            r = critical_speeds(m, m.parameters(**tab.get("set", {})), uniform_inputs(m, kpx, kpy),
                                v_max=args.v_max, n_grid=120)
            vc = r.critical_speed_mps
            th = "-" if tab["thesis"][i][j] is None else tab["thesis"][i][j]
            low = [iv for iv in r.intervals if iv[1] is not None]
            note = "*" if low else " "
            row.append(f"{vc:8.2f}{note}[{th:>4}]" if vc is not None else f"{'-':>8} [{th:>4}]")
        print(f"{kpx:>11.3g} " + "".join(f"{c:>16}" for c in row))
    print("* = a further, bounded instability interval below the hunting onset (see critical-speed)")
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="railhunt", description="Lateral stability (hunting) of railway vehicles")
    sub = ap.add_subparsers(dest="command", required=True)

    r = sub.add_parser("regenerate-model", help="re-derive models from modelgen into generated/")
    r.add_argument("model", nargs="?", help=f"one of {', '.join(GENERATED_MODELS)} (default: all)")
    r.add_argument("--all", action="store_true", help="regenerate every model")
    r.add_argument("--check", action="store_true", help="exit non-zero naming stale models instead of writing")
    r.add_argument("--options", default="thesis", help="derivation option set: thesis (default) or consistent")
    r.add_argument("--jobs", type=int, help="worker processes (default: one per core)")
    r.add_argument("--full", action="store_true",
                   help="with --check: regenerate and compare every byte (slow) instead of the source hashes")
    r.set_defaults(func=cmd_regenerate)

    d = sub.add_parser("demo", help="centred equilibrium, eigenvalues and evaluation time of a model")
    d.add_argument("--model", default="wheelset", help="model name (default wheelset)")
    d.add_argument("--speed", type=float, default=30.0, help="forward speed V in m/s (default 30)")
    d.add_argument("--set", action="append", metavar="NAME=VALUE", help="override a parameter (SI units)")
    d.add_argument("--no-vehicle", dest="vehicle", action="store_false",
                   help="skip the full vehicle's critical speed at the end")
    d.set_defaults(func=cmd_demo)

    c = sub.add_parser("critical-speed", help="linear critical speed and every instability interval")
    c.add_argument("--model", default="wheelset", help="model name (default wheelset)")
    c.add_argument("--set", action="append", metavar="NAME=VALUE", help="override a parameter or input (SI units)")
    c.add_argument("--v-min", type=float, default=1.0, help="lowest speed of the scan, m/s (default 1)")
    c.add_argument("--v-max", type=float, default=150.0, help="highest speed of the scan, m/s (default 150)")
    c.add_argument("--grid", type=int, default=150, help="number of speeds in the bracketing grid (default 150)")
    c.add_argument("--json", action="store_true", help="print one JSON object")
    c.add_argument("--plot", metavar="FILE", help="write a damping-ratio / root-locus figure (PNG)")
    c.set_defaults(func=cmd_critical_speed)

    s = sub.add_parser("simulate", help="time simulation from the thesis initial disturbance, with figures")
    s.add_argument("--model", default="wheelset", help="model name (default wheelset)")
    s.add_argument("--speed", type=float, required=True, help="forward speed V in m/s")
    s.add_argument("--set", action="append", metavar="NAME=VALUE", help="override a parameter or input (SI units)")
    s.add_argument("--t-end", type=float, default=10.0, help="simulated time in s (default 10)")
    s.add_argument("--method", default="cvodes", choices=["cvodes", "radau", "bdf"], help="integrator")
    s.add_argument("--rtol", type=float, default=1e-6, help="relative tolerance (default 1e-6)")
    s.add_argument("--out", default="out/simulation", help="output folder for data and figures")
    s.set_defaults(func=cmd_simulate)

    st = sub.add_parser("study", help="run a parameter study (built-in thesis-<table> or a TOML file), resumable")
    st.add_argument("study", nargs="?", help="built-in name (thesis-2-3 ... thesis-4-3; see --list) or a TOML file")
    st.add_argument("--list", action="store_true", help="list the built-in studies")
    st.add_argument("--out", help="output folder (default out/<study>); rerunning skips finished cases")
    st.add_argument("--method", choices=["linear", "thesis", "ramp", "continuation", "semi-active"],
                    help="override the study's analysis method (built-in studies: thesis)")
    st.add_argument("--workers", type=int, help="local worker processes (default: one per core; 1 = in-process)")
    st.add_argument("--scheduler", help="Dask scheduler address, or 'local' to start a LocalCluster")
    st.set_defaults(func=cmd_study)

    bf = sub.add_parser("bifurcation", help="limit-cycle branch from the Hopf point (shooting, pseudo-arclength)")
    bf.add_argument("--model", default="wheelset", help="model name (default wheelset)")
    bf.add_argument("--set", action="append", metavar="NAME=VALUE", help="override a parameter or input (SI units)")
    bf.add_argument("--amplitude0", type=float, default=2e-4, help="amplitude of the first orbit, m (default 2e-4)")
    bf.add_argument("--ds", type=float, default=2e-3, help="pseudo-arclength step (default 2e-3)")
    bf.add_argument("--points", type=int, default=20, help="number of continuation steps (default 20)")
    bf.add_argument("--json", action="store_true", help="print one JSON object")
    bf.add_argument("--plot", metavar="FILE", help="write the bifurcation diagram (PNG)")
    bf.set_defaults(func=cmd_bifurcation)

    sc = sub.add_parser("schedule-stiffness", help="optimal k_px schedules through nlpsol/IPOPT (time or speed)")
    sc.add_argument("problem", choices=["time", "speed"], help="time: k_px(t) per wheelset; speed: k_px(V_op)")
    sc.add_argument("--model", default="vehicle", help="model name (default vehicle)")
    sc.add_argument("--set", action="append", metavar="NAME=VALUE",
                    help="override a parameter or input (SI units); k_py defaults to 5.84e5 N/m")
    sc.add_argument("--speed", type=float, default=30.0, help="time problem: forward speed in m/s (default 30)")
    sc.add_argument("--horizon", type=float, default=2.0, help="time problem: horizon in s (default 2)")
    sc.add_argument("--control-dt", type=float, default=0.1, help="time problem: control interval in s (0.1)")
    sc.add_argument("--k-lo", type=float, default=2.85e5, help="soft k_px in N/m (default 2.85e5)")
    sc.add_argument("--k-hi", type=float, default=2.85e6, help="stiff k_px in N/m (default 2.85e6)")
    sc.add_argument("--max-iter", type=int, default=60, help="IPOPT iteration limit (default 60)")
    sc.add_argument("--speeds", type=float, nargs="+", default=[20.0, 30.0, 40.0, 50.0],
                    help="speed problem: operating speeds in m/s")
    sc.add_argument("--margin", type=float, default=1.2, help="speed problem: onset >= margin x V_op (1.2)")
    sc.add_argument("--json", action="store_true", help="print one JSON object")
    sc.add_argument("--plot", metavar="FILE", help="write a figure (PNG)")
    sc.set_defaults(func=cmd_schedule)

    t = sub.add_parser("table", help="linear critical-speed grid of a thesis stiffness table beside the thesis")
    t.add_argument("table", choices=["2-4", "3-3", "4-3"], help="thesis table number")
    t.add_argument("--v-max", type=float, default=200.0, help="highest speed of the scan, m/s (default 200)")
    t.set_defaults(func=cmd_table)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, KeyError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
