"""Benchmark (not a test): the optimal time schedule of k_px on the full vehicle (issue 14, step 2).

The thesis vehicle at V (default 30 m/s) from its thesis initial disturbance, 2 s horizon, 20 x 4 controls,
k_px in [2.85e5, 2.85e6] N/m.  Reports per speed: IPOPT status, iterations and wall time of the collocation
transcription (smooth rhs, exact Hessian), the re-simulation on the exact model (decayed?, end amplitude), and
the passive yardstick with the same share of stiffness.  Baseline in the same process: the multiple-shooting
transcription on the exact model for a few IPOPT iterations (wall time per iteration).

Usage: python benchmarks/bench_schedule.py [--speeds 25 30 40 ...] [--shooting-iter N] [--disturbance F]
       [--chain]  (each speed from the previous speed's answer) [--decay-norm peak] [--horizon 2]
       [--decay-fraction 0.1]
"""

from __future__ import annotations

import argparse
import platform
import time

from railhunt.solvers import load_model
from railhunt.solvers.control.laws import SwitchingLaw
from railhunt.solvers.control.schedule import compare_on_case, optimal_time_schedule
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.solvers.studies.tables import uniform_inputs

K_LO, K_HI = 2.85e5, 2.85e6


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--speeds", type=float, nargs="+", default=[30.0], help="speeds in m/s")
    ap.add_argument("--shooting-iter", type=int, default=5, help="IPOPT iterations of the shooting baseline")
    ap.add_argument("--max-cpu", type=float, default=180.0, help="IPOPT CPU-time limit per speed in s")
    ap.add_argument("--chain", action="store_true",
                    help="start each speed from the previous speed's schedule (speeds in the order given)")
    ap.add_argument("--disturbance", type=float, default=1.0,
                    help="scale of the thesis initial disturbance (1: 6.35 mm on the leading wheelsets)")
    ap.add_argument("--decay-norm", default="rms", choices=["peak", "rms"],
                    help="the decay condition: each late node bounded, or their root mean square")
    ap.add_argument("--horizon", type=float, default=2.0, help="horizon in s")
    ap.add_argument("--decay-fraction", type=float, default=0.1,
                    help="share of the initial amplitude to decay to by the end of the horizon")
    a = ap.parse_args()
    m = load_model("vehicle")
    u0 = uniform_inputs(m, K_LO, 5.84e5)
    xe = equilibrium(m, m.parameters({"V": a.speeds[0]}), u0)
    x0 = xe + a.disturbance * (m.initial_state() - xe)
    print(f"machine: {platform.machine()} python {platform.python_version()}")
    if a.shooting_iter > 0:
        p = m.parameters({"V": a.speeds[0]})
        s = optimal_time_schedule(m, p, u0, x0, K_LO, K_HI, method="shooting", max_iter=a.shooting_iter)
        base = s.wall_time_s / max(s.iterations, 1)
        print(f"baseline shooting at {a.speeds[0]:g} m/s: {s.iterations} iterations in {s.wall_time_s:.1f} s "
              f"({base:.2f} s per iteration), {s.status}")
    else:
        base = None
    print("V m/s | status | iterations | solve s | s/iteration (ratio to shooting) | use s | re-sim decayed | "
          "end mm | passive same share: share, decayed, linear onset m/s")
    prev = None
    for V in a.speeds:
        p = m.parameters({"V": V})
        t0 = time.perf_counter()
        s = optimal_time_schedule(m, p, u0, x0, K_LO, K_HI, max_cpu_s=a.max_cpu, horizon_s=a.horizon,
                                  start_schedule=prev if a.chain else None, decay_norm=a.decay_norm,
                                  decay_fraction=a.decay_fraction)
        prev = s
        rows = compare_on_case(m, p, u0, x0, a.horizon, K_LO, K_HI, s,
                               [SwitchingLaw("relative_yaw", K_LO, K_HI, 0.0)], a.decay_fraction, a.decay_norm)
        opt, passive = rows[0], rows[1]
        share = (opt["stiffness_use_s"] / (a.horizon * len(m.input_indices("k_px"))))
        u = u0.copy()
        u[m.input_indices("k_px")] = K_LO + share * (K_HI - K_LO)
        onset = critical_speeds(m, p, u, v_max=150.0).critical_speed_mps
        per = s.wall_time_s / max(s.iterations, 1)
        ratio = f" ({base / per:.0f}x faster)" if base else ""
        print(f"{V:g} | {s.status} | {s.iterations} | {s.wall_time_s:.1f} | {per:.2f}{ratio} | "
              f"{opt['stiffness_use_s']:.3f} | {opt['decayed']} | {1e3 * opt['end_amplitude_m']:.3f} | "
              f"{share:.2f}, {passive['decayed']}, {onset} | decay ratio (<= 1 meets it): stiff "
              f"{s.stiff_decay_ratio:.2f}, schedule {opt['decay_ratio']:.2f}, passive {passive['decay_ratio']:.2f} "
              f"({time.perf_counter() - t0:.0f} s in all)", flush=True)


if __name__ == "__main__":
    main()
