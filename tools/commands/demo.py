"""`railhunt demo`: a model's centred equilibrium, eigenvalues, evaluation time and linear critical speed."""

from __future__ import annotations

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.dynamics import stability
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.runtime.model import Model
from railhunt.tools import validate as val
from railhunt.tools.commands import shared


def add_parsers(sub) -> None:
    d = sub.add_parser("demo", help="centred equilibrium, eigenvalues and evaluation time of a model")
    shared.add_model(d)
    d.add_argument("--speed", type=shared.SPEED, help="forward speed V in m/s (default 30)")
    shared.add_set(d)
    d.add_argument("--no-critical-speed", "--no-vehicle", dest="vehicle", action="store_false",
                   help="skip the model's linear critical speed at the end")
    d.set_defaults(func=cmd_demo)


def cmd_demo(args) -> int:

    m = load_model(args.model)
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
