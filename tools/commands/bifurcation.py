"""`railhunt bifurcation`: the limit-cycle branch and the nonlinear critical speed it gives."""

from __future__ import annotations

import json
import sys

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.continuation import MONODROMY, PARAMETRISATIONS, continue_orbits
from railhunt.solvers.dynamics.nonlinear import hunting_state
from railhunt.solvers.dynamics.nonlinear_speed import nonlinear_speed
from railhunt.tools import validate as val
from railhunt.tools.commands import shared
from railhunt.tools.validate import InputError, number

#: Largest number of continuation steps of `bifurcation`.
MAX_POINTS = 1000


def add_parsers(sub) -> None:
    bf = sub.add_parser("bifurcation", help="limit-cycle branch from the Hopf point (shooting with saltation "
                                            "matrices across contact switches; pseudo-arclength or amplitude steps)")
    shared.add_model(bf)
    shared.add_set(bf)
    bf.add_argument("--amplitude0", type=number("m", 0.0, 0.01, lo_open=True), default=2e-4,
                    help="lateral amplitude of the first orbit, m, (0, 0.01] (default 2e-4)")
    bf.add_argument("--ds", type=number("", 0.0, 1.0, lo_open=True), default=2e-3,
                    help="first pseudo-arclength step, (0, 1] (default 2e-3)")
    bf.add_argument("--points", type=number("", 1, MAX_POINTS, integer=True), default=20,
                    help=f"continuation steps, 1-{MAX_POINTS} (default 20)")
    bf.add_argument("--parametrisation", choices=PARAMETRISATIONS, default="arclength",
                    help="arclength: pseudo-arclength steps in (orbit, period, speed); amplitude: steps in the leading "
                         "wheelset's amplitude, up to --da-max (for branches that stand vertical in speed, as on a "
                         "conical tread, and through the flange; cannot pass a fold in amplitude)")
    bf.add_argument("--da-max", type=number("m", 0.0, 0.005, lo_open=True), default=1e-3,
                    help="largest amplitude step, m, (0, 0.005] (default 1e-3)")
    bf.add_argument("--da-min", type=number("m", 0.0, 1e-4, lo_open=True), default=1e-7,
                    help="amplitude steps that fail below this hand over to pseudo-arclength, m, (0, 1e-4] "
                         "(default 1e-7; 1e-6 lets a vehicle branch pass where its wheelset's amplitude turns back)")
    bf.add_argument("--from-hunting", type=shared.SPEED, metavar="V",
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
    bf.add_argument("--monodromy", choices=MONODROMY, default="auto",
                    help="orbit Jacobians: CVODES sensitivities (with saltation matrices at contact switches), "
                         "central differences of the flow for every orbit, or auto (above 20 states: differences "
                         "for switching orbits and for tread orbits after the first 4; default)")
    bf.add_argument("--json", action="store_true", help="print one JSON object")
    bf.add_argument("--plot", metavar="FILE", help="write the bifurcation diagram (PNG, PDF, SVG)")
    bf.set_defaults(func=cmd_bifurcation)


def cmd_bifurcation(args) -> int:

    plot = val.figure_file(args.plot)
    m = load_model(args.model)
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
        # deferred: matplotlib (0.4 s) only when a figure is asked for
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
        "origin": b.origin,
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
    kind = b.hopf if b.origin == "hopf" else "the branch followed from a simulated cycle"
    print(f"{m.name}: linear critical speed (Hopf) {hopf_v:.3f} m/s, {kind}; nonlinear critical speed "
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
