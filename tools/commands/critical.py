"""`railhunt critical-speed` and `table`: linear critical speeds (and a nonlinear one by a chosen method)."""

from __future__ import annotations

import json
import sys

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.nonlinear_speed import CRITICAL_METHODS, nonlinear_critical_speed
from railhunt.solvers.studies.tables import THESIS_TABLES, uniform_inputs
from railhunt.tools import validate as val
from railhunt.tools.commands import shared
from railhunt.tools.output import bar
from railhunt.tools.validate import InputError, number


def add_parsers(sub) -> None:
    c = sub.add_parser("critical-speed", help="linear critical speed and every instability interval")
    shared.add_model(c)
    shared.add_set(c)
    c.add_argument("--v-min", type=shared.SPEED, default=1.0, help="lowest speed of the scan, m/s (default 1)")
    c.add_argument("--v-max", type=shared.SPEED, default=150.0,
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

    t = sub.add_parser("table", help="linear critical-speed grid of a thesis stiffness table beside the thesis")
    t.add_argument("table", choices=list(THESIS_TABLES), help="thesis table number")
    t.add_argument("--v-max", type=shared.SPEED, default=200.0, help="highest speed of the scan, m/s (default 200)")
    t.set_defaults(func=cmd_table)


def cmd_critical_speed(args) -> int:

    plot = val.figure_file(args.plot)
    m = load_model(args.model)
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
        # deferred: matplotlib (0.4 s) only when a figure is asked for
        from railhunt.tools.figures.dynamics import damping_vs_speed

        damping_vs_speed(r, str(plot))
    nl = None
    if args.method != "linear" and r.critical_speed_mps is not None:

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


def cmd_table(args) -> int:

    tab = THESIS_TABLES[args.table]
    m = load_model(tab["model"])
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
