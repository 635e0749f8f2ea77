"""Validation run (not a test): the continuation's fold against the ramp method on subcritical cells (issue 14).

For every cell of a thesis table (default Table 2-4, the single wheelset) and for the constant-conicity
wheelset: the linear Hopf speed, the branch of limit cycles by amplitude continuation through two-point contact
(``continue_orbits(parametrisation="amplitude")``), its Hopf type and first fold, and on subcritical cells the
ramp method's nonlinear critical speed (bisected to 1 %) from 1.3 x the Hopf speed.  The two are independent:
one is a fold of computed periodic orbits, the other the lowest speed at which a decelerating simulation keeps
hunting.  Reports each cell's relative difference and the wall time of both (the ramp is the baseline, in the
same process).

Usage: python benchmarks/bench_folds.py [--table 2-4] [--cells 0 1 ...] [--no-conical] [--points 30] [--da-min 1e-6]
       [--decide V ...]  (120 s runs at those speeds instead, where fold and ramp disagree)
       [--from-hunting V]  (the branch from the cycle a run settles on at V m/s instead of from the Hopf point)
       [--ramp-dwell S ...]  (only the ramp, with each of these dwells in s, to compare with a fold found before)
"""

from __future__ import annotations

import argparse
import itertools
import platform
import time

import numpy as np

from railhunt.solvers import load_model
from railhunt.solvers.dynamics.continuation import continue_orbits
from railhunt.solvers.dynamics.nonlinear import hunting_state, ramp_method
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.dynamics.stability import equilibrium
from railhunt.solvers.studies.tables import THESIS_TABLES, uniform_inputs


def cell(m, p, u, label: str, points: int, da_min: float | None = None, from_hunting: float | None = None) -> None:
    t0 = time.perf_counter()
    def progress(pt, step, n):
        # each orbit as it is found (a vehicle branch runs for many minutes)
        print(f"#   orbit {step}/{n}: {1e3 * pt.amplitude_m:.3f} mm, {pt.speed_mps:.3f} m/s, "
              f"{'stable' if pt.stable else 'unstable'}, {time.perf_counter() - t0:.0f} s", flush=True)

    extra = {} if da_min is None else {"da_min": da_min}   # else continue_orbits' own default
    if from_hunting is not None:   # the flange-hunting branch, from the cycle a run settles on (as the CLI does)
        extra = {"start": (hunting_state(m, p, u), from_hunting), "ds": 0.05}
    b = continue_orbits(m, p, u, n_points=points, parametrisation="amplitude", da_max=1e-3, progress=progress,
                        **extra)
    t_cont = time.perf_counter() - t0
    # a branch from a run may end without a fold where its flange contact vanishes (grazing-sliding)
    fold = b.folds_mps[0] if b.folds_mps else (b.grazing_mps if b.ends_at_grazing else None)
    a_max = max((q.amplitude_m for q in b.points), default=float("nan"))
    row = f"{label} | {b.hopf_speed_mps:.2f} | {b.hopf} | "
    row += ((f"{fold:.2f}" + ("" if b.folds_mps else " (grazing)")) if fold else "none")
    row += f" | {1e3 * a_max:.2f} | {len(b.points)} | {t_cont:.0f} | "
    if b.hopf != "subcritical" and not fold:
        print(row + "- | - | - |", b.status, flush=True)
        return
    # a fold below the Hopf speed is compared whatever hopf_kind says: on nearly neutral cone cycles the first
    # orbits' stability is noise
    t0 = time.perf_counter()
    r = ramp_method(m, p, u, v_start=1.3 * b.hopf_speed_mps, rate_mps2=0.05)
    t_ramp = time.perf_counter() - t0
    vr = r.critical_speed_mps
    diff = f"{100 * (fold - vr) / vr:+.2f} %" if (fold and vr) else "-"
    print(row + (f"{vr:.2f}" if vr else "none") + f" | {diff} | {t_ramp:.0f} |", b.status, "; ramp:", r.status,
          flush=True)


def ramps(m, p, u, label: str, dwells: list[float]) -> None:
    """The ramp method alone from 1.3 x the Hopf speed at 0.05 m/s^2, once with each dwell (s): its bias below a
    fold, where the motion decays slowly, shrinks as the dwell grows (``ramp_method``)."""
    from railhunt.solvers.dynamics.critical import critical_speeds

    vc = critical_speeds(m, p, u).critical_speed_mps
    for dw in dwells:
        t0 = time.perf_counter()
        r = ramp_method(m, p, u, v_start=1.3 * vc, rate_mps2=0.05, dwell_s=dw)
        vr = r.critical_speed_mps
        print(f"{label} | Hopf {vc:.2f} m/s | dwell {dw:g} s | ramp " + (f"{vr:.2f}" if vr else "none")
              + f" m/s | {time.perf_counter() - t0:.0f} s | {r.status}", flush=True)


