"""Speeds and amplitudes of a vehicle under a semi-active stiffness law (thesis section 5.2), by simulation.

A law that is soft while the motion is small leaves the linearisation at the centre equal to the soft passive
vehicle, so every controlled case reports two speeds:

* the **onset speed**: the lowest speed at which a tiny disturbance (the thesis's disturbance scaled to
  ``tiny_m`` of leading-wheelset lateral displacement) is not decaying -- the centre has lost stability
  (decaying: on the wheelset that moves most the last quarter's largest |y_w - y*| is below 0.995 x the third
  quarter's, or below 1e-5 x the scale, *and* not above the initial displacement);
* the **flange-hunting speed**: the lowest speed at which the motion from the thesis's full disturbance
  (6.35 mm) still reaches flange contact in the last quarter of the run: any wheel in two-point or flange
  contact by its contact regime (``nonlinear.off_tread``), which counts a wheel sliding along the two-point
  boundary (its excursion stays at y_FC, so a test "excursion > y_FC" misses it);

and the amplitude of the bounded motion at a stated speed.  Both speeds are bisected to ``tol_rel``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np

from railhunt.solvers.control.laws import SwitchingLaw, controller, metrics
from railhunt.solvers.dynamics.critical import critical_speeds
from railhunt.solvers.dynamics.nonlinear import judge, lateral_motion, run_length_s
from railhunt.solvers.dynamics.simulate import simulate
from railhunt.solvers.dynamics.stability import equilibrium, start_state
from railhunt.solvers.runtime.model import Model


@dataclass
class Run:
    speed_mps: float
    growing: bool           # not decaying (the module rule of nonlinear.py, on the wheelset that moves most)
    flange: bool            # flange contact in the last quarter of the run (any wheel)
    amplitude_m: float      # largest |y_w - y*| of any wheelset in the last quarter (m)
    fraction_stiff: float
    switches_per_s: float
    peak_carbody_accel_mps2: float | None
    decay_time_s: float | None
    wheelset: str = ""      # label of the wheelset that decides (largest in flange contact, else largest B2)


def run_law(model: Model, p: np.ndarray, u0: np.ndarray, law: SwitchingLaw | None, V: float, scale: float = 1.0,
            t_end: float | None = None, dt_out: float = 2e-3) -> Run:
    """Simulate from ``scale`` times the thesis disturbance at ``V`` (m/s) under ``law`` (None = passive)."""
    q = np.asarray(p, dtype=float).copy()
    q[model.speed_index] = V
    t_end = run_length_s(model) if t_end is None else t_end
    xe = equilibrium(model, q, u0 if law is None else controller(model, law, u0).u_base)
    x0 = xe + scale * (start_state(model, q) - xe)
    ctrl = None if law is None else controller(model, law, u0)
    r = simulate(model, q, x0=x0, t_end=t_end, inputs=u0 if ctrl is None else None, control=ctrl, dt_out=dt_out)
    if r.status == "derailed":  # climbed beyond the flange region: flange hunting, whatever else
        return Run(V, True, True, float("nan"), float("nan"), float("nan"), None, None)
    m = metrics(model, r, ctrl, xe)
    j = judge(model, r, xe, floor_m=1e-5 * scale)
    # decaying: the module rule of nonlinear.py (``judge``), and still inside the initial disturbance.  The second
    # condition matters for laws that are soft below a threshold: from a tiny disturbance the unstable centre lets
    # the motion grow until the law acts, and the bounded motion there may wax and wane (b2 < b1) -- it has left
    # the centre all the same, so it is not decaying
    a0 = float(lateral_motion(model, x0[None, :], xe).max())
    growing = not j.decaying or float(j.b2_m[j.deciding]) > a0
    return Run(V, growing, bool(j.off_tread.any()), float(j.b2_m.max()), m.fraction_stiff, m.switches_per_s,
               m.peak_carbody_accel_mps2, m.decay_time_s, model.structure.wheelsets[j.deciding].label)


def _lowest_speed(pred: Callable[[float], bool], v_lo: float, v_hi: float, tol_rel: float) -> tuple[float | None, str]:
    """Lowest speed (m/s) in [v_lo, v_hi] where ``pred`` holds, by bisection (pred monotone in V)."""
    if pred(v_lo):
        return None, f"already at {v_lo:g} m/s"
    if not pred(v_hi):
        return None, f"not up to {v_hi:g} m/s"
    lo, hi = v_lo, v_hi
    while hi - lo > tol_rel * hi:
        mid = 0.5 * (lo + hi)
        if pred(mid):
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi), "bracketed"


def law_speeds(model: Model, p: np.ndarray, u0: np.ndarray, law: SwitchingLaw | None, v_lo: float = 8.0,
               v_hi: float = 120.0, tol_rel: float = 0.02, tiny_m: float = 1e-4, amplitude_speed_mps: float = 30.0,
               dt_out: float = 2e-3) -> dict:
    """Onset and flange-hunting speeds (m/s) of ``law`` and the bounded amplitude (m) at ``amplitude_speed_mps``."""
    x0 = model.initial_state()
    scale = tiny_m / float(np.abs(x0[[w.lateral for w in model.structure.wheelsets]]).max())
    onset, s1 = _lowest_speed(lambda V: run_law(model, p, u0, law, V, scale, dt_out=dt_out).growing, v_lo, v_hi,
                              tol_rel)
    flange, s2 = _lowest_speed(lambda V: run_law(model, p, u0, law, V, 1.0, dt_out=dt_out).flange, v_lo, v_hi,
                               tol_rel)
    at = run_law(model, p, u0, law, amplitude_speed_mps, 1.0, dt_out=dt_out)
    return {"onset_speed_mps": onset, "onset_status": s1, "flange_hunting_speed_mps": flange, "flange_status": s2,
            "bounded_amplitude_m": None if at.flange else at.amplitude_m, "amplitude_speed_mps": amplitude_speed_mps,
            "fraction_stiff": at.fraction_stiff, "switches_per_s": at.switches_per_s,
            "peak_carbody_accel_mps2": at.peak_carbody_accel_mps2, "decay_time_s": at.decay_time_s,
            "law": "passive" if law is None else law.kind, **({} if law is None else {"law_settings": asdict(law)})}


def passive_tradeoff(model: Model, p: np.ndarray, u0: np.ndarray, k_lo: float, k_hi: float, n: int = 9,
                     target: str = "k_px") -> list[dict]:
    """The yardstick: linear onset speed (m/s) for constant ``target`` stiffness between k_lo and k_hi (N/m),
    against the fraction of time stiff it corresponds to, f = (k - k_lo)/(k_hi - k_lo) (1 at k_hi)."""

    out = []
    idx = model.input_indices(target)
    for f in np.linspace(0.0, 1.0, n):
        u = np.asarray(u0, dtype=float).copy()
        u[idx] = k_lo + f * (k_hi - k_lo)
        r = critical_speeds(model, p, u, v_max=150.0, n_grid=100)
        out.append({"fraction_stiff": float(f), target: float(u[idx[0]]), "onset_speed_mps": r.critical_speed_mps})
    return out
