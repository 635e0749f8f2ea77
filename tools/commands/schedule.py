"""`railhunt schedule-stiffness`: optimal k_px schedules in time or speed (solvers/control/schedule.py)."""

from __future__ import annotations

import json
import sys
import time

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.control.curving_schedule import OBJECTIVES, curving_schedule
from railhunt.solvers.control.laws import SwitchingLaw
from railhunt.solvers.control.schedule import (
    DECAY_NORMS,
    PROBLEMS,
    STARTS,
    TRANSCRIPTIONS,
    VERIFY_RATIO,
    compare_on_case,
    speed_schedule,
    stiff_decay_ratio,
    verified_time_schedule,
)
from railhunt.solvers.dynamics.stability import start_state
from railhunt.tools import validate as val
from railhunt.tools.commands import shared
from railhunt.tools.validate import InputError, number


def add_parsers(sub) -> None:
    sc = sub.add_parser("schedule-stiffness", help="optimal k_px schedules through nlpsol/IPOPT (time, speed or "
                                                   "curving)")
    sc.add_argument("problem", choices=PROBLEMS,
                    help="time: k_px(t) per wheelset; speed: k_px(V_op); curving: k_px per wheelset for a curve "
                         "under the stability constraint")
    shared.add_model(sc)
    shared.add_set(sc, "; every value not set is the model's own default")
    sc.add_argument("--speed", type=shared.SPEED, default=30.0, help="time problem: forward speed in m/s (default 30)")
    sc.add_argument("--horizon", type=number("s", 0.0, 60.0, lo_open=True), default=2.0,
                    help="time problem: horizon in s, (0, 60] (default 2)")
    sc.add_argument("--control-dt", type=shared.POSITIVE_S, default=0.1,
                    help="time problem: control interval in s, (0, horizon] (default 0.1)")
    sc.add_argument("--k-lo", type=shared.STIFFNESS, default=2.85e5, help="soft k_px in N/m (default 2.85e5)")
    sc.add_argument("--k-hi", type=shared.STIFFNESS, default=2.85e6, help="stiff k_px in N/m (default 2.85e6)")
    sc.add_argument("--max-iter", type=number("", 1, 10000, integer=True), default=500,
                    help="IPOPT iteration limit, 1-10000 (default 500)")
    sc.add_argument("--max-cpu", type=number("s", 1.0, 1e5), default=600.0,
                    help="time problem: IPOPT CPU-time limit in s, [1, 1e5] (default 600)")
    sc.add_argument("--method", choices=TRANSCRIPTIONS, default="collocation",
                    help="time problem: Radau collocation of the smooth model (centre plate regularised; default) "
                         "or multiple shooting with CVODES on the exact model")
    sc.add_argument("--collocation-dt", type=number("s", 1e-3, 0.1), default=0.02,
                    help="time problem, collocation: interval in s, [0.001, 0.1], dividing --control-dt "
                         "(default 0.02)")
    sc.add_argument("--start", choices=STARTS, default="stiff",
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
    sc.add_argument("--decay-norm", choices=DECAY_NORMS, default="rms",
                    help="time problem: the decay condition over the horizon's last 0.3 s, on every wheelset's "
                         "lateral displacement (m) and yaw (rad): its root mean square within the decay fraction "
                         "/ sqrt(2) of the initial amplitude (default; one row each), or every collocation node "
                         "within the decay fraction (one row per node: IPOPT stalls on their dependent active "
                         "bounds above 30 m/s on the vehicle, benchmarks/RESULTS.md)")
    sc.add_argument("--speeds", type=shared.SPEED, nargs="+", default=[20.0, 30.0, 40.0, 50.0],
                    help="speed problem: operating speeds in m/s")
    sc.add_argument("--margin", type=number("", 1.0, 5.0), default=1.2,
                    help="speed problem: onset >= margin x V_op, [1, 5] (default 1.2)")
    sc.add_argument("--radius", type=number("m", 150.0, 1e5), default=1200.0,
                    help="curving problem: curve radius in m, [150, 1e5] (default 1200)")
    sc.add_argument("--cant-mm", type=number("mm", 0.0, 250.0), default=100.0,
                    help="curving problem: cant in mm, [0, 250] (default 100)")
    sc.add_argument("--objective", choices=OBJECTIVES, default="wear",
                    help="curving problem: minimise the wear numbers (N) or the guiding forces |Sigma Y| (N)")
    sc.add_argument("--json", action="store_true", help="print one JSON object")
    sc.add_argument("--plot", metavar="FILE", help="write a figure (PNG, PDF, SVG)")
    sc.set_defaults(func=cmd_schedule)


def cmd_schedule(args) -> int:
    from railhunt.tools.figures.agg import plt  # deferred: matplotlib (0.4 s) only when a figure is asked for

    val.figure_file(args.plot)
    m = load_model(args.model)
    u, p = val.settings_without_speed(m, args.set, "give the speed with --speed (time problem) or --speeds "
                                                   "(speed problem), m/s")
    _check(args, m)
    if args.problem == "curving":
        return _curving(args, m, p, u, plt)
    if args.problem == "speed":
        return _speed(args, m, p, u, plt)
    return _time(args, m, p, u, plt)


def _check(args, m) -> None:
    """Every option of the problem asked for, against the model, before anything is solved."""
    if not m.input_indices("k_px"):
        raise InputError(f"--model {m.name} has no primary stiffness input k_px to schedule")
    if not args.k_lo < args.k_hi:
        raise InputError(f"--k-lo {args.k_lo:g} N/m must be below --k-hi {args.k_hi:g} N/m")
    if args.problem in ("time", "curving"):
        val.speed(m, args.speed, "--speed")
        if args.problem == "curving":
            val.speed(m, args.speed * args.margin, "--speed x --margin")
            if not m.structure.track:
                raise InputError(f"--model {m.name} has no track inputs; regenerate it")
        if args.control_dt > args.horizon:
            raise InputError(f"--control-dt {args.control_dt:g} s must not exceed --horizon {args.horizon:g} s")
        per = args.control_dt / args.collocation_dt
        if args.problem == "time" and args.method == "collocation" and abs(per - round(per)) > 1e-9 * per:
            raise InputError(f"--collocation-dt {args.collocation_dt:g} s must divide --control-dt "
                             f"{args.control_dt:g} s into whole intervals")
    else:
        for v in args.speeds:
            val.speed(m, v, "--speeds")
            val.speed(m, v * args.margin, "--speeds x --margin")


def _speed(args, m, p, u, plt) -> int:
    """The speed problem: the smallest uniform k_px whose linear onset is ``--margin`` x each operating speed."""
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


def _time(args, m, p, u, plt) -> int:
    """The time problem: k_px(t) per wheelset from IPOPT, verified on the exact model and compared with the
    switching laws on the same case."""
    q = m.with_speed(p, args.speed)
    x0 = start_state(m, q)
    t0 = time.perf_counter()
    how = (f"Radau collocation every {args.collocation_dt:g} s of the smooth model" if args.method == "collocation"
           else "multiple shooting on the exact model")
    print(f"time schedule of {m.name} at {args.speed:g} m/s over {args.horizon:g} s (IPOPT, {how}) ...",
          file=sys.stderr)
    ratio = stiff_decay_ratio(m, q, u, x0, args.k_lo, args.k_hi, args.horizon, args.decay_fraction,
                              args.decay_norm)
    if ratio > 1:   # IPOPT takes minutes to say "infeasible"; say why first
        print(f"note: with --k-hi on every wheelset the motion misses the decay condition by {ratio:.2g}x "
              f"(--decay-fraction {args.decay_fraction:g} within --horizon {args.horizon:g} s): the problem is "
              f"likely infeasible; lengthen --horizon or raise --decay-fraction", file=sys.stderr)
    def said(rec):
        print(f"  IPOPT with decay fraction {rec['decay_fraction']:.3g}: {rec['ipopt_status']}, "
              f"{rec['iterations']} iterations, {rec['wall_time_s']:.0f} s; on the exact model the decay "
              f"condition at {rec['exact_decay_ratio']:.2f} of its bound", file=sys.stderr)

    sched, passes = verified_time_schedule(
        m, q, u, x0, k_lo=args.k_lo, k_hi=args.k_hi, passes=args.verify_passes, progress=said,
        horizon_s=args.horizon, control_dt_s=args.control_dt, max_iter=args.max_iter, max_cpu_s=args.max_cpu,
        method=args.method, collocation_dt_s=args.collocation_dt, start=args.start,
        decay_penalty=args.decay_penalty, decay_norm=args.decay_norm, decay_fraction=args.decay_fraction,
        # collocation starts from a passive run: from a law's run IPOPT stalled on the vehicle (500 iterations at
        # 30 m/s, measured)
        warm_law=SwitchingLaw("relative_yaw", args.k_lo, args.k_hi, threshold=5e-4)
        if args.method == "shooting" else None)
    laws = [SwitchingLaw("relative_yaw", args.k_lo, args.k_hi, threshold=t) for t in (0.0, 0.001, 0.003)] + [
        SwitchingLaw("yaw_work", args.k_lo, args.k_hi)]
    rows = compare_on_case(m, q, u, x0, args.horizon, args.k_lo, args.k_hi, sched, laws, args.decay_fraction,
                           args.decay_norm)
    wall = time.perf_counter() - t0
    clean = [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]
    data = {"problem": "time", "model": m.name, "speed_mps": args.speed, "method": sched.method,
            "ipopt_status": sched.status, "success": sched.success, "ipopt_iterations": sched.iterations,
            "solve_time_s": sched.wall_time_s, "wall_time_s": wall, "stiff_decay_ratio": sched.stiff_decay_ratio,
            "verified": bool(rows[0]["decay_ratio"] <= VERIFY_RATIO), "passes": passes,
            "t_control_s": sched.t_control_s.tolist(), "k_px": sched.k_px.tolist(), "comparison": clean}
    if args.json:
        print(json.dumps(data, indent=1))
    else:
        print(f"IPOPT ({sched.method}): {sched.status} after {sched.iterations} iterations in "
              f"{sched.wall_time_s:.1f} s; stiffness use {sched.stiffness_use_s:.3f} s "
              f"(sum over wheelsets of the time at k_hi-equivalent)")
        print(f"  {'run (full model)':28s} {'use s':>7s} {'peak a_c':>9s} {'decay s':>8s} {'end mm':>7s} "
              f"{'away':>5s} {'decay cond.':>11s}")
        for r in clean:
            dec = "-" if r["decay_time_s"] is None else f"{r['decay_time_s']:.2f}"
            acc = r["peak_carbody_accel_mps2"]
            print(f"  {r['name']:28s} {r['stiffness_use_s']:7.3f} {'-' if acc is None else f'{acc:.3f}':>9s} "
                  f"{dec:>8s} {1e3 * r['end_amplitude_m']:7.3f} {r['away_share']:5.2f} {r['decay_ratio']:11.2f}")
        print("  (decay cond.: each wheelset's lateral displacement and yaw over the horizon's last 0.3 s against "
              "the decay bound, <= 1 meets it)")
    if args.plot:
        _time_figure(args, m, sched, rows, plt)
    # the answer counts only once the exact model confirms it: an open-loop schedule above the soft vehicle's onset
    # amplifies the optimiser's model error (smooth centre plate, collocation), at 60 m/s into flange hunting
    verified = rows[0]["decay_ratio"] <= VERIFY_RATIO
    if not verified:
        print(f"not verified: on the exact model the schedule misses the decay condition by "
              f"{rows[0]['decay_ratio']:.3g}x (IPOPT on the smooth model: {sched.status}; end amplitude "
              f"{1e3 * rows[0]['end_amplitude_m']:.3g} mm, the largest wheelset's lateral displacement); do not "
              f"use it", file=sys.stderr)
    elif not sched.success:
        print("IPOPT did not converge; its last iterate decays on the exact model: feasible, not optimal",
              file=sys.stderr)
    return 0 if verified else 1


def _time_figure(args, m, sched, rows, plt) -> None:
    """The schedule per wheelset, and the lateral motion of the wheelset that moves most under each run."""
    fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t_steps = np.append(sched.t_control_s, args.horizon)    # the last interval drawn to the horizon
    for j in range(sched.k_px.shape[1]):
        axs[0].step(t_steps, np.append(sched.k_px[:, j], sched.k_px[-1, j]), where="post",
                    label=f"wheelset {j + 1}")
    ratio_opt = rows[0]["decay_ratio"]
    axs[0].set_title(f"{m.name} at {args.speed:g} m/s: schedule uses {rows[0]['stiffness_use_s']:.2f} wheelset-s "
                     f"of {args.horizon * sched.k_px.shape[1]:g}; decay condition at {ratio_opt:.2f} of its bound "
                     f"({'verified' if ratio_opt <= VERIFY_RATIO else 'NOT verified'})", fontsize=9)
    axs[0].set_ylabel("k_px (N/m)")
    axs[0].legend(fontsize=7)
    # the wheelset that moves most under the schedule, whichever it is
    lat = [w.lateral for w in m.structure.wheelsets]
    big = m.structure.wheelsets[int(np.argmax(np.abs(rows[0]["_result"].x[:, lat]).max(axis=0)))]
    for r in rows:
        res = r["_result"]
        axs[1].plot(res.t, 1e3 * res.x[:, big.lateral], lw=0.8, label=r["name"])
    axs[1].axvspan(args.horizon - 0.3, args.horizon, color="0.9", zorder=0, label="decay window (last 0.3 s)")
    axs[1].set_xlabel("time (s)")
    axs[1].set_ylabel(f"{big.label} lateral displacement (mm)")
    axs[1].legend(fontsize=7)
    for a in axs:
        a.grid(True)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=110)


