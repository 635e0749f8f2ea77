"""Benchmark (not a test): the simulated on-track test (issue 13).

The thesis vehicle at its linear critical speed over 2 km of ERRI-high track (seed 0), tangent and with a
R = 1200 m curve, at several integrator tolerances: wall time, real-time factor (simulated / wall time) and the
criteria, so that the tolerance's effect on the answer is measured beside its speed.  Baseline in the same
process: the same vehicle and speed on perfect tangent track from the thesis initial disturbance for the same
simulated time, without track inputs (the plain `simulate`).

Usage: python benchmarks/bench_track.py [--quick]
"""

from __future__ import annotations

import platform
import sys
import tempfile
import time
from pathlib import Path

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.ontrack.run import run_track_test
from railhunt.solvers.track.inputs import track_inputs
from railhunt.solvers.track.irregularity import synthesise
from railhunt.solvers.track.route import load_route, tangent

CURVE = """
[[segment]]
type = "tangent"
length_m = 400
[[segment]]
type = "transition"
length_m = 150
[[segment]]
type = "curve"
length_m = 1000
radius_m = 1200
cant_mm = 100
direction = "left"
[[segment]]
type = "transition"
length_m = 150
[[segment]]
type = "tangent"
length_m = 300
"""


def main() -> None:
    quick = "--quick" in sys.argv
    m = load_model("vehicle")
    vc = critical_speeds(m).critical_speed_mps
    p = m.parameters({"V": vc})
    u = m.u_default.copy()
    length = 600.0 if quick else 2000.0
    with tempfile.TemporaryDirectory() as td:
        path = Path(td) / "curve.toml"
        path.write_text(CURVE)
        curve = load_route(path)
    routes = {"tangent": tangent(length), "R 1200 m curve": curve if not quick else tangent(length)}
    irr = synthesise("erri_high", length, seed=0)
    print(f"# vehicle at its linear critical speed {vc:.2f} m/s, {length:g} m of ERRI-high track; "
          f"{platform.processor() or platform.machine()}")
    print("| route | rtol | simulated s | wall s | x real time | vs baseline | sum_Y_rms kN | bogie_accel m/s^2 | "
          "Y/Q 2 m | sum_Y_2m kN |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, route in routes.items():
        track = track_inputs(m, p, route, irr)
        t_sim = (track.s_end - track.s_start) / vc
        t0 = time.perf_counter()
        simulate(m, p, t_end=t_sim, inputs=u, dt_out=2e-3)
        base = time.perf_counter() - t0
        for rtol in ((1e-6, 1e-5, 1e-4) if not quick else (1e-5,)):
            r = run_track_test(m, p, u, track, rtol=rtol)
            c = r.criteria
            print(f"| {name} | {rtol:g} | {r.sim.t[-1]:.1f} | {r.wall_time_s:.2f} | {r.realtime_factor:.1f} | "
                  f"{r.wall_time_s / base:.2f} | {c['sum_Y_rms']['value']:.3f} | {c['bogie_accel_rms']['value']:.3f} | "
                  f"{c['Y_over_Q_2m']['value']:.4f} | {c['sum_Y_2m']['value']:.3f} |", flush=True)
        print(f"| {name}: baseline (perfect track, thesis disturbance, no track inputs) | 1e-06 | {t_sim:.1f} | "
              f"{base:.2f} | {t_sim / base:.1f} | 1.00 | | | | |")


if __name__ == "__main__":
    main()
