"""`railhunt` command line: argument parsing, input checks and output only.

Every bad input is one line on stderr naming the option, its unit and what is allowed, with exit status 2,
before anything is computed or written.  An interrupt (Ctrl-C, SIGTERM) exits with status 130 after keeping
finished work; any other failure is one line with status 1, and ``--debug`` shows its traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import warnings

import numpy as np

from railhunt.solvers.dynamics.simulate import METHODS as SIMULATION_METHODS
from railhunt.solvers.runtime.paths import available_models
from railhunt.tools import validate as val
from railhunt.tools.output import bar
from railhunt.tools.validate import InputError, number

#: Longest simulated time the command line accepts (s); longer runs belong in a script or a study.
MAX_T_END_S = 3600.0
#: Largest number of continuation steps of `bifurcation`.
MAX_POINTS = 1000
#: `critical-speed --method`: the linear onset alone, or with a nonlinear method (``nonlinear_critical_speed``)
CRITICAL_METHODS = ("linear", "thesis", "ramp", "continuation")


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error (argparse itself prints the usage block before its message)."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _load(name: str):
    from railhunt.solvers import load_model

    return load_model(name)


# -- models and parameters ------------------------------------------------------------------------------

def _regenerate_one(model: str, option_name: str | None, check: bool, full: bool, root: str
                    ) -> tuple[str, list[str], list[str], float]:
    """Check or regenerate one model, a shipped spec's name or a spec file (in a worker process); returns
    (model name, stale files, log lines, seconds)."""
    from pathlib import Path

    from railhunt.modelgen import emit
    from railhunt.modelgen.options import option_set

    lines: list[str] = []
    t0 = time.perf_counter()
    spec = emit.resolve(model)
    opts = option_set(option_name) if option_name else None
    if check:
        stale = emit.check(spec, opts, target_root=Path(root), log=lines.append, full=full)
    else:
        emit.regenerate(spec, opts, target_root=Path(root), log=lines.append)
        stale = []
    return spec.name, stale, lines, time.perf_counter() - t0


def cmd_regenerate(args) -> int:
    import difflib
    import os
    from concurrent.futures import ProcessPoolExecutor
    from pathlib import Path

    from railhunt.modelgen.emit import model_names
    from railhunt.modelgen.options import OPTION_SETS
    from railhunt.modelgen.spec import SpecError, load_spec, shipped_specs
    from railhunt.solvers.runtime.interrupt import ignore_in_worker, stop_pool
    from railhunt.solvers.runtime.paths import PACKAGED_MODELS, writable_models_folder

    known = model_names()
    if args.model and args.model not in known:
        close = difflib.get_close_matches(args.model, known, n=3)
        raise InputError(f"unknown model {args.model!r}; {'did you mean ' + ', '.join(close) + '? ' if close else ''}"
                         f"the generator knows {', '.join(known)} (or give --spec FILE)")
    if args.options is not None and args.options not in OPTION_SETS:
        raise InputError(f"--options {args.options!r}: choose one of {', '.join(sorted(OPTION_SETS))}")
    if args.full and not args.check:
        raise InputError("--full applies only with --check")
    if args.spec and (args.model or args.all):
        raise InputError("--spec FILE names the model itself; give either a model name, --all or --spec")
    for f in args.spec or []:
        try:
            spec = load_spec(f)  # every spec error before anything is derived or written
        except SpecError as e:
            raise InputError(f"--spec {e}") from None
        shipped = shipped_specs().get(spec.name)
        if shipped is not None and shipped.resolve() != Path(f).resolve() and not (args.replace or args.check):
            raise InputError(f"--spec {f}: name = {spec.name!r} is a shipped model's; a user model of that name would "
                             f"take its place in every command: rename it, or give --replace to shadow it on purpose")
    if args.replace and not args.spec:
        raise InputError("--replace applies only with --spec FILE")
    models = list(args.spec) if args.spec else (known if args.all or not args.model else [args.model])
    if args.models_dir:
        root = val.out_folder(args.models_dir, "--models-dir")
    elif args.spec:  # a user's spec goes to the user's models folder, never into the installed package
        root = writable_models_folder(user_spec=True)
    else:
        root = PACKAGED_MODELS if args.check else writable_models_folder()
    if not args.check:
        try:
            root.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"--models-dir {root}: cannot be created ({e.strerror})") from None
        if not os.access(root, os.W_OK):
            raise InputError(f"models folder {root} is not writable; give --models-dir DIR (a writable folder)")
    # each spec names its option set; --options overrides it
    jobs = [(m, args.options, args.check, args.full, str(root)) for m in models]
    n_proc = max(1, min(len(jobs), args.jobs or val.cpu_count()))
    print(f"{'checking' if args.check else 'regenerating'} {', '.join(models)} in {root} ({n_proc} process(es)) ...")
    if n_proc == 1:
        results = [_regenerate_one(*j) for j in jobs]
    else:  # derivation is CPU-bound sympy work: one process per model
        ex = ProcessPoolExecutor(n_proc, initializer=ignore_in_worker, initargs=(os.getpid(),))
        try:
            results = list(ex.map(_regenerate_one, *zip(*jobs, strict=True)))
        except KeyboardInterrupt:
            stop_pool(ex)
            raise
        ex.shutdown()
    stale_models = []
    for m, stale, lines, dt in results:
        for line in lines:
            print(f"  [{m}] {line.strip()}")
        if args.check and stale:
            stale_models.append(m)
            print(f"STALE: {root / m} differs from its source in {', '.join(stale)}; "
                  f"run `railhunt regenerate-model {m}`")
        elif args.check:
            print(f"  {m} is up to date ({dt:.1f} s)")
        else:
            print(f"  {m} done in {dt:.1f} s -> {root / m}")
    if stale_models:
        print(f"stale models: {', '.join(stale_models)}", file=sys.stderr)
        return 1
    return 0


def cmd_models(args) -> int:
    from railhunt.solvers.runtime.paths import model_sources

    rows = []
    for name in available_models():
        folder, *shadowed = model_sources(name)
        man = json.loads((folder / "manifest.json").read_text())
        structure = man.get("structure", {})
        rows.append({"name": name, "model": name, "spec": man.get("spec"), "description": man["description"],
                     "states": len(man["states"]), "inputs": len(man["inputs"]),
                     "wheelsets": len(structure.get("wheelsets", [])), "folder": str(folder),
                     "shadows": [str(f) for f in shadowed],
                     "parameters": [{k: q[k] for k in ("name", "meaning", "unit", "default", "lower", "upper",
                                                       "lower_open")} for q in man["parameters"]]})
    if args.json:
        print(json.dumps(rows, indent=1))
        return 0
    for r in rows:
        print(f"  {r['name']:20s} {r['states']:3d} states, {r['wheelsets']} wheelset(s), {len(r['parameters'])} "
              f"parameters  {r['description']}")
        print(f"  {'':20s} {r['folder']}")
        for f in r["shadows"]:
            print(f"  {'':20s} (wins over {f})")
    print("  (railhunt parameters --model NAME lists a model's parameters with units and ranges)")
    return 0


def cmd_parameters(args) -> int:
    m = _load(args.model)
    if args.json:
        print(json.dumps({"model": m.name, "parameters": m.manifest["parameters"], "inputs": m.manifest["inputs"]},
                         indent=1))
        return 0
    print(f"{m.name}: parameters (set with --set NAME=VALUE, SI units)")
    print(f"  {'name':10s} {'unit':8s} {'default':>12s}  {'valid range':24s} meaning")
    for q in m.manifest["parameters"]:
        rng = f"{'(' if q['lower_open'] else '['}{q['lower']:g}, {q['upper']:g}]"
        print(f"  {q['name']:10s} {q['unit']:8s} {q['default']:12.6g}  {rng:24s} {q['meaning']}")
    print(f"{m.name}: inputs (also --set NAME=VALUE; per wheelset where numbered)")
    for q in m.manifest["inputs"]:
        lo, hi = m.structure.input_range(q["index"])
        print(f"  {q['name']:10s} {q['unit']:8s} {q['default']:12.6g}  {f'[{lo:g}, {hi:g}]':24s} {q['description']}")
    return 0


# -- analyses -------------------------------------------------------------------------------------------

def cmd_demo(args) -> int:
    from railhunt.solvers.dynamics import stability

    m = _load(args.model)
    u, p, speed = val.speed_and_settings(m, args.speed, args.set, default=30.0)
    print(f"model {m.name}: {m.manifest['description']}  [{m.backend} backend]")
    x = stability.equilibrium(m, p, u)
    print("centred equilibrium (it is not x = 0: the tread normal forces push the rails outwards):")
    for n, unit, v in zip(m.state_names, m.state_units, x, strict=True):
        print(f"  {n:10s} = {v:+.6e} {unit}")
    J = m.jac_x(x, u, p)
    print(f"eigenvalues at V = {speed:g} m/s ({speed * 3.6:.1f} km/h):")
    for mode in stability.modes(m, J):
        print("  " + mode.describe())
    t_c = m.timing()
    print(f"rhs + jac_x evaluation: {t_c * 1e6:.2f} us per call ({m.backend}, buffered)")
    if m.backend == "c":
        from railhunt.solvers.runtime.model import Model

        vm = Model(m.name, backend="vm")
        print(f"                        {vm.timing(repeat=300) * 1e6:.2f} us per call (CasADi VM)")
    rails = m.structure.bodies_of("rail")
    if rails:
        push = [abs(x[b.coordinates["y"]]) * 1e6 for b in rails]
        if max(push) - min(push) < 0.05:  # every rail alike: one number, not a list of them
            print(f"rails pushed outwards at the centre: {push[0]:.1f} um each, under all {len(rails) // 2} "
                  f"wheelset(s)")
        else:
            print("rails pushed outwards at the centre: "
                  + ", ".join(f"{b.label} {x[b.coordinates['y']] * 1e6:+.1f} um" for b in rails))
    if args.vehicle:
        from railhunt.solvers.dynamics.critical import critical_speeds

        r = critical_speeds(m, p, u)
        if r.critical_speed_mps is None:
            print(f"{m.name}: {r.status}")
        else:
            spans = "; ".join(f"{'V_min' if a is None else f'{a:.2f}'} to {'V_max' if b is None else f'{b:.2f}'}"
                              for a, b in r.intervals)
            print(f"{m.name} ({m.nx} states): linear critical speed V_c = {r.critical_speed_mps:.3f} m/s "
                  f"({3.6 * r.critical_speed_mps:.1f} km/h) at {r.frequency_hz:.2f} Hz, mode {r.hunting_mode}; "
                  f"unstable from {spans} m/s")
    return 0 if np.all(np.isfinite(J)) else 1


def cmd_critical_speed(args) -> int:
    from railhunt.solvers.dynamics.critical import critical_speeds

    plot = val.figure_file(args.plot)
    m = _load(args.model)
    u, p = val.settings_without_speed(m, args.set, "critical-speed scans the speed; give the range with "
                                                   "--v-min/--v-max (m/s)")
    v_min, v_max = val.speed(m, args.v_min, "--v-min"), val.speed(m, args.v_max, "--v-max")
    if not v_min < v_max:
        raise InputError(f"--v-min {v_min:g} m/s must be below --v-max {v_max:g} m/s")

    def grid_progress(done, total):
        bar(done / max(total, 1), f"{done}/{total} speeds", prefix=f"{m.name}: ")

    try:
        r = critical_speeds(m, p, u, v_min=v_min, v_max=v_max, n_grid=args.grid, keep_modes=bool(plot),
                            progress=grid_progress if args.grid > 400 else None)
    finally:
        if args.grid > 400:
            print(file=sys.stderr)
    if plot:
        from railhunt.tools.figures.dynamics import damping_vs_speed

        damping_vs_speed(r, str(plot))
    nl = None
    if args.method != "linear" and r.critical_speed_mps is not None:
        from railhunt.solvers.dynamics.continuation import nonlinear_critical_speed

        def nl_progress(line):
            if not args.json:
                print(f"\r  {line}   ", end="", file=sys.stderr, flush=True)

        print(f"{m.name}: nonlinear critical speed by the {args.method} method ...", file=sys.stderr)
        try:
            nl = nonlinear_critical_speed(m, p, u, args.method, r.critical_speed_mps, progress=nl_progress)
        finally:
            print(file=sys.stderr)
    if args.json:
        out = r.to_json()
        if nl is not None:
            out.update({"nonlinear_method": args.method, "nonlinear_critical_speed_mps": nl.speed_mps,
                        "nonlinear_status": nl.status, "deciding_wheelset": nl.wheelset})
        print(json.dumps(out, indent=2))
        return 0
    if r.critical_speed_mps is None:
        print(f"{m.name}: {r.status}")
    else:
        print(f"{m.name}: linear critical speed V_c = {r.critical_speed_mps:.3f} m/s "
              f"({r.critical_speed_mps * 3.6:.1f} km/h), hunting frequency {r.frequency_hz:.3f} Hz, "
              f"mode {r.hunting_mode}")
    if nl is not None:
        v = "-" if nl.speed_mps is None else f"{nl.speed_mps:.3f} m/s ({nl.speed_mps * 3.6:.1f} km/h)"
        print(f"  nonlinear critical speed ({args.method} method): {v}, decided by {nl.wheelset or '-'}; "
              f"{nl.status}")
    for lo, hi in r.intervals:
        a = f"V_min = {v_min:g}" if lo is None else f"{lo:.3f}"
        b = f"V_max = {v_max:g}" if hi is None else f"{hi:.3f}"
        print(f"  unstable from {a} to {b} m/s")
    print(f"  scanned {v_min:g}-{v_max:g} m/s on {len(r.speeds)} speeds")
    return 0


def cmd_simulate(args) -> int:
    from railhunt.solvers.dynamics.simulate import simulate
    from railhunt.tools.figures.dynamics import simulation_figures

    out = val.out_folder(args.out)
    m = _load(args.model)
    u, p, speed = val.speed_and_settings(m, args.speed, args.set)

    def progress(f):
        bar(f, f"{100 * f:5.1f} %")

    offsets = val.disturbance(m, args.disturbance)
    x0 = None
    if offsets is not None:
        from railhunt.solvers.dynamics.stability import equilibrium

        x0 = equilibrium(m, p, u)
        for k, v in offsets.items():
            x0[k] += v
    r = simulate(m, p, x0=x0, t_end=args.t_end, inputs=u, method=args.method, rtol=args.rtol,
                 atol=args.rtol * 1e-3, progress=progress)
    print(file=sys.stderr)
    out.mkdir(parents=True, exist_ok=True)
    r.to_csv(out / "simulation.csv", model=m)
    r.to_npz(out / "simulation.npz")
    files = simulation_figures(r, out)
    half = r.x[len(r.t) // 2:]
    amps = [(w, float(np.abs(half[:, w.lateral]).max())) for w in m.structure.wheelsets]
    big = max(amps, key=lambda a: a[1])[0]
    print(f"{m.name} at V = {speed:g} m/s for {r.t[-1]:g} s from "
          f"{'the thesis disturbance' if x0 is None else 'the centred equilibrium with --disturbance'}: "
          f"{r.status} ({r.message}); {args.method} in {r.wall_time_s:.2f} s")
    print("  max |lateral displacement| over the second half: "
          + ", ".join(f"{w.label} {1e3 * a:.3f} mm" for w, a in amps) + f" (largest: {big.label})")
    print(f"  wrote {out / 'simulation.csv'}, {out / 'simulation.npz'} and {len(files)} figures")
    return 0


def cmd_study(args) -> int:

    from railhunt.solvers.studies.study import BUILTIN, load_study, plot_study, run_study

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
    from railhunt.tools.commands.profile_study import has_profile_grid, run_profile_study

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
        from railhunt.tools.commands.semiactive_report import report_semi_active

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


def cmd_bifurcation(args) -> int:
    from railhunt.solvers.dynamics.continuation import continue_orbits, nonlinear_speed
    from railhunt.solvers.dynamics.nonlinear import hunting_state

    plot = val.figure_file(args.plot)
    m = _load(args.model)
    u, p = val.settings_without_speed(m, args.set, "the branch is followed in speed; the Hopf point is its start")
    def progress(pt, step, n):
        print(f"\r  step {step}/{n}: V = {pt.speed_mps:.3f} m/s, amplitude {1e3 * pt.amplitude_m:.3f} mm, "
              f"{'stable' if pt.stable else 'unstable'}   ", end="", file=sys.stderr, flush=True)

    start = None
    if args.from_hunting is not None:
        val.speed(m, args.from_hunting, "--from-hunting")
        try:
            start = (hunting_state(m, p, u), args.from_hunting)
        except ValueError as e:
            raise InputError(f"--from-hunting: {e}") from None
        print(f"{m.name}: following the hunting cycle at {args.from_hunting:g} m/s down in speed ...", file=sys.stderr)
    else:
        print(f"{m.name}: following the limit cycles from the Hopf point ...", file=sys.stderr)
    try:
        b = continue_orbits(m, p, u, amplitude0=args.amplitude0, ds=args.ds, n_points=args.points, progress=progress,
                            parametrisation=args.parametrisation, da_max=args.da_max, monodromy=args.monodromy,
                            da_min=args.da_min, start=start)
    finally:
        print(file=sys.stderr)
    nl, how = b.nonlinear_critical_speed_mps, "continuation (lowest stable limit cycle on the branch)"
    nl_status = b.status
    if b.hopf_speed_mps == b.hopf_speed_mps and b.points:
        def ramp_progress(line):
            print(f"\r  {line}   ", end="", file=sys.stderr, flush=True)

        try:
            nl, method, nl_status = nonlinear_speed(m, p, u, b, b.hopf_speed_mps, dwell_s=args.ramp_dwell,
                                                    skip_ramp=args.no_ramp, progress=ramp_progress)
        finally:
            print(file=sys.stderr)
        if method == "ramp":
            how = f"ramp method ({nl_status}; decided by {b.decided_by})"
        elif b.ends_at_grazing and nl == b.grazing_mps:
            how = "continuation (where the branch's flange contact vanishes: grazing-sliding, extrapolated)"
        if nl is None and nl_status.startswith("contradiction"):
            how = "none: the methods contradict each other"
    if plot and b.points:
        from railhunt.tools.figures.dynamics import bifurcation_diagram

        bifurcation_diagram(b, str(plot), (nl, "ramp method" if how.startswith("ramp") else "continuation"))
    hopf_v = b.hopf_speed_mps if b.hopf_speed_mps == b.hopf_speed_mps else None
    out = {
        "model": m.name,
        "linear_critical_speed_mps": hopf_v,
        "nonlinear_critical_speed_mps": nl,
        "nonlinear_method": how,
        "nonlinear_status": nl_status,
        "hopf": b.hopf,
        "folds_mps": b.folds_mps,
        "grazing_mps": b.grazing_mps,
        "ends_at_grazing": b.ends_at_grazing,
        "secondary_bifurcations": [{"speed_mps": v, "kind": k} for v, k in b.secondary],
        "parametrisation": args.parametrisation,
        "status": b.status,
        "orbits": len(b.points),
        "stable_orbits": sum(q.stable for q in b.points),
        "amplitude_wheelset": b.amplitude_wheelset,
        "branch": [{"speed_mps": q.speed_mps, "amplitude_m": q.amplitude_m, "period_s": q.period_s,
                    "stable": q.stable, "max_nontrivial_multiplier": float(sorted(abs(q.multipliers))[-2]),
                    "contact_time_s": None if q.contact_s is None else q.contact_s.tolist(),
                    "wheelset_amplitudes_m": None if q.wheelset_amplitudes_m is None else
                    dict(zip([w.label for w in m.structure.wheelsets], q.wheelset_amplitudes_m.tolist(),
                             strict=True))}
                   for q in b.points],
        "parameters": m.parameter_dict(p),
    }
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    if hopf_v is None:
        print(f"{m.name}: no Hopf point ({b.status}); nothing to continue")
        return 0
    print(f"{m.name}: linear critical speed (Hopf) {hopf_v:.3f} m/s, {b.hopf}; nonlinear critical speed "
          f"{'-' if nl is None else f'{nl:.3f} m/s'} by {how}; branch: {b.status}")
    if nl is None and nl_status != b.status:
        print(f"  {nl_status}")
    labels = [w.label for w in m.structure.wheelsets]
    print(f"  amplitudes (mm) measured on {b.amplitude_wheelset}; per wheelset: {', '.join(labels)}")
    for q in b.points:
        per = "" if q.wheelset_amplitudes_m is None else \
            "  [" + " ".join(f"{1e3 * a:.3f}" for a in q.wheelset_amplitudes_m) + "]"
        print(f"  V = {q.speed_mps:8.3f} m/s  amplitude {1e3 * q.amplitude_m:6.3f} mm  period {q.period_s:.4f} s  "
              f"{'stable' if q.stable else 'unstable'}{per}")
    return 0


def cmd_table(args) -> int:
    from railhunt.solvers.dynamics.critical import critical_speeds
    from railhunt.solvers.studies.tables import THESIS_TABLES, uniform_inputs

    tab = THESIS_TABLES[args.table]
    m = _load(tab["model"])
    v_max = val.speed(m, args.v_max, "--v-max")
    print(f"Table {args.table}: linear critical speed (m/s) [thesis nonlinear value] -- {tab['title']}")
    print("k_px \\ k_py " + "".join(f"{k:>16.3g}" for k in tab["k_py"]))
    for i, kpx in enumerate(tab["k_px"]):
        row = []
        for j, kpy in enumerate(tab["k_py"]):
            r = critical_speeds(m, m.parameters(**tab.get("set", {})), uniform_inputs(m, kpx, kpy),
                                v_max=v_max, n_grid=120)
            vc = r.critical_speed_mps
            th = "-" if tab["thesis"][i][j] is None else tab["thesis"][i][j]
            low = [iv for iv in r.intervals if iv[1] is not None]
            note = "*" if low else " "
            row.append(f"{vc:8.2f}{note}[{th:>4}]" if vc is not None else f"{'-':>8} [{th:>4}]")
        print(f"{kpx:>11.3g} " + "".join(f"{c:>16}" for c in row))
    print("* = a further, bounded instability interval below the hunting onset (see critical-speed)")
    return 0


def cmd_schedule(args) -> int:
    from railhunt.tools.commands.schedule import cmd_schedule as run

    return run(args)


# -- parser ---------------------------------------------------------------------------------------------

def build_parser() -> argparse.ArgumentParser:
    models = available_models()
    model_type = val.model_name(models)
    model_help = f"model name, one of: {', '.join(models)}"
    speed = number("m/s", 0.0, None, lo_open=True)
    positive_s = number("s", 0.0, None, lo_open=True)
    stiffness = number("N/m", 0.0, 1e12, lo_open=True)

    ap = Parser(prog="railhunt", description="Lateral stability (hunting) of railway vehicles. "
                                             f"Models: {', '.join(models)}.")
    ap.add_argument("--debug", action="store_true", help="show the Python traceback of a failure")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)

    def add_model(p):
        p.add_argument("--model", default=val.DEFAULT_MODEL, type=model_type,
                       help=f"{model_help} (default {val.DEFAULT_MODEL})")

    def add_set(p, extra=""):
        p.add_argument("--set", action="append", metavar="NAME=VALUE",
                       help=f"override a parameter or input, SI units (see `railhunt parameters`){extra}")

    r = sub.add_parser("regenerate-model", help="derive models from their specs into the models folder")
    r.add_argument("model", nargs="?", help="shipped model to regenerate (default: all shipped specs)")
    r.add_argument("--all", action="store_true", help="regenerate every model")
    r.add_argument("--check", action="store_true",
                   help="exit 1 naming stale or damaged models (sha256 of every file) instead of writing")
    r.add_argument("--options", help="derivation option set overriding the spec's own: thesis or consistent")
    r.add_argument("--spec", action="append", metavar="FILE",
                   help="generate the vehicle described in a spec file (TOML, see docs/spec.md); repeatable")
    r.add_argument("--jobs", type=val.workers, help=f"worker processes, 1-{val.cpu_count()} (default: one per core)")
    r.add_argument("--full", action="store_true",
                   help="with --check: regenerate and compare every byte (slow) instead of the hashes")
    r.add_argument("--models-dir", metavar="DIR",
                   help="folder to write the models to (default: for --spec the user's models folder, "
                        "RAILHUNT_MODELS; for a shipped model the installed folder if writable, else the user's)")
    r.add_argument("--replace", action="store_true",
                   help="with --spec: let a user model take the name of a shipped one (it then wins in every "
                        "command; `railhunt models` shows which)")
    r.set_defaults(func=cmd_regenerate)

    mo = sub.add_parser("models", help="list the available models and where each is loaded from")
    mo.add_argument("--json", action="store_true", help="print JSON")
    mo.set_defaults(func=cmd_models)

    pa = sub.add_parser("parameters", help="list a model's parameters and inputs: unit, default, valid range")
    add_model(pa)
    pa.add_argument("--json", action="store_true", help="print JSON")
    pa.set_defaults(func=cmd_parameters)

    d = sub.add_parser("demo", help="centred equilibrium, eigenvalues and evaluation time of a model")
    add_model(d)
    d.add_argument("--speed", type=speed, help="forward speed V in m/s (default 30)")
    add_set(d)
    d.add_argument("--no-critical-speed", "--no-vehicle", dest="vehicle", action="store_false",
                   help="skip the model's linear critical speed at the end")
    d.set_defaults(func=cmd_demo)

    c = sub.add_parser("critical-speed", help="linear critical speed and every instability interval")
    add_model(c)
    add_set(c)
    c.add_argument("--v-min", type=speed, default=1.0, help="lowest speed of the scan, m/s (default 1)")
    c.add_argument("--v-max", type=speed, default=150.0,
                   help="highest speed of the scan, m/s (default 150; at most the model's V range)")
    c.add_argument("--grid", type=number("speeds", 10, 100000, integer=True), default=150,
                   help="least number of speeds in the bracketing grid, 10-100000 (default 150); the grid is "
                        "never coarser than 1 m/s and refines itself where the growth rate nearly touches zero")
    c.add_argument("--method", choices=CRITICAL_METHODS, default="linear",
                   help="linear: the eigenvalue onset only (default); thesis, ramp, continuation: also the nonlinear "
                        "critical speed by that method (simulations from the thesis disturbance bisected, the "
                        "ramp down from the hunting motion, or the limit-cycle branch from the Hopf point), with "
                        "the wheelset that decides")
    c.add_argument("--json", action="store_true", help="print one JSON object")
    c.add_argument("--plot", metavar="FILE", help="write a damping-ratio / root-locus figure (PNG, PDF, SVG)")
    c.set_defaults(func=cmd_critical_speed)

    s = sub.add_parser("simulate", help="time simulation from the thesis initial disturbance, with figures")
    add_model(s)
    s.add_argument("--speed", type=speed, help="forward speed V in m/s (or --set V=...)")
    add_set(s)
    s.add_argument("--t-end", type=number("s", 0.0, MAX_T_END_S, lo_open=True), default=10.0,
                   help=f"simulated time in s, (0, {MAX_T_END_S:g}] (default 10)")
    s.add_argument("--method", default="cvodes", choices=SIMULATION_METHODS, help="integrator")
    s.add_argument("--disturbance", action="append", metavar="COORD@BODY=VALUE",
                   help="start from the centred equilibrium with this offset, m or rad (e.g. y@w1=0.005, "
                        "psi@w3=0.002; repeatable; bodies and coordinates as in `railhunt parameters`' structure) "
                        "instead of the thesis disturbance")
    s.add_argument("--rtol", type=number("", 1e-12, 1e-2), default=1e-6,
                   help="relative tolerance, [1e-12, 1e-2] (default 1e-6)")
    s.add_argument("--out", default="out/simulation", help="output folder for data and figures")
    s.set_defaults(func=cmd_simulate)

    st = sub.add_parser("study", help="run a parameter study (built-in thesis-<table> or a TOML file), resumable")
    st.add_argument("study", nargs="?", help="built-in name (thesis-2-3 ... thesis-5-2; see --list) or a TOML file")
    st.add_argument("--list", action="store_true", help="list the built-in studies")
    st.add_argument("--out", help="output folder (default out/<study>); rerunning skips finished cases")
    st.add_argument("--method", choices=["linear", "thesis", "ramp", "continuation", "semi-active", "track-test"],
                    help="override the study's analysis method (built-in studies: thesis)")
    st.add_argument("--workers", type=val.workers,
                    help=f"local worker processes, 1-{val.cpu_count()} (default: one per core; 1 = in-process)")
    st.add_argument("--scheduler", type=val.scheduler,
                    help="Dask scheduler address (tcp://host:port), or 'local' for a LocalCluster")
    st.add_argument("--scheduler-timeout", type=number("s", 0.0, 600.0, lo_open=True), default=10.0,
                    help="seconds to wait for a Dask scheduler to answer, (0, 600] (default 10)")
    st.set_defaults(func=cmd_study)

    bf = sub.add_parser("bifurcation", help="limit-cycle branch from the Hopf point (shooting with saltation "
                                            "matrices across contact switches; pseudo-arclength or amplitude steps)")
    add_model(bf)
    add_set(bf)
    bf.add_argument("--amplitude0", type=number("m", 0.0, 0.01, lo_open=True), default=2e-4,
                    help="lateral amplitude of the first orbit, m, (0, 0.01] (default 2e-4)")
    bf.add_argument("--ds", type=number("", 0.0, 1.0, lo_open=True), default=2e-3,
                    help="first pseudo-arclength step, (0, 1] (default 2e-3)")
    bf.add_argument("--points", type=number("", 1, MAX_POINTS, integer=True), default=20,
                    help=f"continuation steps, 1-{MAX_POINTS} (default 20)")
    bf.add_argument("--parametrisation", choices=["arclength", "amplitude"], default="arclength",
                    help="arclength: pseudo-arclength steps in (orbit, period, speed); amplitude: steps in the leading "
                         "wheelset's amplitude, up to --da-max (for branches that stand vertical in speed, as on a "
                         "conical tread, and through the flange; cannot pass a fold in amplitude)")
    bf.add_argument("--da-max", type=number("m", 0.0, 0.005, lo_open=True), default=1e-3,
                    help="largest amplitude step, m, (0, 0.005] (default 1e-3)")
    bf.add_argument("--da-min", type=number("m", 0.0, 1e-4, lo_open=True), default=1e-7,
                    help="amplitude steps that fail below this hand over to pseudo-arclength, m, (0, 1e-4] "
                         "(default 1e-7; 1e-6 lets a vehicle branch pass where its wheelset's amplitude turns back)")
    bf.add_argument("--from-hunting", type=speed, metavar="V",
                    help="instead of the Hopf point, start on the hunting cycle at V m/s (20 s from the thesis "
                         "disturbance at 1.3 x the linear critical speed, then 60 s at V) and follow it down in "
                         "speed to its fold, or to the grazing where its flange contact is lost and a run leaves the "
                         "cycle: the flange-hunting branch, where the Hopf branch does not reach it "
                         "(pseudo-arclength from --ds; 0.05 suits a flange branch)")
    bf.add_argument("--ramp-dwell", type=number("s", 1.0, 600.0), default=None, metavar="S",
                    help="where the ramp method gives the nonlinear speed: its dwell at each speed in s, [1, 600] "
                         "(default the thesis run length, 10 s for the truck and the vehicle; 60 s brings the "
                         "vehicle's ramp within about 1 %% of the fold on Table 4-3's k_px = 9.12e5 N/m cells, "
                         "benchmarks/RESULTS.md)")
    bf.add_argument("--no-ramp", action="store_true",
                    help="where the branch gives no nonlinear critical speed (a subcritical branch without a fold, "
                         "or one that stops short of the flange), do not fall back on the ramp method (minutes of "
                         "simulation); the answer is then '-'")
    bf.add_argument("--monodromy", choices=["auto", "saltation", "differences"], default="auto",
                    help="orbit Jacobians: CVODES sensitivities (with saltation matrices at contact switches), "
                         "central differences of the flow for every orbit, or auto (above 20 states: differences "
                         "for switching orbits and for tread orbits after the first 4; default)")
    bf.add_argument("--json", action="store_true", help="print one JSON object")
    bf.add_argument("--plot", metavar="FILE", help="write the bifurcation diagram (PNG, PDF, SVG)")
    bf.set_defaults(func=cmd_bifurcation)

    sc = sub.add_parser("schedule-stiffness", help="optimal k_px schedules through nlpsol/IPOPT (time, speed or "
                                                   "curving)")
    sc.add_argument("problem", choices=["time", "speed", "curving"],
                    help="time: k_px(t) per wheelset; speed: k_px(V_op); curving: k_px per wheelset for a curve "
                         "under the stability constraint")
    add_model(sc)
    add_set(sc, "; every value not set is the model's own default")
    sc.add_argument("--speed", type=speed, default=30.0, help="time problem: forward speed in m/s (default 30)")
    sc.add_argument("--horizon", type=number("s", 0.0, 60.0, lo_open=True), default=2.0,
                    help="time problem: horizon in s, (0, 60] (default 2)")
    sc.add_argument("--control-dt", type=positive_s, default=0.1,
                    help="time problem: control interval in s, (0, horizon] (default 0.1)")
    sc.add_argument("--k-lo", type=stiffness, default=2.85e5, help="soft k_px in N/m (default 2.85e5)")
    sc.add_argument("--k-hi", type=stiffness, default=2.85e6, help="stiff k_px in N/m (default 2.85e6)")
    sc.add_argument("--max-iter", type=number("", 1, 10000, integer=True), default=500,
                    help="IPOPT iteration limit, 1-10000 (default 500)")
    sc.add_argument("--max-cpu", type=number("s", 1.0, 1e5), default=600.0,
                    help="time problem: IPOPT CPU-time limit in s, [1, 1e5] (default 600)")
    sc.add_argument("--method", choices=["collocation", "shooting"], default="collocation",
                    help="time problem: Radau collocation of the smooth model (centre plate regularised; default) "
                         "or multiple shooting with CVODES on the exact model")
    sc.add_argument("--collocation-dt", type=number("s", 1e-3, 0.1), default=0.02,
                    help="time problem, collocation: interval in s, [0.001, 0.1], dividing --control-dt "
                         "(default 0.02)")
    sc.add_argument("--start", choices=["stiff", "half"], default="stiff",
                    help="time problem, collocation: IPOPT's initial guess, the passive run with every k_px at "
                         "--k-hi (default) or halfway between --k-lo and --k-hi")
    sc.add_argument("--decay-penalty", type=number("s/mm", 0.0, 1e6), default=0.0,
                    help="time problem: 0 (default) keeps the decay bounds hard; > 0 makes them elastic at this cost "
                         "in the objective (s of stiffness use) per mm (lateral) or mrad (yaw) of violation, "
                         "[0, 1e6]; the status says any violation left (measured: it removes IPOPT's stall on "
                         "dependent active bounds but converges no faster, benchmarks/RESULTS.md)")
    sc.add_argument("--decay-fraction", type=number("", 0.0, 1.0, lo_open=True), default=0.1,
                    help="time problem: the share of the initial amplitude (of each wheelset's lateral "
                         "displacement in m and yaw in rad) the motion must decay to by the end of the horizon, "
                         "(0, 1] (default 0.1)")
    sc.add_argument("--verify-passes", type=number("", 0, 10, integer=True), default=3,
                    help="time problem: while the exact model's re-simulation misses the decay condition by more "
                         "than 10 %%, solve again from the answer with the optimiser's decay fraction divided by "
                         "the miss, at most this many times, 0-10 (default 3)")
    sc.add_argument("--decay-norm", choices=["peak", "rms"], default="rms",
                    help="time problem: the decay condition over the horizon's last 0.3 s, on every wheelset's "
                         "lateral displacement (m) and yaw (rad): its root mean square within the decay fraction "
                         "/ sqrt(2) of the initial amplitude (default; one row each), or every collocation node "
                         "within the decay fraction (one row per node: IPOPT stalls on their dependent active "
                         "bounds above 30 m/s on the vehicle, benchmarks/RESULTS.md)")
    sc.add_argument("--speeds", type=speed, nargs="+", default=[20.0, 30.0, 40.0, 50.0],
                    help="speed problem: operating speeds in m/s")
    sc.add_argument("--margin", type=number("", 1.0, 5.0), default=1.2,
                    help="speed problem: onset >= margin x V_op, [1, 5] (default 1.2)")
    sc.add_argument("--radius", type=number("m", 150.0, 1e5), default=1200.0,
                    help="curving problem: curve radius in m, [150, 1e5] (default 1200)")
    sc.add_argument("--cant-mm", type=number("mm", 0.0, 250.0), default=100.0,
                    help="curving problem: cant in mm, [0, 250] (default 100)")
    sc.add_argument("--objective", choices=["wear", "guiding_force"], default="wear",
                    help="curving problem: minimise the wear numbers (N) or the guiding forces |Sigma Y| (N)")
    sc.add_argument("--json", action="store_true", help="print one JSON object")
    sc.add_argument("--plot", metavar="FILE", help="write a figure (PNG, PDF, SVG)")
    sc.set_defaults(func=cmd_schedule)

    from railhunt.tools.commands.profile import add_parsers as add_profile_commands

    add_profile_commands(sub)

    from railhunt.tools.commands.track import add_parsers as add_track_commands

    add_track_commands(sub)

    t = sub.add_parser("table", help="linear critical-speed grid of a thesis stiffness table beside the thesis")
    t.add_argument("table", choices=["2-4", "3-3", "4-3"], help="thesis table number")
    t.add_argument("--v-max", type=speed, default=200.0, help="highest speed of the scan, m/s (default 200)")
    t.set_defaults(func=cmd_table)
    return ap


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _show_warning(message, category, filename, lineno, file=None, line=None):
    print(f"warning: {_one_line(message)}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    from railhunt.solvers.dynamics.stability import EquilibriumError
    from railhunt.solvers.runtime.interrupt import install_handlers
    from railhunt.solvers.runtime.model import ModelError

    try:
        args = build_parser().parse_args(argv)
    except SystemExit as e:  # --help, or a bad option (already reported on one line)
        return int(e.code or 0)
    if not args.debug:
        warnings.showwarning = _show_warning
    install_handlers()
    try:
        return args.func(args)
    except KeyboardInterrupt as e:
        from railhunt.solvers.studies.study import StudyInterrupted

        what = str(e) if isinstance(e, StudyInterrupted) else "interrupted; nothing half-written is kept"
        print(f"railhunt {args.command}: {what}", file=sys.stderr)
        return 130
    except (InputError, ModelError) as e:
        if args.debug:
            raise
        print(f"railhunt {args.command}: error: {_one_line(e)}", file=sys.stderr)
        return 2
    except ValueError as e:
        if args.debug:
            raise
        print(f"railhunt {args.command}: error: {_one_line(e)}", file=sys.stderr)
        return 2
    except EquilibriumError as e:  # the model itself (its spec), not a numerical accident: no traceback hint
        if args.debug:
            raise
        print(f"railhunt {args.command}: error: {_one_line(e)}", file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001 - the command line never shows a traceback unless asked
        if args.debug:
            raise
        print(f"railhunt {args.command}: failed: {type(e).__name__}: {_one_line(e)} (rerun with --debug for the "
              f"traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
