"""Benchmarks (not tests): evaluation, simulation and critical-speed timings against a plain numpy baseline
run in the same process.  Usage: python benchmarks/bench.py [--quick] > benchmarks/RESULTS.md"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))
from baseline import BASELINES, P0, fd_jacobian  # noqa: E402

from railhunt.solvers import load_model  # noqa: E402
from railhunt.solvers.dynamics.critical import critical_speeds  # noqa: E402
from railhunt.solvers.dynamics.simulate import simulate  # noqa: E402
from railhunt.solvers.runtime.model import Model  # noqa: E402


def best(f, repeat=5, number=1):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            f()
        ts.append((time.perf_counter() - t0) / number)
    return min(ts)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    rows_eval, rows_sim, rows_cs, rows_flange = [], [], [], []
    for name in ("wheelset", "truck", "vehicle"):
        c, vm = load_model(name), Model(name, backend="vm")
        base = BASELINES[name]
        x = c.initial_state()
        t_c = c.timing(repeat=20000)
        t_vm = vm.timing(repeat=500)
        t_np = best(lambda base=base, x=x: fd_jacobian(base, x), repeat=3, number=20 if name == "wheelset" else 3)
        ops = vm.functions["rhs"].n_instructions() + vm.functions["jac_x"].n_instructions()
        ops_flat = None
        try:
            ops_flat = (vm.functions["rhs"].expand().n_instructions()
                        + vm.functions["jac_x"].expand().n_instructions())
        except RuntimeError:
            pass
        rows_eval.append((name, c.nx, t_c, t_vm, t_np, ops, ops_flat, c.manifest["c_bytes"]))

        vc = critical_speeds(c, n_grid=60, v_max=150).critical_speed_mps
        V = round(0.95 * vc, 1)
        p = c.parameters(V=V)
        r1 = simulate(c, p, t_end=10.0)
        t1 = best(lambda p=p, c=c: simulate(c, p, t_end=10.0), repeat=3)
        t_radau = None
        try:
            t0 = time.perf_counter()
            simulate(c, p, t_end=10.0, method="radau")
            t_radau = time.perf_counter() - t0
        except Exception as e:  # noqa: BLE001 - reported in the table
            t_radau = f"failed: {str(e)[:40]}"
        pd = c.parameter_dict(p)
        P = dict(P0)
        P.update({k: v for k, v in pd.items() if k in P})
        P["V"] = V
        t0 = time.perf_counter()
        sol = solve_ivp(lambda t, z, P=P, base=base: base(z, P), (0, 10.0), x, method="Radau",
                        jac=lambda t, z, P=P, base=base: fd_jacobian(lambda q: base(q, P), z),
                        rtol=1e-6, atol=1e-9, t_eval=np.linspace(0, 10, 10001))
        t_base = time.perf_counter() - t0
        err = np.abs(sol.y.T[: len(r1.t)] - r1.x[: sol.y.shape[1]]).max() if sol.success else float("nan")
        rows_sim.append((name, V, r1.status, t1, t_radau, t_base, sol.success, err))

        V2 = round(1.15 * vc, 1)
        r2 = simulate(c, c.parameters(V=V2), t_end=10.0)
        amp = np.abs(r2.x[len(r2.t) // 2:, 0]).max()
        rows_flange.append((name, V2, r2.status, r2.wall_time_s, amp, r2.stats))
        t_cs = best(lambda c=c: critical_speeds(c, v_min=1.0, v_max=150.0, n_grid=150), repeat=3)
        rows_cs.append((name, vc, t_cs))
        if args.quick:
            break

    print("# Benchmarks\n")
    print(f"Machine: {platform.machine()}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, "
          f"Python {platform.python_version()}; run with `python benchmarks/bench.py`.\n")
    print("## rhs + jac_x evaluation (one call from Python, buffered)\n")
    print("| model | states | compiled C | CasADi VM | numpy rhs + FD Jacobian | C speed-up vs numpy | "
          "instructions (rhs + jac_x, nested) | flattened | ns per instruction (C) | C source |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, nx, t_c, t_vm, t_np, ops, ops_flat, cb in rows_eval:
        print(f"| {name} | {nx} | {t_c * 1e6:.2f} us | {t_vm * 1e6:.1f} us | {t_np * 1e6:.0f} us | "
              f"{t_np / t_c:.0f}x | {ops} | {ops_flat or '-'} | "
              f"{(t_c / ops_flat * 1e9) if ops_flat else float('nan'):.2f} | {cb / 1024:.0f} KiB |")
    print("\n## 10 s simulation from the thesis initial state at 0.95 V_c\n")
    print("| model | V (m/s) | status | CVODES (compiled, exact J) | scipy Radau (compiled, exact J) | "
          "scipy Radau + numpy rhs + FD J | speed-up | max |difference| to baseline |")
    print("|---|---|---|---|---|---|---|---|")
    for name, V, st, t1, tr, tb, ok, err in rows_sim:
        trs = f"{tr:.2f} s" if isinstance(tr, float) else tr
        print(f"| {name} | {V} | {st} | {t1:.3f} s | {trs} | {tb:.2f} s{'' if ok else ' (failed)'} | "
              f"{tb / t1:.0f}x | {err:.1e} |")
    print("\n## 10 s simulation hunting into flange contact (1.15 V_c), CVODES\n")
    print("| model | V (m/s) | status | wall time | amplitude of y_w1 (mm) | chunk fallbacks |")
    print("|---|---|---|---|---|---|")
    for name, V, st, t, amp, stt in rows_flange:
        print(f"| {name} | {V} | {st} | {t:.2f} s | {1e3 * amp:.2f} | {stt['fallbacks']} |")
    print("\n## Linear critical speed (instability-interval search 1-150 m/s, 150-speed grid, Hopf polish)\n")
    print("| model | V_c (m/s) | wall time |")
    print("|---|---|---|")
    for name, vc, t in rows_cs:
        print(f"| {name} | {vc:.3f} | {t:.3f} s |")


if __name__ == "__main__":
    main()
