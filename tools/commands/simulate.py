"""`railhunt simulate`: a time simulation with its CSV, NPZ and figures."""

from __future__ import annotations

import sys

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.simulate import METHODS, simulate
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.tools import validate as val
from railhunt.tools.commands import shared
from railhunt.tools.output import bar
from railhunt.tools.validate import number

#: Longest simulated time the command line accepts (s); longer runs belong in a script or a study.
MAX_T_END_S = 3600.0


def add_parsers(sub) -> None:
    s = sub.add_parser("simulate", help="time simulation from the thesis initial disturbance, with figures")
    shared.add_model(s)
    s.add_argument("--speed", type=shared.SPEED, help="forward speed V in m/s (or --set V=...)")
    shared.add_set(s)
    s.add_argument("--t-end", type=number("s", 0.0, MAX_T_END_S, lo_open=True), default=10.0,
                   help=f"simulated time in s, (0, {MAX_T_END_S:g}] (default 10)")
    s.add_argument("--method", default="cvodes", choices=METHODS, help="integrator")
    s.add_argument("--disturbance", action="append", metavar="COORD@BODY=VALUE",
                   help="start from the centred equilibrium with this offset, m or rad (e.g. y@w1=0.005, "
                        "psi@w3=0.002; repeatable; bodies and coordinates as in `railhunt parameters`' structure) "
                        "instead of the thesis disturbance")
    s.add_argument("--rtol", type=number("", 1e-12, 1e-2), default=1e-6,
                   help="relative tolerance, [1e-12, 1e-2] (default 1e-6)")
    s.add_argument("--out", default="out/simulation", help="output folder for data and figures")
    s.set_defaults(func=cmd_simulate)


def cmd_simulate(args) -> int:
    # deferred: matplotlib (0.4 s) only when a figure is asked for
    from railhunt.tools.figures.dynamics import simulation_figures

    out = val.out_folder(args.out)
    m = load_model(args.model)
    u, p, speed = val.speed_and_settings(m, args.speed, args.set)

    def progress(f):
        bar(f, f"{100 * f:5.1f} %")

    offsets = val.disturbance(m, args.disturbance)
    x0 = None
    if offsets is not None:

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