def _curving(args, m, p, u, plt) -> int:

    print(f"curving schedule of {m.name} at {args.speed:g} m/s on R = {args.radius:g} m, {args.cant_mm:g} mm cant "
          f"(IPOPT) ...", file=sys.stderr)
    r = curving_schedule(m, p, u, args.speed, args.radius, args.cant_mm * 1e-3 / 1.5, margin=args.margin,
                         objective=args.objective)
    data = {"problem": "curving", "model": m.name, **r.__dict__}
    if args.json:
        print(json.dumps(data, indent=1))
    else:
        print(f"IPOPT: {r.status} in {r.wall_time_s:.1f} s; minimise {r.objective} on R = {r.radius_m:g} m at "
              f"{r.speed_mps:g} m/s with linear onset >= {r.required_mps:.1f} m/s (verified: "
              f"{'-' if r.linear_onset_mps is None else f'{r.linear_onset_mps:.2f}'} m/s)")
        for w, k in zip(r.wheelsets, r.k_px, strict=True):
            print(f"  {w['wheelset']}: k_px {k:10.4g} N/m  angle of attack {1e3 * w['angle_of_attack_rad']:7.3f} mrad  "
                  f"Sigma Y {1e-3 * w['sum_Y_N']:7.2f} kN  T gamma {w['wear_number_N']:7.2f} N")
        print(f"  objective {r.objective_value:.3f} N; passive: " + ", ".join(
            f"k_px {k} N/m -> {v['objective_N']:.3f} N (onset {v['linear_onset_mps']:.1f} m/s)"
            for k, v in r.passive.items()))
    if args.plot:
        fig, ax = plt.subplots(figsize=(6.5, 4))
        ax.bar([w["wheelset"] for w in r.wheelsets], r.k_px)
        ax.set_yscale("log")
        ax.set_ylabel("optimal k_px (N/m)")
        ax.set_title(f"{m.name}: min {r.objective} on R {r.radius_m:g} m at {r.speed_mps:g} m/s, onset >= "
                     f"{r.required_mps:.1f} m/s", fontsize=9)
        ax.grid(True, axis="y", which="both")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
    return 0 if r.success else 1
