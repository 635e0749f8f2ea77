"""Wall time of a 20-cell thesis table by the thesis method (target: < 5 min on a 2-core machine), against a
plain baseline in the same process: one classification run (the unit of the bisection) with scipy's Radau on
the numpy transcription of the thesis code with a finite-difference Jacobian.

    python benchmarks/bench_tables.py [--tables 2-4 4-3] [--workers 2]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np  # noqa: E402

from railhunt.solvers import load_model  # noqa: E402
from railhunt.solvers.dynamics.nonlinear import classify  # noqa: E402
from railhunt.solvers.studies.runner import run_study  # noqa: E402
from railhunt.solvers.studies.schema import load_study  # noqa: E402


def one_run_ratio(model_name: str, V: float, t_end: float) -> tuple[float, float]:
    """Seconds for one classification run: railhunt (CVODES on the generated C) and the plain baseline."""
    from baseline import BASELINES, P0, fd_jacobian
    from scipy.integrate import solve_ivp

    m = load_model(model_name)
    u = m.u_default
    p = m.parameters({"V": V})
    t0 = time.perf_counter()
    classify(m, p, u, t_end=t_end)
    t_rh = time.perf_counter() - t0
    P = dict(P0)
    P.update({k: v for k, v in m.parameter_dict(p).items() if k in P})
    P["V"] = V
    base = BASELINES[model_name]
    t0 = time.perf_counter()
    solve_ivp(lambda t, z: base(z, P), (0, t_end), m.initial_state(), method="Radau",
              jac=lambda t, z: fd_jacobian(lambda q: base(q, P), z), rtol=1e-6, atol=1e-9,
              t_eval=np.linspace(0, t_end, 10001))
    return t_rh, time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tables", nargs="+", default=["2-4", "4-3"])
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    for key in args.tables:
        st = load_study(f"thesis-{key}")
        with tempfile.TemporaryDirectory() as td:
            t0 = time.perf_counter()
            rows = run_study(st, td, workers=args.workers, method="thesis")
            wall = time.perf_counter() - t0
        dev = [abs(r["critical_speed_mps"] / r["thesis_critical_speed_mps"] - 1) for r in rows]
        print(f"thesis-{key} ({st.model}): {len(rows)} cells by the thesis method in {wall:.1f} s with "
              f"{args.workers} workers; max deviation from the thesis {100 * max(dev):.1f} %")
    for name, V, T in (("wheelset", 30.0, 10.0), ("vehicle", 18.0, 10.0)):
        a, b = one_run_ratio(name, V, T)
        print(f"one {T:g} s classification run, {name} at {V:g} m/s: railhunt {a:.3f} s, numpy+Radau baseline "
              f"{b:.2f} s, ratio {b / a:.0f}x")


if __name__ == "__main__":
    main()
