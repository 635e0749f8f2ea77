"""Benchmark (not a test): the Jacobian an integrator asks a compiled model for.

CVODES's Newton matrix needs d xdot/dx.  CasADi differentiates ``<model>_rhs`` through the library's
``jac_<model>_rhs``, which by CasADi's convention returns the Jacobian with respect to every input (x, u, p).
The generated ``jac_<model>_rhs`` computes only the blocks its caller asks for; ``jac_<model>_rhs_all`` (in the
same library) is CasADi's own version, which computes all three whatever the caller needs: it is the baseline,
run in the same process on the same state.

Usage: python benchmarks/bench_jacobian.py
"""

from __future__ import annotations

import platform
import time

import casadi as ca
import numpy as np

from railhunt.solvers import load_model


def per_call(f: ca.Function, args: list[np.ndarray], outputs: list[int], repeat: int = 5000) -> float:
    """Mean time (s) of one buffered call of ``f`` that asks for ``outputs`` only (the others NULL)."""
    buf, trigger = f.buffer()
    keep = [np.ascontiguousarray(a, dtype=float) for a in args]
    for i, a in enumerate(keep):
        buf.set_arg(i, memoryview(a))
    outs = {i: np.zeros(f.nnz_out(i)) for i in outputs}
    for i, o in outs.items():
        buf.set_res(i, memoryview(o))
    trigger()
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(repeat):
            trigger()
        best = min(best, (time.perf_counter() - t0) / repeat)
    return best


def main() -> None:
    print(f"# {platform.processor() or platform.machine()}")
    print("| model | states | jac_<m>_rhs_all, every block (baseline) us | jac_<m>_rhs, d xdot/dx only us | ratio | "
          "through CasADi's MX jacobian us |")
    print("|---|---|---|---|---|---|")
    for name in ("wheelset", "truck", "vehicle"):
        m = load_model(name)
        lib = m.library
        x = m.initial_state()
        args = [x, m.u_default, m.p_default, np.zeros(m.nx)]
        t_all = per_call(ca.external(f"jac_{name}_rhs_all", str(lib)), args, [0, 1, 2])
        t_x = per_call(ca.external(f"jac_{name}_rhs", str(lib)), args, [0])
        f = m.functions["rhs"]
        xs, us, ps = ca.MX.sym("x", m.nx), ca.MX.sym("u", m.nu), ca.MX.sym("p", m.np)
        jac = ca.Function("jac_through_mx", [xs, us, ps], [ca.densify(ca.jacobian(f(xs, us, ps), xs))])
        t_mx = per_call(jac, args[:3], [0])
        print(f"| {name} | {m.nx} | {1e6 * t_all:.2f} | {1e6 * t_x:.2f} | {t_all / t_x:.2f} | {1e6 * t_mx:.2f} |",
              flush=True)


if __name__ == "__main__":
    main()
