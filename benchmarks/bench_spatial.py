"""The three-dimensional Cooperrider car (issue 31) beside the thesis vehicle, in one process: generation of its
model (derivation, CasADi functions, C, manifest), compiled rhs + jac_x per wheelset, a 10 s hunting run at
1.05 x its linear critical speed from the thesis disturbance, and its linear critical speed.  Every figure is also
given as a ratio to the thesis vehicle's, measured in the same process (the baseline).

Usage: python benchmarks/bench_spatial.py
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from railhunt.modelgen.emit.writer import generate_into
from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.simulate import simulate

CAR, BASE = "cooperrider_car", "vehicle"


def _best(fn, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as td:
        gen = {}
        for name in (CAR, BASE):
            out = Path(td, name)
            out.mkdir()
            gen[name] = _best(lambda n=name, o=out: generate_into(n, None, o), repeat=1)
    rows.append(("generation (s)", gen[CAR], gen[BASE]))
    models = {n: load_model(n) for n in (CAR, BASE)}
    per_w = {n: m.timing("rhs+jac_x") / len(m.structure.wheelsets) for n, m in models.items()}
    rows.append(("rhs + jac_x per wheelset (us)", 1e6 * per_w[CAR], 1e6 * per_w[BASE]))
    vc = {n: critical_speeds(m).critical_speed_mps for n, m in models.items()}
    lin = {n: _best(lambda m=m: critical_speeds(m)) for n, m in models.items()}
    rows.append(("linear critical speed (s)", lin[CAR], lin[BASE]))
    run = {}
    for n, m in models.items():
        p = m.with_speed(m.p_default, 1.05 * vc[n])
        run[n] = _best(lambda m=m, p=p: simulate(m, p, t_end=10.0), repeat=2)
    rows.append(("10 s run at 1.05 V_c, CVODES (s)", run[CAR], run[BASE]))
    print(f"linear critical speeds: {CAR} {vc[CAR]:.3f} m/s, {BASE} {vc[BASE]:.3f} m/s")
    print(f"{'':36s} {CAR:>16s} {BASE:>10s} {'ratio':>7s}")
    for what, a, b in rows:
        print(f"{what:36s} {a:16.4g} {b:10.4g} {a / b:7.2f}")


if __name__ == "__main__":
    main()
