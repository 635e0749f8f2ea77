"""Benchmark (not a test): spec vehicles against the thesis vehicle, in the same process.

Generation (derive + CasADi + emit) of each spec vehicle, and the compiled rhs + jac_x per call and per
wheelset, as a ratio to the thesis vehicle (the plain baseline here: the same generator on the thesis's own
topology).  Usage: python benchmarks/bench_specs.py
"""

from __future__ import annotations

import platform
import tempfile
import time
from pathlib import Path

from railhunt.modelgen.emit.writer import generate_into
from railhunt.solvers import load_model


def main() -> None:
    rows = []
    base = None
    for name in ("vehicle", "vehicle_mixed", "vehicle_3axle", "vehicle_yaw_dampers", "wagon_2axle"):
        with tempfile.TemporaryDirectory() as td:
            t0 = time.perf_counter()
            timing = generate_into(name, None, Path(td))
            gen = time.perf_counter() - t0
        m = load_model(name)
        t_eval = min(m.timing(repeat=3000) for _ in range(5))
        n_w = len(m.structure.wheelsets)
        per_w = t_eval / n_w
        if base is None:
            base = per_w
        rows.append((name, m.nx, n_w, gen, timing["derive_s"], timing["casadi_s"], t_eval, per_w, per_w / base))
    print(f"spec vehicles on {platform.machine()}, Python {platform.python_version()}")
    print()
    print("| model | states | wheelsets | generation s (derive + CasADi) | rhs + jac_x us | per wheelset us "
          "| ratio per wheelset vs vehicle |")
    print("|---|---|---|---|---|---|---|")
    for name, nx, nw, gen, d, c, t, pw, ratio in rows:
        print(f"| {name} | {nx} | {nw} | {gen:.1f} ({d:.1f} + {c:.1f}) | {1e6 * t:.2f} | {1e6 * pw:.2f} | "
              f"{ratio:.2f} |")


if __name__ == "__main__":
    main()
