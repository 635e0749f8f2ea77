"""Nonlinear critical speed by time simulation: the thesis method (bisection on decaying vs sustained).

Classification rule (stated, and tested on clear cases): after the thesis's initial disturbance, the lateral
displacement of the leading wheelset is cut into windows of ``window_s`` seconds and A_k is the largest
|y_w - y_w*| in window k (y_w* the centred equilibrium).  The motion is

* "decaying" when A_last < ``decay_ratio`` * A_(last-2) (still shrinking over the last two windows) or
  A_last < ``floor_m`` (settled at the centre);
* "sustained" otherwise (growing, a limit cycle, or flange hunting).

The critical speed is bisected between a decaying and a sustained speed to ``tol_mps``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .model import Model
from .simulate import simulate
from .stability import equilibrium


@dataclass
class Classification:
    speed_mps: float
    verdict: str           # "decaying" | "sustained" | "derailed"
    amplitudes_m: list[float]
    final_amplitude_m: float


@dataclass
class NonlinearResult:
    model: str
    method: str
    critical_speed_mps: float | None
    status: str
    bracket_mps: tuple[float | None, float | None]
    runs: list[Classification] = field(default_factory=list)


def classify(model: Model, p: np.ndarray, u: np.ndarray | None = None, t_end: float = 20.0,
             window_s: float = 2.0, decay_ratio: float = 0.97, floor_m: float = 1e-5,
             state: str | None = None, x0=None) -> Classification:
    """Simulate from the thesis's initial disturbance and classify the motion (rule in the module docstring)."""
    name = state or model.state_names[0]
    r = simulate(model, p, x0=x0, t_end=t_end, inputs=u)
    V = float(p[model.params["V"].index])
    if r.status == "derailed":
        return Classification(V, "derailed", [], float("nan"))
    xe = equilibrium(model, p, u)
    y = r.state(name) - xe[model.state_names.index(name)]
    n_w = int(round(window_s / (r.t[1] - r.t[0])))
    amps = [float(np.abs(y[k:k + n_w]).max()) for k in range(0, len(y) - n_w + 1, n_w)]
    if len(amps) < 3:
        raise ValueError(f"t_end = {t_end} s gives fewer than three {window_s} s windows")
    decaying = amps[-1] < decay_ratio * amps[-3] or amps[-1] < floor_m
    return Classification(V, "decaying" if decaying else "sustained", amps, amps[-1])


def thesis_method(model: Model, p: np.ndarray | None = None, u: np.ndarray | None = None,
                  v_lo: float = 5.0, v_hi: float = 150.0, tol_mps: float = 0.1, guess: float | None = None,
                  **classify_kw) -> NonlinearResult:
    """Bisect the speed (m/s) at which the response to the thesis disturbance stops decaying."""
    p = model.p_default if p is None else np.asarray(p, dtype=float)
    iv = model.params["V"].index
    runs: list[Classification] = []

    def at(V):
        q = p.copy()
        q[iv] = V
        c = classify(model, q, u, **classify_kw)
        runs.append(c)
        return c.verdict != "decaying"

    lo, hi = v_lo, v_hi
    if guess is not None and v_lo < guess < v_hi:
        # bracket by stepping from a guess (e.g. the linear hunting onset), so that a separate low-speed
        # instability interval below it is not mistaken for the hunting onset
        hi = min(v_hi, 1.05 * guess)
        for _ in range(12):
            if at(hi) or hi >= v_hi:
                break
            hi = min(v_hi, 1.1 * hi)
        lo = max(v_lo, 0.95 * guess)
        for _ in range(12):
            if not at(lo) or lo <= v_lo:
                break
            hi, lo = lo, max(v_lo, lo / 1.1)
    if at(lo):
        return NonlinearResult(model.name, "thesis", None, f"sustained already at {lo:g} m/s", (None, lo), runs)
    if not at(hi):
        return NonlinearResult(model.name, "thesis", None, f"decaying up to {hi:g} m/s", (hi, None), runs)
    while hi - lo > tol_mps:
        mid = 0.5 * (lo + hi)
        if at(mid):
            hi = mid
        else:
            lo = mid
    return NonlinearResult(model.name, "thesis", 0.5 * (lo + hi), "bracketed", (lo, hi), runs)


@dataclass
class RampResult:
    model: str
    critical_speed_mps: float | None
    status: str
    speeds_mps: np.ndarray
    amplitudes_m: np.ndarray
    rate_mps2: float


def ramp_method(model: Model, p: np.ndarray | None = None, u: np.ndarray | None = None, v_start: float = 80.0,
                v_stop: float = 5.0, rate_mps2: float = 0.5, segment_s: float = 0.5, warm_s: float = 10.0,
                die_m: float = 2e-4, state: str | None = None) -> RampResult:
    """Deceleration method: settle on the hunting motion at ``v_start`` (m/s), then lower the speed at
    ``rate_mps2`` (m/s^2) in constant-speed segments of ``segment_s`` (s) and report the speed at which the
    oscillation of ``state`` (default the first wheelset's lateral displacement) dies, i.e. its amplitude per
    segment about the centred equilibrium falls below ``die_m`` (m) and keeps falling.
    """
    p = model.p_default if p is None else np.asarray(p, dtype=float)
    iv = model.params["V"].index
    name = state or model.state_names[0]
    k = model.state_names.index(name)
    q = p.copy()
    q[iv] = v_start
    r = simulate(model, q, t_end=warm_s, inputs=u)
    x = r.x[-1]
    V = v_start
    speeds, amps = [], []
    dv = rate_mps2 * segment_s
    while V > v_stop:
        q[iv] = V
        xe = equilibrium(model, q, u)
        seg = simulate(model, q, x0=x, t_end=segment_s, inputs=u, stop_on_derailment=False)
        x = seg.x[-1]
        speeds.append(V)
        amps.append(float(np.abs(seg.x[:, k] - xe[k]).max()))
        if len(amps) >= 3 and amps[-1] < die_m and amps[-1] <= amps[-2] <= amps[-3]:
            # first speed of the final decay below die_m, refined by linear interpolation of the amplitude
            j = next(i for i in range(len(amps)) if all(a < die_m for a in amps[i:]))
            if j == 0:
                return RampResult(model.name, None, f"no hunting at {v_start:g} m/s", np.array(speeds),
                                  np.array(amps), rate_mps2)
            a0, a1 = amps[j - 1], amps[j]
            vc = speeds[j - 1] - (speeds[j - 1] - speeds[j]) * (a0 - die_m) / max(a0 - a1, 1e-30)
            return RampResult(model.name, float(vc), "oscillation died", np.array(speeds), np.array(amps), rate_mps2)
        V -= dv
    return RampResult(model.name, None, f"still oscillating at {v_stop:g} m/s", np.array(speeds), np.array(amps),
                      rate_mps2)
