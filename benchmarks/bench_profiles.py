"""Benchmark (not a test): real-profile contact geometry and tabulated-contact models (issue 12).

* the contact-geometry table of S1002/UIC60 1:40, 0.05 mm steps over +-12 mm (481 steps), against the issue's
  2 s;
* equivalent conicity (both methods, 13 amplitudes) on that table;
* compiled rhs + jac_x of the tabulated vehicle against the closed-form thesis vehicle, in the same process;
* optionally (``--table``) the 20-cell Table 4-3 by the thesis method on vehicle_s1002.

Usage: python benchmarks/bench_profiles.py [--table]
"""

from __future__ import annotations

import platform
import sys
import tempfile
import time

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.wheelrail import conicity as co
from railhunt.solvers.wheelrail import contact_geometry as cg
from railhunt.solvers.wheelrail import profile_io as pi


def _table_time(p, ys, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        steps = cg.table(p, ys)
        best = min(best, time.perf_counter() - t0)
    return best, steps


def main() -> None:
    w, r = pi.load("S1002", "wheel"), pi.load("UIC60", "rail")
    p = cg.pair(w, w, r, r, cg.Setup())
    ys = np.arange(-12e-3, 12.00001e-3, 0.05e-3)
    t_tab, steps = _table_time(p, ys)
    t0 = time.perf_counter()
    ev = cg.events(p, steps)
    t_ev = time.perf_counter() - t0
    dr = np.array([s.delta_r_m for s in steps])
    t0 = time.perf_counter()
    co.conicity(ys, dr, np.arange(1.0, 7.01, 0.5) * 1e-3)
    t_con = time.perf_counter() - t0
    print(f"profiles and tabulated contact on {platform.machine()}, Python {platform.python_version()}")
    print()
    print("| what | wall s |")
    print("|---|---|")
    print(f"| contact table S1002/UIC60 1:40, {len(ys)} steps (0.05 mm over +-12 mm), rolling wheelset | "
          f"{t_tab:.2f} |")
    print(f"| its {len(ev)} jumps and two-point events located to 1 um by bisection | {t_ev:.2f} |")
    print(f"| equivalent conicity, 13 amplitudes, Annex B + C | {t_con:.2f} |")
    print()
    base = load_model("vehicle")
    tab = load_model("vehicle_s1002")
    tb = min(base.timing(repeat=3000) for _ in range(5))
    tt = min(tab.timing(repeat=3000) for _ in range(5))
    print("| model | states | rhs + jac_x us | ratio vs vehicle |")
    print("|---|---|---|---|")
    print(f"| vehicle (closed-form new wheel) | {base.nx} | {1e6 * tb:.2f} | 1.00 |")
    print(f"| vehicle_s1002 (tabulated S1002/UIC60, 4 branches per wheel) | {tab.nx} | {1e6 * tt:.2f} | "
          f"{tt / tb:.2f} |")
    # the cost of a tabulated contact depends on how many branches carry load where it is evaluated: at the
    # thesis disturbance (leading wheelsets 6.35 mm, trailing 3 mm) 1-2 per wheel, at the centred equilibrium
    # two on each wheel (S1002's tread branches overlap about y = 0)
    print()
    print("| state | vehicle us | vehicle_s1002 us | ratio |")
    print("|---|---|---|---|")
    for label, fb, ft in (("thesis disturbance", base.initial_state(), tab.initial_state()),
                          ("centred equilibrium", np.zeros(base.nx), np.zeros(tab.nx))):
        b = min(base.timing(repeat=3000, x=fb) for _ in range(5))
        t = min(tab.timing(repeat=3000, x=ft) for _ in range(5))
        print(f"| {label} | {1e6 * b:.2f} | {1e6 * t:.2f} | {t / b:.2f} |")
    if "--table" in sys.argv:
        import dataclasses

        from railhunt.solvers.studies.runner import run_study
        from railhunt.solvers.studies.schema import load_study

        st = dataclasses.replace(load_study("thesis-4-3", method="thesis"), model="vehicle_s1002", thesis=None,
                                 name="thesis-4-3-s1002")
        with tempfile.TemporaryDirectory() as td:
            t0 = time.perf_counter()
            rows = run_study(st, td, workers=2, method="thesis")
            dt = time.perf_counter() - t0
        print()
        print(f"Table 4-3 grid by the thesis method on vehicle_s1002: {len(rows)} cells in {dt:.0f} s")
        def fmt(v):
            return "-" if v is None else f"{v:.2f}"

        for row in rows:
            print(f"  k_px {row['k_px']:.3g} k_py {row['k_py']:.3g}: {fmt(row['critical_speed_mps'])} m/s "
                  f"(linear {fmt(row.get('linear_critical_speed_mps'))}) {row.get('status') or ''}")


if __name__ == "__main__":
    main()