def decide(m, p, u, speeds: list[float], t_end: float = 120.0, start_mm: float = 8.05,
           from_speed: float | None = None) -> None:
    """Where fold and ramp disagree: long runs from the model's initial disturbance scaled so that the leading
    wheelset starts ``start_mm`` off centre (just below the flange), the envelope of its lateral displacement
    (mm) at 5, 30, 60, 90 and 115 s: growing or steady is flange hunting, shrinking is decay.  With
    ``from_speed`` (m/s) each run starts instead from the end of a 20 s run at that speed (the ramp's start:
    the flange-hunting motion, which a branch of its own may carry below the continuation's fold)."""
    lead = m.structure.wheelsets[0].lateral

    def at(V):
        """Parameters at V, the equilibrium there and the scaled disturbance."""
        q = p.copy()
        q[m.speed_index] = V
        xe = equilibrium(m, q, u)
        dx = m.initial_state() - xe
        return q, xe, xe + dx * (start_mm * 1e-3 / abs(dx[lead]))

    x_hunt = None
    if from_speed is not None:
        q, _, x0 = at(from_speed)
        x_hunt = simulate(m, q, x0=x0, t_end=20.0, inputs=u).x[-1]
    for V in speeds:
        q, xe, x0 = at(V)
        x0 = x0 if x_hunt is None else x_hunt
        t0 = time.perf_counter()
        r = simulate(m, q, x0=x0, t_end=t_end, inputs=u, dt_out=2e-3)
        y = np.abs(r.x[:, lead] - xe[lead])
        env = [1e3 * y[(r.t >= s - 1) & (r.t <= s + 1)].max() if r.t[-1] >= s else np.nan
               for s in (5, 30, 60, 90, 115)]
        print(f"# V {V:g} m/s: envelope mm " + ", ".join(f"{e:.2f}" for e in env)
              + f" ({r.status}, {time.perf_counter() - t0:.0f} s)", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--table", default="2-4", choices=sorted(THESIS_TABLES), help="thesis table")
    ap.add_argument("--cells", type=int, nargs="*", help="cell numbers in row-major order (default all)")
    ap.add_argument("--no-conical", action="store_true", help="skip the constant-conicity wheelset")
    ap.add_argument("--points", type=int, default=30, help="continuation steps per branch")
    ap.add_argument("--da-min", type=float, default=None, help="amplitude step (m) below which pseudo-arclength "
                    "takes over (default: continue_orbits' da_min)")
    ap.add_argument("--decide", type=float, nargs="+", metavar="V",
                    help="instead of the continuation: 120 s runs at these speeds (m/s) from 8.05 mm, each cell")
    ap.add_argument("--from-speed", type=float, metavar="V",
                    help="with --decide: start each run from the end of a 20 s run at this speed (m/s)")
    ap.add_argument("--from-hunting", type=float, metavar="V",
                    help="continue instead from the cycle the hunting motion settles on at this speed (m/s), down "
                         "in speed by pseudo-arclength (the flange-hunting branch of the stiff cells)")
    ap.add_argument("--ramp-dwell", type=float, nargs="+", metavar="S",
                    help="instead of the continuation: the ramp alone with each of these dwells (s), each cell")
    a = ap.parse_args()
    tab = THESIS_TABLES[a.table]
    m = load_model(tab["model"])
    p = m.parameters(tab["set"])
    print(f"machine: {platform.machine()} python {platform.python_version()}")
    if not a.decide and not a.ramp_dwell:
        print("cell (k_px, k_py N/m) | Hopf m/s | Hopf type | fold m/s | largest amplitude mm | orbits | "
              "continuation s | ramp m/s | fold vs ramp | ramp s | status")
    cells = list(itertools.product(tab["k_px"], tab["k_py"]))
    for i, (kx, ky) in enumerate(cells):
        if (a.cells is None or i in a.cells) and a.ramp_dwell:
            ramps(m, p, uniform_inputs(m, kx, ky), f"{a.table} ({kx:.3g}, {ky:.3g})", a.ramp_dwell)
        elif (a.cells is None or i in a.cells) and a.decide:
            print(f"{a.table} ({kx:.3g}, {ky:.3g})")
            decide(m, p, uniform_inputs(m, kx, ky), a.decide, from_speed=a.from_speed)
        elif a.cells is None or i in a.cells:
            cell(m, p, uniform_inputs(m, kx, ky), f"{a.table} ({kx:.3g}, {ky:.3g})", a.points, a.da_min,
                 a.from_hunting)
    if not a.no_conical and not a.decide and not a.ramp_dwell:
        mc = load_model("wheelset_conical")
        cell(mc, mc.p_default, mc.u_default, "wheelset_conical (defaults)", a.points)


if __name__ == "__main__":
    main()
